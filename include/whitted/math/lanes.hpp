#pragma once
// Lanes: the scalar types the geometry and noise code is written for. A "lane type" V is either
// a plain floating-point scalar (float, double: one lane) or a SIMD packet of them
// (`Packet<T>`, std::experimental::native_simd: 8 floats with AVX2, 16 with AVX-512). Code that
// is written with `select`, `any`, `to_int` and the std:: maths functions found by ADL compiles
// for both, so the packet path and the scalar path are one implementation.
//
// `Lanes<V>` names what goes with a lane type: its scalar, its mask (bool for scalars), and the
// integer lanes of the same width that hashing needs.

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <experimental/simd>
#include <immintrin.h>
#include <type_traits>

#include "scalar.hpp"

// Packet helpers are tiny but take and return whole registers; GCC's inliner gives up on them
// inside the large packet functions, and a call then passes every operand through memory
// (measured: a non-inlined select was 17 % of a packet frame).
#define WHITTED_LANE_INLINE [[gnu::always_inline]] inline

namespace whitted {

namespace stdx = std::experimental;

#ifdef WHITTED_PACKET_WIDTH
/// A packet of a fixed number of lanes, chosen at configure time (measured in bench/).
template <class T>
using Packet = stdx::simd<T, stdx::simd_abi::deduce_t<T, WHITTED_PACKET_WIDTH>>;
#else
/// The widest packet the target's vector unit holds natively.
template <class T>
using Packet = stdx::native_simd<T>;
#endif

template <class V>
struct Lanes {
    using Scalar = V;
    using Mask = bool;
    using Int = std::int32_t;
    using UInt = std::uint32_t;
    static constexpr int size = 1;
};

template <class T, class Abi>
struct Lanes<stdx::simd<T, Abi>> {
    using Scalar = T;
    using Mask = stdx::simd_mask<T, Abi>;
    using Int = stdx::rebind_simd_t<std::int32_t, stdx::simd<T, Abi>>;
    using UInt = stdx::rebind_simd_t<std::uint32_t, stdx::simd<T, Abi>>;
    static constexpr int size = int(stdx::simd_size_v<T, Abi>);
};

template <class V>
inline constexpr bool is_packet_v = stdx::is_simd_v<V>;

template <class V>
using MaskOf = typename Lanes<V>::Mask;

template <class P>
using ScalarOf = typename Lanes<P>::Scalar;

// --- masks --------------------------------------------------------------------------------

constexpr bool any(bool m) { return m; }
constexpr bool all(bool m) { return m; }
constexpr bool none(bool m) { return !m; }
template <class T, class Abi>
WHITTED_LANE_INLINE bool any(const stdx::simd_mask<T, Abi>& m) { return stdx::any_of(m); }
template <class T, class Abi>
WHITTED_LANE_INLINE bool all(const stdx::simd_mask<T, Abi>& m) { return stdx::all_of(m); }
template <class T, class Abi>
WHITTED_LANE_INLINE bool none(const stdx::simd_mask<T, Abi>& m) { return stdx::none_of(m); }

/// a || b for scalars, lane-wise a | b for masks.
template <class M>
WHITTED_LANE_INLINE M either(const M& a, const M& b) {
    if constexpr (std::is_same_v<M, bool>) return a || b;
    else return a | b;
}

/// Lane i of a lane type, a mask or an integer lane (a scalar is its own lane 0).
template <class V>
WHITTED_LANE_INLINE auto lane_value(const V& v, int i) {
    if constexpr (requires { v[i]; }) return v[i];
    else return v;
}

/// Sets lane i (a scalar's only lane).
template <class V, class X>
WHITTED_LANE_INLINE void set_lane_value(V& v, int i, const X& x) {
    if constexpr (requires { v[i] = x; }) v[i] = x;
    else v = V(x);
}

/// Every lane of a mask as a bool, stored at once: for loops over lanes that branch per lane.
/// (Reading the lanes one by one in such a loop, GCC 12 at -O3 with AVX-512 gave lane 7 of a
/// double mask the wrong value when it fed a function argument — tests/test_packet.cpp caught
/// it in lab-glass's media; a store of the whole mask has no such trouble.)
template <class M>
WHITTED_LANE_INLINE auto lane_flags(const M& m) {
    if constexpr (std::is_same_v<M, bool>) {
        return std::array<bool, 1>{m};
    } else {
        std::array<bool, M::size()> flags;
        m.copy_to(flags.data(), stdx::element_aligned);
        return flags;
    }
}

/// The first set lane of a mask that has one (0 for a scalar's true).
template <class M>
WHITTED_LANE_INLINE int first_lane(const M& m) {
    if constexpr (std::is_same_v<M, bool>) return 0;
    else return stdx::find_first_set(m);
}

/// How many lanes of a mask are set.
template <class M>
WHITTED_LANE_INLINE int lane_count(const M& m) {
    if constexpr (std::is_same_v<M, bool>) return m ? 1 : 0;
    else return stdx::popcount(m);
}

/// Lane-wise `m ? a : b` for packets (the scalar overload lives in scalar.hpp).
template <class T, class Abi>
WHITTED_LANE_INLINE stdx::simd<T, Abi> select(const stdx::simd_mask<T, Abi>& m, const stdx::simd<T, Abi>& a,
                          const stdx::simd<T, Abi>& b) {
    stdx::simd<T, Abi> r = b;
    where(m, r) = a;
    return r;
}

/// |x| for scalars and packets alike. Packet code calls this, never `fabs`: GCC 12's
/// std::experimental::fabs takes each lane's fabs one at a time (its generic math fallback),
/// while its abs clears the sign bits in one instruction (measured: the lane-by-lane form was
/// a third of a plane's span test in a profile of lab-full, docs/performance.md).
template <class V>
WHITTED_LANE_INLINE V lane_abs(const V& x) {
    if constexpr (is_packet_v<V>) return stdx::abs(x);
    else return std::fabs(x);
}

/// x clamped to [0, 1] (NaN gives 0), for scalars and packets alike.
template <class V>
WHITTED_LANE_INLINE V lane_clamp01(const V& x) {
    using T = typename Lanes<V>::Scalar;
    const V low = select(x > T(0), x, V(T(0)));
    return select(low < T(1), low, V(T(1)));
}

// --- fused multiply-add ---------------------------------------------------------------------
//
// whitted::whitted compiles with -ffp-contract=off (the same code must round the same way
// wherever it is inlined), so the compiler fuses nothing by itself; the hot sums (the noise's
// interpolations, the octave sums) ask for it. std::experimental's fma runs lane by lane, hence
// the intrinsics. Where the target has no FMA unit (no FP_FAST_FMAF), both the scalar and the
// packet form are a·b + c, so they still agree with each other.

#if defined(__FMA__) || defined(__AVX512F__)
#define WHITTED_HAVE_FMA 1
#else
#define WHITTED_HAVE_FMA 0
#endif

/// a·b + c rounded once where the target fuses it cheaply, for scalars and packets alike.
template <class V>
WHITTED_LANE_INLINE V lane_fma(const V& a, const V& b, const V& c) {
#if WHITTED_HAVE_FMA
    if constexpr (!is_packet_v<V>) {
        return std::fma(a, b, c);
    } else {
        using T = typename Lanes<V>::Scalar;
        constexpr std::size_t bytes = sizeof(T) * std::size_t(Lanes<V>::size);
#if defined(__AVX512F__)
        if constexpr (bytes == 64 && std::is_same_v<T, float>)
            return V(_mm512_fmadd_ps(static_cast<__m512>(a), static_cast<__m512>(b), static_cast<__m512>(c)));
        else if constexpr (bytes == 64 && std::is_same_v<T, double>)
            return V(_mm512_fmadd_pd(static_cast<__m512d>(a), static_cast<__m512d>(b), static_cast<__m512d>(c)));
        else
#endif
        if constexpr (bytes == 32 && std::is_same_v<T, float>)
            return V(_mm256_fmadd_ps(static_cast<__m256>(a), static_cast<__m256>(b), static_cast<__m256>(c)));
        else if constexpr (bytes == 32 && std::is_same_v<T, double>)
            return V(_mm256_fmadd_pd(static_cast<__m256d>(a), static_cast<__m256d>(b), static_cast<__m256d>(c)));
        else if constexpr (bytes == 16 && std::is_same_v<T, float>)
            return V(_mm_fmadd_ps(static_cast<__m128>(a), static_cast<__m128>(b), static_cast<__m128>(c)));
        else if constexpr (bytes == 16 && std::is_same_v<T, double>)
            return V(_mm_fmadd_pd(static_cast<__m128d>(a), static_cast<__m128d>(b), static_cast<__m128d>(c)));
        else
            return V([&](auto i) { return std::fma(T(a[i]), T(b[i]), T(c[i])); });
    }
#else
    return a * b + c;
#endif
}

/// a·b + c rounded once on every target, for scalars and packets alike: geometry that relies on
/// the exact product (the compensated discriminant, shifted ray origins) calls this rather than
/// lane_fma, which is a·b + c where the target cannot fuse.
template <class V>
WHITTED_LANE_INLINE V exact_fma(const V& a, const V& b, const V& c) {
    if constexpr (!is_packet_v<V>) {
        return std::fma(a, b, c);
    } else {
#if WHITTED_HAVE_FMA
        return lane_fma(a, b, c);
#else
        using T = typename Lanes<V>::Scalar;
        return V([&](auto i) { return std::fma(T(a[i]), T(b[i]), T(c[i])); });
#endif
    }
}

// --- conversions between real and integer lanes ---------------------------------------------
//
// GCC 12's AVX-512 intrinsics (sqrt, roundscale, conversions) start from an "undefined"
// register that -Wuninitialized reports once inlined (GCC bug 105593); the warning names no
// defect of ours and is silenced for these wrappers only. Packet code calls them rather than
// std::experimental's functions directly.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#if !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

template <class V>
WHITTED_LANE_INLINE V lane_sqrt(const V& x) {
    using std::sqrt;
    return sqrt(x);
}

template <class V>
WHITTED_LANE_INLINE V lane_floor(const V& x) {
    using std::floor;
    return floor(x);
}

/// Truncation to 32-bit integer lanes; the caller keeps |x| < 2^31.
template <class V>
WHITTED_LANE_INLINE typename Lanes<V>::Int to_int(const V& x) {
    if constexpr (is_packet_v<V>) return stdx::static_simd_cast<typename Lanes<V>::Int>(x);
    else return static_cast<std::int32_t>(x);
}

template <class V>
WHITTED_LANE_INLINE V to_real(const typename Lanes<V>::Int& i) {
    if constexpr (is_packet_v<V>) return stdx::static_simd_cast<V>(i);
    else return static_cast<V>(i);
}

template <class V>
WHITTED_LANE_INLINE typename Lanes<V>::UInt to_unsigned(const typename Lanes<V>::Int& i) {
    if constexpr (is_packet_v<V>) return stdx::static_simd_cast<typename Lanes<V>::UInt>(i);
    else return static_cast<std::uint32_t>(i);
}

template <class V>
WHITTED_LANE_INLINE typename Lanes<V>::Int to_signed(const typename Lanes<V>::UInt& u) {
    if constexpr (is_packet_v<V>) return stdx::static_simd_cast<typename Lanes<V>::Int>(u);
    else return static_cast<std::int32_t>(u);
}

#pragma GCC diagnostic pop

/// The bits of one lane type read as another of the same size (std::bit_cast wants trivially
/// copyable types, which std::experimental's fixed-size packets are not).
template <class To, class From>
WHITTED_LANE_INLINE To lane_bit_cast(const From& from) {
    static_assert(sizeof(To) == sizeof(From));
    To to;
    std::memcpy(static_cast<void*>(&to), static_cast<const void*>(&from), sizeof(To));
    return to;
}

/// `magnitude` with the sign bit of `sign`, for scalars and packets alike. Packets by their
/// bits: std::experimental's copysign does not compile with Clang 14 for 4-float (SSE) packets
/// (its sign mask is a constexpr variable initialised by a non-constant expression).
template <class V>
WHITTED_LANE_INLINE V lane_copysign(const V& magnitude, const V& sign) {
    if constexpr (is_packet_v<V>) {
        using T = typename Lanes<V>::Scalar;
        using Bits = stdx::rebind_simd_t<std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>, V>;
        const Bits sign_bit(typename Bits::value_type(1) << (8 * sizeof(T) - 1));
        return lane_bit_cast<V>((lane_bit_cast<Bits>(magnitude) & ~sign_bit) | (lane_bit_cast<Bits>(sign) & sign_bit));
    } else {
        return std::copysign(magnitude, sign);
    }
}

/// sin over lanes. Float packets: reduced to [−π/2, π/2] (Cody–Waite 2π in two parts, exact for
/// |x| < 2^12) and a degree-11 Taylor polynomial, within 2e-7 of std::sin; std::experimental's
/// own sin trips the GCC warning above in its out-of-line body. Double packets: std::sin per
/// lane (accuracy first), scalars: std::sin.
template <class V>
V lane_sin(const V& x) {
    if constexpr (!is_packet_v<V>) {
        using std::sin;
        return sin(x);
    } else if constexpr (std::is_same_v<typename Lanes<V>::Scalar, double>) {
        V r;
        for (int i = 0; i < Lanes<V>::size; ++i) r[i] = std::sin(double(x[i]));
        return r;
    } else {
        const V turns = lane_floor(x * 0.159154943091895336f + 0.5f);
        V r = (x - turns * 6.28125f) - turns * 1.93530717958647692e-3f;  // in about [−π, π]
        r = select(r > 1.57079632679489662f, 3.14159265358979324f - r, r);
        r = select(r < -1.57079632679489662f, -3.14159265358979324f - r, r);
        const V r2 = r * r;
        return r * (1.0f + r2 * (-1.0f / 6 + r2 * (1.0f / 120 + r2 * (-1.0f / 5040 + r2 * (1.0f / 362880 + r2 * (-1.0f / 39916800))))));
    }
}

}  // namespace whitted
