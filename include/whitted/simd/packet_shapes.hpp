#pragma once
// Shapes asked about a packet of rays at once.
//
// Spheres, planes, cones, placed shapes and CSG solids of convex operands answer with their own
// code instantiated for packets (`Sphere::roots<U>`, `Cone::span<U>`, `Intersection::lane_spans<U>`,
// …): every lane gets the arithmetic the scalar path does. Any other shape (a union, a user's
// shape without lane code) is asked lane by lane through its scalar interface, so every scene can
// be traced in packets and the vector code grows one shape at a time.

#include <concepts>

#include "../shape/plane.hpp"
#include "../shape/sphere.hpp"
#include "../shape/transformed.hpp"
#include "packet.hpp"

namespace whitted {

/// Nearest hits of a packet of rays: `t` is +∞ in lanes without one; `surface` holds the
/// SurfaceId as an (exact) real, so that it shares the ray lanes' masks.
template <class P>
using PacketHit = LaneHit<P>;

namespace packet_detail {
/// A shape without lane code, asked lane by lane through its scalar interface.
template <class S, class P>
PacketHit<P> intersect_lane_by_lane(const S& shape, const Ray<P>& ray, const P& tmax, const MaskOf<P>& active) {
    using T = ScalarOf<P>;
    PacketHit<P> hits{P(infinity<T>()), P(T(0))};
    const auto lanes = lane_flags(active);
    for (int i = 0; i < Lanes<P>::size; ++i) {
        if (!lanes[std::size_t(i)]) continue;
        const ShapeHit<T> h = shape.intersect(lane(ray, i), T(tmax[i]));
        hits.t[i] = h.t;
        hits.surface[i] = T(h.surface);
    }
    return hits;
}
}  // namespace packet_detail

/// Shapes with lane code (spheres, planes, cones, CSG of convex operands: `intersect_lanes` or
/// a convex `span`) answer for all lanes at once; any other shape lane by lane through its
/// scalar interface.
template <class S, class P>
WHITTED_LANE_INLINE PacketHit<P> intersect_packet(const S& shape, const Ray<P>& ray, const P& tmax, const MaskOf<P>& active) {
    if constexpr (requires { shape.template intersect_lanes<P>(ray, tmax); }) {
        return shape.template intersect_lanes<P>(ray, tmax);
    } else if constexpr (ConvexLaneSpan<S, P>) {
        return first_hit_lanes(shape.template span<P>(ray), tmax);
    } else {
        return packet_detail::intersect_lane_by_lane(shape, ray, tmax, active);
    }
}

/// As Transformed::intersect: rays from far away start near the shape (`approach`).
template <class S, class P>
WHITTED_LANE_INLINE PacketHit<P> intersect_packet(const Transformed<S>& shape, const Ray<P>& ray, const P& tmax, const MaskOf<P>& active) {
    using T = ScalarOf<P>;
    const P inf(infinity<T>());
    const auto a = shape.approach(ray);
    if (all(a.misses || !active)) return {inf, P(T(0))};
    const MaskOf<P> shifted = a.shift > T(0);
    PacketHit<P> h = intersect_packet(shape.shape(), shape.to_world().ray_to_local(a.moved(ray)), select(shifted, inf, tmax), active && !a.misses);
    const P t = select(shifted, h.t + a.shift, h.t);
    return {select(!a.misses && t <= tmax, t, inf), h.surface};
}

/// Where a packet of rays meets one shape: the hit points (reprojected when the error-bound
/// offsets need it), their outward normals and the points in the shape's own frame.
template <class P>
struct PacketSurface {
    SurfacePosition<P> at;
    Vec3<P> outward;
    Vec3<P> local;
};

/// `refine_point` false: the raw hit o + t·d with no error bound (the fixed-epsilon offsets).
template <class S, class P>
PacketSurface<P> surface_packet(const S& shape, const Ray<P>& ray, const PacketHit<P>& hit, bool refine_point,
                                const MaskOf<P>& active) {
    using T = ScalarOf<P>;
    PacketSurface<P> s;
    if constexpr (LaneGeometry<S, P>) {
        // Single-surface shapes: every lane is on surface 0.
        const Vec3<P> raw = ray.at(hit.t);
        s.at = refine_point ? shape.template refine<P>(raw, 0) : SurfacePosition<P>{raw, P(T(0))};
        s.outward = shape.template normal<P>(s.at.point, 0);
        s.local = shape.template local_point<P>(s.at.point);
    } else if constexpr (LaneSurfaces<S, P>) {
        // Composites: each lane on its own surface.
        const Vec3<P> raw = ray.at(hit.t);
        s.at = refine_point ? refine_on(shape, raw, hit.surface) : SurfacePosition<P>{raw, P(T(0))};
        s.outward = normal_on(shape, s.at.point, hit.surface);
        s.local = shape.template local_point<P>(s.at.point);
    } else {
        const auto lanes = lane_flags(active);
        for (int i = 0; i < Lanes<P>::size; ++i) {
            if (!lanes[std::size_t(i)]) continue;
            const SurfaceId surface = SurfaceId(T(hit.surface[i]));
            const Vec3<T> raw = lane(ray, i).at(T(hit.t[i]));
            const SurfacePosition<T> at = refine_point ? shape.refine(raw, surface) : SurfacePosition<T>{raw, T(0)};
            set_lane(s.at.point, i, at.point);
            s.at.error[i] = at.error;
            set_lane(s.outward, i, shape.normal(at.point, surface));
            set_lane(s.local, i, shape.local_point(at.point));
        }
    }
    return s;
}

}  // namespace whitted
