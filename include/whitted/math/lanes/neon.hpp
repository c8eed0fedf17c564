#pragma once
// The one header that names Arm NEON intrinsics (AArch64, where NEON is always present).
// Empty on every other target; callers reach it through instruction_set.hpp, which says which
// operations exist.

#include <cstddef>

#include "attributes.hpp"

#if defined(__aarch64__) || defined(_M_ARM64)
#define WHITTED_NEON 1
#include <arm_neon.h>
#else
#define WHITTED_NEON 0
#endif

namespace whitted::neon {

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
unsigned sign_bits(R) = delete;  // NEON has no movemask; any_set and all_set reduce instead
template <class R>
bool any_set(R) = delete;
template <class R>
bool all_set(R) = delete;

#if WHITTED_NEON
template <> struct RegisterOf<float, 16> { using type = float32x4_t; static constexpr bool exists = true; };
template <> struct RegisterOf<double, 16> { using type = float64x2_t; static constexpr bool exists = true; };

WHITTED_LANE_INLINE float32x4_t fma(float32x4_t a, float32x4_t b, float32x4_t c) { return vfmaq_f32(c, a, b); }
WHITTED_LANE_INLINE float64x2_t fma(float64x2_t a, float64x2_t b, float64x2_t c) { return vfmaq_f64(c, a, b); }
WHITTED_LANE_INLINE float32x4_t sqrt(float32x4_t x) { return vsqrtq_f32(x); }
WHITTED_LANE_INLINE float64x2_t sqrt(float64x2_t x) { return vsqrtq_f64(x); }
WHITTED_LANE_INLINE float32x4_t floor(float32x4_t x) { return vrndmq_f32(x); }
WHITTED_LANE_INLINE float64x2_t floor(float64x2_t x) { return vrndmq_f64(x); }

/// Whether any, or every, lane of a mask (all-ones or zero lanes, in a register) is set: the
/// largest or smallest of its 32-bit parts, in one instruction.
WHITTED_LANE_INLINE bool any_set(float32x4_t m) { return vmaxvq_u32(vreinterpretq_u32_f32(m)) != 0; }
WHITTED_LANE_INLINE bool any_set(float64x2_t m) { return vmaxvq_u32(vreinterpretq_u32_f64(m)) != 0; }
WHITTED_LANE_INLINE bool all_set(float32x4_t m) { return vminvq_u32(vreinterpretq_u32_f32(m)) != 0; }
WHITTED_LANE_INLINE bool all_set(float64x2_t m) { return vminvq_u32(vreinterpretq_u32_f64(m)) != 0; }

/// Tells a spinning core that it waits (the YIELD hint).
WHITTED_FORCE_INLINE void cpu_relax() {
#if defined(_MSC_VER) && !defined(__clang__)
    __yield();
#else
    __asm__ __volatile__("yield");
#endif
}
#endif

}  // namespace whitted::neon
