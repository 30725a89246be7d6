#pragma once
/// The "did you mean" of the command line: which known name a mistyped word most likely meant.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace arap::app {

/// The optimal-string-alignment distance between `a` and `b`: the fewest insertions, deletions, substitutions and
/// swaps of two adjacent characters that turn one into the other ("defrom" is 1 from "deform"). Costs
/// O(|a| × |b|).
int editDistance(std::string_view a, std::string_view b);

/// The name of `candidates` closest to `word` by editDistance(), if it is close enough to be what was meant: at
/// most a third of the word's length away (so "-x" suggests nothing), the first listed of equally close ones.
/// Leading dashes count in neither: "--ouput" is compared as "ouput" with "output".
std::optional<std::string> closestMatch(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace arap::app
