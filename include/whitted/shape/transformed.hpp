#pragma once
// Any shape placed in the world by an affine transform. The ray is carried into the shape's
// frame without renormalising its direction, so t means the same point in both frames and the
// spans of the local shape are the spans of the placed one.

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

    Transformed(S shape, const Transform<T>& to_world) : shape_(std::move(shape)), to_world_(to_world) {}

    const S& shape() const { return shape_; }
    const Transform<T>& to_world() const { return to_world_; }

    auto spans(const Ray<T>& ray) const { return shape_.spans(to_world_.ray_to_local(ray)); }
    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const {
        return shape_.intersect(to_world_.ray_to_local(ray), tmax);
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
};

}  // namespace whitted
