// Triangle meshes on their own (Scene's brute-force loop): what a mesh refuses, watertightness
// at shared edges and vertices, the outward normals, and the error bound of reprojected hits.
#include <catch2/catch.hpp>

#include <cmath>
#include <stdexcept>

#include <whitted/whitted.hpp>

#include "mesh_shapes.hpp"
#include "test_main_helpers.hpp"
#include "test_scalars.hpp"

using namespace whitted;

TEST_CASE("a triangle mesh refuses no triangles, an index past its vertices and a vertex that is not finite", "[mesh]") {
    const std::vector<Vec3<float>> three{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    CHECK_THROWS_WITH(TriangleMesh<float>(three, {}), "whitted::TriangleMesh: no triangles");
    CHECK_THROWS_WITH(TriangleMesh<float>(three, {{0, 1, 3}}), "whitted::TriangleMesh: triangle 0 names vertex 3 of 3");
    CHECK_THROWS_WITH(TriangleMesh<float>({{0, 0, 0}, {1, 0, 0}, {0, NAN, 0}}, {{0, 1, 2}}),
                      "whitted::TriangleMesh: vertex 2 is not finite");
    CHECK_NOTHROW(TriangleMesh<float>(three, {{0, 1, 2}}));
}

TEMPLATE_TEST_CASE("a closed mesh's normals point out of the solid it bounds", "[mesh]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const test::MeshArrays arrays = test::icosphere(2, 1.5, {0.25, -0.5, 2});
    const TriangleMesh<T> mesh(arrays.vertices, arrays.triangles);
    for (SurfaceId i = 0; i < mesh.triangle_count(); ++i) {
        const auto [a, b, c] = mesh.triangle(i);
        const Vec3<T> centroid = (a + b + c) / T(3);
        CHECK(dot(mesh.normal(centroid, i), centroid - Vec3<T>{T(0.25), T(-0.5), T(2)}) > T(0));
    }
}

TEMPLATE_TEST_CASE("rays aimed exactly at a closed mesh's shared edges and vertices never pass between its triangles", "[mesh]",
                   WHITTED_TEST_SCALARS) {
    // The watertight test gives a ray that enters the solid through an edge or a vertex one of
    // the triangles there, however the edge functions round (tests/mesh_shapes.hpp).
    using T = TestType;
    const test::MeshArrays arrays = test::icosphere(2, 1.0, {0.5, 0.25, -1});
    const TriangleMesh<T> mesh(arrays.vertices, arrays.triangles);
    test::Rng rng(17);
    int aimed = 0, missed = 0;
    for (const double distance : {3.0, 1e3}) {
        test::for_each_ray_at_edges<T>(arrays, rng, distance, [&](const Ray<T>& ray) {
            ++aimed;
            const ShapeHit<T> h = mesh.intersect(ray, T(2));
            missed += !h.hit() || !(h.t <= T(1) + T(1e-3));
        });
    }
    CHECK(aimed > 4500);
    CHECK(missed == 0);
}

TEMPLATE_TEST_CASE("a mesh hit reprojected onto its triangle lies within its stated error of the triangle's plane", "[mesh][accuracy]",
                   WHITTED_TEST_SCALARS) {
    // The plane through the triangle's exact (float) vertices, in long double, is the truth;
    // grazing rays and scales from 2^-10 to 2^20 included.
    using T = TestType;
    using R = test::Reference;
    test::Rng rng(29);
    int hits = 0;
    for (const double scale : {0x1p-10, 1.0, 0x1p10, 0x1p20}) {
        const test::MeshArrays arrays = test::icosphere(1, scale, {0.3 * scale, 0.1 * scale, -0.2 * scale});
        const TriangleMesh<T> mesh(arrays.vertices, arrays.triangles);
        for (int n = 0; n < 2000; ++n) {
            const Vec3<T> origin = Vec3<T>(Vec3<double>{0.3, 0.1, -0.2} * scale) + rng.unit_vector<T>() * T(scale * rng.uniform(1.5, 50));
            const Vec3<T> aim = Vec3<T>(Vec3<double>{0.3, 0.1, -0.2} * scale) + rng.in_box<T>(scale);
            const Ray<T> ray{origin, aim - origin};
            const ShapeHit<T> h = mesh.intersect(ray, infinity<T>());
            if (!h.hit()) continue;
            ++hits;
            const SurfacePosition<T> at = mesh.refine(ray.at(h.t), h.surface);
            const auto [a, b, c] = mesh.triangle(h.surface);
            const Vec3<R> plane = cross(test::widen(b) - test::widen(a), test::widen(c) - test::widen(a));
            const R distance = std::fabs(dot(test::widen(at.point) - test::widen(a), plane)) / std::sqrt(dot(plane, plane));
            CHECK(distance <= R(std::sqrt(3.0)) * R(at.error));
            CHECK(at.error <= T(64) * std::numeric_limits<T>::epsilon() * T(2 * scale));  // and the bound is a few ulps
        }
    }
    CHECK(hits > 4000);
}
