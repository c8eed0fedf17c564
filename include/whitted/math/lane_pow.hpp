#pragma once
// x^y over lanes. libstdc++ evaluates pow on a packet one lane at a time, which costs more than
// the rest of the Phong term, so float packets use polynomials; scalars and double lanes use
// std::pow.

#include <cmath>
#include <limits>
#include <type_traits>

#include "lanes.hpp"

namespace whitted {

/// x^y for x >= 0 over float lanes, as 2^(y·log2 x) with polynomials accurate to a few ulps
/// of float (tests/test_packet.cpp measures the error against std::pow). libstdc++ evaluates
/// pow on a packet one lane at a time, which costs more than the rest of the Phong term.
/// Double lanes keep std::pow per lane: the packet path must not lose double's accuracy.
template <class P>
P pow_packet(const P& x, const P& y)
    requires(is_packet_v<P> && std::is_same_v<ScalarOf<P>, float>)
{
    using Int = typename Lanes<P>::Int;
    // x = m·2^e with m in [√½, √2): log2 x = e + log2 m, log2 m by the atanh series in
    // s = (m − 1)/(m + 1), |s| <= 0.172, to s⁹ (truncation below 1e-9).
    const Int bits = lane_bit_cast<Int>(x);
    P exponent = to_real<P>(((bits >> 23) & 0xff) - 127);
    P m = lane_bit_cast<P>((bits & 0x007fffff) | 0x3f800000);  // in [1, 2)
    const auto high = m > 1.41421356f;
    m = select(high, m * 0.5f, m);
    exponent = select(high, exponent + 1.0f, exponent);
    const P s = (m - 1.0f) / (m + 1.0f), s2 = s * s;
    const P series = s * (2.0f + s2 * (2.0f / 3.0f + s2 * (2.0f / 5.0f + s2 * (2.0f / 7.0f + s2 * (2.0f / 9.0f)))));
    const P log2x = exponent + series * 1.44269504088896341f;

    // 2^z = 2^n · 2^f with n = round(z), |f| <= ½: e^(f ln 2) by its Taylor series to degree 7.
    P z = y * log2x;
    // A NaN x or y gives NaN, as std::pow does, and its lanes convert no NaN to an integer
    // (undefined behaviour, found by the scene-file fuzzer in masked-off lanes).
    const auto undefined = !(z == z);
    z = select(undefined, P(0.0f), select(z < -126.0f, P(-126.0f), select(z > 127.0f, P(127.0f), z)));
    const P n = lane_floor(z + 0.5f);
    const P g = (z - n) * 0.693147180559945309f;
    const P e = 1.0f + g * (1.0f + g * (0.5f + g * (1.0f / 6.0f + g * (1.0f / 24.0f + g * (1.0f / 120.0f + g * (1.0f / 720.0f + g * (1.0f / 5040.0f)))))));
    const P scale = lane_bit_cast<P>((to_int(n) + 127) << 23);
    P result = e * scale;
    result = select(undefined, P(std::numeric_limits<float>::quiet_NaN()), result);
    // Exact special cases: x = 0 gives 0 (y > 0) or 1 (y = 0), and anything to the power 0 is 1.
    result = select(x == 0.0f, P(0.0f), result);
    result = select(y == 0.0f, P(1.0f), result);
    result = select(z <= -126.0f, P(0.0f), result);  // below float's normal range: the term is negligible
    return result;
}

template <class P>
P pow_packet(const P& x, const P& y)
    requires(is_packet_v<P> && std::is_same_v<ScalarOf<P>, double>)
{
    P r;
    for (int i = 0; i < int(P::size()); ++i) r[i] = std::pow(double(x[i]), double(y[i]));
    return r;
}

/// x^y for x >= 0: std::pow for scalars, pow_packet for packets.
template <class V>
V lane_pow(const V& x, const V& y) {
    if constexpr (is_packet_v<V>) {
        return pow_packet(x, y);
    } else {
        using std::pow;
        return pow(x, y);
    }
}

}  // namespace whitted
