#pragma once
// Plane n·p = d, taken as the boundary of the half-space n·p <= d below it: the solid is the
// side the normal points away from. That makes a plane a CSG operand (a `HalfSpace`) and gives
// its inside test a meaning; as a floor it is simply a surface whose normal points up.

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "../math/bounds.hpp"
#include "../math/ray.hpp"
#include "span.hpp"
#include "surface_position.hpp"
#include "texture_coordinates.hpp"

namespace whitted {

template <class T>
class Plane {
public:
    using Scalar = T;
    static constexpr std::size_t max_spans = 1;
    static constexpr std::size_t surface_count = 1;
    static std::string type_name() { return "plane"; }

    /// The plane through `point` with outward normal `normal` (any length but zero).
    Plane(const Vec3<T>& normal, const Vec3<T>& point) {
        using std::isfinite;
        const T len = length(normal);
        if (!(len > T(0)) || !isfinite(len))
            throw std::invalid_argument("whitted::Plane: normal must be non-zero and finite");
        if (!is_finite(point)) throw std::invalid_argument("whitted::Plane: non-finite point");
        normal_ = normal / len;
        offset_ = dot(normal_, point);
        anchor_ = point;
        // A frame in the plane for materials: u, v tangent, origin at the given point, so a
        // pattern moves with the plane.
        const Vec3<T> helper = std::fabs(normal_.x) < T(0.9) ? Vec3<T>{1, 0, 0} : Vec3<T>{0, 1, 0};
        tangent_u_ = normalize(cross(helper, normal_));
        tangent_v_ = cross(normal_, tangent_u_);
    }

    const Vec3<T>& unit_normal() const { return normal_; }
    T offset() const { return offset_; }
    /// The point the plane was given: the origin of its material frame.
    const Vec3<T>& anchor() const { return anchor_; }
    T signed_distance(const Vec3<T>& p) const { return dot(normal_, p) - offset_; }

    SpanList<T, 1> spans(const Ray<T>& ray) const { return to_span_list(span(ray)); }

    /// The span of the half-space along a ray or along each ray of a packet (U).
    template <class U>
    WHITTED_LANE_INLINE LaneSpan<U> span(const Ray<U>& ray) const {
        // n·(o + t·d) <= d  ⇔  t·(n·d) <= d − n·o.
        const Vec3<U> n(normal_);
        const U along = dot(n, ray.direction);
        const U gap = U(offset_) - dot(n, ray.origin);
        const U t = gap / along;
        const U inf(infinity<T>()), minus_inf(-infinity<T>()), none_ = U(T(no_surface)), surface0 = U(T(0));
        const MaskOf<U> valid = valid_lanes(ray);  // a NaN must not read as "parallel and inside"
        const MaskOf<U> leaving = valid && along > T(0), entering = valid && along < T(0);
        const MaskOf<U> inside = valid && along == T(0) && gap >= T(0);
        return {select(entering, t, select(leaving || inside, minus_inf, inf)),
                select(leaving, t, select(entering || inside, inf, minus_inf)),
                select(entering, surface0, none_), select(leaving, surface0, none_)};
    }

    /// The first hit in (0, tmax] of one ray, or of each ray of a packet (U): the plane's one
    /// ray test, which `intersect` and the packet path share.
    template <class U>
    WHITTED_LANE_INLINE LaneHit<U> intersect_lanes(const Ray<U>& ray, const U& tmax) const {
        const Vec3<U> n(normal_);
        const U t = (U(offset_) - dot(n, ray.origin)) / dot(n, ray.direction);
        const auto hit = t > T(0) && t <= tmax;  // false for NaN (parallel ray in the plane)
        return {select(hit, t, U(infinity<T>())), U(T(0))};
    }
    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const { return to_shape_hit(intersect_lanes<T>(ray, tmax)); }

    // The geometry at a point, for a point of this scalar type or a packet of points (U).
    template <class U = T>
    Vec3<U> normal(const Vec3<U>&, SurfaceId = 0) const { return Vec3<U>(normal_); }

    /// p − n·(n·p − d): the foot of p on the plane, within a few roundings of |p| + |d|.
    template <class U = T>
    SurfacePosition<U> refine(const Vec3<U>& p, SurfaceId = 0) const {
        const Vec3<U> n(normal_);
        const Vec3<U> q = p - n * (dot(n, p) - offset_);
        return {q, gamma<T>(8) * (max_abs(p) + std::fabs(offset_))};
    }
    bool contains(const Vec3<T>& p) const { return dot(normal_, p) <= offset_; }
    template <class U = T>
    Vec3<U> local_point(const Vec3<U>& p) const {
        const Vec3<U> rel = p - Vec3<U>(anchor_);
        return {dot(rel, Vec3<U>(tangent_u_)), dot(rel, Vec3<U>(tangent_v_)), dot(rel, Vec3<U>(normal_))};
    }
    /// The planar map: the point's coordinates along the plane's two tangents from its anchor
    /// (local_point's x and y), in the plane's units.
    MapPoint<T> map_point(const Vec3<T>& p, SurfaceId = 0) const {
        const Vec3<T> rel = p - anchor_;
        return {dot(rel, tangent_u_), dot(rel, tangent_v_), tangent_u_, tangent_v_};
    }
    std::optional<Bounds3<T>> bounds() const { return std::nullopt; }

private:
    Vec3<T> normal_{0, 0, 1};
    T offset_ = 0;
    Vec3<T> anchor_{0, 0, 0};
    Vec3<T> tangent_u_{1, 0, 0};
    Vec3<T> tangent_v_{0, 1, 0};
};

/// A plane and the solid below it are one and the same object here.
template <class T>
using HalfSpace = Plane<T>;

}  // namespace whitted
