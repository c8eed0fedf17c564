#pragma once
// The one header that names x86 intrinsics. Everything here is guarded by the compiler's own
// target macros, so it is empty on other targets and for x86 targets without the instruction
// set; callers test `whitted::x86::has_fma<T, Bytes>` and fall back to portable code.

#include <cstddef>

#include "attributes.hpp"

#if defined(__x86_64__) || defined(__i386__) || defined(_M_X64) || defined(_M_IX86)
#define WHITTED_X86 1
#include <immintrin.h>
#else
#define WHITTED_X86 0
#endif

namespace whitted::x86 {

/// The register type of `Bytes` bytes of T that the target's vector unit holds (`exists` false if none).
template <class T, std::size_t Bytes>
struct RegisterOf {
    static constexpr bool exists = false;
};
/// Overloads for the registers the target has follow; this one takes the rest.
template <class R>
R fma(R, R, R) = delete;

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

#if defined(__FMA__) || defined(__AVX512F__)
WHITTED_LANE_INLINE __m128 fma(__m128 a, __m128 b, __m128 c) { return _mm_fmadd_ps(a, b, c); }
WHITTED_LANE_INLINE __m128d fma(__m128d a, __m128d b, __m128d c) { return _mm_fmadd_pd(a, b, c); }
WHITTED_LANE_INLINE __m256 fma(__m256 a, __m256 b, __m256 c) { return _mm256_fmadd_ps(a, b, c); }
WHITTED_LANE_INLINE __m256d fma(__m256d a, __m256d b, __m256d c) { return _mm256_fmadd_pd(a, b, c); }
#endif
#if defined(__AVX512F__)
WHITTED_LANE_INLINE __m512 fma(__m512 a, __m512 b, __m512 c) { return _mm512_fmadd_ps(a, b, c); }
WHITTED_LANE_INLINE __m512d fma(__m512d a, __m512d b, __m512d c) { return _mm512_fmadd_pd(a, b, c); }
#endif

/// Tells a spinning core to yield its pipeline to the other hyperthread.
WHITTED_FORCE_INLINE void cpu_relax() { _mm_pause(); }
#endif

/// Whether a fused multiply-add of `Bytes` bytes of T runs as one instruction here.
template <class T, std::size_t Bytes>
inline constexpr bool has_fma = [] {
    if constexpr (!RegisterOf<T, Bytes>::exists) return false;
    else return requires(typename RegisterOf<T, Bytes>::type r) { fma(r, r, r); };
}();

}  // namespace whitted::x86
