#pragma once
// The supernodal structure of a Cholesky factor L (as CHOLMOD's symbolic analysis lays it out), its elimination tree,
// and how to split that tree into independent parts for several threads.

#include <algorithm>
#include <vector>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace arap {

/// Supernode s of L holds the columns super[s] .. super[s + 1] − 1 (nc of them) and the nr rows
/// rowIndex[pi[s]] .. rowIndex[pi[s + 1] − 1], ascending, whose first nc are its own columns; CHOLMOD stores its
/// values column-major, nr by nc, from px[s]. The arrays are borrowed, not owned.
struct SupernodalLayout {
  int columns = 0;                ///< n, the order of L.
  int supernodes = 0;             ///< nsuper.
  const int* super = nullptr;     ///< nsuper + 1 first columns.
  const int* pi = nullptr;        ///< nsuper + 1 offsets into rowIndex.
  const int* px = nullptr;        ///< nsuper + 1 offsets of the values.
  const int* rowIndex = nullptr;  ///< pi[nsuper] row indices.

  int firstColumn(int s) const { return super[s]; }
  int columnCount(int s) const { return super[s + 1] - super[s]; }
  int rowCount(int s) const { return pi[s + 1] - pi[s]; }
  const int* rows(int s) const { return rowIndex + pi[s]; }
};

/// The supernode of each column of L (n entries). Cost: O(n).
std::vector<int> supernodeOfColumns(const SupernodalLayout& layout);

/// The parent of each supernode in the supernodal elimination tree (the supernode of its first row below its own
/// columns), −1 for a root. Children come before their parents. Cost: O(nsuper + n).
std::vector<int> supernodeParents(const SupernodalLayout& layout);

/// Supernodes shared among threads: each part is a set of whole subtrees (a supernode with all its descendants),
/// ascending, so that parts can be worked on at once; `top`, ascending, holds the supernodes above them, which come
/// after every part (or before, going up the tree).
struct SubtreeSplit {
  std::vector<std::vector<int>> parts;  ///< One per thread.
  std::vector<int> top;
};

/// Splits the tree given by `parent` (supernodeParents) into `parts` parts of about equal `work` (one value per
/// supernode, ≥ 0): candidate subtrees, largest first, go to the least loaded part; while the busiest part has over
/// `slack` more than the mean, the largest candidate moves to the top and its children become candidates, at most
/// `maxTop` times. One part holds the whole tree.
SubtreeSplit splitSubtrees(const std::vector<int>& parent, const std::vector<double>& work, int parts, double slack,
                           std::size_t maxTop);

/// The threads that work on `parts` parts at once: OpenMP's allowed count now, at most one per part.
inline int partsTeam(int parts) {
#ifdef _OPENMP
  return std::max(1, std::min(parts, omp_get_max_threads()));
#else
  (void)parts;
  return 1;
#endif
}

/// Inside a parallel region: run(t) for the calling thread's parts, t = its number, then every team size on, so that
/// a team smaller than the parts takes several each (the same arithmetic, in the same part, whatever the team).
template <typename Run>
void forThisThreadsParts(int parts, Run&& run) {
  int first = 0, stride = 1;
#ifdef _OPENMP
  first = omp_get_thread_num();
  stride = omp_get_num_threads();
#endif
  for (int t = first; t < parts; t += stride) run(t);
}

}  // namespace arap
