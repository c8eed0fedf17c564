#pragma once
// The portable lane backend: packets of N lanes as plain arrays, every operation a loop over the
// lanes that the optimiser turns into vector instructions. Standard C++20 only, for standard
// libraries without std::experimental::simd (libc++, MSVC's) and for any target; lanes.hpp
// chooses it there, or everywhere when WHITTED_LANES_PORTABLE is defined.
//
// Masks hold one integer of the scalar's size per lane, all bits set or none, so that a
// comparison, a select and a mask operation are each one vector instruction and a mask converts
// to integer lanes without a branch.

#include <bit>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "attributes.hpp"
#include "neon.hpp"
#include "x86.hpp"

namespace whitted::lane_backend {

inline constexpr const char* name = "portable";

template <class T>
using MaskBits = std::conditional_t<sizeof(T) == 8, std::int64_t,
                                    std::conditional_t<sizeof(T) == 4, std::int32_t,
                                                       std::conditional_t<sizeof(T) == 2, std::int16_t, std::int8_t>>>;

template <class T, int N>
class Packet;

/// N lane flags of packets of T.
template <class T, int N>
class Mask {
public:
    using value_type = bool;
    using Bits = MaskBits<T>;
    static constexpr std::size_t size() { return std::size_t(N); }

    Mask() = default;
    WHITTED_LANE_INLINE explicit Mask(bool b) {
        for (int i = 0; i < N; ++i) bits_[i] = b ? Bits(-1) : Bits(0);
    }

    /// One lane, writable as a bool.
    class Reference {
    public:
        WHITTED_LANE_INLINE explicit Reference(Bits& bits) : bits_(bits) {}
        WHITTED_LANE_INLINE Reference& operator=(bool b) {
            bits_ = b ? Bits(-1) : Bits(0);
            return *this;
        }
        WHITTED_LANE_INLINE operator bool() const { return bits_ != 0; }

    private:
        Bits& bits_;
    };
    WHITTED_LANE_INLINE bool operator[](int i) const { return bits_[i] != 0; }
    WHITTED_LANE_INLINE Reference operator[](int i) { return Reference(bits_[i]); }
    WHITTED_LANE_INLINE Bits bits(int i) const { return bits_[i]; }
    WHITTED_LANE_INLINE Bits& bits(int i) { return bits_[i]; }

    template <class F>
    WHITTED_LANE_INLINE static Mask from_bits(F&& bits_of_lane) {
        Mask m;
        for (int i = 0; i < N; ++i) m.bits_[i] = bits_of_lane(i);
        return m;
    }

    WHITTED_LANE_INLINE friend Mask operator&&(const Mask& a, const Mask& b) { return from_bits([&](int i) { return Bits(a.bits_[i] & b.bits_[i]); }); }
    WHITTED_LANE_INLINE friend Mask operator||(const Mask& a, const Mask& b) { return from_bits([&](int i) { return Bits(a.bits_[i] | b.bits_[i]); }); }
    WHITTED_LANE_INLINE friend Mask operator&(const Mask& a, const Mask& b) { return a && b; }
    WHITTED_LANE_INLINE friend Mask operator|(const Mask& a, const Mask& b) { return a || b; }
    WHITTED_LANE_INLINE friend Mask operator^(const Mask& a, const Mask& b) { return from_bits([&](int i) { return Bits(a.bits_[i] ^ b.bits_[i]); }); }
    WHITTED_LANE_INLINE friend Mask operator!(const Mask& a) { return from_bits([&](int i) { return Bits(~a.bits_[i]); }); }
    WHITTED_LANE_INLINE friend Mask operator==(const Mask& a, const Mask& b) { return !(a ^ b); }
    WHITTED_LANE_INLINE friend Mask operator!=(const Mask& a, const Mask& b) { return a ^ b; }
    WHITTED_LANE_INLINE Mask& operator&=(const Mask& b) { return *this = *this && b; }
    WHITTED_LANE_INLINE Mask& operator|=(const Mask& b) { return *this = *this || b; }

private:
    alignas(sizeof(Bits) * N) Bits bits_[N];
};

/// N lanes of T.
template <class T, int N>
class Packet {
public:
    using value_type = T;
    using mask_type = Mask<T, N>;
    static constexpr std::size_t size() { return std::size_t(N); }

    Packet() = default;
    /// Every lane x (any arithmetic value converts, as it would to T).
    template <class U>
        requires std::is_arithmetic_v<U>
    WHITTED_LANE_INLINE Packet(U x) {  // NOLINT: implicit, as a scalar operand of packet arithmetic
        for (int i = 0; i < N; ++i) lanes_[i] = T(x);
    }
    /// Lane i is lane_value(std::integral_constant<std::size_t, i>{}).
    template <class F>
        requires std::is_invocable_v<F&, std::integral_constant<std::size_t, 0>>
    WHITTED_LANE_INLINE explicit Packet(F&& lane_value) {
        generate(lane_value, std::make_index_sequence<std::size_t(N)>{});
    }

    WHITTED_LANE_INLINE T operator[](int i) const { return lanes_[i]; }
    WHITTED_LANE_INLINE T& operator[](int i) { return lanes_[i]; }
    WHITTED_LANE_INLINE const T* data() const { return lanes_; }
    WHITTED_LANE_INLINE T* data() { return lanes_; }

    template <class F>
    WHITTED_LANE_INLINE static Packet from_lanes(F&& value_of_lane) {
        Packet p;
        for (int i = 0; i < N; ++i) p.lanes_[i] = value_of_lane(i);
        return p;
    }

    WHITTED_LANE_INLINE Packet operator-() const { return from_lanes([&](int i) { return T(-lanes_[i]); }); }
    WHITTED_LANE_INLINE Packet operator+() const { return *this; }
    WHITTED_LANE_INLINE Packet operator~() const
        requires std::is_integral_v<T>
    {
        return from_lanes([&](int i) { return T(~lanes_[i]); });
    }

#define WHITTED_PORTABLE_ARITHMETIC(op)                                                                   \
    WHITTED_LANE_INLINE friend Packet operator op(const Packet& a, const Packet& b) {                     \
        return from_lanes([&](int i) { return T(a.lanes_[i] op b.lanes_[i]); });                          \
    }                                                                                                     \
    WHITTED_LANE_INLINE Packet& operator op##=(const Packet& b) { return *this = *this op b; }
    WHITTED_PORTABLE_ARITHMETIC(+)
    WHITTED_PORTABLE_ARITHMETIC(-)
    WHITTED_PORTABLE_ARITHMETIC(*)
    WHITTED_PORTABLE_ARITHMETIC(/)
#undef WHITTED_PORTABLE_ARITHMETIC

#define WHITTED_PORTABLE_BITWISE(op)                                                                      \
    WHITTED_LANE_INLINE friend Packet operator op(const Packet& a, const Packet& b)                       \
        requires std::is_integral_v<T>                                                                    \
    {                                                                                                     \
        return from_lanes([&](int i) { return T(a.lanes_[i] op b.lanes_[i]); });                          \
    }                                                                                                     \
    WHITTED_LANE_INLINE Packet& operator op##=(const Packet& b)                                           \
        requires std::is_integral_v<T>                                                                    \
    {                                                                                                     \
        return *this = *this op b;                                                                        \
    }
    WHITTED_PORTABLE_BITWISE(&)
    WHITTED_PORTABLE_BITWISE(|)
    WHITTED_PORTABLE_BITWISE(^)
#undef WHITTED_PORTABLE_BITWISE

    /// Shifts by one count for every lane (arithmetic right shifts for signed lanes, as C++20
    /// defines them).
    WHITTED_LANE_INLINE friend Packet operator<<(const Packet& a, int count)
        requires std::is_integral_v<T>
    {
        using U = std::make_unsigned_t<T>;
        return from_lanes([&](int i) { return T(U(a.lanes_[i]) << count); });
    }
    WHITTED_LANE_INLINE friend Packet operator>>(const Packet& a, int count)
        requires std::is_integral_v<T>
    {
        return from_lanes([&](int i) { return T(a.lanes_[i] >> count); });
    }

#define WHITTED_PORTABLE_COMPARISON(op)                                                                   \
    WHITTED_LANE_INLINE friend mask_type operator op(const Packet& a, const Packet& b) {                  \
        using Bits = typename mask_type::Bits;                                                            \
        return mask_type::from_bits([&](int i) { return a.lanes_[i] op b.lanes_[i] ? Bits(-1) : Bits(0); }); \
    }
    WHITTED_PORTABLE_COMPARISON(<)
    WHITTED_PORTABLE_COMPARISON(<=)
    WHITTED_PORTABLE_COMPARISON(>)
    WHITTED_PORTABLE_COMPARISON(>=)
    WHITTED_PORTABLE_COMPARISON(==)
    WHITTED_PORTABLE_COMPARISON(!=)
#undef WHITTED_PORTABLE_COMPARISON

private:
    template <class F, std::size_t... I>
    WHITTED_LANE_INLINE void generate(F& lane_value, std::index_sequence<I...>) {
        ((lanes_[I] = T(lane_value(std::integral_constant<std::size_t, I>{}))), ...);
    }

    alignas(sizeof(T) * N) T lanes_[N];
};

/// The widest packet of T the target's vector unit holds natively (16 bytes where nothing wider
/// is known: SSE2, NEON and most others).
template <class T>
inline constexpr int native_bytes =
#if defined(__AVX512F__)
    64;
#elif defined(__AVX__)
    32;
#else
    16;
#endif

template <class T>
using NativePacket = Packet<T, native_bytes<T> / int(sizeof(T))>;
template <class T, int N>
using FixedPacket = Packet<T, N>;

template <class V>
inline constexpr bool is_packet = false;
template <class T, int N>
inline constexpr bool is_packet<Packet<T, N>> = true;
template <class M>
inline constexpr bool is_mask = false;
template <class T, int N>
inline constexpr bool is_mask<Mask<T, N>> = true;

template <class V>
struct Traits;
template <class T, int N>
struct Traits<Packet<T, N>> {
    using Scalar = T;
    using Mask = lane_backend::Mask<T, N>;
    using Int = Packet<std::int32_t, N>;
    using UInt = Packet<std::uint32_t, N>;
    using Bits = Packet<std::conditional_t<sizeof(T) == 4, std::uint32_t, std::uint64_t>, N>;
    static constexpr int size = N;
};

template <class T, int N>
WHITTED_LANE_INLINE bool any(const Mask<T, N>& m) {
    typename Mask<T, N>::Bits all_or = 0;
    for (int i = 0; i < N; ++i) all_or |= m.bits(i);
    return all_or != 0;
}
template <class T, int N>
WHITTED_LANE_INLINE bool all(const Mask<T, N>& m) {
    typename Mask<T, N>::Bits all_and = -1;
    for (int i = 0; i < N; ++i) all_and &= m.bits(i);
    return all_and != 0;
}
template <class T, int N>
WHITTED_LANE_INLINE bool none(const Mask<T, N>& m) { return !any(m); }
template <class T, int N>
WHITTED_LANE_INLINE int first_set(const Mask<T, N>& m) {
    for (int i = 0; i < N; ++i)
        if (m[i]) return i;
    return N;
}
template <class T, int N>
WHITTED_LANE_INLINE int popcount(const Mask<T, N>& m) {
    int count = 0;
    for (int i = 0; i < N; ++i) count += m[i] ? 1 : 0;
    return count;
}
template <class T, int N>
WHITTED_LANE_INLINE void store_mask(const Mask<T, N>& m, bool* flags) {
    for (int i = 0; i < N; ++i) flags[i] = m[i];
}

/// Lane-wise m ? a : b, by the mask's bits (a blend, no branch).
template <class T, int N>
WHITTED_LANE_INLINE Packet<T, N> select(const Mask<T, N>& m, const Packet<T, N>& a, const Packet<T, N>& b) {
    return Packet<T, N>::from_lanes([&](int i) { return m.bits(i) ? a[i] : b[i]; });
}

template <class P>
WHITTED_LANE_INLINE P abs(const P& x) {
    return P::from_lanes([&](int i) { return std::abs(x[i]); });
}
/// The larger of a and b, or b where either is NaN (x86's max rule, one instruction there).
template <class P>
WHITTED_LANE_INLINE P max(const P& a, const P& b) {
    return P::from_lanes([&](int i) { return a[i] > b[i] ? a[i] : b[i]; });
}
template <class P>
WHITTED_LANE_INLINE P min(const P& a, const P& b) {
    return P::from_lanes([&](int i) { return a[i] < b[i] ? a[i] : b[i]; });
}
template <class P>
WHITTED_LANE_INLINE P sqrt(const P& x) {
    return P::from_lanes([&](int i) { return std::sqrt(x[i]); });
}
template <class P>
WHITTED_LANE_INLINE P floor(const P& x) {
    return P::from_lanes([&](int i) { return std::floor(x[i]); });
}

/// Lane-wise value conversion between packets of the same width (truncation towards zero from
/// real to integer lanes, modulo 2^32 between signed and unsigned).
template <class To, class From>
WHITTED_LANE_INLINE To convert(const From& x) {
    static_assert(To::size() == From::size());
    using U = typename To::value_type;
    return To::from_lanes([&](int i) { return static_cast<U>(x[i]); });
}

/// A mask of one lane type as the mask of another of the same width.
template <class ToMask, class T, int N>
WHITTED_LANE_INLINE ToMask convert_mask(const Mask<T, N>& m) {
    static_assert(ToMask::size() == std::size_t(N));
    using Bits = typename ToMask::Bits;
    return ToMask::from_bits([&](int i) { return Bits(m.bits(i)); });
}

/// Lanes to and from memory aligned to the packet's size.
template <class P, class T>
WHITTED_LANE_INLINE void store(const P& v, T* to) {
    for (int i = 0; i < int(P::size()); ++i) to[i] = v[i];
}
template <class P, class T>
WHITTED_LANE_INLINE P load(const T* from) {
    return P::from_lanes([&](int i) { return from[i]; });
}

/// a·b + c rounded once. The loop of std::fma becomes vector FMA instructions where the target
/// has them (the optimiser knows std::fma), and lane-by-lane library calls where it does not.
template <class P>
inline constexpr bool fused_in_registers =
    x86::has_fma<typename P::value_type, sizeof(typename P::value_type) * P::size()> ||
    neon::has_fma<typename P::value_type, sizeof(typename P::value_type) * P::size()>;

template <class P>
WHITTED_LANE_INLINE P fma(const P& a, const P& b, const P& c) {
    return P::from_lanes([&](int i) { return std::fma(a[i], b[i], c[i]); });
}

}  // namespace whitted::lane_backend
