#pragma once
// Affine transform from an object's own frame to the world: world = M·local + translation.
// The inverse is stored alongside, because rays are carried into the local frame far more
// often than transforms are built.

#include <cmath>
#include <limits>
#include <stdexcept>

#include "bounds.hpp"
#include "ray.hpp"
#include "vec3.hpp"

namespace whitted {

template <class T>
struct Mat3 {
    Vec3<T> row[3]{{T(1), T(0), T(0)}, {T(0), T(1), T(0)}, {T(0), T(0), T(1)}};

    /// M·v, for v of this scalar type or a packet of it.
    template <class U>
    constexpr Vec3<U> operator*(const Vec3<U>& v) const {
        auto row_dot = [&](const Vec3<T>& r) { return r.x * v.x + r.y * v.y + r.z * v.z; };
        return {row_dot(row[0]), row_dot(row[1]), row_dot(row[2])};
    }
    constexpr Mat3 transposed() const {
        Mat3 m;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m.row[i][j] = row[j][i];
        return m;
    }
    friend constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
        const Mat3 bt = b.transposed();
        Mat3 m;
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) m.row[i][j] = dot(a.row[i], bt.row[j]);
        return m;
    }
    constexpr T determinant() const { return dot(row[0], cross(row[1], row[2])); }

    /// Inverse by the adjugate; throws for a singular matrix.
    Mat3 inverse() const {
        const T det = determinant();
        using std::isfinite;
        if (!(det != T(0)) || !isfinite(det))
            throw std::invalid_argument("whitted::Mat3: singular or non-finite transform");
        // Columns of the inverse are the cross products of the rows, divided by det.
        Mat3 cols;
        cols.row[0] = cross(row[1], row[2]) / det;
        cols.row[1] = cross(row[2], row[0]) / det;
        cols.row[2] = cross(row[0], row[1]) / det;
        return cols.transposed();
    }

    static constexpr Mat3 diagonal(const Vec3<T>& d) {
        Mat3 m;
        m.row[0] = {d.x, T(0), T(0)};
        m.row[1] = {T(0), d.y, T(0)};
        m.row[2] = {T(0), T(0), d.z};
        return m;
    }

    /// Rotation by `angle` radians about the unit axis `axis` (right-handed, Rodrigues).
    static Mat3 rotation(const Vec3<T>& axis, T angle) {
        using std::cos;
        using std::sin;
        const Vec3<T> u = normalize(axis);
        const T c = cos(angle), s = sin(angle), k = T(1) - c;
        Mat3 m;
        m.row[0] = {c + u.x * u.x * k, u.x * u.y * k - u.z * s, u.x * u.z * k + u.y * s};
        m.row[1] = {u.y * u.x * k + u.z * s, c + u.y * u.y * k, u.y * u.z * k - u.x * s};
        m.row[2] = {u.z * u.x * k - u.y * s, u.z * u.y * k + u.x * s, c + u.z * u.z * k};
        return m;
    }
};

template <class T>
class Transform {
public:
    Transform() = default;
    Transform(const Mat3<T>& linear, const Vec3<T>& translation)
        : linear_(linear), inverse_linear_(linear.inverse()), translation_(translation) {
        if (!is_finite(translation))
            throw std::invalid_argument("whitted::Transform: non-finite translation");
    }

    static Transform translation(const Vec3<T>& t) { return {Mat3<T>{}, t}; }
    static Transform rotation(const Vec3<T>& axis, T angle) { return {Mat3<T>::rotation(axis, angle), {}}; }
    static Transform scale(const Vec3<T>& s) { return {Mat3<T>::diagonal(s), {}}; }
    static Transform scale(T s) { return scale(Vec3<T>(s)); }

    /// `a * b` applies b first, then a.
    friend Transform operator*(const Transform& a, const Transform& b) {
        return {a.linear_ * b.linear_, a.linear_ * b.translation_ + a.translation_};
    }

    // Points and vectors of this scalar type or packets of it (U).
    template <class U>
    Vec3<U> point_to_world(const Vec3<U>& p) const { return linear_ * p + Vec3<U>(translation_); }
    template <class U>
    Vec3<U> point_to_local(const Vec3<U>& p) const { return inverse_linear_ * (p - Vec3<U>(translation_)); }
    template <class U>
    Vec3<U> vector_to_local(const Vec3<U>& v) const { return inverse_linear_ * v; }
    template <class U>
    Vec3<U> vector_to_world(const Vec3<U>& v) const { return linear_ * v; }
    /// Normals transform by the inverse transpose; the result is not normalised.
    template <class U>
    Vec3<U> normal_to_world(const Vec3<U>& n) const { return inverse_linear_.transposed() * n; }
    Vec3<T> normal_to_local(const Vec3<T>& n) const { return linear_.transposed() * n; }

    /// The same line in local coordinates, with the same parameter t for the same point.
    template <class U>
    Ray<U> ray_to_local(const Ray<U>& r) const {
        return {point_to_local(r.origin), vector_to_local(r.direction)};
    }

    /// A box holding the image of `local`: its corners carried over, then widened by the
    /// rounding of M·c + t (three products and three sums per component), so the box stays
    /// conservative.
    Bounds3<T> bounds_to_world(const Bounds3<T>& local) const {
        Bounds3<T> world;
        for (int i = 0; i < 8; ++i) world.extend(point_to_world(local.corner(i)));
        const T rounding = T(4) * std::numeric_limits<T>::epsilon() * (linear_norm() * magnitude(local) + max_abs(translation_));
        return widened(world, rounding);
    }

    const Mat3<T>& linear() const { return linear_; }
    /// Maximum absolute row sum of the linear part: |M v|∞ <= norm · |v|∞.
    T linear_norm() const {
        using std::fabs;
        T norm = 0;
        for (const Vec3<T>& r : linear_.row) norm = std::fmax(norm, fabs(r.x) + fabs(r.y) + fabs(r.z));
        return norm;
    }
    const Vec3<T>& translation_part() const { return translation_; }

private:
    Mat3<T> linear_{};
    Mat3<T> inverse_linear_{};
    Vec3<T> translation_{};
};

}  // namespace whitted
