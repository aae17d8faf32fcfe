// Hints to the compiler, for code built for speed (-O2) on a flash budget:
// LTL2CBF_RT_COLD marks code that runs at setup or on rare paths
// (construction, problem switches, non-finite data), which GCC and Clang
// then optimise for size and keep out of the hot path, as LLVM's
// LLVM_ATTRIBUTE_COLD does. Other compilers ignore it.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define LTL2CBF_RT_COLD __attribute__((cold))
#else
#define LTL2CBF_RT_COLD
#endif
