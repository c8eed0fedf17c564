#pragma once
// A triangle mesh: flat triangles that share their vertices, as one surface (its surfaces, in the
// SurfaceId sense, are its triangles). It is a Surface, not a Shape: an object can be made of it,
// CSG cannot combine it.
//
// Vertices are floats, as files hold them (EmbreeScene's callbacks read these very arrays);
// every computation is done in T on their exact values.
// Triangles wind counter-clockwise seen from outside, as OBJ and PLY files do: the outward
// normal is (p1 − p0) × (p2 − p0).
//
// - The ray test is the watertight one of Woop, Benthin and Wald (JCGT 2013) as pbrt-v4 writes
//   it: the vertices are moved into the ray's frame (sheared so that the ray runs along +z), and
//   the edge functions of two triangles sharing an edge are the same products of the same
//   numbers subtracted in opposite orders, exact negatives of each other, so a ray that enters
//   the solid through the edge or a shared vertex meets at least one of them (an edge function
//   of 0 counts as inside, for both). pbrt-v4 tests a triangle again in double where an edge
//   function rounds to 0 in float; that is left out here: the neighbour across another edge of
//   the same vertex is not tested again, and the two precisions' decisions can leave a hole
//   there (measured: rays aimed at an icosphere's vertices passed through it). A hit nearer
//   than the bound on the error of t is refused (no hit on the triangle a ray leaves).
// - `refine` reprojects a point through its barycentric coordinates, p = Σ bᵢ·pᵢ; its distance to
//   the triangle's plane is within γ(10)·max_c Σ|bᵢ·pᵢ,c| (pbrt-v4 gives γ(7) for the
//   interpolation; 3 more for barycentrics that sum to 1 only within rounding).
// - The brute-force `intersect` tests every triangle: a reference, and what Scene does; scenes
//   with meshes of more than a few triangles belong behind Embree (EmbreeScene).

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "../math/bounds.hpp"
#include "../math/lanes.hpp"
#include "../math/ray.hpp"
#include "../math/transform.hpp"
#include "shape.hpp"
#include "span.hpp"
#include "surface_position.hpp"

namespace whitted {

/// The vertices and triangles of a mesh, checked once and shared by every copy of its surface.
struct TriangleMeshData {
    using Triangle = std::array<std::uint32_t, 3>;

    /// Throws std::invalid_argument for no triangles, an index past the vertices, a vertex that
    /// is not finite, or more triangles than a SurfaceId can name.
    TriangleMeshData(std::vector<Vec3<float>> vertices, std::vector<Triangle> triangles)
        : vertices_(std::move(vertices)), triangles_(std::move(triangles)) {
        if (triangles_.empty()) throw std::invalid_argument("whitted::TriangleMesh: no triangles");
        if (triangles_.size() >= no_surface)
            throw std::invalid_argument("whitted::TriangleMesh: " + std::to_string(triangles_.size()) + " triangles, more than " +
                                        std::to_string(no_surface - 1) + " (the most a SurfaceId names exactly in float)");
        for (std::size_t i = 0; i < vertices_.size(); ++i)
            if (!is_finite(vertices_[i])) throw std::invalid_argument("whitted::TriangleMesh: vertex " + std::to_string(i) + " is not finite");
        for (std::size_t i = 0; i < triangles_.size(); ++i)
            for (const std::uint32_t v : triangles_[i])
                if (v >= vertices_.size())
                    throw std::invalid_argument("whitted::TriangleMesh: triangle " + std::to_string(i) + " names vertex " + std::to_string(v) +
                                                " of " + std::to_string(vertices_.size()));
        for (const Vec3<float>& v : vertices_) box_.extend(v);
    }

    /// With vertex normals for smooth shading: `normals`, and for each triangle the normals of
    /// its corners (`normal_triangles`, indices into `normals`; a triangle whose first index is
    /// `no_normal` is shaded flat). An empty `normal_triangles` with one normal per vertex gives
    /// each corner its vertex's normal. Throws std::invalid_argument as above, and for a normal
    /// that is zero or not finite, or an index past the normals.
    TriangleMeshData(std::vector<Vec3<float>> vertices, std::vector<Triangle> triangles, std::vector<Vec3<float>> normals,
                     std::vector<Triangle> normal_triangles = {})
        : TriangleMeshData(std::move(vertices), std::move(triangles)) {
        normals_ = std::move(normals);
        normal_triangles_ = std::move(normal_triangles);
        for (std::size_t i = 0; i < normals_.size(); ++i)
            if (!is_finite(normals_[i]) || !(max_abs(normals_[i]) > 0.0f))
                throw std::invalid_argument("whitted::TriangleMesh: normal " + std::to_string(i) + " is zero or not finite");
        if (normal_triangles_.empty()) {
            if (!normals_.empty() && normals_.size() != vertices_.size())
                throw std::invalid_argument("whitted::TriangleMesh: " + std::to_string(normals_.size()) + " vertex normals for " +
                                            std::to_string(vertices_.size()) + " vertices");
            return;
        }
        if (normal_triangles_.size() != triangles_.size())
            throw std::invalid_argument("whitted::TriangleMesh: corner normals for " + std::to_string(normal_triangles_.size()) + " of " +
                                        std::to_string(triangles_.size()) + " triangles");
        for (std::size_t i = 0; i < normal_triangles_.size(); ++i) {
            if (normal_triangles_[i][0] == no_normal) continue;
            for (const std::uint32_t n : normal_triangles_[i])
                if (n >= normals_.size())
                    throw std::invalid_argument("whitted::TriangleMesh: triangle " + std::to_string(i) + " names normal " + std::to_string(n) +
                                                " of " + std::to_string(normals_.size()));
        }
    }

    /// A triangle of normal_triangles without normals of its own (shaded flat).
    static constexpr std::uint32_t no_normal = 0xffffffffu;

    /// A point of the texture map: (u, v), v up, as OBJ's vt.
    using Uv = std::array<float, 2>;
    /// A triangle of uv_triangles without texture coordinates ((0, 0) all over).
    static constexpr std::uint32_t no_uv = 0xffffffffu;

    /// Gives the mesh a texture map: `uvs`, and for each triangle those of its corners
    /// (`uv_triangles`, indices into `uvs`, or no_uv); an empty `uv_triangles` with one point
    /// per vertex gives each corner its vertex's. Throws std::invalid_argument for a point that
    /// is not finite or an index past the points.
    void set_texture_coordinates(std::vector<Uv> uvs, std::vector<Triangle> uv_triangles = {}) {
        for (std::size_t i = 0; i < uvs.size(); ++i)
            if (!std::isfinite(uvs[i][0]) || !std::isfinite(uvs[i][1]))
                throw std::invalid_argument("whitted::TriangleMesh: texture coordinate " + std::to_string(i) + " is not finite");
        if (uv_triangles.empty()) {
            if (!uvs.empty() && uvs.size() != vertices_.size())
                throw std::invalid_argument("whitted::TriangleMesh: " + std::to_string(uvs.size()) + " vertex texture coordinates for " +
                                            std::to_string(vertices_.size()) + " vertices");
        } else {
            if (uv_triangles.size() != triangles_.size())
                throw std::invalid_argument("whitted::TriangleMesh: corner texture coordinates for " + std::to_string(uv_triangles.size()) +
                                            " of " + std::to_string(triangles_.size()) + " triangles");
            for (std::size_t i = 0; i < uv_triangles.size(); ++i) {
                if (uv_triangles[i][0] == no_uv) continue;
                for (const std::uint32_t c : uv_triangles[i])
                    if (c >= uvs.size())
                        throw std::invalid_argument("whitted::TriangleMesh: triangle " + std::to_string(i) + " names texture coordinate " +
                                                    std::to_string(c) + " of " + std::to_string(uvs.size()));
            }
        }
        uvs_ = std::move(uvs);
        uv_triangles_ = std::move(uv_triangles);
    }

    std::size_t vertex_count() const { return vertices_.size(); }
    std::size_t triangle_count() const { return triangles_.size(); }
    std::span<const Vec3<float>> vertices() const { return vertices_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const Bounds3<float>& box() const { return box_; }
    bool has_normals() const { return !normals_.empty(); }
    std::span<const Vec3<float>> normals() const { return normals_; }
    const std::vector<Triangle>& normal_triangles() const { return normal_triangles_; }
    /// The normals of triangle i's corners, or null if it is shaded flat.
    const Vec3<float>* corner_normal(std::size_t i, int corner) const {
        if (normals_.empty()) return nullptr;
        if (normal_triangles_.empty()) return &normals_[triangles_[i][std::size_t(corner)]];
        const std::uint32_t n = normal_triangles_[i][std::size_t(corner)];
        return n == no_normal ? nullptr : &normals_[n];
    }

    bool has_texture_coordinates() const { return !uvs_.empty(); }
    std::span<const Uv> uvs() const { return uvs_; }
    const std::vector<Triangle>& uv_triangles() const { return uv_triangles_; }
    /// The texture coordinates of triangle i's corners, or null if it has none.
    const Uv* corner_uv(std::size_t i, int corner) const {
        if (uvs_.empty()) return nullptr;
        if (uv_triangles_.empty()) return &uvs_[triangles_[i][std::size_t(corner)]];
        const std::uint32_t c = uv_triangles_[i][std::size_t(corner)];
        return c == no_uv ? nullptr : &uvs_[c];
    }

private:
    std::vector<Vec3<float>> vertices_;
    std::vector<Triangle> triangles_;
    std::vector<Vec3<float>> normals_;
    std::vector<Triangle> normal_triangles_;
    std::vector<Uv> uvs_;
    std::vector<Triangle> uv_triangles_;
    Bounds3<float> box_;
};

namespace triangle_detail {

/// The ray's frame of the watertight test, computed once per ray: its largest direction
/// component becomes z, x and y follow it cyclically (so the handedness, and the sign of the edge
/// functions, is kept), and the shear (sx, sy) makes the ray run along +z; sz scales z.
template <class U>
struct Shear {
    int kx = 0, ky = 1, kz = 2;
    U sx{}, sy{}, sz{};
    bool valid = false;  ///< false: the direction is zero

    Shear() = default;
    explicit Shear(const Vec3<U>& d) {
        using std::fabs;
        kz = fabs(d.x) > fabs(d.y) ? (fabs(d.x) > fabs(d.z) ? 0 : 2) : (fabs(d.y) > fabs(d.z) ? 1 : 2);
        kx = (kz + 1) % 3;
        ky = (kx + 1) % 3;
        const U dz = d[kz];
        if (dz == U(0)) return;
        sx = -d[kx] / dz;
        sy = -d[ky] / dz;
        sz = U(1) / dz;
        valid = true;
    }
};

/// The watertight test of the triangle (a, b, c) against the ray from `origin` in the frame
/// `shear`: the hit with 0 < t <= tmax, or none.
template <class U>
ShapeHit<U> intersect(const Vec3<U>& a, const Vec3<U>& b, const Vec3<U>& c, const Vec3<U>& origin, const Shear<U>& shear, U tmax,
                      SurfaceId i) {
    using std::fabs;
    if (!shear.valid) return {};
    const auto in_frame = [&](const Vec3<U>& v) {
        const Vec3<U> q = v - origin;
        const U qz = q[shear.kz];
        return Vec3<U>{q[shear.kx] + shear.sx * qz, q[shear.ky] + shear.sy * qz, qz};
    };
    const Vec3<U> p0 = in_frame(a), p1 = in_frame(b), p2 = in_frame(c);
    // Plain products, not a compensated difference: the edge function of the other triangle on
    // the same edge is then the same two products subtracted the other way, exactly its
    // negative, which is what makes the test watertight.
    const U e0 = p1.x * p2.y - p1.y * p2.x, e1 = p2.x * p0.y - p2.y * p0.x, e2 = p0.x * p1.y - p0.y * p1.x;
    if ((e0 < U(0) || e1 < U(0) || e2 < U(0)) && (e0 > U(0) || e1 > U(0) || e2 > U(0))) return {};
    const U det = e0 + e1 + e2;
    if (det == U(0)) return {};
    const U z0 = p0.z * shear.sz, z1 = p1.z * shear.sz, z2 = p2.z * shear.sz;
    const U scaled = e0 * z0 + e1 * z1 + e2 * z2;
    if (det < U(0) && (scaled >= U(0) || scaled < tmax * det)) return {};
    if (det > U(0) && (scaled <= U(0) || scaled > tmax * det)) return {};
    const U inverse = U(1) / det;
    const U t = scaled * inverse;
    // pbrt-v4's bound on the error of t: a hit closer than it may be the triangle the ray
    // starts on.
    const U max_z = std::fmax(std::fmax(fabs(z0), fabs(z1)), fabs(z2));
    const U max_x = std::fmax(std::fmax(fabs(p0.x), fabs(p1.x)), fabs(p2.x));
    const U max_y = std::fmax(std::fmax(fabs(p0.y), fabs(p1.y)), fabs(p2.y));
    const U delta_x = gamma<U>(5) * (max_x + max_z), delta_y = gamma<U>(5) * (max_y + max_z), delta_z = gamma<U>(3) * max_z;
    const U delta_e = U(2) * (gamma<U>(2) * max_x * max_y + delta_y * max_x + delta_x * max_y);
    const U max_e = std::fmax(std::fmax(fabs(e0), fabs(e1)), fabs(e2));
    const U delta_t = U(3) * (gamma<U>(3) * max_e * max_z + delta_e * max_z + delta_z * max_e) * fabs(inverse);
    if (!(t > delta_t) || !(t <= tmax)) return {};
    return {t, i};
}

}  // namespace triangle_detail

template <class T>
class TriangleMesh {
public:
    using Scalar = T;
    static std::string type_name() { return "triangle mesh"; }

    /// `data` in the world; `frame` takes the mesh's own coordinates (its file's) to the world,
    /// where materials are evaluated: the vertices are not moved by it.
    /// Vertex normals are in the frame's coordinates (the file's), as the vertices were before
    /// they were placed.
    explicit TriangleMesh(std::shared_ptr<const TriangleMeshData> data, const Transform<T>& frame = {})
        : data_(std::move(data)), frame_(frame) {
        if (!data_) throw std::invalid_argument("whitted::TriangleMesh: no data");
        inverse_scale_ = T(1) / std::cbrt(std::fabs(frame_.linear().determinant()));
    }
    TriangleMesh(std::vector<Vec3<float>> vertices, std::vector<TriangleMeshData::Triangle> triangles)
        : TriangleMesh(std::make_shared<const TriangleMeshData>(std::move(vertices), std::move(triangles))) {}

    const TriangleMeshData& data() const { return *data_; }
    std::size_t triangle_count() const { return data_->triangle_count(); }

    /// Triangle i's vertices, in T.
    std::array<Vec3<T>, 3> triangle(std::size_t i) const {
        const auto& t = data_->triangles()[i];
        const auto& v = data_->vertices();
        return {Vec3<T>(v[t[0]]), Vec3<T>(v[t[1]]), Vec3<T>(v[t[2]])};
    }

    /// The nearest triangle with 0 < t <= tmax, every triangle tested.
    ShapeHit<T> intersect(const Ray<T>& ray, T tmax) const {
        const MovedRay moved = move_near(ray);
        if (moved.misses) return {};
        ShapeHit<T> best;
        for (std::size_t i = 0; i < triangle_count(); ++i) {
            const ShapeHit<T> h = moved.test(*this, SurfaceId(i), tmax);
            if (h.hit()) {
                best = h;
                tmax = h.t;
            }
        }
        return best;
    }

    /// The ray from a point of its line near the mesh: o' = o + s·d, one rounding per component
    /// (fma), s where the line enters the mesh's box grown by 1/256 of its size (0 if it starts
    /// inside); a line that misses that box meets no triangle. The edge functions subtract o'
    /// from the vertices: from o itself, a ray starting 2^10 mesh sizes away would round them
    /// by more than the boxes Embree culls with are padded, and could be refused by every
    /// triangle whose box it meets. Every triangle of one query is tested from the same o',
    /// which watertightness needs: a caller that tests triangles one by one (Embree's
    /// callbacks) moves the ray once per query and mesh.
    struct MovedRay {
        Vec3<T> origin;
        triangle_detail::Shear<T> shear;
        T s;
        bool misses;  ///< the line misses the grown box: no triangle can be met
        ShapeHit<T> test(const TriangleMesh& mesh, SurfaceId i, T tmax) const {
            if (misses) return {};
            const auto [p0, p1, p2] = mesh.triangle(i);
            const ShapeHit<T> h = triangle_detail::intersect<T>(p0, p1, p2, origin, shear, tmax - s, i);
            if (!h.hit()) return h;
            const T t = h.t + s;
            return t <= tmax ? ShapeHit<T>{t, i} : ShapeHit<T>{};
        }
    };

    MovedRay move_near(const Ray<T>& ray) const {
        using std::fmax, std::fmin;
        const Bounds3<float>& b = data_->box();
        const Vec3<T> lower(b.lower), upper(b.upper);
        const T grow = max_abs(upper - lower) * T(0x1p-8);
        T enter = T(0), exit = infinity<T>();
        const auto slab = [&](T o, T d, T lo, T hi) {
            const T inverse = T(1) / d;
            const T t0 = (lo - grow - o) * inverse, t1 = (hi + grow - o) * inverse;
            enter = fmax(enter, fmin(t0, t1));  // fmax/fmin skip the NaN of 0·∞ (d = 0 on the slab's face)
            exit = fmin(exit, fmax(t0, t1));
        };
        slab(ray.origin.x, ray.direction.x, lower.x, upper.x);
        slab(ray.origin.y, ray.direction.y, lower.y, upper.y);
        slab(ray.origin.z, ray.direction.z, lower.z, upper.z);
        // The growth is far beyond the slab test's rounding: a line it calls a miss misses.
        const triangle_detail::Shear<T> shear(ray.direction);
        if (enter > exit) return {ray.origin, shear, T(0), true};
        if (!(enter > T(0) && enter < infinity<T>())) return {ray.origin, shear, T(0), false};
        const Vec3<T> o{exact_fma(enter, ray.direction.x, ray.origin.x), exact_fma(enter, ray.direction.y, ray.origin.y),
                        exact_fma(enter, ray.direction.z, ray.origin.z)};
        return {o, shear, enter, false};
    }

    /// Triangle `i` alone: the watertight test (see the top of this file), from the same moved
    /// origin as `intersect` (so a mesh tested triangle by triangle, as Embree's callbacks test
    /// it, answers as the loop does, and stays watertight).
    ShapeHit<T> intersect_triangle(SurfaceId i, const MovedRay& moved, T tmax) const { return moved.test(*this, i, tmax); }

    /// The outward normal of triangle `surface` (by its winding).
    Vec3<T> normal(const Vec3<T>&, SurfaceId surface) const {
        const auto [p0, p1, p2] = triangle(surface);
        return normalize(cross(p1 - p0, p2 - p0));
    }

    /// The normal to shade with at p on triangle `surface`, whose outward normal is `outward`:
    /// its corners' normals interpolated by p's barycentric coordinates (`outward` itself where
    /// the mesh has none), turned to the outward side where a file's normals point against the
    /// winding.
    Vec3<T> shading_normal(const Vec3<T>& p, SurfaceId surface, const Vec3<T>& outward) const {
        const Vec3<float>* n0 = data_->corner_normal(surface, 0);
        if (!n0) return outward;
        const auto [p0, p1, p2] = triangle(surface);
        const std::optional<std::array<T, 3>> b = barycentric(p0, p1, p2, p);
        if (!b) return outward;
        const Vec3<T> n = frame_.normal_to_world(Vec3<T>(*n0) * (*b)[0] + Vec3<T>(*data_->corner_normal(surface, 1)) * (*b)[1] +
                                                 Vec3<T>(*data_->corner_normal(surface, 2)) * (*b)[2]);
        const T length_squared = dot(n, n);
        if (!(length_squared > T(0)) || !(length_squared < infinity<T>())) return outward;
        const Vec3<T> unit = n * (T(1) / std::sqrt(length_squared));
        return dot(unit, outward) < T(0) ? -unit : unit;
    }

    bool has_texture_coordinates() const { return data_->has_texture_coordinates(); }
    /// The corners' texture coordinates interpolated by p's barycentric coordinates ((0, 0) on a
    /// triangle without them), and their gradients over the triangle's plane: the vectors g in
    /// it with g · (p1 − p0) and g · (p2 − p0) the coordinates' changes along those edges.
    MapPoint<T> map_point(const Vec3<T>& p, SurfaceId surface) const {
        const TriangleMeshData::Uv* c0 = data_->corner_uv(surface, 0);
        if (!c0) return {};
        const TriangleMeshData::Uv &c1 = *data_->corner_uv(surface, 1), &c2 = *data_->corner_uv(surface, 2);
        const auto [p0, p1, p2] = triangle(surface);
        const std::optional<std::array<T, 3>> b = barycentric(p0, p1, p2, p);
        if (!b) return {};
        const auto [b0, b1, b2] = *b;
        const Vec3<T> e1 = p1 - p0, e2 = p2 - p0;
        const T a = dot(e1, e1), m = dot(e1, e2), c = dot(e2, e2), det = a * c - m * m;
        const auto gradient = [&](T d1, T d2) {
            if (!(det > T(0))) return Vec3<T>{};
            return (e1 * (d1 * c - d2 * m) + e2 * (d2 * a - d1 * m)) * (T(1) / det);
        };
        const T u0 = T((*c0)[0]), v0 = T((*c0)[1]);
        return {u0 * b0 + T(c1[0]) * b1 + T(c2[0]) * b2, v0 * b0 + T(c1[1]) * b1 + T(c2[1]) * b2, gradient(T(c1[0]) - u0, T(c2[0]) - u0),
                gradient(T(c1[1]) - v0, T(c2[1]) - v0)};
    }

    /// p reprojected onto triangle `surface` through its barycentric coordinates.
    SurfacePosition<T> refine(const Vec3<T>& p, SurfaceId surface) const {
        const auto [p0, p1, p2] = triangle(surface);
        const std::optional<std::array<T, 3>> b = barycentric(p0, p1, p2, p);
        if (!b) return {p, T(0)};  // degenerate: never hit
        const auto [b0, b1, b2] = *b;
        const Vec3<T> point = p0 * b0 + p1 * b1 + p2 * b2;
        const Vec3<T> sum = abs(p0 * b0) + abs(p1 * b1) + abs(p2 * b2);
        return {point, gamma<T>(10) * max_component(sum)};
    }

    /// p in the mesh's own coordinates (its frame's), where materials are evaluated.
    Vec3<T> local_point(const Vec3<T>& p) const { return frame_.point_to_local(p); }
    const Transform<T>& frame() const { return frame_; }
    /// Local units per world unit (materials are evaluated in the frame's coordinates).
    T local_length_scale() const { return inverse_scale_; }

    std::optional<Bounds3<T>> bounds() const {
        const Bounds3<float>& b = data_->box();
        return Bounds3<T>{Vec3<T>(b.lower), Vec3<T>(b.upper)};
    }

private:
    /// The barycentric coordinates of p's projection onto the triangle's plane (none for a
    /// degenerate triangle, which no ray hits).
    static std::optional<std::array<T, 3>> barycentric(const Vec3<T>& p0, const Vec3<T>& p1, const Vec3<T>& p2, const Vec3<T>& p) {
        const Vec3<T> u = p1 - p0, v = p2 - p0, w = p - p0;
        const T uu = dot(u, u), uv = dot(u, v), vv = dot(v, v), wu = dot(w, u), wv = dot(w, v);
        const T det = uu * vv - uv * uv;
        if (!(det > T(0))) return std::nullopt;
        const T b1 = (vv * wu - uv * wv) / det, b2 = (uu * wv - uv * wu) / det;
        return std::array<T, 3>{T(1) - b1 - b2, b1, b2};
    }

    std::shared_ptr<const TriangleMeshData> data_;
    Transform<T> frame_;
    T inverse_scale_ = 1;  ///< 1 / the geometric mean of the frame's scales
};

template <class T>
inline constexpr bool is_triangle_mesh<TriangleMesh<T>> = true;

}  // namespace whitted
