#include "supernodal_layout.h"

#include <algorithm>
#include <numeric>

namespace arap {

std::vector<int> supernodeOfColumns(const SupernodalLayout& layout) {
  std::vector<int> superOfColumn(static_cast<std::size_t>(layout.columns));
  for (int s = 0; s < layout.supernodes; ++s) {
    std::fill_n(superOfColumn.begin() + layout.firstColumn(s), layout.columnCount(s), s);
  }
  return superOfColumn;
}

std::vector<int> supernodeParents(const SupernodalLayout& layout) {
  const std::vector<int> superOfColumn = supernodeOfColumns(layout);
  std::vector<int> parent(static_cast<std::size_t>(layout.supernodes), -1);
  for (int s = 0; s < layout.supernodes; ++s) {
    if (layout.rowCount(s) > layout.columnCount(s)) parent[s] = superOfColumn[layout.rows(s)[layout.columnCount(s)]];
  }
  return parent;
}

SubtreeSplit splitSubtrees(const std::vector<int>& parent, const std::vector<double>& work, int parts, double slack,
                           std::size_t maxTop) {
  const int count = static_cast<int>(parent.size());
  std::vector<std::vector<int>> children(static_cast<std::size_t>(count));
  std::vector<int> candidates;  // At first the roots.
  for (int s = 0; s < count; ++s) {
    if (parent[s] >= 0) {
      children[parent[s]].push_back(s);
    } else {
      candidates.push_back(s);
    }
  }
  std::vector<double> subtreeWork = work;  // Children come before their parents.
  for (int s = 0; s < count; ++s) {
    if (parent[s] >= 0) subtreeWork[parent[s]] += subtreeWork[s];
  }

  SubtreeSplit split;
  std::vector<int> owner;
  const double total = std::accumulate(work.begin(), work.end(), 0.0);
  double topWork = 0;
  for (;;) {
    std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return subtreeWork[a] > subtreeWork[b]; });
    std::vector<double> load(static_cast<std::size_t>(parts), 0.0);
    owner.assign(candidates.size(), 0);
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const auto least = std::min_element(load.begin(), load.end()) - load.begin();
      owner[k] = static_cast<int>(least);
      load[least] += subtreeWork[candidates[k]];
    }
    const double busiest = *std::max_element(load.begin(), load.end());
    const double mean = (total - topWork) / parts;
    if (parts == 1 || busiest <= (1 + slack) * mean || split.top.size() >= maxTop || candidates.empty()) break;
    const int largest = candidates.front();
    candidates.erase(candidates.begin());
    split.top.push_back(largest);
    topWork += work[largest];
    candidates.insert(candidates.end(), children[largest].begin(), children[largest].end());
  }

  // Each candidate's subtree goes to its owner: parents after children, so walk down from each candidate.
  std::vector<int> assigned(static_cast<std::size_t>(count), -1);
  for (std::size_t k = 0; k < candidates.size(); ++k) assigned[candidates[k]] = owner[k];
  std::vector<char> inTop(static_cast<std::size_t>(count), 0);
  for (const int s : split.top) inTop[s] = 1;
  for (int s = count - 1; s >= 0; --s) {
    if (assigned[s] < 0 && !inTop[s] && parent[s] >= 0 && assigned[parent[s]] >= 0) assigned[s] = assigned[parent[s]];
  }
  split.parts.assign(static_cast<std::size_t>(parts), {});
  for (int s = 0; s < count; ++s) {
    if (assigned[s] >= 0) split.parts[assigned[s]].push_back(s);
  }
  std::sort(split.top.begin(), split.top.end());
  return split;
}

}  // namespace arap
