// R3D_CLONES before a function with plain element-wise loops: GCC compiles it twice, for AVX2
// and for the baseline, and picks one at run time by the CPU. The loops must do the same IEEE
// operations on either path (the build has no FMA contraction), so the results are the same.
#pragma once

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define R3D_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define R3D_CLONES
#endif
