#pragma once
// Compiler-specific spellings, each behind a macro that has one for every compiler the headers
// are meant for (GCC, Clang, MSVC); any other compiler gets the plain standard form.

// Lane helpers are tiny but take and return whole registers; GCC's inliner gives up on them
// inside the large packet functions, and a call then passes every operand through memory
// (measured: a non-inlined select was 17 % of a packet frame).
#if defined(_MSC_VER) && !defined(__clang__)
#define WHITTED_FORCE_INLINE __forceinline
#elif defined(__GNUC__) || defined(__clang__)
#define WHITTED_FORCE_INLINE [[gnu::always_inline]] inline
#else
#define WHITTED_FORCE_INLINE inline
#endif

#define WHITTED_LANE_INLINE WHITTED_FORCE_INLINE

// A rare path kept out of line, so that the common path around it stays small enough to inline.
#if defined(_MSC_VER) && !defined(__clang__)
#define WHITTED_NOINLINE __declspec(noinline)
#elif defined(__GNUC__) || defined(__clang__)
#define WHITTED_NOINLINE [[gnu::noinline]]
#else
#define WHITTED_NOINLINE
#endif

// GCC 12's AVX-512 intrinsics (sqrt, roundscale, conversions) start from an "undefined" register
// that -Wuninitialized reports once inlined (GCC bug 105593); the warning names no defect of
// ours and is silenced only between these two macros, around the wrappers of such intrinsics.
#if defined(__GNUC__) && !defined(__clang__)
#define WHITTED_BEGIN_AVX512_INTRINSICS                                  \
    _Pragma("GCC diagnostic push")                                       \
    _Pragma("GCC diagnostic ignored \"-Wuninitialized\"")                \
    _Pragma("GCC diagnostic ignored \"-Wmaybe-uninitialized\"")
#define WHITTED_END_AVX512_INTRINSICS _Pragma("GCC diagnostic pop")
#elif defined(__clang__)
#define WHITTED_BEGIN_AVX512_INTRINSICS \
    _Pragma("GCC diagnostic push") _Pragma("GCC diagnostic ignored \"-Wuninitialized\"")
#define WHITTED_END_AVX512_INTRINSICS _Pragma("GCC diagnostic pop")
#else
#define WHITTED_BEGIN_AVX512_INTRINSICS
#define WHITTED_END_AVX512_INTRINSICS
#endif
