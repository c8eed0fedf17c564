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
#include <numbers>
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

    SpanList<T, 1> spans(const Ray<T>& ray) const { return to_span_list(span(ray)); }

    /// The span of K along a ray, or along each ray of a packet (U): one implementation, every
    /// case computed and each lane's own selected.
    template <class U>
    WHITTED_LANE_INLINE LaneSpan<U> span(const Ray<U>& ray) const {
        using Mask = MaskOf<U>;
        const U inf(infinity<T>()), minus_inf(-infinity<T>());
        const Vec3<U>& o = ray.origin;
        const Vec3<U>& d = ray.direction;
        const U a = d.x * d.x + d.y * d.y - d.z * d.z;
        const U h = o.x * d.x + o.y * d.y - o.z * d.z;
        const U c = o.x * o.x + o.y * o.y - o.z * o.z;
        const QuadraticRoots<U> roots = solve_quadratic(a, h, c);

        // Where along the line f <= 0, as up to two closed pieces [lo0, hi0] and [lo1, hi1]:
        // a = 0, 2·h·t + c <= 0 (h = 0: f is the constant c along the line); a > 0, between the
        // roots; otherwise (a < 0) outside them, or everywhere if there are none.
        const Mask linear = a == T(0);
        const Mask between = a > T(0);
        const Mask outside = !linear && !between;
        const Mask rising = h > T(0);
        const Mask constant_inside = c <= T(0);
        const U lo0 = select(linear, select(roots.real, select(rising, minus_inf, roots.near), select(constant_inside, minus_inf, inf)),
                             select(between, select(roots.real, roots.near, inf), minus_inf));
        const U hi0 = select(linear, select(roots.real, select(rising, roots.near, inf), select(constant_inside, inf, minus_inf)),
                             select(between, select(roots.real, roots.far, minus_inf), select(roots.real, roots.near, inf)));
        const Mask two_pieces = outside && roots.real;
        const U lo1 = select(two_pieces, roots.far, inf);
        const U hi1 = select(two_pieces, inf, minus_inf);

        // Cut to z >= 0: oz + t·dz >= 0 (parallel to z = 0 and below it: nothing).
        const U cut = -o.z / d.z;
        const U z_lo = select(d.z > T(0), cut, select(d.z < T(0), minus_inf, select(o.z < T(0), inf, minus_inf)));
        const U z_hi = select(d.z < T(0), cut, inf);

        U enter = inf, exit = minus_inf;
        hull_of_cut_piece(lo0, hi0, z_lo, z_hi, enter, exit);
        hull_of_cut_piece(lo1, hi1, z_lo, z_hi, enter, exit);

        // A NaN would fail every comparison above and leave the whole line "inside" (the pieces
        // start as ±∞): a ray that is not valid meets nothing.
        const Mask found = valid_lanes(ray) && enter <= exit;
        const U none_ = U(T(no_surface)), surface0 = U(T(0));
        return {select(found, enter, inf), select(found, exit, minus_inf),
                select(found && enter != minus_inf, surface0, none_), select(found && exit != inf, surface0, none_)};
    }

    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const { return first_hit(spans(ray), tmax); }

    /// Mean curvature: 0 along a generator, 1/(√2·ρ) around the axis at distance ρ from it
    /// (half-angle 45°), positive since the surface bends away from its outward normal. At the
    /// apex it is unbounded; there it is capped at that of ρ = 1e-6.
    template <class U = T>
    U curvature(const Vec3<U>& p, SurfaceId = 0) const {
        const U rho = lane_sqrt(p.x * p.x + p.y * p.y);
        return T(0.5 / std::numbers::sqrt2) / select(rho > T(1e-6), rho, U(T(1e-6)));
    }

    /// ∇f/|∇f| = (x, y, −z)/|…|, pointing out of K. At the apex the gradient vanishes; the
    /// normal there is taken as −z, the direction the tip points in.
    template <class U = T>
    Vec3<U> normal(const Vec3<U>& p, SurfaceId = 0) const {
        const Vec3<U> g{p.x, p.y, -p.z};
        const U len = length(g);
        return select(len > T(0), g / select(len > T(0), len, U(T(1))), Vec3<U>{U(T(0)), U(T(0)), U(T(-1))});
    }
    bool contains(const Vec3<T>& p) const { return p.x * p.x + p.y * p.y - p.z * p.z <= T(0) && p.z >= T(0); }

    /// One Newton step p − f(p)·∇f/|∇f|² towards f = 0. The computed point's distance to the
    /// surface is of the order of its own error, so one step leaves only rounding, of the order
    /// of u·|p| (the gradient's magnitude is 2|p|, which cancels).
    template <class U = T>
    SurfacePosition<U> refine(const Vec3<U>& p, SurfaceId = 0) const {
        const U f = p.x * p.x + p.y * p.y - p.z * p.z;
        const Vec3<U> g{T(2) * p.x, T(2) * p.y, T(-2) * p.z};
        const U g2 = dot(g, g);
        const Vec3<U> q = select(g2 > T(0), p - g * (f / select(g2 > T(0), g2, U(T(1)))), p);
        return {q, gamma<T>(16) * max_abs(p)};
    }
    template <class U = T>
    Vec3<U> local_point(const Vec3<U>& p) const { return p; }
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

private:
    /// Widens [enter, exit] to take in the piece [lo, hi] cut to [z_lo, z_hi], if any of it is
    /// left. (A function, not a lambda: GCC would not inline the lambda into a packet frame.)
    template <class U>
    WHITTED_LANE_INLINE static void hull_of_cut_piece(const U& lo, const U& hi, const U& z_lo, const U& z_hi, U& enter, U& exit) {
        const U piece_lo = select(lo > z_lo, lo, z_lo);
        const U piece_hi = select(hi < z_hi, hi, z_hi);
        const MaskOf<U> kept = piece_lo <= piece_hi;
        enter = select(kept && piece_lo < enter, piece_lo, enter);
        exit = select(kept && piece_hi > exit, piece_hi, exit);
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
