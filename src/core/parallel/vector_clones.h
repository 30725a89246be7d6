#pragma once
// ARAP_VECTOR_CLONES before a hot function compiles it twice, for the x86-64 baseline and for x86-64-v3 (AVX2 and
// FMA), and lets the loader pick the one the processor runs (GCC's function multi-versioning, through an ifunc). The
// build stays portable; on this project's machines the v3 clone makes the vectorized loops about 1.3 to 1.4 times
// faster. Results may differ in the last bits between the two, as FMA rounds once where mul and add round twice.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ARAP_VECTOR_CLONES __attribute__((target_clones("default", "arch=x86-64-v3")))
#else
#define ARAP_VECTOR_CLONES
#endif
