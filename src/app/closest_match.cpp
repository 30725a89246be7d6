#include "closest_match.h"

#include <algorithm>

namespace arap::app {
namespace {

std::string_view withoutDashes(std::string_view name) {
  const auto start = name.find_first_not_of('-');
  return start == std::string_view::npos ? std::string_view() : name.substr(start);
}

}  // namespace

int editDistance(std::string_view a, std::string_view b) {
  // Three rows of the dynamic programme: the swap of two adjacent characters looks two rows back.
  const std::size_t columns = b.size() + 1;
  std::vector<int> twoBack(columns), previous(columns), current(columns);
  for (std::size_t j = 0; j < columns; ++j) previous[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = static_cast<int>(i);
    for (std::size_t j = 1; j < columns; ++j) {
      const int substitution = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitution});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], twoBack[j - 2] + 1);
      }
    }
    std::swap(twoBack, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  const std::string_view typed = withoutDashes(word);
  // A third of the word: one slip in a short word, two in "max-iteratoins"; never a whole other word.
  const int allowed = static_cast<int>(typed.size() / 3);
  std::optional<std::string> best;
  int bestDistance = allowed + 1;
  for (const std::string& candidate : candidates) {
    const int distance = editDistance(typed, withoutDashes(candidate));
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

}  // namespace arap::app
