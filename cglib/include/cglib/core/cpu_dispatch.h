/// \file
/// Run-time choice of the instruction set for a few hot loops. cglib is built for the
/// portable x86-64 baseline (SSE2), so the same program runs on every x86-64 CPU; a loop
/// that is worth it is compiled a second time for AVX2 with FMA (8 floats per instruction
/// instead of 4, multiply and add in one step) and called where the CPU has them:
///
///     CGLIB_TARGET_AVX2_FMA void kernel_avx2(...) { kernel_body(...); }
///     void kernel_baseline(...) { kernel_body(...); }
///     ...
///     cglib::cpu_has_avx2_fma() ? kernel_avx2(...) : kernel_baseline(...);
///
/// `kernel_body` is marked CGLIB_ALWAYS_INLINE so that each caller gets its own copy,
/// compiled for the caller's instruction set (a call to one shared copy would run the
/// baseline code). The two versions may round differently (FMA rounds once where multiply
/// and add round twice); within one program run every call takes the same version.
#pragma once

#if (defined(__GNUC__) || defined(__clang__)) && (defined(__x86_64__) || defined(__i386__))
#define CGLIB_TARGET_AVX2_FMA __attribute__((target("avx2,fma")))
#define CGLIB_ALWAYS_INLINE inline __attribute__((always_inline))
#else // other compilers and CPUs: one version, and cpu_has_avx2_fma() is false
#define CGLIB_TARGET_AVX2_FMA
#define CGLIB_ALWAYS_INLINE inline
#endif

namespace cglib {

/// True if the CPU and the operating system support AVX2 and FMA, so that functions marked
/// CGLIB_TARGET_AVX2_FMA may run. The environment variable CGLIB_DISABLE_AVX2 (any value)
/// makes it false, to test the baseline versions on any machine. Decided at the first
/// call; later calls return the same answer.
bool cpu_has_avx2_fma();

} // namespace cglib
