#pragma once
/// Peak memory of the running process, for the benchmark's per-case memory column.

namespace arap::bench {

/// The peak resident set size of this process so far, in MiB (getrusage's ru_maxrss). Each case runs in a process of
/// its own so that this is the peak of that case alone.
double peakResidentMegabytes();

}  // namespace arap::bench
