// ESLAM_VECTOR_CLONES before a function of plain, auto-vectorised loops: on
// x86-64 Linux with GCC it is compiled twice, for the x86-64 baseline (SSE2)
// and for AVX2, and the dynamic loader picks the one the CPU runs (an ifunc);
// the integer results are the same, only the vector width differs. Elsewhere
// (the Cortex-A9 with NEON, clang, sanitizer builds, or -DESLAM_NO_VECTOR_CLONES
// to test the baseline code on an AVX2 machine) it is one function,
// vectorised for the target as usual.
#pragma once

#if defined(__x86_64__) && defined(__linux__) && defined(__GNUC__) && !defined(__clang__) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(ESLAM_NO_VECTOR_CLONES)
#define ESLAM_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define ESLAM_VECTOR_CLONES
#endif
