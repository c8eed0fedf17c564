#pragma once
// Three-component vector for points, directions and normals.

#include <cmath>

#include "lanes.hpp"
#include "scalar.hpp"

namespace whitted {

template <class T>
struct Vec3 {
    T x{}, y{}, z{};

    constexpr Vec3() = default;
    constexpr Vec3(T x_, T y_, T z_) : x(x_), y(y_), z(z_) {}
    constexpr explicit Vec3(T s) : x(s), y(s), z(s) {}

    template <class U>
    constexpr explicit Vec3(const Vec3<U>& v) : x(T(v.x)), y(T(v.y)), z(T(v.z)) {}

    constexpr T operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr T& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

    constexpr Vec3 operator-() const { return {-x, -y, -z}; }
    constexpr Vec3& operator+=(const Vec3& v) { x += v.x; y += v.y; z += v.z; return *this; }
    constexpr Vec3& operator-=(const Vec3& v) { x -= v.x; y -= v.y; z -= v.z; return *this; }
    constexpr Vec3& operator*=(T s) { x *= s; y *= s; z *= s; return *this; }

    friend constexpr Vec3 operator+(Vec3 a, const Vec3& b) { return a += b; }
    friend constexpr Vec3 operator-(Vec3 a, const Vec3& b) { return a -= b; }
    friend constexpr Vec3 operator*(Vec3 a, T s) { return a *= s; }
    friend constexpr Vec3 operator*(T s, Vec3 a) { return a *= s; }
    friend constexpr Vec3 operator/(const Vec3& a, T s) { return {a.x / s, a.y / s, a.z / s}; }
    // Not declared constexpr: a packet's == is not (clang refuses the declaration); a defaulted
    // == is constexpr wherever it can be.
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

template <class T>
WHITTED_LANE_INLINE constexpr T dot(const Vec3<T>& a, const Vec3<T>& b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}

template <class T>
WHITTED_LANE_INLINE constexpr Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

template <class T>
constexpr Vec3<T> hadamard(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}

template <class T>
WHITTED_LANE_INLINE constexpr T length_squared(const Vec3<T>& v) {
    return dot(v, v);
}

template <class T>
WHITTED_LANE_INLINE T length(const Vec3<T>& v) {
    return lane_sqrt(dot(v, v));
}

template <class T>
WHITTED_LANE_INLINE Vec3<T> normalize(const Vec3<T>& v) {
    return v / length(v);
}

template <class T>
WHITTED_LANE_INLINE constexpr T max_component(const Vec3<T>& v) {
    if constexpr (is_packet_v<T>) {
        return lane_max(v.x, lane_max(v.y, v.z));
    } else {
        // fmax's rule (a NaN operand yields the other), inline: std::fmax is a libm call here,
        // 4 % of a scalar frame.
        auto larger = [](T a, T b) { return (b > a || a != a) ? b : a; };
        return larger(v.x, larger(v.y, v.z));
    }
}

template <class T>
WHITTED_LANE_INLINE Vec3<T> abs(const Vec3<T>& v) {
    return {lane_abs(v.x), lane_abs(v.y), lane_abs(v.z)};
}

template <class T>
WHITTED_LANE_INLINE T max_abs(const Vec3<T>& v) {
    return max_component(abs(v));
}

template <class T>
constexpr Vec3<T> min(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x < b.x ? a.x : b.x, a.y < b.y ? a.y : b.y, a.z < b.z ? a.z : b.z};
}

template <class T>
constexpr Vec3<T> max(const Vec3<T>& a, const Vec3<T>& b) {
    return {a.x > b.x ? a.x : b.x, a.y > b.y ? a.y : b.y, a.z > b.z ? a.z : b.z};
}

template <class T>
bool is_finite(const Vec3<T>& v) {
    using std::isfinite;
    return isfinite(v.x) && isfinite(v.y) && isfinite(v.z);
}

/// Mirror direction of `incident` about the plane with unit normal `normal`.
template <class T>
WHITTED_LANE_INLINE constexpr Vec3<T> reflect(const Vec3<T>& incident, const Vec3<T>& normal) {
    return incident - normal * (T(2) * dot(incident, normal));
}

}  // namespace whitted
