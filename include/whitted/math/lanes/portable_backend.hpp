#pragma once
// The portable lane backend, for standard libraries without std::experimental::simd (libc++,
// MSVC's) and for any target; lanes.hpp chooses it there, or everywhere when
// WHITTED_LANES_PORTABLE is defined. A packet of N lanes is one fixed-size vector: GCC's and
// Clang's vector extensions, whose operators are the target's vector instructions, or an array
// whose every operation is a loop (array_vector.hpp) for compilers without them. Square root,
// floor and fused multiply-add go to the instruction set's own instructions where x86.hpp or
// neon.hpp has them, and to the C library lane by lane where not.
//
// Masks hold one integer of the scalar's size per lane, all bits set or none, so that a
// comparison, a select and a mask operation are each one vector instruction and a mask converts
// to integer lanes without a branch.

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#include "array_vector.hpp"
#include "attributes.hpp"
#include "bits.hpp"
#include "instruction_set.hpp"

#if (defined(__GNUC__) || defined(__clang__)) && !defined(WHITTED_LANES_ARRAY_VECTORS)
#define WHITTED_VECTOR_EXTENSIONS 1
#else
#define WHITTED_VECTOR_EXTENSIONS 0
#endif

namespace whitted::lane_backend {

#if WHITTED_VECTOR_EXTENSIONS
inline constexpr const char* name = "portable, vector extensions";
// A typedef inside a class template: GCC drops the attribute from an alias template's
// dependent type, but keeps it here.
template <class T, int N>
struct VectorOf {
    typedef T type __attribute__((vector_size(sizeof(T) * N)));  // NOLINT(modernize-use-using)
};
template <class T, int N>
using Vector = typename VectorOf<T, N>::type;

/// Every lane x. x − 0 rather than x + 0, which would turn −0 into +0; x − 0 is x for every x,
/// so the compiler makes it a broadcast.
template <class V, class T>
WHITTED_LANE_INLINE V splat(T x) { return x - V{}; }
/// Lane-wise value conversion (truncation towards zero from real to integer lanes).
template <class To, class From>
WHITTED_LANE_INLINE To convert_vector(const From& x) { return __builtin_convertvector(x, To); }
#else
inline constexpr const char* name = "portable, arrays";
template <class T, int N>
using Vector = ArrayVector<T, N>;

template <class V, class T>
WHITTED_LANE_INLINE V splat(T x) { return V::splat(x); }
template <class To, class From>
WHITTED_LANE_INLINE To convert_vector(const From& x) {
    return To::of([&](int i) { return static_cast<typename To::value_type>(x[i]); });
}
#endif

template <class T>
using MaskBits = std::conditional_t<sizeof(T) == 8, std::int64_t,
                                    std::conditional_t<sizeof(T) == 4, std::int32_t, std::int16_t>>;

/// One lane of a vector, writable (a vector extension's lane has no address of its own).
template <class Vec, class T>
class LaneReference {
public:
    WHITTED_LANE_INLINE LaneReference(Vec& v, int i) : v_(v), i_(i) {}
    WHITTED_LANE_INLINE operator T() const { return v_[i_]; }  // NOLINT: reads as the lane's value
    WHITTED_LANE_INLINE LaneReference& operator=(T x) {
        v_[i_] = x;
        return *this;
    }
    WHITTED_LANE_INLINE LaneReference& operator=(const LaneReference& other) { return *this = T(other); }
    WHITTED_LANE_INLINE LaneReference& operator+=(T x) { return *this = T(*this) + x; }
    WHITTED_LANE_INLINE LaneReference& operator-=(T x) { return *this = T(*this) - x; }
    WHITTED_LANE_INLINE LaneReference& operator*=(T x) { return *this = T(*this) * x; }

private:
    Vec& v_;
    int i_;
};

template <class T, int N>
class Packet;

/// N lane flags of packets of T.
template <class T, int N>
class Mask {
public:
    using value_type = bool;
    using Bits = MaskBits<T>;
    using BitsVector = Vector<Bits, N>;
    static constexpr std::size_t size() { return std::size_t(N); }

    Mask() = default;
    WHITTED_LANE_INLINE explicit Mask(bool b) : bits_(splat<BitsVector>(b ? Bits(-1) : Bits(0))) {}
    WHITTED_LANE_INLINE static Mask of_bits(const BitsVector& bits) {
        Mask m;
        m.bits_ = bits;
        return m;
    }
    WHITTED_LANE_INLINE const BitsVector& bits() const { return bits_; }

    /// One lane, writable as a bool.
    class Reference {
    public:
        WHITTED_LANE_INLINE Reference(BitsVector& bits, int i) : bits_(bits), i_(i) {}
        WHITTED_LANE_INLINE Reference& operator=(bool b) {
            bits_[i_] = b ? Bits(-1) : Bits(0);
            return *this;
        }
        WHITTED_LANE_INLINE operator bool() const { return bits_[i_] != 0; }  // NOLINT

    private:
        BitsVector& bits_;
        int i_;
    };
    WHITTED_LANE_INLINE bool operator[](int i) const { return bits_[i] != 0; }
    WHITTED_LANE_INLINE Reference operator[](int i) { return Reference(bits_, i); }

    WHITTED_LANE_INLINE friend Mask operator&&(const Mask& a, const Mask& b) { return of_bits(a.bits_ & b.bits_); }
    WHITTED_LANE_INLINE friend Mask operator||(const Mask& a, const Mask& b) { return of_bits(a.bits_ | b.bits_); }
    WHITTED_LANE_INLINE friend Mask operator&(const Mask& a, const Mask& b) { return a && b; }
    WHITTED_LANE_INLINE friend Mask operator|(const Mask& a, const Mask& b) { return a || b; }
    WHITTED_LANE_INLINE friend Mask operator^(const Mask& a, const Mask& b) { return of_bits(a.bits_ ^ b.bits_); }
    WHITTED_LANE_INLINE friend Mask operator!(const Mask& a) { return of_bits(~a.bits_); }
    WHITTED_LANE_INLINE friend Mask operator==(const Mask& a, const Mask& b) { return !(a ^ b); }
    WHITTED_LANE_INLINE friend Mask operator!=(const Mask& a, const Mask& b) { return a ^ b; }
    WHITTED_LANE_INLINE Mask& operator&=(const Mask& b) { return *this = *this && b; }
    WHITTED_LANE_INLINE Mask& operator|=(const Mask& b) { return *this = *this || b; }

private:
    BitsVector bits_;
};

/// N lanes of T.
template <class T, int N>
class Packet {
public:
    using value_type = T;
    using mask_type = Mask<T, N>;
    using Vec = Vector<T, N>;
    static constexpr std::size_t size() { return std::size_t(N); }

    Packet() = default;
    /// Every lane x (any arithmetic value converts, as it would to T).
    template <class U>
        requires std::is_arithmetic_v<U>
    WHITTED_LANE_INLINE Packet(U x) : v_(splat<Vec>(T(x))) {}  // NOLINT: implicit, as a scalar operand of packet arithmetic
    /// Lane i is lane_value(std::integral_constant<std::size_t, i>{}).
    template <class F>
        requires std::is_invocable_v<F&, std::integral_constant<std::size_t, 0>>
    WHITTED_LANE_INLINE explicit Packet(F&& lane_value) {
        generate(lane_value, std::make_index_sequence<std::size_t(N)>{});
    }
    WHITTED_LANE_INLINE static Packet of_vector(const Vec& v) {
        Packet p;
        p.v_ = v;
        return p;
    }
    WHITTED_LANE_INLINE const Vec& vector() const { return v_; }

    WHITTED_LANE_INLINE T operator[](int i) const { return v_[i]; }
    WHITTED_LANE_INLINE LaneReference<Vec, T> operator[](int i) { return {v_, i}; }

    WHITTED_LANE_INLINE Packet operator-() const { return of_vector(-v_); }
    WHITTED_LANE_INLINE Packet operator+() const { return *this; }
    WHITTED_LANE_INLINE Packet operator~() const
        requires std::is_integral_v<T>
    {
        return of_vector(~v_);
    }

#define WHITTED_PORTABLE_ARITHMETIC(op)                                                               \
    WHITTED_LANE_INLINE friend Packet operator op(const Packet& a, const Packet& b) {                 \
        return of_vector(a.v_ op b.v_);                                                               \
    }                                                                                                 \
    WHITTED_LANE_INLINE Packet& operator op##=(const Packet& b) { return *this = *this op b; }
    WHITTED_PORTABLE_ARITHMETIC(+)
    WHITTED_PORTABLE_ARITHMETIC(-)
    WHITTED_PORTABLE_ARITHMETIC(*)
    WHITTED_PORTABLE_ARITHMETIC(/)
#undef WHITTED_PORTABLE_ARITHMETIC

#define WHITTED_PORTABLE_BITWISE(op)                                                                  \
    WHITTED_LANE_INLINE friend Packet operator op(const Packet& a, const Packet& b)                   \
        requires std::is_integral_v<T>                                                                \
    {                                                                                                 \
        return of_vector(a.v_ op b.v_);                                                               \
    }                                                                                                 \
    WHITTED_LANE_INLINE Packet& operator op##=(const Packet& b)                                       \
        requires std::is_integral_v<T>                                                                \
    {                                                                                                 \
        return *this = *this op b;                                                                    \
    }
    WHITTED_PORTABLE_BITWISE(&)
    WHITTED_PORTABLE_BITWISE(|)
    WHITTED_PORTABLE_BITWISE(^)
#undef WHITTED_PORTABLE_BITWISE

    /// Shifts by one count for every lane (arithmetic right shifts for signed lanes, as C++20
    /// defines them; left shifts through the unsigned lanes, where no shift overflows).
    WHITTED_LANE_INLINE friend Packet operator<<(const Packet& a, int count)
        requires std::is_integral_v<T>
    {
        using Unsigned = Vector<std::make_unsigned_t<T>, N>;
        return of_vector(bits_as<Vec>(bits_as<Unsigned>(a.v_) << count));
    }
    WHITTED_LANE_INLINE friend Packet operator>>(const Packet& a, int count)
        requires std::is_integral_v<T>
    {
        return of_vector(a.v_ >> count);
    }

#define WHITTED_PORTABLE_COMPARISON(op)                                                               \
    WHITTED_LANE_INLINE friend mask_type operator op(const Packet& a, const Packet& b) {              \
        return mask_type::of_bits(bits_as<typename mask_type::BitsVector>(a.v_ op b.v_));             \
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
        v_ = Vec{T(lane_value(std::integral_constant<std::size_t, I>{}))...};
    }

    Vec v_;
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

/// The instruction set's register that holds N lanes of T (where lane_registers says it has one).
template <class T, int N>
using RegisterFor = typename lane_registers::RegisterOf<T, sizeof(T) * std::size_t(N)>::type;

/// The lanes of a mask as the bits of one integer (bit i: lane i): one instruction where the
/// instruction set gathers sign bits (x86), a loop elsewhere.
template <class T, int N>
WHITTED_LANE_INLINE std::uint64_t lane_bits(const Mask<T, N>& m) {
    static_assert(N <= 64);
    if constexpr (lane_registers::has_sign_bits<T, sizeof(T) * std::size_t(N)>) {
        return isa::sign_bits(bits_as<RegisterFor<T, N>>(m.bits()));
    } else {
        std::uint64_t bits = 0;
        for (int i = 0; i < N; ++i) bits |= std::uint64_t(m.bits()[i] & 1) << i;
        return bits;
    }
}
/// any and all: one instruction with the sign bits (x86) or a reduction (NEON), a loop elsewhere.
template <class T, int N>
WHITTED_LANE_INLINE bool any(const Mask<T, N>& m) {
    constexpr std::size_t bytes = sizeof(T) * std::size_t(N);
    if constexpr (lane_registers::has_sign_bits<T, bytes>) {
        return lane_bits(m) != 0;
    } else if constexpr (lane_registers::has_mask_reduction<T, bytes>) {
        return isa::any_set(bits_as<RegisterFor<T, N>>(m.bits()));
    } else {
        typename Mask<T, N>::Bits all_or = 0;
        for (int i = 0; i < N; ++i) all_or |= m.bits()[i];
        return all_or != 0;
    }
}
template <class T, int N>
WHITTED_LANE_INLINE bool all(const Mask<T, N>& m) {
    constexpr std::size_t bytes = sizeof(T) * std::size_t(N);
    if constexpr (lane_registers::has_sign_bits<T, bytes>) {
        return lane_bits(m) == (std::uint64_t(-1) >> (64 - N));
    } else if constexpr (lane_registers::has_mask_reduction<T, bytes>) {
        return isa::all_set(bits_as<RegisterFor<T, N>>(m.bits()));
    } else {
        typename Mask<T, N>::Bits all_and = -1;
        for (int i = 0; i < N; ++i) all_and &= m.bits()[i];
        return all_and != 0;
    }
}
template <class T, int N>
WHITTED_LANE_INLINE bool none(const Mask<T, N>& m) { return !any(m); }
template <class T, int N>
WHITTED_LANE_INLINE int first_set(const Mask<T, N>& m) {
    const std::uint64_t bits = lane_bits(m);
    return bits != 0 ? std::countr_zero(bits) : N;
}
template <class T, int N>
WHITTED_LANE_INLINE int popcount(const Mask<T, N>& m) { return std::popcount(lane_bits(m)); }
template <class T, int N>
WHITTED_LANE_INLINE void store_mask(const Mask<T, N>& m, bool* flags) {
    for (int i = 0; i < N; ++i) flags[i] = m[i];
}

/// Lane-wise m ? a : b, by the mask's bits (a blend, no branch).
template <class T, int N>
WHITTED_LANE_INLINE Packet<T, N> select(const Mask<T, N>& m, const Packet<T, N>& a, const Packet<T, N>& b) {
    using Bits = typename Mask<T, N>::BitsVector;
    using Vec = typename Packet<T, N>::Vec;
    const Bits& take_a = m.bits();
    return Packet<T, N>::of_vector(bits_as<Vec>((bits_as<Bits>(a.vector()) & take_a) | (bits_as<Bits>(b.vector()) & ~take_a)));
}

/// |x| by clearing the sign bits.
template <class P>
WHITTED_LANE_INLINE P abs(const P& x) {
    using T = typename P::value_type;
    using Bits = typename P::mask_type::BitsVector;
    const Bits magnitude = splat<Bits>(~(typename P::mask_type::Bits(1) << (8 * sizeof(T) - 1)));
    return P::of_vector(bits_as<typename P::Vec>(bits_as<Bits>(x.vector()) & magnitude));
}
/// std::max's and std::min's rules, lane by lane.
template <class P>
WHITTED_LANE_INLINE P max(const P& a, const P& b) { return select(a < b, b, a); }
template <class P>
WHITTED_LANE_INLINE P min(const P& a, const P& b) { return select(b < a, b, a); }

/// op on the packets' lanes as the instruction set's register (the same bits).
template <class P, class Op, class... Ps>
WHITTED_LANE_INLINE P in_registers(Op op, const P& x, const Ps&... xs) {
    using R = RegisterFor<typename P::value_type, int(P::size())>;
    return P::of_vector(bits_as<typename P::Vec>(op(bits_as<R>(x.vector()), bits_as<R>(xs.vector())...)));
}

/// Square root, floor and a·b + c rounded once: one instruction where the target has it, the C
/// library lane by lane where not.
template <class P>
WHITTED_LANE_INLINE P sqrt(const P& x) {
    if constexpr (lane_registers::has_sqrt<typename P::value_type, lane_registers::bytes_of<P>>)
        return in_registers([](auto r) { return isa::sqrt(r); }, x);
    else return P([&](auto i) { return std::sqrt(x[int(i)]); });
}
template <class P>
WHITTED_LANE_INLINE P floor(const P& x) {
    if constexpr (lane_registers::has_floor<typename P::value_type, lane_registers::bytes_of<P>>)
        return in_registers([](auto r) { return isa::floor(r); }, x);
    else return P([&](auto i) { return std::floor(x[int(i)]); });
}
template <class P>
WHITTED_LANE_INLINE P fma(const P& a, const P& b, const P& c) {
    if constexpr (lane_registers::has_fma<typename P::value_type, lane_registers::bytes_of<P>>)
        return in_registers([](auto x, auto y, auto z) { return isa::fma(x, y, z); }, a, b, c);
    else return P([&](auto i) { return std::fma(a[int(i)], b[int(i)], c[int(i)]); });
}

/// Lane-wise value conversion between packets of the same width (truncation towards zero from
/// real to integer lanes, modulo 2^32 between signed and unsigned).
template <class To, class From>
WHITTED_LANE_INLINE To convert(const From& x) {
    static_assert(To::size() == From::size());
    return To::of_vector(convert_vector<typename To::Vec>(x.vector()));
}

/// A mask of one lane type as the mask of another of the same width.
template <class ToMask, class T, int N>
WHITTED_LANE_INLINE ToMask convert_mask(const Mask<T, N>& m) {
    static_assert(ToMask::size() == std::size_t(N));
    return ToMask::of_bits(convert_vector<typename ToMask::BitsVector>(m.bits()));
}

/// Lanes to and from memory aligned to the packet's size.
template <class P, class T>
WHITTED_LANE_INLINE void store(const P& v, T* to) {
    std::memcpy(static_cast<void*>(to), static_cast<const void*>(&v), sizeof(P));
}
template <class P, class T>
WHITTED_LANE_INLINE P load(const T* from) {
    P p;
    std::memcpy(static_cast<void*>(&p), static_cast<const void*>(from), sizeof(P));
    return p;
}

}  // namespace whitted::lane_backend
