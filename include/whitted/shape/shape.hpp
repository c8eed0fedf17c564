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
concept SmoothSurface = requires(const S& s, const Vec3<typename S::Scalar>& p, SurfaceId surface) {
    { s.shading_normal(p, surface) } -> std::same_as<Vec3<typename S::Scalar>>;
};

/// A shape whose geometry at a point can also be asked for a packet of points (U): the packet
/// path uses it where it exists and asks lane by lane elsewhere.
template <class S, class U>
concept LaneGeometry = requires(const S& s, const Vec3<U>& p) {
    { s.template refine<U>(p, SurfaceId{0}) } -> std::same_as<SurfacePosition<U>>;
    { s.template normal<U>(p, SurfaceId{0}) } -> std::same_as<Vec3<U>>;
    { s.template local_point<U>(p) } -> std::same_as<Vec3<U>>;
};

}  // namespace whitted
