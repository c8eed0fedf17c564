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

namespace {
/// An icosphere with vertex normals: each vertex's normal is its direction from the centre, the
/// sphere's own normal there.
template <class T>
TriangleMesh<T> smooth_icosphere(int levels, double radius, const Vec3<double>& centre, const Transform<T>& frame = {}) {
    const test::MeshArrays a = test::icosphere(levels, radius, centre);
    std::vector<Vec3<float>> normals;
    for (const Vec3<float>& v : a.vertices) normals.push_back(Vec3<float>(normalize(Vec3<double>(v) - centre)));
    return TriangleMesh<T>(std::make_shared<const TriangleMeshData>(a.vertices, a.triangles, std::move(normals)), frame);
}
}  // namespace

TEMPLATE_TEST_CASE("a mesh's vertex normals, interpolated, are the sphere's normal it approximates", "[mesh]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Vec3<double> centre{0.25, -0.5, 2};
    const TriangleMesh<T> smooth = smooth_icosphere<T>(3, 1.5, centre);
    const test::MeshArrays arrays = test::icosphere(3, 1.5, centre);
    const TriangleMesh<T> flat(arrays.vertices, arrays.triangles);
    test::Rng rng(53);
    double worst_smooth = 1, worst_flat = 1;
    for (int n = 0; n < 2000; ++n) {
        const Vec3<T> from = Vec3<T>(centre) + rng.unit_vector<T>() * T(4);
        const Ray<T> ray{from, Vec3<T>(centre) + rng.in_box<T>(0.6) - from};
        const ShapeHit<T> h = smooth.intersect(ray, infinity<T>());
        REQUIRE(h.hit());
        const Vec3<T> p = ray.at(h.t);
        const Vec3<double> sphere = normalize(Vec3<double>(p) - centre);
        const Vec3<T> shading = smooth.shading_normal(p, h.surface, smooth.normal(p, h.surface));
        CHECK(double(length(shading)) == Approx(1.0).epsilon(1e-5));
        CHECK(dot(shading, smooth.normal(p, h.surface)) > T(0));  // on the outward side
        worst_smooth = std::min(worst_smooth, dot(Vec3<double>(shading), sphere));
        worst_flat = std::min(worst_flat, dot(Vec3<double>(flat.shading_normal(p, h.surface, flat.normal(p, h.surface))), sphere));
        // Without normals the shading normal is the triangle's own.
        CHECK(flat.shading_normal(p, h.surface, flat.normal(p, h.surface)) == flat.normal(p, h.surface));
    }
    // 1 280 triangles: the facets' normals are up to 4.6 degrees off the sphere's, the
    // interpolated ones under 0.5.
    CHECK(worst_flat < std::cos(3.0 * 3.14159265 / 180));
    CHECK(worst_smooth > std::cos(0.5 * 3.14159265 / 180));
}

TEMPLATE_TEST_CASE("a placed mesh's vertex normals turn with its frame and face outwards whatever the file says", "[mesh]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    // Vertices placed by a rotation, normals given in the mesh's own frame: the shading normal
    // at a vertex is the rotated normal.
    const Transform<T> frame = Transform<T>::rotation(Vec3<T>{0, 0, 1}, T(0.5)) * Transform<T>::scale(Vec3<T>{T(1), T(2), T(1)});
    const std::vector<Vec3<float>> model{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    std::vector<Vec3<float>> world;
    for (const Vec3<float>& v : model) world.push_back(Vec3<float>(frame.point_to_world(Vec3<T>(v))));
    const Vec3<float> tilted = Vec3<float>(normalize(Vec3<double>{0.3, 0.2, 1}));
    const TriangleMesh<T> mesh(std::make_shared<const TriangleMeshData>(world, std::vector<TriangleMeshData::Triangle>{{0, 1, 2}},
                                                                        std::vector<Vec3<float>>{tilted, tilted, tilted}),
                               frame);
    const Vec3<T> p = (Vec3<T>(world[0]) + Vec3<T>(world[1]) + Vec3<T>(world[2])) / T(3);
    const Vec3<T> expected = normalize(frame.normal_to_world(Vec3<T>(tilted)));
    const Vec3<T> got = mesh.shading_normal(p, 0, mesh.normal(p, 0));
    CHECK(double(dot(got, expected)) == Approx(1.0).epsilon(1e-6));
    // Normals against the winding are turned to the outward side.
    const Vec3<float> down = -tilted;
    const TriangleMesh<T> reversed(std::make_shared<const TriangleMeshData>(world, std::vector<TriangleMeshData::Triangle>{{0, 1, 2}},
                                                                            std::vector<Vec3<float>>{down, down, down}),
                                   frame);
    CHECK(double(dot(reversed.shading_normal(p, 0, reversed.normal(p, 0)), expected)) == Approx(1.0).epsilon(1e-6));
    // Bad normals are refused.
    CHECK_THROWS_WITH(TriangleMeshData(model, {{0, 1, 2}}, {{0, 0, 1}, {0, 0, 0}, {0, 0, 1}}),
                      "whitted::TriangleMesh: normal 1 is zero or not finite");
    CHECK_THROWS_WITH(TriangleMeshData(model, {{0, 1, 2}}, {{0, 0, 1}}), "whitted::TriangleMesh: 1 vertex normals for 3 vertices");
    CHECK_THROWS_WITH(TriangleMeshData(model, {{0, 1, 2}}, {{0, 0, 1}}, {{0, 0, 1}}),
                      "whitted::TriangleMesh: triangle 0 names normal 1 of 1");
}

TEMPLATE_TEST_CASE("a smooth icosphere renders closer to the sphere it approximates than a flat one", "[mesh][render]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using Ball = Object<Sphere<T>, SimpleMaterial<T>>;
    using Mesh = Object<TriangleMesh<T>, SimpleMaterial<T>>;
    LightingProperties<T> p;
    p.ambient = Rgb<T>(T(0.05));
    p.diffuse = Rgb<T>(T(0.7), T(0.4), T(0.2));
    p.specular = Rgb<T>(T(0.6));
    p.shininess = T(40);
    p.reflectivity = T(0.25);
    const auto render_with = [&](auto&& add) {
        Scene<T, Ball, Mesh> scene;
        add(scene);
        scene.add(PointLight<T>{{T(3), T(-4), T(5)}, Rgb<T>(T(1))});
        scene.background = Rgb<T>(T(0.3), T(0.4), T(0.5));
        const Camera<T> camera({T(0), T(-4), T(0.5)}, {T(0), T(0), T(0)}, T(0.6), T(4) / T(3));
        Image image(96, 72);
        Settings settings;
        settings.samples_per_pixel = 1;
        render(scene, camera, settings, image);
        return image;
    };
    const Image sphere = render_with([&](auto& s) { s.add(Ball{Sphere<T>({0, 0, 0}, T(1)), SimpleMaterial<T>(p), "ball"}); });
    const Image smooth = render_with([&](auto& s) { s.add(Mesh{smooth_icosphere<T>(3, 1.0, {}), SimpleMaterial<T>(p), "smooth"}); });
    const test::MeshArrays a = test::icosphere(3, 1.0, {});
    const Image flat = render_with([&](auto& s) { s.add(Mesh{TriangleMesh<T>(a.vertices, a.triangles), SimpleMaterial<T>(p), "flat"}); });
    // Over the pixels all three cover (the outlines are the same polygon for both meshes): the
    // shading is what differs.
    const auto inside_rms = [&](const Image& image) {
        double squares = 0;
        int n = 0;
        for (std::size_t i = 0; i < sphere.pixels().size(); ++i) {
            const Rgb<float> b = sphere.pixels()[i], f = flat.pixels()[i], x = image.pixels()[i];
            const Rgb<float> sky(0.3f, 0.4f, 0.5f);
            if (b == sky || f == sky || x == sky) continue;
            const Rgb<float> d = x - b;
            squares += double(d.r * d.r + d.g * d.g + d.b * d.b);
            n += 3;
        }
        REQUIRE(n > 3 * 1500);
        return std::sqrt(squares / n);
    };
    const double to_smooth = inside_rms(smooth), to_flat = inside_rms(flat);
    CHECK(to_smooth < 0.25 * to_flat);
    CHECK(to_smooth < 0.01);
}
