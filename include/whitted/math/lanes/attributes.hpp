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
