#pragma once
// Texture maps: where a surface point lies on its surface's map and how the map stretches
// there (what a shape says, MapPoint), and what a material is given (TextureCoordinates: the
// point and its footprint on the map).

#include <cmath>

#include "../math/vec3.hpp"

namespace whitted {

/// A point of a surface on the surface's texture map: (u, v), v up as in OBJ files, and the
/// gradients of u and v along the surface (in the units of the point: a footprint's axis a
/// spans dot(du_dp, a) of u). Shapes that have a map give it (shape/shape.hpp, MappedSurface):
/// spherical on spheres, planar on planes, a mesh's own.
template <class T>
struct MapPoint {
    T u{}, v{};
    Vec3<T> du_dp{}, dv_dp{};
};

/// Where a point lies on its surface's map, and its footprint there: the ellipse spanned by two
/// axes, x and y, each given by how far it reaches in u and in v (the derivatives a filtered
/// texture lookup takes). All 0: a point.
template <class T>
struct TextureCoordinates {
    T u{}, v{};
    T du_dx{}, dv_dx{}, du_dy{}, dv_dy{};
    friend bool operator==(const TextureCoordinates&, const TextureCoordinates&) = default;
};

/// The footprint on the map of a ray cone `width` wide (across the ray) meeting a surface of
/// outward normal `normal` from the direction `view` (unit): an ellipse with its short axis,
/// `width` long, across the ray and its long one stretched by 1 / |cos| along the ray's
/// trace on the surface (capped where the ray grazes it, as surface_footprint is).
template <class T>
TextureCoordinates<T> footprint_on_map(const MapPoint<T>& m, const Vec3<T>& normal, const Vec3<T>& view, T width) {
    constexpr T min_cos = T(0.02);
    TextureCoordinates<T> c{m.u, m.v};
    if (!(width > T(0))) return c;
    const T cos_incidence = dot(normal, view);
    Vec3<T> along = view - normal * cos_incidence;  // the ray's trace on the tangent plane
    T along_length = length(along);
    if (!(along_length > T(1e-6))) {  // head on: a circle, along any tangent
        along = std::fabs(normal.x) < T(0.9) ? cross(normal, Vec3<T>{1, 0, 0}) : cross(normal, Vec3<T>{0, 1, 0});
        along_length = length(along);
    }
    along = along * (T(1) / along_length);
    const Vec3<T> across = cross(normal, along);
    const Vec3<T> x = across * width;
    const Vec3<T> y = along * (width / std::fmax(std::fabs(cos_incidence), min_cos));
    c.du_dx = dot(m.du_dp, x);
    c.dv_dx = dot(m.dv_dp, x);
    c.du_dy = dot(m.du_dp, y);
    c.dv_dy = dot(m.dv_dp, y);
    return c;
}

}  // namespace whitted
