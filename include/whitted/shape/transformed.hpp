#pragma once
// Any shape placed in the world by an affine transform. The ray is carried into the shape's
// frame without renormalising its direction, so t means the same point in both frames and the
// spans of the local shape are the spans of the placed one.

#include <cmath>
#include <optional>
#include <string>

#include "../math/transform.hpp"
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
        if (const auto b = shape_.bounds(); b && is_finite(b->lower) && is_finite(b->upper)) {
            local_centre_ = (b->lower + b->upper) * T(0.5);
            local_radius_ = length(b->upper - b->lower) * T(0.5);
        }
    }

    const S& shape() const { return shape_; }
    const Transform<T>& to_world() const { return to_world_; }

    auto spans(const Ray<T>& ray) const {
        const Approach a = approach(to_world_.ray_to_local(ray));
        auto list = shape_.spans(a.ray);
        if (a.shift > T(0)) {
            for (std::size_t i = 0; i < list.count; ++i) {
                list.spans[i].enter.t += a.shift;  // ±∞ stay what they are
                list.spans[i].exit.t += a.shift;
            }
        }
        return list;
    }
    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const {
        const Approach a = approach(to_world_.ray_to_local(ray));
        if (!(a.shift > T(0))) return shape_.intersect(a.ray, tmax);
        // The bound is checked on the distance returned, not on tmax − shift, whose rounding
        // could exclude the very hit an earlier query returned.
        ShapeHit<T> h = shape_.intersect(a.ray, infinity<T>());
        h.t += a.shift;
        return h.t <= tmax ? h : ShapeHit<T>{};
    }
    // The geometry at a point, for a point of this scalar type or a packet of points (U); a
    // packet needs the inner shape's geometry to take packets too.
    template <class U = T>
        requires(std::is_same_v<U, T> || LaneGeometry<S, U>)
    Vec3<U> normal(const Vec3<U>& p, SurfaceId surface) const {
        const Vec3<U> local_normal = inner_normal(to_world_.point_to_local(p), surface);
        return normalize(to_world_.normal_to_world(local_normal));
    }
    bool contains(const Vec3<T>& p) const { return shape_.contains(to_world_.point_to_local(p)); }

    /// Refined in the local frame and carried back: the local error grows by the transform's
    /// norm, and the transform itself adds a few roundings of |M|·|p_local| + |t|.
    template <class U = T>
        requires(std::is_same_v<U, T> || LaneGeometry<S, U>)
    SurfacePosition<U> refine(const Vec3<U>& p, SurfaceId surface) const {
        const SurfacePosition<U> local = inner_refine(to_world_.point_to_local(p), surface);
        const T norm = to_world_.linear_norm();
        const U error = local.error * (norm * (T(1) + gamma<T>(3))) +
                        gamma<T>(4) * (norm * max_abs(local.point) + max_abs(to_world_.translation_part()));
        return {to_world_.point_to_world(local.point), error};
    }
    template <class U = T>
        requires(std::is_same_v<U, T> || LaneGeometry<S, U>)
    Vec3<U> local_point(const Vec3<U>& p) const {
        if constexpr (std::is_same_v<U, T>) return shape_.local_point(to_world_.point_to_local(p));
        else return shape_.template local_point<U>(to_world_.point_to_local(p));
    }
    std::optional<Bounds3<T>> bounds() const {
        const auto local = shape_.bounds();
        if (!local) return std::nullopt;
        return to_world_.bounds_to_world(*local);
    }

private:
    /// The local ray, moved along itself to just before the shape's bounds when it starts far
    /// from them (more than 8 bounding radii). A far origin makes every product of the shape's
    /// test large: the cone's quadratic, solved from 1e7 away in double, puts its hits 0.6 units
    /// off. Every point of the bounds lies at t >= t_c − R/|d| (t_c: the ray's closest approach
    /// to their centre), so starting at t_c − 2R/|d| loses nothing, and the shape is solved at
    /// its own scale. The distances returned are the caller's: shift + local t.
    struct Approach {
        Ray<T> ray;
        T shift = 0;
    };
    Approach approach(const Ray<T>& local) const {
        if (!(local_radius_ > T(0))) return {local};
        const Vec3<T> to_centre = local_centre_ - local.origin;
        if (!(max_abs(to_centre) > T(8) * local_radius_)) return {local};
        const T dd = dot(local.direction, local.direction);
        const T shift = dot(to_centre, local.direction) / dd - T(2) * local_radius_ / std::sqrt(dd);
        if (!(shift > T(0)) || !(shift < infinity<T>())) return {local};
        return {{local.at(shift), local.direction}, shift};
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
    Vec3<T> local_centre_{};  ///< of the shape's own bounds; radius 0: unbounded
    T local_radius_ = 0;
};

}  // namespace whitted
