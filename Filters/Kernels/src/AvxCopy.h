/**
 * @file   AvxCopy.h
 * @brief  ANIMSEG_AVX_COPY marks a function with vectorised loops to be compiled twice, for
 *         processors with AVX (four double lanes) and without (two), the copy being chosen when
 *         the library is loaded. Internal header.
 *
 * Results are identical either way: AVX has no fused multiply-add, so every lane does the same
 * IEEE operations, and without -ffast-math the compiler vectorises no floating-point sum across
 * lanes (it would reassociate it). Only GCC on x86-64 Linux makes the copies (ifunc dispatch).
 */
#ifndef animseg_AvxCopy_h
#define animseg_AvxCopy_h

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ANIMSEG_AVX_COPY __attribute__((target_clones("avx", "default")))
/// For the callees of an ANIMSEG_AVX_COPY function whose loops should be in each copy.
#define ANIMSEG_INLINE_INTO_COPY __attribute__((always_inline)) inline
#else
#define ANIMSEG_AVX_COPY
#define ANIMSEG_INLINE_INTO_COPY inline
#endif

#endif
