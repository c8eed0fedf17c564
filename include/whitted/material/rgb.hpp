#pragma once
// Linear RGB colour (or radiance, or a per-channel weight). A type of its own so that colours
// and geometric vectors cannot be mixed up.

#include <cmath>

#include "../math/lanes.hpp"
#include "../math/scalar.hpp"

namespace whitted {

template <class T>
struct Rgb {
    T r{}, g{}, b{};

    constexpr Rgb() = default;
    constexpr Rgb(T r_, T g_, T b_) : r(r_), g(g_), b(b_) {}
    constexpr explicit Rgb(T grey) : r(grey), g(grey), b(grey) {}
    template <class U>
    constexpr explicit Rgb(const Rgb<U>& c) : r(T(c.r)), g(T(c.g)), b(T(c.b)) {}

    constexpr Rgb& operator+=(const Rgb& c) { r += c.r; g += c.g; b += c.b; return *this; }
    constexpr Rgb& operator*=(const Rgb& c) { r *= c.r; g *= c.g; b *= c.b; return *this; }
    constexpr Rgb& operator*=(T s) { r *= s; g *= s; b *= s; return *this; }

    friend constexpr Rgb operator+(Rgb a, const Rgb& c) { return a += c; }
    friend constexpr Rgb operator-(const Rgb& a, const Rgb& c) { return {a.r - c.r, a.g - c.g, a.b - c.b}; }
    friend constexpr Rgb operator*(Rgb a, const Rgb& c) { return a *= c; }
    friend constexpr Rgb operator*(Rgb a, T s) { return a *= s; }
    friend constexpr Rgb operator*(T s, Rgb a) { return a *= s; }
    friend bool operator==(const Rgb&, const Rgb&) = default;
};

template <class T>
constexpr T max_channel(const Rgb<T>& c) {
    return c.r > c.g ? (c.r > c.b ? c.r : c.b) : (c.g > c.b ? c.g : c.b);
}

template <class T>
constexpr Rgb<T> lerp(const Rgb<T>& a, const Rgb<T>& b, T weight) {
    return a + (b - a) * weight;
}

template <class T>
bool is_finite(const Rgb<T>& c) {
    using std::isfinite;
    return isfinite(c.r) && isfinite(c.g) && isfinite(c.b);
}

// --- colours of packets: one lane in and out, lane-wise selection, the largest channel ----

template <class P>
Rgb<ScalarOf<P>> lane(const Rgb<P>& c, int i) {
    return {c.r[i], c.g[i], c.b[i]};
}
template <class P>
void set_lane(Rgb<P>& c, int i, const Rgb<ScalarOf<P>>& s) {
    c.r[i] = s.r;
    c.g[i] = s.g;
    c.b[i] = s.b;
}
template <class P>
WHITTED_LANE_INLINE Rgb<P> select(const MaskOf<P>& m, const Rgb<P>& a, const Rgb<P>& b)
    requires is_packet_v<P>
{
    return {select(m, a.r, b.r), select(m, a.g, b.g), select(m, a.b, b.b)};
}
/// Largest channel of each lane.
template <class P>
P max_channel(const Rgb<P>& c)
    requires is_packet_v<P>
{
    return lane_max(c.r, lane_max(c.g, c.b));
}

}  // namespace whitted
