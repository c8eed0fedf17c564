#pragma once
// Sphere |p − c|² = r², solid inside.

#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "../math/bounds.hpp"
#include "../math/lanes.hpp"
#include "../math/quadratic.hpp"
#include "../math/ray.hpp"
#include "span.hpp"
#include "surface_position.hpp"
#include "texture_coordinates.hpp"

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
        // The ray test squares distances: a sphere whose r², or whose distance to the origin
        // squared, overflows could never be hit and would contain everything.
        if (!isfinite(radius * radius) || !isfinite(T(3) * (max_abs(center) + radius) * (max_abs(center) + radius)))
            throw std::invalid_argument("whitted::Sphere: radius or centre too large for the scalar type (its square overflows)");
    }

    const Vec3<T>& center() const { return center_; }
    T radius() const { return radius_; }

    /// Roots of |o + t·d − c|² = r², for a ray of this scalar type or a packet of rays (U).
    template <class U = T>
    WHITTED_LANE_INLINE QuadraticRoots<U> roots(const Ray<U>& ray) const {
        // From far away (more than 16 radii) the rounding of f = o − c alone moves the line by
        // ε·|f|, which can exceed the radius: solve from the line's point closest to the centre
        // instead, o' = o + s·d with one rounding per component (fma), so the answer errs by the
        // magnitudes near the sphere, not by the distance travelled (Mitsuba's and Ray Tracing
        // Gems' remedy). s only moves the origin along the line; t = s + t'. Packets do the same
        // per lane, and pay one comparison when no lane is far.
        const Vec3<U> f = ray.origin - Vec3<U>(center_);
        const MaskOf<U> far = dot(f, f) > T(256) * radius_ * radius_;
        if (none(far)) return direct_roots(ray);
        const Vec3<U>& d = ray.direction;
        const U s = -dot(f, d) / dot(d, d);
        const MaskOf<U> moved = far && s < infinity<T>() && s > -infinity<T>();
        const Vec3<U> closest{exact_fma(s, d.x, ray.origin.x), exact_fma(s, d.y, ray.origin.y), exact_fma(s, d.z, ray.origin.z)};
        QuadraticRoots<U> r = direct_roots(Ray<U>{select(moved, closest, ray.origin), d});
        r.near = select(moved, r.near + s, r.near);  // +∞ (no root) stays +∞
        r.far = select(moved, r.far + s, r.far);
        return r;
    }

private:
    template <class U>
    WHITTED_LANE_INLINE QuadraticRoots<U> direct_roots(const Ray<U>& ray) const {
        using std::sqrt;
        // With f = o − c: a = d·d, h = f·d, c = f·f − r². The discriminant h² − a·c is computed
        // as a·(r² − |l|²), l = f − (h/a)·d being the vector from the centre to the point of the
        // line closest to it: that difference stays accurate for rays far from the sphere
        // (Ray Tracing Gems, ch. 7), where h² and a·c would cancel.
        const Vec3<U> f = ray.origin - Vec3<U>(center_);
        const U a = dot(ray.direction, ray.direction);
        const U h = dot(f, ray.direction);
        const U ff = dot(f, f);
        if constexpr (is_packet_v<U>) {
            // A packet most often misses the sphere in every lane. The textbook discriminant
            // h² − a·(f·f − r²) says so without a division or a square root; it is trusted only
            // where it is negative beyond its own rounding error (a few ulps of the terms), so
            // no lane the accurate test below would keep is dropped.
            const U r2(radius_ * radius_);
            const U rough = h * h - a * (ff - r2);
            const U slack = T(8) * std::numeric_limits<T>::epsilon() * (h * h + a * (ff + r2));
            if (none(rough >= -slack)) return QuadraticRoots<U>{};
        }
        const Vec3<U> l = f - ray.direction * (h / a);
        const U l_len = length(l);
        const U disc = a * ((radius_ - l_len) * (radius_ + l_len));
        QuadraticRoots<U> r;
        r.real = disc >= T(0);
        if (none(r.real)) return r;  // a packet goes on while any lane meets the sphere
        const U c = ff - radius_ * radius_;
        const U q = -(h + lane_copysign(lane_sqrt(disc), h));
        const U t0 = q / a;
        const U t1 = select(q != T(0), c / q, t0);
        const U inf(infinity<T>());
        r.near = select(r.real, select(t0 < t1, t0, t1), inf);
        r.far = select(r.real, select(t0 < t1, t1, t0), inf);
        return r;
    }

public:
    SpanList<T, 1> spans(const Ray<T>& ray) const { return to_span_list(span(ray)); }

    /// The span of the ball along a ray or along each ray of a packet (U).
    template <class U>
    WHITTED_LANE_INLINE LaneSpan<U> span(const Ray<U>& ray) const {
        const QuadraticRoots<U> r = roots(ray);
        const LaneSpan<U> empty = empty_lane_span<U>();
        return {select(r.real, r.near, empty.enter), select(r.real, r.far, empty.exit),
                select(r.real, U(T(0)), empty.enter_surface), select(r.real, U(T(0)), empty.exit_surface)};
    }

    /// The first hit in (0, tmax] of one ray, or of each ray of a packet (U): the sphere's one
    /// ray test, which `intersect` and the packet path share.
    template <class U>
    WHITTED_LANE_INLINE LaneHit<U> intersect_lanes(const Ray<U>& ray, const U& tmax) const {
        const QuadraticRoots<U> r = roots(ray);
        const U t = select(r.near > T(0), r.near, r.far);
        const auto hit = r.real && t > T(0) && t <= tmax;
        return {select(hit, t, U(infinity<T>())), U(T(0))};
    }
    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const { return to_shape_hit(intersect_lanes<T>(ray, tmax)); }

    // The geometry at a point, for a point of this scalar type or a packet of points (U).
    template <class U = T>
    Vec3<U> normal(const Vec3<U>& p, SurfaceId = 0) const { return normalize(p - Vec3<U>(center_)); }

    /// c + r·(p − c)/|p − c|: exact up to a few roundings of magnitude |c| + r.
    template <class U = T>
    SurfacePosition<U> refine(const Vec3<U>& p, SurfaceId = 0) const {
        const Vec3<U> v = p - Vec3<U>(center_);
        const U len = length(v);
        const U error(gamma<T>(8) * (max_abs(center_) + radius_));
        return {select(len > T(0), Vec3<U>(center_) + v * (radius_ / len), p), error};
    }
    /// Mean curvature, positive: the surface bends away from its outward normal (ray cones).
    template <class U = T>
    U curvature(const Vec3<U>&, SurfaceId = 0) const { return U(T(1) / radius_); }
    bool contains(const Vec3<T>& p) const { return length_squared(p - center_) <= radius_ * radius_; }
    template <class U = T>
    Vec3<U> local_point(const Vec3<U>& p) const { return p - Vec3<U>(center_); }
    /// The spherical map, as an equirectangular image wraps a globe: u the longitude about z
    /// from −x (0 to 1, eastward), v the latitude from the south pole (0) to the north (1). u
    /// changes by 1/(2πρ) a unit eastward at distance ρ from the axis, v by 1/(πr) northward.
    MapPoint<T> map_point(const Vec3<T>& p, SurfaceId = 0) const {
        constexpr T pi = std::numbers::pi_v<T>;
        const Vec3<T> q = p - center_;
        const T ring = std::fmax(std::hypot(q.x, q.y), radius_ * T(1e-6));  // at the poles, any east
        const Vec3<T> east{-q.y / ring, q.x / ring, T(0)};
        const Vec3<T> north = Vec3<T>{-q.z * q.x / ring, -q.z * q.y / ring, ring} * (T(1) / radius_);
        return {T(0.5) + std::atan2(q.y, q.x) / (2 * pi), T(0.5) + std::atan2(q.z, std::hypot(q.x, q.y)) / pi, east * (T(1) / (2 * pi * ring)),
                north * (T(1) / (pi * radius_))};
    }
    /// c ± r, rounded outward.
    std::optional<Bounds3<T>> bounds() const {
        return widened(Bounds3<T>{center_ - Vec3<T>(radius_), center_ + Vec3<T>(radius_)});
    }

private:
    Vec3<T> center_;
    T radius_;
};

}  // namespace whitted
