#pragma once
// Any shape placed in the world by an affine transform. The ray is carried into the shape's
// frame without renormalising its direction, so t means the same point in both frames and the
// spans of the local shape are the spans of the placed one.

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "../math/transform.hpp"
#include "lane_shape.hpp"
#include "shape.hpp"

namespace whitted {

template <Shape S>
class Transformed {
public:
    using Scalar = typename S::Scalar;
    using T = Scalar;
    static constexpr std::size_t max_spans = S::max_spans;
    static constexpr std::size_t surface_count = S::surface_count;
    static std::string type_name() { return "transformed " + S::type_name(); }

    Transformed(S shape, const Transform<T>& to_world) : shape_(std::move(shape)), to_world_(to_world) {
        using std::cbrt;
        using std::fabs;
        inverse_scale_ = T(1) / cbrt(fabs(to_world_.linear().determinant()));
        if (const auto b = bounds(); b && is_finite(b->lower) && is_finite(b->upper)) {
            centre_ = (b->lower + b->upper) * T(0.5);
            radius_ = length(b->upper - b->lower) * T(0.5);
            // The ball through the box's corners, widened by the rounding of its centre and
            // radius (a few ε of their magnitudes), so that it holds the whole box.
            constexpr T eps = std::numeric_limits<T>::epsilon();
            cull_radius_ = radius_ + T(8) * eps * (max_abs(centre_) + radius_);
        }
    }

    const S& shape() const { return shape_; }
    const Transform<T>& to_world() const { return to_world_; }

    auto spans(const Ray<T>& ray) const {
        const Approach<T> a = approach(ray);
        auto list = shape_.spans(to_world_.ray_to_local(a.moved(ray)));
        if (a.shift > T(0)) {
            for (std::size_t i = 0; i < list.count; ++i) {
                list.spans[i].enter.t += a.shift;  // ±∞ stay what they are
                list.spans[i].exit.t += a.shift;
            }
        }
        return list;
    }
    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const { return to_shape_hit(intersect_lanes<T>(ray, tmax)); }

    /// The first hit in (0, tmax] of one ray, or of each active lane of a packet (U): the
    /// shape's test on the ray carried into its frame from near its bounds (`approach`).
    template <class U>
    WHITTED_LANE_INLINE LaneHit<U> intersect_lanes(const Ray<U>& ray, const U& tmax, const MaskOf<U>& active = MaskOf<U>(true)) const {
        const U inf(infinity<T>());
        const Approach<U> a = approach(ray);
        if (all(a.misses || !active)) return {inf, U(T(0))};
        // A moved ray is solved without a bound and checked on the distance returned, not on
        // tmax − shift, whose rounding could exclude the very hit an earlier query returned.
        const MaskOf<U> shifted = a.shift > T(0);
        const LaneHit<U> h = intersect_on_lanes(shape_, to_world_.ray_to_local(a.moved(ray)), select(shifted, inf, tmax), active && !a.misses);
        const U t = select(shifted, h.t + a.shift, h.t);
        return {select(!a.misses && t <= tmax, t, inf), h.surface};
    }

    /// The spans along each lane's ray (U: a packet), as `spans` computes them for one.
    template <class U>
        requires LaneSpanned<S, U>
    auto lane_spans(const Ray<U>& ray) const {
        const Approach<U> a = approach(ray);
        auto list = lane_spans_of(shape_, to_world_.ray_to_local(a.moved(ray)));
        const MaskOf<U> shifted = a.shift > T(0);
        for (LaneSpan<U>& span : list) {
            span.enter = select(shifted, span.enter + a.shift, span.enter);
            span.exit = select(shifted, span.exit + a.shift, span.exit);
        }
        return list;
    }

    /// Geometry on given surfaces per lane, when the placed shape is a composite.
    template <class U>
        requires(!LaneGeometry<S, U> && LaneSurfaces<S, U>)
    SurfacePosition<U> refine_lanes(const Vec3<U>& p, const U& surface) const {
        return to_world(refine_on(shape_, to_world_.point_to_local(p), surface));
    }
    template <class U>
        requires(!LaneGeometry<S, U> && LaneSurfaces<S, U>)
    Vec3<U> normal_lanes(const Vec3<U>& p, const U& surface) const {
        return normalize(to_world_.normal_to_world(normal_on(shape_, to_world_.point_to_local(p), surface)));
    }

    /// The inner shape's curvature, scaled by the transform (exact for a uniform scale; the
    /// geometric mean of the scales otherwise — ray cones are isotropic).
    template <class U>
    U curvature_lanes(const Vec3<U>& p, const U& surface) const {
        return curvature_on(shape_, to_world_.point_to_local(p), surface) * inverse_scale_;
    }
    /// Local units per world unit, for footprints (the same geometric mean of the scales).
    T local_length_scale() const { return inverse_scale_ * whitted::local_length_scale(shape_); }

    /// The inner shape's map; its gradients turned to the world as normals are (a gradient
    /// is a covector).
    MapPoint<T> map_point(const Vec3<T>& p, SurfaceId surface) const
        requires MappedSurface<S>
    {
        const MapPoint<T> inner = shape_.map_point(to_world_.point_to_local(p), surface);
        return {inner.u, inner.v, to_world_.normal_to_world(inner.du_dp), to_world_.normal_to_world(inner.dv_dp)};
    }
    bool has_texture_coordinates() const
        requires MappedSurface<S>
    {
        return whitted::has_texture_coordinates(shape_);
    }

    /// The ray of each lane as the placed shape's test starts it (see `approach`): its hits are
    /// the caller's at `shift` + t, and `misses` lanes meet nothing (they pass the bounding ball,
    /// or it lies behind them).
    template <class U>
    struct Approach {
        Vec3<U> origin;  ///< the moved ray's; its direction is the caller's (kept apart: a whole
                         ///< Ray of float packets is copied by a libc call)
        U shift = U(T(0));
        MaskOf<U> misses = MaskOf<U>(false);

        /// The caller's ray moved to `origin`.
        Ray<U> moved(const Ray<U>& caller) const { return {origin, caller.direction}; }
    };

    // The geometry at a point, for a point of this scalar type or a packet of points (U); a
    // packet needs the inner shape's geometry to take packets too.
    template <class U = T>
        requires(std::is_same_v<U, T> || LaneGeometry<S, U>)
    Vec3<U> normal(const Vec3<U>& p, SurfaceId surface) const {
        const Vec3<U> local_normal = inner_normal(to_world_.point_to_local(p), surface);
        return normalize(to_world_.normal_to_world(local_normal));
    }
    bool contains(const Vec3<T>& p) const { return shape_.contains(to_world_.point_to_local(p)); }

    /// Refined in the local frame and carried back (`to_world`).
    template <class U = T>
        requires(std::is_same_v<U, T> || LaneGeometry<S, U>)
    SurfacePosition<U> refine(const Vec3<U>& p, SurfaceId surface) const {
        return to_world(inner_refine(to_world_.point_to_local(p), surface));
    }
    template <class U = T>
        requires(std::is_same_v<U, T> || LaneSurfaces<S, U>)
    Vec3<U> local_point(const Vec3<U>& p) const {
        if constexpr (std::is_same_v<U, T>) return shape_.local_point(to_world_.point_to_local(p));
        else return shape_.template local_point<U>(to_world_.point_to_local(p));
    }
    std::optional<Bounds3<T>> bounds() const {
        const auto local = shape_.bounds();
        if (!local) return std::nullopt;
        return to_world_.bounds_to_world(*local);
    }

    /// The ray, moved along itself to just before the shape's bounds when it starts far from
    /// them (more than 8 bounding radii). A far origin makes every product of the shape's test
    /// large — the cone's quadratic, solved from 1e7 away in double, put its hits 0.6 units off —
    /// and carrying it into the local frame rounds it by ε·|o|. Every point of the bounds lies at
    /// t >= t_c − R/|d| (t_c: the ray's closest approach to their centre), so starting at
    /// t_c − 2R/|d| (one rounding per component: fma) loses nothing, and the shape is solved at
    /// its own scale. The distances returned are the caller's: shift + t.
    ///
    /// Lines that pass the ball through the bounds' corners (or rays it lies behind) are told
    /// they miss before anything else: the shape's own test (a cone's quadratic and a plane's, a
    /// transform of the ray) is skipped for them, and a packet none of whose lanes comes near
    /// skips it altogether. The test errs by a few ε of |c − o|, so the ball is widened by 32ε of
    /// that for it: no ray that could meet the shape is dropped.
    template <class U>
    WHITTED_LANE_INLINE Approach<U> approach(const Ray<U>& ray) const {
        if (!(radius_ > T(0))) return {ray.origin};
        constexpr T eps = std::numeric_limits<T>::epsilon();
        const Vec3<U> to_centre = Vec3<U>(centre_) - ray.origin;
        const Vec3<U>& d = ray.direction;
        const U dd = dot(d, d);
        const U along = dot(to_centre, d);
        const U closest = along / dd;
        const U distance2 = dot(to_centre, to_centre);
        const Vec3<U> aside = to_centre - d * closest;  // from the line's closest point to the centre
        const U reach = cull_radius_ + T(32) * eps * max_abs(to_centre);
        const U reach2 = reach * reach;
        // (NaN compares false: a bad ray is left to the shape.)
        const MaskOf<U> passes_by = dot(aside, aside) > reach2 || (along < T(0) && distance2 > reach2);
        const MaskOf<U> far = distance2 > T(64) * radius_ * radius_;
        if (none(far)) return {ray.origin, U(T(0)), passes_by};
        const U shift = closest - T(2) * radius_ / lane_sqrt(dd);
        // A bad ray is left to the shape. shift <= 0 from 8R away: the line's closest approach
        // is behind the origin, or within 2R ahead and so (by Pythagoras) more than √60·R to the
        // side — it never meets the ball.
        const MaskOf<U> usable = far && shift > -infinity<T>() && shift < infinity<T>();
        const MaskOf<U> moves = usable && shift > T(0);
        const Vec3<U> start{exact_fma(shift, d.x, ray.origin.x), exact_fma(shift, d.y, ray.origin.y),
                            exact_fma(shift, d.z, ray.origin.z)};
        return {select(moves, start, ray.origin), select(moves, shift, U(T(0))), passes_by || (usable && !moves)};
    }

private:
    /// A point refined in the local frame, carried back: the local error grows by the
    /// transform's norm, and the transform itself adds a few roundings of |M|·|p_local| + |t|.
    template <class U>
    SurfacePosition<U> to_world(const SurfacePosition<U>& local) const {
        const T norm = to_world_.linear_norm();
        const U error = local.error * (norm * (T(1) + gamma<T>(3))) +
                        gamma<T>(4) * (norm * max_abs(local.point) + max_abs(to_world_.translation_part()));
        return {to_world_.point_to_world(local.point), error};
    }

    template <class U>
    Vec3<U> inner_normal(const Vec3<U>& p, SurfaceId surface) const {
        if constexpr (std::is_same_v<U, T>) return shape_.normal(p, surface);
        else return shape_.template normal<U>(p, surface);
    }
    template <class U>
    SurfacePosition<U> inner_refine(const Vec3<U>& p, SurfaceId surface) const {
        if constexpr (std::is_same_v<U, T>) return shape_.refine(p, surface);
        else return shape_.template refine<U>(p, surface);
    }

    S shape_;
    Transform<T> to_world_;
    Vec3<T> centre_{};  ///< of the placed shape's bounds; radius 0: unbounded
    T radius_ = 0;
    T cull_radius_ = 0;    ///< radius_ with room for the rounding of centre_ and radius_
    T inverse_scale_ = 1;  ///< 1 / the geometric mean of the transform's scales
};

}  // namespace whitted
