#pragma once
// Closed triangle meshes for the tests: an icosphere (the icosahedron with each triangle split in
// four, `levels` times, the new vertices pushed onto the sphere). Convex and closed, wound
// counter-clockwise seen from outside, every edge shared by two triangles.

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include <whitted/shape/triangle_mesh.hpp>

namespace whitted::test {

struct MeshArrays {
    std::vector<Vec3<float>> vertices;
    std::vector<TriangleMeshData::Triangle> triangles;
};

/// An icosphere of `radius` about `centre`, 20·4^levels triangles.
inline MeshArrays icosphere(int levels, double radius = 1.0, const Vec3<double>& centre = {}) {
    const double g = (1.0 + std::sqrt(5.0)) / 2.0;
    std::vector<Vec3<double>> unit{{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                                   {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
    for (auto& v : unit) v = normalize(v);
    std::vector<TriangleMeshData::Triangle> faces{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                                  {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                                  {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
    for (int level = 0; level < levels; ++level) {
        std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> middles;
        const auto middle = [&](std::uint32_t a, std::uint32_t b) {
            const auto key = std::minmax(a, b);
            const auto [it, added] = middles.try_emplace(key, std::uint32_t(unit.size()));
            if (added) unit.push_back(normalize(unit[a] + unit[b]));
            return it->second;
        };
        std::vector<TriangleMeshData::Triangle> split;
        for (const auto& [a, b, c] : faces) {
            const std::uint32_t ab = middle(a, b), bc = middle(b, c), ca = middle(c, a);
            split.push_back({a, ab, ca});
            split.push_back({b, bc, ab});
            split.push_back({c, ca, bc});
            split.push_back({ab, bc, ca});
        }
        faces = std::move(split);
    }
    MeshArrays out;
    for (const auto& v : unit) out.vertices.push_back(Vec3<float>(centre + v * radius));
    out.triangles = std::move(faces);
    return out;
}

/// Every edge of the mesh once, as its two vertices.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> edges_of(const MeshArrays& m) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, int> seen;
    for (const auto& t : m.triangles)
        for (int i = 0; i < 3; ++i) ++seen[std::minmax(t[std::size_t(i)], t[std::size_t((i + 1) % 3)])];
    std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
    for (const auto& [edge, count] : seen) out.push_back(edge);
    return out;
}

/// The outward normals of the triangles that hold vertex `a`, and `b` too unless b == a: the
/// triangles a ray aimed at that vertex or edge may meet.
template <class T>
std::vector<Vec3<T>> normals_around(const MeshArrays& m, std::uint32_t a, std::uint32_t b) {
    std::vector<Vec3<T>> out;
    for (const auto& t : m.triangles) {
        const auto holds = [&](std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; };
        if (!holds(a) || !holds(b)) continue;
        const Vec3<T> p0(m.vertices[t[0]]), p1(m.vertices[t[1]]), p2(m.vertices[t[2]]);
        out.push_back(normalize(cross(p1 - p0, p2 - p0)));
    }
    return out;
}

/// Rays aimed exactly at points of a closed mesh's shared edges and at its vertices (at an
/// edge's ends, its middle, a third of the way and 10^-6 from either end, computed in T), from
/// `distance` away and from the front of every triangle there: each enters the solid at its
/// target, t = 1, so it must meet the mesh by then. A ray that only touches an edge (in front of
/// one of its triangles and behind the other) may meet it or not, and is not asked.
template <class T, class Rng, class F>
void for_each_ray_at_edges(const MeshArrays& m, Rng& rng, double distance, F&& f) {
    for (const auto& [i, j] : edges_of(m)) {
        const Vec3<T> a(m.vertices[i]), b(m.vertices[j]);
        const std::vector<Vec3<T>> at_vertex = normals_around<T>(m, i, i), at_edge = normals_around<T>(m, i, j);
        for (const T fraction : {T(0), T(0.5), T(1) / T(3), T(1e-6), T(1) - T(1e-6)}) {
            const Vec3<T> target = a + (b - a) * fraction;
            const std::vector<Vec3<T>>& normals = fraction == T(0) ? at_vertex : at_edge;
            Vec3<T> mean{};
            for (const Vec3<T>& n : normals) mean = mean + n;
            for (int tries = 0; tries < 64; ++tries) {
                const Vec3<T> away = normalize(normalize(mean) + rng.template unit_vector<T>() * T(0.9));
                bool in_front = true;
                for (const Vec3<T>& n : normals) in_front = in_front && dot(away, n) > T(1e-3);
                if (!in_front) continue;
                const Vec3<T> origin = target + away * T(distance);
                f(Ray<T>{origin, target - origin});
                break;
            }
        }
    }
}

}  // namespace whitted::test
