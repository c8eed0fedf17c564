#pragma once
// Where a packet of rays meets a shape: the hit points, normals and local points of its lanes
// (the hits themselves: intersect_packet, shape/lane_shape.hpp).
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
        for_each_lane(active, [&](int i) {
            const SurfaceId surface = SurfaceId(T(hit.surface[i]));
            const Vec3<T> raw = lane(ray, i).at(T(hit.t[i]));
            const SurfacePosition<T> at = refine_point ? shape.refine(raw, surface) : SurfacePosition<T>{raw, T(0)};
            set_lane(s.at.point, i, at.point);
            s.at.error[i] = at.error;
            set_lane(s.outward, i, shape.normal(at.point, surface));
            set_lane(s.local, i, shape.local_point(at.point));
        });
    }
    return s;
}

/// The normal to shade with at the active lanes' points: a SmoothSurface's shading normal, asked
/// lane by lane, else the outward normal `outward` itself.
template <class S, class P>
Vec3<P> shading_normal_on(const S& shape, const Vec3<P>& p, const P& surface, const Vec3<P>& outward, const MaskOf<P>& active) {
    if constexpr (SmoothSurface<S>) {
        using T = ScalarOf<P>;
        if constexpr (!is_packet_v<P>) {
            return shape.shading_normal(p, SurfaceId(surface), outward);
        } else {
            Vec3<P> n = outward;
            for_each_lane(active, [&](int i) { set_lane(n, i, shape.shading_normal(lane(p, i), SurfaceId(T(surface[i])), lane(outward, i))); });
            return n;
        }
    } else {
        return outward;
    }
}

/// Where the active lanes' points lie on a MappedSurface's map, and the footprints there of
/// ray cones `width` wide arriving along `view` at surfaces of outward normal `normal`
/// (footprint_on_map), asked lane by lane; (0, 0) elsewhere and on a surface without a map.
template <class S, class P>
TextureCoordinates<P> texture_coordinates_on(const S& shape, const Vec3<P>& p, const P& surface, const Vec3<P>& normal, const Vec3<P>& view,
                                             const P& width, const MaskOf<P>& active) {
    if constexpr (MappedSurface<S>) {
        using T = ScalarOf<P>;
        if constexpr (!is_packet_v<P>) {
            return footprint_on_map(shape.map_point(p, SurfaceId(surface)), normal, view, width);
        } else {
            TextureCoordinates<P> c;
            for_each_lane(active, [&](int i) {
                const TextureCoordinates<T> one =
                    footprint_on_map(shape.map_point(lane(p, i), SurfaceId(T(surface[i]))), lane(normal, i), lane(view, i), T(width[i]));
                set_lane_value(c.u, i, one.u);
                set_lane_value(c.v, i, one.v);
                set_lane_value(c.du_dx, i, one.du_dx);
                set_lane_value(c.dv_dx, i, one.dv_dx);
                set_lane_value(c.du_dy, i, one.du_dy);
                set_lane_value(c.dv_dy, i, one.dv_dy);
            });
            return c;
        }
    } else {
        return {};
    }
}

}  // namespace whitted
