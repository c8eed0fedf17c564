#pragma once
// Sphere |p − c|² = r², solid inside.

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "../math/bounds.hpp"
#include "../math/quadratic.hpp"
#include "../math/ray.hpp"
#include "span.hpp"
#include "surface_position.hpp"

namespace whitted {

template <class T>
class Sphere {
public:
    using Scalar = T;
    static constexpr std::size_t max_spans = 1;
    static constexpr std::size_t surface_count = 1;
    static std::string type_name() { return "sphere"; }

    Sphere(const Vec3<T>& center, T radius) : center_(center), radius_(radius) {
        using std::isfinite;
        if (!is_finite(center)) throw std::invalid_argument("whitted::Sphere: non-finite centre");
        if (!(radius > T(0)) || !isfinite(radius))
            throw std::invalid_argument("whitted::Sphere: radius must be positive and finite");
    }

    const Vec3<T>& center() const { return center_; }
    T radius() const { return radius_; }

    /// Roots of |o + t·d − c|² = r².
    QuadraticRoots<T> roots(const Ray<T>& ray) const {
        using std::sqrt;
        // With f = o − c: a = d·d, h = f·d, c = f·f − r². The discriminant h² − a·c is computed
        // as a·(r² − |l|²), l = f − (h/a)·d being the vector from the centre to the point of the
        // line closest to it: that difference stays accurate for rays far from the sphere
        // (Ray Tracing Gems, ch. 7), where h² and a·c would cancel.
        const Vec3<T> f = ray.origin - center_;
        const T a = dot(ray.direction, ray.direction);
        const T h = dot(f, ray.direction);
        const Vec3<T> l = f - ray.direction * (h / a);
        const T l_len = length(l);
        const T disc = a * ((radius_ - l_len) * (radius_ + l_len));
        QuadraticRoots<T> r;
        if (!(disc >= T(0))) return r;
        using std::copysign;
        const T c = dot(f, f) - radius_ * radius_;
        const T q = -(h + copysign(sqrt(disc), h));
        const T t0 = q / a;
        const T t1 = q != T(0) ? c / q : t0;
        r.near = t0 < t1 ? t0 : t1;
        r.far = t0 < t1 ? t1 : t0;
        r.real = true;
        return r;
    }

    SpanList<T, 1> spans(const Ray<T>& ray) const {
        SpanList<T, 1> list;
        const QuadraticRoots<T> r = roots(ray);
        if (r.real) list.push({{r.near, 0}, {r.far, 0}});
        return list;
    }

    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const {
        const QuadraticRoots<T> r = roots(ray);
        const T t = select(r.near > T(0), r.near, r.far);
        const bool hit = r.real && t > T(0) && t <= tmax;
        return hit ? ShapeHit<T>{t, 0} : ShapeHit<T>{};
    }

    Vec3<T> normal(const Vec3<T>& p, SurfaceId = 0) const { return normalize(p - center_); }

    /// c + r·(p − c)/|p − c|: exact up to a few roundings of magnitude |c| + r.
    SurfacePosition<T> refine(const Vec3<T>& p, SurfaceId = 0) const {
        const Vec3<T> v = p - center_;
        const T len = length(v);
        if (!(len > T(0))) return {p, gamma<T>(8) * (max_abs(center_) + radius_)};
        return {center_ + v * (radius_ / len), gamma<T>(8) * (max_abs(center_) + radius_)};
    }
    bool contains(const Vec3<T>& p) const { return length_squared(p - center_) <= radius_ * radius_; }
    Vec3<T> local_point(const Vec3<T>& p) const { return p - center_; }
    std::optional<Bounds3<T>> bounds() const {
        return Bounds3<T>{center_ - Vec3<T>(radius_), center_ + Vec3<T>(radius_)};
    }

private:
    Vec3<T> center_;
    T radius_;
};

}  // namespace whitted
