// DA_BSP_VECTOR_CLONES before a hot loop's function: GCC on x86-64 then also builds an AVX2 clone of
// it, chosen at load time where the CPU has AVX2 (four doubles a vector where the baseline, SSE2, has
// two). Not FMA: a fused multiply-add rounds once where the baseline rounds twice, and the clone must
// give the same bits as the baseline build. Virtual functions cannot be cloned.
#pragma once

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define DA_BSP_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define DA_BSP_VECTOR_CLONES
#endif
