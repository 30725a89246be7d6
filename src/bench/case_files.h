#pragma once
/// The files through which the harness hands a case to the peers (which run in other processes, one of them in
/// Python) and through which their results are compared with ours. All are plain text, written atomically:
/// - `mesh.off`: the mesh, written by writeMesh with round-trip precision;
/// - `constraints.txt`: the count m, then m lines `id x y z` (every constrained vertex, sorted, with its target);
/// - positions files: the count n, then n lines `x y z` (#V by 3, a solver's result).

#include <filesystem>
#include <vector>

#include "arap/mesh.h"

namespace arap::bench {

/// Every constrained vertex and where it must go.
struct ConstraintTargets {
  std::vector<int> ids;  ///< Sorted vertex ids.
  Positions targets;     ///< #ids by 3, aligned with `ids`.
};

/// Writes `constraints.txt` as described above. Throws OutputError.
void writeConstraintTargets(const std::filesystem::path& path, const ConstraintTargets& constraints);

/// Reads a file written by writeConstraintTargets. Throws InputError naming the file and line.
ConstraintTargets readConstraintTargets(const std::filesystem::path& path);

/// Writes #V by 3 positions as described above. Throws OutputError.
void writePositions(const std::filesystem::path& path, const Positions& positions);

/// Reads a file written by writePositions. Throws InputError naming the file and line.
Positions readPositions(const std::filesystem::path& path);

/// The largest distance between corresponding rows of `a` and `b` (both #V by 3) divided by the bounding-box
/// diagonal of `b`: the agreement measure of the benchmark. Throws std::invalid_argument on a shape mismatch.
double maxRelativeDistance(const Positions& a, const Positions& b);

}  // namespace arap::bench
