#pragma once
// The one header that names x86 intrinsics. Everything here is guarded by the compiler's own
// target macros, so it is empty on other targets and for x86 targets without the instruction
// set; callers reach it through instruction_set.hpp, which says which operations exist.

#include <cstddef>

#include "attributes.hpp"

#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64) || defined(_M_IX86)
#define WHITTED_X86 1
#include <immintrin.h>
#else
#define WHITTED_X86 0
#endif

// FMA3: GCC and Clang say so by __FMA__; MSVC defines no such macro, and /arch:AVX2 implies it.
#if WHITTED_X86 && (defined(__FMA__) || defined(__AVX512F__) || (defined(_MSC_VER) && defined(__AVX2__)))
#define WHITTED_X86_FMA 1
#else
#define WHITTED_X86_FMA 0
#endif

namespace whitted::x86 {

/// The register type of `Bytes` bytes of T that the target's vector unit holds (`exists` false if none).
template <class T, std::size_t Bytes>
struct RegisterOf {
    static constexpr bool exists = false;
};
/// Overloads for the registers the target has follow; these take the rest.
template <class R>
R fma(R, R, R) = delete;
template <class R>
R sqrt(R) = delete;
template <class R>
R floor(R) = delete;
template <class R>
unsigned sign_bits(R) = delete;
template <class R>
bool any_set(R) = delete;  // sign_bits answers any and all here
template <class R>
bool all_set(R) = delete;

#if WHITTED_X86
template <> struct RegisterOf<float, 16> { using type = __m128; static constexpr bool exists = true; };
template <> struct RegisterOf<double, 16> { using type = __m128d; static constexpr bool exists = true; };
#if defined(__AVX__)
template <> struct RegisterOf<float, 32> { using type = __m256; static constexpr bool exists = true; };
template <> struct RegisterOf<double, 32> { using type = __m256d; static constexpr bool exists = true; };
#endif
#if defined(__AVX512F__)
template <> struct RegisterOf<float, 64> { using type = __m512; static constexpr bool exists = true; };
template <> struct RegisterOf<double, 64> { using type = __m512d; static constexpr bool exists = true; };
#endif

#if WHITTED_X86_FMA
WHITTED_LANE_INLINE __m128 fma(__m128 a, __m128 b, __m128 c) { return _mm_fmadd_ps(a, b, c); }
WHITTED_LANE_INLINE __m128d fma(__m128d a, __m128d b, __m128d c) { return _mm_fmadd_pd(a, b, c); }
WHITTED_LANE_INLINE __m256 fma(__m256 a, __m256 b, __m256 c) { return _mm256_fmadd_ps(a, b, c); }
WHITTED_LANE_INLINE __m256d fma(__m256d a, __m256d b, __m256d c) { return _mm256_fmadd_pd(a, b, c); }
#endif
#if defined(__AVX512F__)
WHITTED_LANE_INLINE __m512 fma(__m512 a, __m512 b, __m512 c) { return _mm512_fmadd_ps(a, b, c); }
WHITTED_LANE_INLINE __m512d fma(__m512d a, __m512d b, __m512d c) { return _mm512_fmadd_pd(a, b, c); }
#endif

WHITTED_LANE_INLINE __m128 sqrt(__m128 x) { return _mm_sqrt_ps(x); }
WHITTED_LANE_INLINE __m128d sqrt(__m128d x) { return _mm_sqrt_pd(x); }
#if defined(__SSE4_1__) || defined(__AVX__)
WHITTED_LANE_INLINE __m128 floor(__m128 x) { return _mm_floor_ps(x); }
WHITTED_LANE_INLINE __m128d floor(__m128d x) { return _mm_floor_pd(x); }
#endif
#if defined(__AVX__)
WHITTED_LANE_INLINE __m256 sqrt(__m256 x) { return _mm256_sqrt_ps(x); }
WHITTED_LANE_INLINE __m256d sqrt(__m256d x) { return _mm256_sqrt_pd(x); }
WHITTED_LANE_INLINE __m256 floor(__m256 x) { return _mm256_floor_ps(x); }
WHITTED_LANE_INLINE __m256d floor(__m256d x) { return _mm256_floor_pd(x); }
#endif
#if defined(__AVX512F__)
WHITTED_BEGIN_AVX512_INTRINSICS
WHITTED_LANE_INLINE __m512 sqrt(__m512 x) { return _mm512_sqrt_ps(x); }
WHITTED_LANE_INLINE __m512d sqrt(__m512d x) { return _mm512_sqrt_pd(x); }
WHITTED_LANE_INLINE __m512 floor(__m512 x) { return _mm512_roundscale_ps(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
WHITTED_LANE_INLINE __m512d floor(__m512d x) { return _mm512_roundscale_pd(x, _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC); }
WHITTED_END_AVX512_INTRINSICS
#endif

/// Bit i set where lane i's sign bit is: a mask of all-ones lanes read as one integer.
WHITTED_LANE_INLINE unsigned sign_bits(__m128 x) { return unsigned(_mm_movemask_ps(x)); }
WHITTED_LANE_INLINE unsigned sign_bits(__m128d x) { return unsigned(_mm_movemask_pd(x)); }
#if defined(__AVX__)
WHITTED_LANE_INLINE unsigned sign_bits(__m256 x) { return unsigned(_mm256_movemask_ps(x)); }
WHITTED_LANE_INLINE unsigned sign_bits(__m256d x) { return unsigned(_mm256_movemask_pd(x)); }
#endif
#if defined(__AVX512F__)
WHITTED_LANE_INLINE unsigned sign_bits(__m512 x) {
    return unsigned(_mm512_cmplt_epi32_mask(_mm512_castps_si512(x), _mm512_setzero_si512()));
}
WHITTED_LANE_INLINE unsigned sign_bits(__m512d x) {
    return unsigned(_mm512_cmplt_epi64_mask(_mm512_castpd_si512(x), _mm512_setzero_si512()));
}
#endif

/// Tells a spinning core to yield its pipeline to the other hyperthread.
WHITTED_FORCE_INLINE void cpu_relax() { _mm_pause(); }
#endif

}  // namespace whitted::x86
