#pragma once
// The solid upper nappe of the cone x² + y² − z² = 0 in its own frame:
//   K = { p : f(p) = px² + py² − pz² <= 0, pz >= 0 },
// a convex solid with its apex at the origin, opening up the +z axis at 45°. Place, orient,
// widen or narrow it with `Transformed<Cone<T>>` (a scale of s in x and y gives half-angle
// atan(s)).
//
// Along the line o + t·d, f is the quadratic a·t² + 2·h·t + c with
//   a = dx² + dy² − dz²,  h = ox·dx + oy·dy − oz·dz,  c = ox² + oy² − oz².
// a < 0: the line is steeper than the cone and f <= 0 outside the roots (one piece per nappe);
// a > 0: f <= 0 between the roots (the line crosses one nappe twice, or misses);
// a = 0: the line is parallel to a generator line and f is linear in t.
// The pieces are then cut to the upper half-space z >= 0. Because K is convex the result is a
// single span, which makes the cut robust: whatever rounding does at the apex, the answer is the
// hull of the pieces that survive.

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

#include "../math/quadratic.hpp"
#include "../math/transform.hpp"
#include "csg.hpp"
#include "plane.hpp"
#include "span.hpp"
#include "surface_position.hpp"
#include "transformed.hpp"

namespace whitted {

template <class T>
class Cone {
public:
    using Scalar = T;
    static constexpr std::size_t max_spans = 1;
    static constexpr std::size_t surface_count = 1;
    static std::string type_name() { return "cone"; }

    SpanList<T, 1> spans(const Ray<T>& ray) const {
        // A NaN would fail every comparison below and leave the whole line "inside" (the pieces
        // start as ±∞): a ray that is not valid meets nothing.
        if (!is_valid(ray)) return {};
        const Vec3<T>& o = ray.origin;
        const Vec3<T>& d = ray.direction;
        const T a = d.x * d.x + d.y * d.y - d.z * d.z;
        const T h = o.x * d.x + o.y * d.y - o.z * d.z;
        const T c = o.x * o.x + o.y * o.y - o.z * o.z;
        const QuadraticRoots<T> roots = solve_quadratic(a, h, c);

        // Where along the line f <= 0, as up to two closed pieces.
        constexpr T inf = infinity<T>();
        T lo[2] = {inf, inf}, hi[2] = {-inf, -inf};
        if (a == T(0)) {
            if (roots.real) {  // 2·h·t + c <= 0
                if (h > T(0)) { lo[0] = -inf; hi[0] = roots.near; }
                else { lo[0] = roots.near; hi[0] = inf; }
            } else if (c <= T(0)) {  // h = 0: f is the constant c along the line
                lo[0] = -inf; hi[0] = inf;
            }
        } else if (a > T(0)) {
            if (roots.real) { lo[0] = roots.near; hi[0] = roots.far; }
        } else {
            if (roots.real) { lo[0] = -inf; hi[0] = roots.near; lo[1] = roots.far; hi[1] = inf; }
            else { lo[0] = -inf; hi[0] = inf; }
        }

        // Cut to z >= 0: oz + t·dz >= 0.
        T z_lo = -inf, z_hi = inf;
        if (d.z > T(0)) z_lo = -o.z / d.z;
        else if (d.z < T(0)) z_hi = -o.z / d.z;
        else if (o.z < T(0)) z_lo = inf;  // parallel to z = 0 and below it: nothing

        T enter = inf, exit = -inf;
        for (int i = 0; i < 2; ++i) {
            const T piece_lo = lo[i] > z_lo ? lo[i] : z_lo;
            const T piece_hi = hi[i] < z_hi ? hi[i] : z_hi;
            if (piece_lo <= piece_hi) {
                enter = piece_lo < enter ? piece_lo : enter;
                exit = piece_hi > exit ? piece_hi : exit;
            }
        }
        SpanList<T, 1> list;
        if (enter <= exit)
            list.push({{enter, enter == -inf ? no_surface : SurfaceId{0}},
                       {exit, exit == inf ? no_surface : SurfaceId{0}}});
        return list;
    }

    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const { return first_hit(spans(ray), tmax); }

    /// ∇f/|∇f| = (x, y, −z)/|…|, pointing out of K. At the apex the gradient vanishes; the
    /// normal there is taken as −z, the direction the tip points in.
    Vec3<T> normal(const Vec3<T>& p, SurfaceId = 0) const {
        const Vec3<T> g{p.x, p.y, -p.z};
        const T len = length(g);
        return len > T(0) ? g / len : Vec3<T>{0, 0, -1};
    }
    bool contains(const Vec3<T>& p) const { return p.x * p.x + p.y * p.y - p.z * p.z <= T(0) && p.z >= T(0); }

    /// One Newton step p − f(p)·∇f/|∇f|² towards f = 0. The computed point's distance to the
    /// surface is of the order of its own error, so one step leaves only rounding, of the order
    /// of u·|p| (the gradient's magnitude is 2|p|, which cancels).
    SurfacePosition<T> refine(const Vec3<T>& p, SurfaceId = 0) const {
        const T f = p.x * p.x + p.y * p.y - p.z * p.z;
        const Vec3<T> g{T(2) * p.x, T(2) * p.y, T(-2) * p.z};
        const T g2 = dot(g, g);
        const Vec3<T> q = g2 > T(0) ? p - g * (f / g2) : p;
        return {q, gamma<T>(16) * max_abs(p)};
    }
    Vec3<T> local_point(const Vec3<T>& p) const { return p; }
    std::optional<Bounds3<T>> bounds() const { return std::nullopt; }

    /// Bounds of K ∩ {n·p <= d} for a plane given in the cone's frame, or nullopt if that
    /// solid is unbounded. It is bounded when the plane tilts less than 45° from the axis
    /// (nz > |n_xy| for a unit n); then on the cap z·(nz − |n_xy|) <= d, so every point has
    /// z <= d / (nz − |n_xy|) and |x|, |y| <= z.
    static std::optional<Bounds3<T>> bounds_below(const Vec3<T>& n_unit, T d) {
        using std::sqrt;
        const T n_xy = sqrt(n_unit.x * n_unit.x + n_unit.y * n_unit.y);
        const T slope = n_unit.z - n_xy;
        if (!(slope > T(0))) return std::nullopt;
        const T z_max = (d > T(0) ? d : T(0)) / slope;
        return Bounds3<T>{{-z_max, -z_max, T(0)}, {z_max, z_max, z_max}};
    }
};

/// Bounds of a placed cone capped by a world-space half-space (the lab's finite cone).
template <class T>
std::optional<Bounds3<T>> clipped_bounds(const Transformed<Cone<T>>& cone, const Plane<T>& cap) {
    // The half-space n·p <= d in world coordinates is (Mᵀn)·q <= d − n·t for q = local point.
    const Transform<T>& xf = cone.to_world();
    const Vec3<T> n_local = xf.normal_to_local(cap.unit_normal());
    const T len = length(n_local);
    const T d_local = (cap.offset() - dot(cap.unit_normal(), xf.translation_part())) / len;
    const auto local = Cone<T>::bounds_below(n_local / len, d_local);
    if (!local) return std::nullopt;
    return xf.bounds_to_world(*local);
}

template <class T>
std::optional<Bounds3<T>> clipped_bounds(const Cone<T>&, const Plane<T>& cap) {
    return Cone<T>::bounds_below(cap.unit_normal(), cap.offset());
}

}  // namespace whitted

namespace whitted {

/// The lab's finite cone: the solid cone of height `height` (apex at the origin, base disc of
/// radius `height` at z = height) as the intersection of the infinite cone with a half-space.
template <class T>
using FiniteCone = Intersection<Cone<T>, HalfSpace<T>>;

template <class T>
FiniteCone<T> finite_cone(T height = T(1)) {
    using std::isfinite;
    if (!(height > T(0)) || !isfinite(height))
        throw std::invalid_argument("whitted::finite_cone: height must be positive and finite");
    return FiniteCone<T>(Cone<T>{}, HalfSpace<T>({T(0), T(0), T(1)}, {T(0), T(0), height}));
}

}  // namespace whitted
