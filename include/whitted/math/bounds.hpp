#pragma once
// Axis-aligned bounding box.

#include <cmath>
#include <initializer_list>

#include "vec3.hpp"

namespace whitted {

template <class T>
struct Bounds3 {
    Vec3<T> lower{infinity<T>()};
    Vec3<T> upper{-infinity<T>()};

    constexpr bool empty() const { return lower.x > upper.x || lower.y > upper.y || lower.z > upper.z; }
    constexpr void extend(const Vec3<T>& p) { lower = min(lower, p); upper = max(upper, p); }
    constexpr bool contains(const Vec3<T>& p) const {
        return p.x >= lower.x && p.y >= lower.y && p.z >= lower.z && p.x <= upper.x &&
               p.y <= upper.y && p.z <= upper.z;
    }
    constexpr Vec3<T> corner(int i) const {
        return {(i & 1) ? upper.x : lower.x, (i & 2) ? upper.y : lower.y, (i & 4) ? upper.z : lower.z};
    }

    static constexpr Bounds3 of(std::initializer_list<Vec3<T>> points) {
        Bounds3 b;
        for (const auto& p : points) b.extend(p);
        return b;
    }
};

/// The box grown by `margin` on every side and then by one more ulp, so that it contains every
/// point within `margin` of the exact box however `lower − margin` and `upper + margin` round:
/// what a computed box (c ± r, transformed corners) needs to be conservative.
template <class T>
Bounds3<T> widened(const Bounds3<T>& b, T margin = T(0)) {
    auto down = [&](T x) { return std::nextafter(x - margin, -infinity<T>()); };
    auto up = [&](T x) { return std::nextafter(x + margin, infinity<T>()); };
    return {{down(b.lower.x), down(b.lower.y), down(b.lower.z)}, {up(b.upper.x), up(b.upper.y), up(b.upper.z)}};
}

/// The largest coordinate magnitude of the box.
template <class T>
T magnitude(const Bounds3<T>& b) {
    return std::fmax(max_abs(b.lower), max_abs(b.upper));
}

template <class T>
constexpr Bounds3<T> intersection(const Bounds3<T>& a, const Bounds3<T>& b) {
    return {max(a.lower, b.lower), min(a.upper, b.upper)};
}

template <class T>
constexpr Bounds3<T> hull(const Bounds3<T>& a, const Bounds3<T>& b) {
    return {min(a.lower, b.lower), max(a.upper, b.upper)};
}

}  // namespace whitted
