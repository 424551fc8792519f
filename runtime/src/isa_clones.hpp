#pragma once
// PROPLOAD_RT_ISA_CLONES: a function compiled twice, for baseline x86-64 (SSE2) and for AVX2,
// the dynamic loader choosing one for the CPU it runs on (GNU ifunc: x86-64, ELF, glibc). The
// AVX2 clone is compiled without FMA, so that it performs the same IEEE operations, in wider
// registers and three-operand form: its results equal the baseline's bit for bit
// (tests/isa/lookup_digest.cpp), only faster. Used on the lookups' entry points and on the
// helpers they call out of line. Elsewhere, or with PROPLOAD_RT_NO_ISA_CLONES defined, it is
// empty and the one baseline function remains.
// PROPLOAD_RT_OUT_OF_LINE: a helper kept out of line, so that its caller's loop stays small;
// cloned where PROPLOAD_RT_ISA_CLONES is (a cloned function is never inlined), [[gnu::noinline]]
// elsewhere. PROPLOAD_RT_HAS_ISA_CLONES: defined where the clones are.
#include <cstddef> // defines __GLIBC__ on glibc

// GCC only: clang 14 names the dispatcher of an external function "<name>.ifunc", leaving callers
// elsewhere without a definition of <name>.
#if defined(__x86_64__) && defined(__ELF__) && defined(__GLIBC__) && defined(__has_attribute) &&   \
    !defined(__clang__) && !defined(PROPLOAD_RT_NO_ISA_CLONES)
#if __has_attribute(target_clones)
#define PROPLOAD_RT_ISA_CLONES [[gnu::target_clones("avx2", "default")]]
#define PROPLOAD_RT_OUT_OF_LINE PROPLOAD_RT_ISA_CLONES
#define PROPLOAD_RT_HAS_ISA_CLONES 1
#endif
#endif
#ifndef PROPLOAD_RT_ISA_CLONES
#define PROPLOAD_RT_ISA_CLONES
#define PROPLOAD_RT_OUT_OF_LINE [[gnu::noinline]]
#endif
