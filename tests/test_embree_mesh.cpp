// Triangle meshes behind Embree: Embree's own triangle geometry beside the analytic shapes'
// user geometry, answering as Scene's loop does, watertight, free of self-intersection at every
// scale, and a transparent mesh counted once in a shadow.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include <whitted/embree/embree_scene.hpp>
#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "embree_checks.hpp"
#include "mesh_shapes.hpp"
#include "test_main_helpers.hpp"
#include "test_scalars.hpp"

using namespace whitted;

namespace {
template <class T>
using MeshObject = Object<TriangleMesh<T>, SimpleMaterial<T, true>>;
template <class T>
using SphereObject = Object<Sphere<T>, SimpleMaterial<T, true>>;
template <class T>
using PlaneObject = Object<Plane<T>, SimpleMaterial<T, true>>;
template <class T>
using MeshScene = Scene<T, SphereObject<T>, MeshObject<T>, PlaneObject<T>>;

template <class T>
SimpleMaterial<T, true> glass(T transparency) {
    LightingProperties<T> p;
    p.diffuse = Rgb<T>(T(0.1));
    p.transparency = Rgb<T>(transparency, transparency * T(0.5), transparency);
    p.reflectivity = T(0.1);
    p.index_of_refraction = T(1.4);
    return SimpleMaterial<T, true>(p);
}
template <class T>
SimpleMaterial<T, true> grey() {
    LightingProperties<T> p;
    p.diffuse = Rgb<T>(T(0.6));
    return SimpleMaterial<T, true>(p);
}

/// Two icospheres (one glass), an analytic glass sphere between them, a floor.
template <class T>
MeshScene<T> mesh_scene() {
    MeshScene<T> scene;
    const test::MeshArrays a = test::icosphere(3, 1.0, {-1.2, 0, 1}), b = test::icosphere(2, 0.7, {1.3, 0.4, 0.9});
    scene.add(MeshObject<T>{TriangleMesh<T>(a.vertices, a.triangles), grey<T>(), "opaque mesh"});
    scene.add(MeshObject<T>{TriangleMesh<T>(b.vertices, b.triangles), glass<T>(T(0.7)), "glass mesh"});
    scene.add(SphereObject<T>{Sphere<T>({T(0.1), T(-0.3), T(0.8)}, T(0.5)), glass<T>(T(0.6)), "glass sphere"});
    scene.add(PlaneObject<T>{Plane<T>({T(0), T(0), T(1)}, {T(0), T(0), T(0)}), grey<T>(), "floor"});
    scene.add(PointLight<T>{{T(2), T(-3), T(6)}, Rgb<T>(T(1))});
    return scene;
}
}  // namespace

TEMPLATE_TEST_CASE("EmbreeScene's triangles answer as Scene's loop over the mesh does, one ray at a time and in packets",
                   "[embree][mesh]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    MeshScene<T> scene = mesh_scene<T>();
    const EmbreeScene<T, SphereObject<T>, MeshObject<T>, PlaneObject<T>> embree(scene);
    test::check_hits_agree(scene, embree, Vec3<T>{0, 0, 1}, 3.0, 71);
    test::check_packet_queries_per_lane(embree, Vec3<T>{0, 0, 1}, 3.0, 73, 5);
}

TEMPLATE_TEST_CASE("rays aimed at a closed mesh's shared edges and vertices meet it behind Embree too (RTC_SCENE_FLAG_ROBUST)",
                   "[embree][mesh]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const test::MeshArrays arrays = test::icosphere(3, 1.0, {0.5, 0.25, -1});
    Scene<T, MeshObject<T>> scene;
    scene.add(MeshObject<T>{TriangleMesh<T>(arrays.vertices, arrays.triangles), grey<T>(), "ball"});
    const EmbreeScene embree(scene);
    test::Rng rng(19);
    int aimed = 0, missed = 0;
    for (const double distance : {3.0, 1e3}) {
        test::for_each_ray_at_edges<T>(arrays, rng, distance, [&](const Ray<T>& ray) {
            ++aimed;
            const SceneHit<T> h = embree.intersect(ray, T(2));
            missed += !h.hit() || !(h.t <= T(1) + T(1e-3)) || !embree.occluded(ray, T(2));
        });
    }
    CHECK(aimed > 19000);
    CHECK(missed == 0);
}

TEMPLATE_TEST_CASE("secondary rays spawned from a mesh's hits never meet the triangle they leave, at scales 2^-10 to 2^20",
                   "[embree][mesh][accuracy]", WHITTED_TEST_SCALARS) {
    // From each hit on a convex mesh, a ray spawned outwards (offset by the hit's error bound,
    // as the integrator spawns it) meets nothing, and one spawned inwards meets another triangle.
    using T = TestType;
    test::Rng rng(31);
    int outward = 0, inward = 0, wrong = 0;
    for (const double scale : {0x1p-10, 0x1p-5, 1.0, 0x1p5, 0x1p10, 0x1p15, 0x1p20}) {
        const Vec3<double> centre = Vec3<double>{0.3, -0.2, 0.1} * scale;
        const test::MeshArrays arrays = test::icosphere(3, scale, centre);
        Scene<T, MeshObject<T>> scene;
        scene.add(MeshObject<T>{TriangleMesh<T>(arrays.vertices, arrays.triangles), grey<T>(), "ball"});
        const EmbreeScene embree(scene);
        const TriangleMesh<T>& mesh = embree.objects().template objects<0>()[0].shape;
        for (int n = 0; n < 17000; ++n) {
            const Vec3<T> origin = Vec3<T>(centre) + rng.unit_vector<T>() * T(scale * rng.uniform(1.5, 20));
            const Ray<T> ray{origin, Vec3<T>(centre) + rng.in_box<T>(0.9 * scale) - origin};
            const SceneHit<T> h = embree.intersect(ray);
            if (!h.hit()) continue;
            const SurfacePosition<T> at = mesh.refine(ray.at(h.t), h.surface);
            const Vec3<T> normal = mesh.normal(at.point, h.surface);
            const Vec3<T> d = rng.unit_vector<T>();
            const Ray<T> spawned{offset_ray_origin(at, normal, d), d};
            const SceneHit<T> next = embree.intersect(spawned);
            if (dot(d, normal) > T(0)) {
                ++outward;
                wrong += next.hit();
            } else {
                ++inward;
                wrong += !next.hit() || next.surface == h.surface;
            }
        }
    }
    CHECK(outward + inward > 100000);
    CHECK(outward > 40000);
    CHECK(inward > 40000);
    CHECK(wrong == 0);
}

TEMPLATE_TEST_CASE("a shadow ray through a closed glass mesh is tinted once, however many triangles it crosses", "[embree][mesh]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    const test::MeshArrays arrays = test::icosphere(3, 1.0, {0, 0, 0});
    Scene<T, MeshObject<T>> scene;
    scene.add(MeshObject<T>{TriangleMesh<T>(arrays.vertices, arrays.triangles), glass<T>(T(0.8)), "glass ball"});
    const EmbreeScene embree(scene);
    test::Rng rng(37);
    for (int n = 0; n < 500; ++n) {
        // Through the ball from one side to the other: two crossings, one mesh.
        const Vec3<T> from = rng.unit_vector<T>() * T(3), to = rng.in_box<T>(0.3) - from;
        const Ray<T> ray{from, to - from};
        const Rgb<T> through = embree.transmittance(ray, T(1), MaterialOptions{});
        CHECK(through == Rgb<T>(T(0.8), T(0.4), T(0.8)));
        CHECK(through == scene.transmittance(ray, T(1), MaterialOptions{}));
    }
}

TEMPLATE_TEST_CASE("a shadow ray through more transparent meshes than a query notes is tinted once by each", "[embree][mesh]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    // Twelve glass balls in a row, each its own mesh: more than the crossings a query keeps
    // (8), so the traversal's notes overflow and every transparent mesh is tested directly.
    Scene<T, MeshObject<T>> scene;
    Rgb<T> expected(T(1));
    for (int i = 0; i < 12; ++i) {
        const test::MeshArrays arrays = test::icosphere(1, 0.3, {double(i), 0, 0});
        const T transparency = T(0.85) - T(0.05) * T(i % 4);
        scene.add(MeshObject<T>{TriangleMesh<T>(arrays.vertices, arrays.triangles), glass<T>(transparency), "ball " + std::to_string(i)});
        expected = expected * Rgb<T>(transparency, transparency * T(0.5), transparency);
    }
    const EmbreeScene embree(scene);
    test::Rng rng(41);
    for (int n = 0; n < 200; ++n) {
        const Vec3<T> from = Vec3<T>{T(-2), T(0), T(0)} + rng.in_box<T>(0.05), to = Vec3<T>{T(13), T(0), T(0)} + rng.in_box<T>(0.05);
        const Ray<T> ray{from, to - from};
        const Rgb<T> through = embree.transmittance(ray, T(1), MaterialOptions{});
        CHECK(through == scene.transmittance(ray, T(1), MaterialOptions{}));
        // Each ball once: the product of their transparencies, to the products' rounding.
        CHECK(through.r == Approx(expected.r).epsilon(1e-5));
        CHECK(through.g == Approx(expected.g).epsilon(1e-5));
        // The first ten balls only, still more than the notes hold: the ray ends between the
        // tenth and the eleventh.
        const Ray<T> short_ray{from, (Vec3<T>{T(9.5), T(0), T(0)} - from) * T(0.5)};
        Rgb<T> ten(T(1));
        for (int i = 0; i < 10; ++i) {
            const T transparency = T(0.85) - T(0.05) * T(i % 4);
            ten = ten * Rgb<T>(transparency, transparency * T(0.5), transparency);
        }
        const Rgb<T> ten_through = embree.transmittance(short_ray, T(2), MaterialOptions{});
        CHECK(ten_through == scene.transmittance(short_ray, T(2), MaterialOptions{}));
        CHECK(ten_through.b == Approx(ten.b).epsilon(1e-5));
    }
}

TEMPLATE_TEST_CASE("a scene file's OBJ cube, placed, is met where the analytic box is, behind Embree as in Scene's loop",
                   "[embree][mesh][scene_file]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // The cube [-1, 1]^3 (quads, wound outward), scaled by 0.5 and moved to (1, 2, 3): the box
    // [0.5, 1.5] x [1.5, 2.5] x [2.5, 3.5].
    const std::string cube = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                             "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 4 1 5 8\nf 2 3 7 6\n";
    const std::string text = "lights:\n  - {position: [4, -5, 9]}\nmaterials:\n  glass: {glass: {transparency: 0.7, reflectivity: 0.1}}\n"
                             "  floor: {phong: {diffuse: 0.6}}\nobjects:\n  - {shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n"
                             "  - {mesh: {file: cube.obj, transform: {translate: [1, 2, 3], scale: 0.5}}, material: glass}\n";
    const scene_file::LoadedScene loaded = scene_file::parse(text, "cube.yaml", scene_file::detail::include_from_disk,
                                                             [&](const std::string& name, const std::string&) {
                                                                 return scene_file::DataFile{name, scene_file::MappedFile::from_bytes(cube)};
                                                             });
    with_described_scene<T>(loaded.scene, 0.0, [&](auto scene) {
        REQUIRE(scene.mesh_count() == 1);
        const Vec3<double> lower{0.5, 1.5, 2.5}, upper{1.5, 2.5, 3.5};
        test::Rng rng(43);
        int hits = 0;
        for (int n = 0; n < 2000; ++n) {
            const Vec3<T> target = Vec3<T>{T(1), T(2), T(3)} + rng.in_box<T>(0.45);
            const Vec3<T> origin = Vec3<T>{T(1), T(2), T(3)} + rng.unit_vector<T>() * T(2.5);
            const Ray<T> ray{origin, target - origin};
            // The slab test in double: where the line enters the box, and through which face.
            double enter = 0, exit = 1e300;
            int axis = -1;
            for (int k = 0; k < 3; ++k) {
                const double o = double(k == 0 ? origin.x : k == 1 ? origin.y : origin.z);
                const double d = double(k == 0 ? ray.direction.x : k == 1 ? ray.direction.y : ray.direction.z);
                const double lo = k == 0 ? lower.x : k == 1 ? lower.y : lower.z, hi = k == 0 ? upper.x : k == 1 ? upper.y : upper.z;
                const double t0 = std::min((lo - o) / d, (hi - o) / d), t1 = std::max((lo - o) / d, (hi - o) / d);
                if (t0 > enter) enter = t0, axis = k;
                exit = std::min(exit, t1);
            }
            REQUIRE(enter < exit);
            const SceneHit<T> h = scene.intersect(ray);
            REQUIRE(h.hit());
            CHECK(double(h.t) == Approx(enter).epsilon(sizeof(T) == 4 ? 1e-5 : 1e-12));
            scene.visit(h, [&](const auto& object) {
                const Vec3<T> normal = object.shape.normal(ray.at(h.t), h.surface);
                const double along = double(axis == 0 ? normal.x : axis == 1 ? normal.y : normal.z);
                CHECK(std::fabs(along) == Approx(1.0).epsilon(1e-5));
                CHECK(dot(normal, ray.direction) < T(0));  // outward: the ray arrives from outside
            });
            ++hits;
        }
        CHECK(hits == 2000);
        const EmbreeScene embree(std::move(scene));
        test::check_hits_agree(embree.objects(), embree, Vec3<T>{1, 2, 3}, 2.0, 47);
    });
}
