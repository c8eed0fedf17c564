#pragma once
// The Shape concept: what the scene, the integrator and CSG need of a solid.
//
//   spans(ray)            where the line o + t·d is inside the solid, for all real t
//   intersect(ray, tmax)  the nearest boundary with 0 < t <= tmax (lab: lineTest)
//   normal(p, surface)    unit outward normal at a point of the given surface (lab: getNormal)
//   contains(p)           the inside test (lab: isInside)
//   refine(p, surface)    p reprojected onto the surface, with a bound on its error
//   local_point(p)        p in the shape's own frame, where materials are evaluated
//   bounds()              an axis-aligned box, or nullopt for unbounded solids
//
// A shape is a value type satisfying this concept, not a subclass: dispatch is resolved at
// compile time.
//
// An object needs less: a Surface answers the ray test and the geometry at a hit (intersect,
// normal, refine, local_point, bounds) without being a solid that CSG could combine. A triangle
// mesh is a surface (shape/triangle_mesh.hpp); every shape is one.

#include <concepts>
#include <cstddef>
#include <optional>
#include <string>

#include "../math/bounds.hpp"
#include "../math/ray.hpp"
#include "span.hpp"
#include "surface_position.hpp"
#include "texture_coordinates.hpp"

namespace whitted {

template <class S>
concept Surface = requires(const S& shape, const Ray<typename S::Scalar>& ray, typename S::Scalar tmax,
                           const Vec3<typename S::Scalar>& p, SurfaceId surface) {
    typename S::Scalar;
    { S::type_name() } -> std::convertible_to<std::string>;
    { shape.intersect(ray, tmax) } -> std::same_as<ShapeHit<typename S::Scalar>>;
    { shape.normal(p, surface) } -> std::same_as<Vec3<typename S::Scalar>>;
    { shape.refine(p, surface) } -> std::same_as<SurfacePosition<typename S::Scalar>>;
    { shape.local_point(p) } -> std::same_as<Vec3<typename S::Scalar>>;
    { shape.bounds() } -> std::same_as<std::optional<Bounds3<typename S::Scalar>>>;
};

template <class S>
concept Shape = Surface<S> && requires(const S& shape, const Ray<typename S::Scalar>& ray, const Vec3<typename S::Scalar>& p) {
    { S::max_spans } -> std::convertible_to<std::size_t>;
    { S::surface_count } -> std::convertible_to<std::size_t>;
    { shape.spans(ray) };
    { shape.contains(p) } -> std::same_as<bool>;
};

/// A surface that shades with a normal of its own (a mesh with vertex normals interpolates
/// them): lighting and the directions of reflection and refraction follow it, while spawned rays
/// and the inside/outside decision follow the outward normal.
template <class S>
concept SmoothSurface = requires(const S& s, const Vec3<typename S::Scalar>& p, SurfaceId surface, const Vec3<typename S::Scalar>& outward) {
    { s.shading_normal(p, surface, outward) } -> std::same_as<Vec3<typename S::Scalar>>;
};

/// A surface with a texture map: where a point p of it (in the surface's own coordinates, as
/// normal takes it) lies on the map, and the map's gradients there (MapPoint). Spheres map
/// spherically, planes along their tangents, meshes by their vertices' coordinates. A surface
/// that has a map only sometimes (a mesh read from a file without one) also says
/// `has_texture_coordinates()`.
template <class S>
concept MappedSurface = requires(const S& s, const Vec3<typename S::Scalar>& p, SurfaceId surface) {
    { s.map_point(p, surface) } -> std::same_as<MapPoint<typename S::Scalar>>;
};

/// Whether this surface has a texture map.
template <class S>
bool has_texture_coordinates(const S& surface) {
    if constexpr (!MappedSurface<S>) return false;
    else if constexpr (requires { { surface.has_texture_coordinates() } -> std::convertible_to<bool>; })
        return surface.has_texture_coordinates();
    else
        return true;
}

/// Whether a surface type is a triangle mesh, a surface of many primitives (specialised by
/// shape/triangle_mesh.hpp): Scene counts them, EmbreeScene makes each one a geometry of its
/// triangles.
template <class S>
inline constexpr bool is_triangle_mesh = false;

/// A shape whose geometry at a point can also be asked for a packet of points (U): the packet
/// path uses it where it exists and asks lane by lane elsewhere.
template <class S, class U>
concept LaneGeometry = requires(const S& s, const Vec3<U>& p) {
    { s.template refine<U>(p, SurfaceId{0}) } -> std::same_as<SurfacePosition<U>>;
    { s.template normal<U>(p, SurfaceId{0}) } -> std::same_as<Vec3<U>>;
    { s.template local_point<U>(p) } -> std::same_as<Vec3<U>>;
};

}  // namespace whitted
