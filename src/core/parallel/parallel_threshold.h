#pragma once
// The size below which the core's loops run on one thread.

namespace arap {

/// Loops over fewer items (vertices, rows, unknowns, triangles) than this run on one thread: below it, waking the
/// OpenMP team and meeting at its barrier cost more than the threads save.
inline constexpr int kParallelThreshold = 4000;

}  // namespace arap
