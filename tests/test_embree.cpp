#include <catch2/catch.hpp>

#include <atomic>
#include <memory>

#include <whitted/embree/embree_scene.hpp>
#include <whitted/whitted.hpp>

#include <whitted/scene_file/scene_file.hpp>

#include "checkerboard.hpp"
#include "cylinder.hpp"
#include "embree_checks.hpp"
#include "scenes/lab_scenes.hpp"
#include "test_main_helpers.hpp"
#include "tested_scenes.hpp"

using namespace whitted;

namespace {

/// Renders `lab` with Scene and with EmbreeScene, one ray at a time and in packets, and returns
/// how many pixels differ at all between the two scenes at the same width (the integrator is
/// the same code; the scenes' answers must be too).
template <class Lab>
int differing_pixels(Lab lab, int width = 64, int height = 48) {
    using T = typename decltype(lab.scene)::Scalar;
    const Camera<T> cam = lab.rig.camera(T(width) / T(height));
    Image brute_one(width, height), brute_packets(width, height), embree_one(width, height), embree_packets(width, height);
    RenderOptions one, packets;
    one.packets = false;
    render(lab.scene, cam, Settings{}, brute_one, one);
    render(lab.scene, cam, Settings{}, brute_packets, packets);
    const EmbreeScene accelerated(std::move(lab.scene));
    render(accelerated, cam, Settings{}, embree_one, one);
    render(accelerated, cam, Settings{}, embree_packets, packets);
    return int(difference(brute_one, embree_one).above + difference(brute_packets, embree_packets).above);
}
}  // namespace

TEMPLATE_TEST_CASE("EmbreeScene renders every lab scene exactly as Scene does", "[embree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::for_each_tested_scene<T>(0.3, [](std::string_view name, auto lab) {
        INFO(name);
        CHECK(differing_pixels(std::move(lab)) == 0);
    });
}

TEMPLATE_TEST_CASE("EmbreeScene renders a user's shape and material (examples/extend) exactly as Scene does", "[embree][extend]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    const SceneDescription d = scene_file::load(std::string(WHITTED_EXTEND_DIR) + "/extend.yaml").scene;
    for (const double time : {0.0, 1.0}) {
        auto lab = scenes::build_lab<T, true>(d, time);
        const Vec3<T> centre = lab.rig.target;
        test::check_hits_agree(lab.scene, EmbreeScene(scenes::build_lab<T, true>(d, time).scene), centre, 3.0, 23);
        CHECK(differing_pixels(std::move(lab)) == 0);
    }
}

TEMPLATE_TEST_CASE("EmbreeScene renders spheres:N exactly as Scene does", "[embree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    for (std::size_t n : {1u, 10u, 300u, 3000u}) {
        INFO("spheres:" << n);
        CHECK(differing_pixels(scenes::make_spheres<T>(n)) == 0);
    }
}

TEMPLATE_TEST_CASE("EmbreeScene renders a sphere set exactly as Scene does", "[embree][ply]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    SceneDescription d;
    d.camera.distance = 30;
    d.camera.pitch = 0.6;
    d.lights.push_back({{10, -12, 30}, Rgb<double>(1)});
    LightingProperties<double> glass;
    glass.diffuse = Rgb<double>(0.6);
    glass.reflectivity = 0.2;
    glass.transparency = Rgb<double>(0.3);
    d.materials.push_back({"atom", glass});
    d.materials.push_back({"floor", LightingProperties<double>{}});
    ShapeDescription floor;
    floor.kind = ShapeDescription::Kind::plane;
    floor.normal = {0, 0, 1};
    d.objects.push_back({"floor", floor, 1, {}});
    SphereSetDescription set;
    set.name = "atoms";
    std::uint64_t state = 7;
    const auto uniform = [&](double lo, double hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
    };
    for (int i = 0; i < 3000; ++i) {
        set.centres.push_back({uniform(-12, 12), uniform(-12, 12), uniform(0.3, 3)});
        set.radii.push_back(uniform(0.1, 0.5));
        set.colours.push_back(Rgb<float>(float(uniform(0, 1)), float(uniform(0, 1)), float(uniform(0, 1))));
    }
    d.sphere_sets.push_back(std::move(set));
    auto lab = scenes::build_lab<T, true>(d, 0.0);
    REQUIRE(lab.scene.object_count() == 3001);
    test::check_hits_agree(lab.scene, EmbreeScene(scenes::build_lab<T, true>(d, 0.0).scene), Vec3<T>{0, 0, 1}, 15.0, 53);
    CHECK(differing_pixels(std::move(lab)) == 0);
}

TEMPLATE_TEST_CASE("random, inside-origin and shadow rays agree hit for hit", "[embree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    {
        auto lab = scenes::lab_scene<T, true>("lab-full", 0.3);
        const auto copy = lab.scene;
        const EmbreeScene embree(std::move(lab.scene));
        CHECK(embree.unbounded_count() == 1);  // the floor
        // Origins from inside the balls and the cone to far outside.
        test::check_hits_agree(copy, embree, Vec3<T>{0, 0, 1}, 4.0, 51);
    }
    {
        auto lab = scenes::make_spheres<T>(2000);
        const auto copy = lab.scene;
        const EmbreeScene embree(std::move(lab.scene));
        test::check_hits_agree(copy, embree, Vec3<T>{0, 0, 1}, 40.0, 52);
    }
}

TEMPLATE_TEST_CASE("tinted shadows through Embree count each transparent object once", "[embree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using Glass = Object<Sphere<T>, GlassMaterial<T>>;
    Scene<T, Glass> scene;
    LightingProperties<T> p;
    p.ambient = p.diffuse = p.specular = Rgb<T>(T(0));
    p.transparency = Rgb<T>(T(0.5), T(0.8), T(0.9));
    p.index_of_refraction = T(1.5);
    scene.add(Glass{Sphere<T>({0, 0, 2}, 1), GlassMaterial<T>(p), "a"});
    scene.add(Glass{Sphere<T>({0, 0, 5}, 1), GlassMaterial<T>(p), "b"});
    const EmbreeScene embree(std::move(scene));
    const Rgb<T> through = embree.transmittance(Ray<T>{{0, 0, -1}, {0, 0, 10}}, T(1), MaterialOptions{});
    CHECK(through.r == Approx(0.25));
    CHECK(through.g == Approx(0.64));
    CHECK(through.b == Approx(0.81));
    // From inside the first ball: it is still on the segment, once.
    const Rgb<T> inside = embree.transmittance(Ray<T>{{0, 0, 2}, {0, 0, 7}}, T(1), MaterialOptions{});
    CHECK(inside.r == Approx(0.25));
}

TEST_CASE("an Embree error becomes an exception carrying Embree's message", "[embree]") {
    EmbreeDevice device;
    RTCGeometry triangles = rtcNewGeometry(device.get(), RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryUserPrimitiveCount(triangles, 3);  // only user geometries have a primitive count
    CHECK_THROWS_WITH(device.check("setting a primitive count"),
                      Catch::Contains("invalid operation") && Catch::Contains("user geometries"));
    rtcReleaseGeometry(triangles);
    CHECK_NOTHROW(device.check("nothing"));  // the error was consumed
}

TEST_CASE("a raised cancel flag stops Embree's build, and the device builds the next scene", "[embree]") {
    using Embree = EmbreeSceneFor<scenes::SpheresScene<float>>::type;
    const auto device = std::make_shared<EmbreeDevice>();
    const std::atomic<bool> raised{true}, down{false};
    CHECK_THROWS_AS(Embree(scenes::make_spheres<float>(2000).scene, device, &raised), EmbreeBuildCancelled);
    // The device's pending error, if Embree got as far as reporting it, was discarded.
    const Embree built(scenes::make_spheres<float>(2000).scene, device, &down);
    CHECK(built.object_count() >= 2000);
    CHECK_NOTHROW(device->check("after a cancelled build"));
    // The scene itself, built-in spheres:N, stops on the flag before Embree sees it.
    CHECK_THROWS_AS(scenes::make_spheres<float>(2000, 1, &raised), SceneBuildCancelled);
    CHECK(scenes::make_spheres<float>(2000, 1, &down).scene.object_count() == 2001);
}

TEST_CASE("Embree's memory is counted", "[embree]") {
    auto lab = scenes::make_spheres<float>(20000);
    const EmbreeScene embree(std::move(lab.scene));
    CHECK(embree.device().bytes_in_use() > 0);
    CHECK(embree.memory_bytes() > 20000 * sizeof(scenes::MirrorBall<float>));
}

TEMPLATE_TEST_CASE("Embree's packet queries answer each lane as one ray, unbounded objects included", "[embree]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using P = Packet<T>;
    if constexpr (embree_packet_width<P>) {
        SECTION("lab-full: the floor unbounded, a glass ball") {
            const EmbreeScene embree(scenes::lab_scene<T, true>("lab-full", 0.3).scene);
            test::check_packet_queries_per_lane(embree, Vec3<T>{0, 0, 1}, 4.0, 61, 5);
        }
        SECTION("two glass planes and an opaque one, all unbounded, among glass balls") {
            // Lanes are stopped by the opaque plane, tinted by the glass ones, in the unbounded
            // objects' order and before Embree's traversal: each must leave off where its own
            // query does.
            using Ball = Object<Sphere<T>, GlassMaterial<T>>;
            using Pane = Object<Plane<T>, GlassMaterial<T>>;
            using Wall = Object<Plane<T>, SimpleMaterial<T>>;
            Scene<T, Wall, Ball, Pane> scene;
            LightingProperties<T> glass;
            glass.transparency = Rgb<T>(T(0.5), T(0.7), T(0.9));
            glass.index_of_refraction = T(1.5);
            scene.add(Wall{Plane<T>({T(1), T(0), T(0)}, {T(3), T(0), T(0)}), SimpleMaterial<T>(LightingProperties<T>{}), "wall"});
            scene.add(Pane{Plane<T>({T(0), T(0), T(1)}, {}), GlassMaterial<T>(glass), "low pane"});
            scene.add(Pane{Plane<T>(normalize(Vec3<T>{T(0), T(1), T(1)}), {T(0), T(0), T(2)}), GlassMaterial<T>(glass), "slanted pane"});
            test::Rng place(62);
            for (int k = 0; k < 40; ++k) scene.add(Ball{Sphere<T>(place.in_box<T>(4.0), T(place.uniform(0.2, 0.8))), GlassMaterial<T>(glass), "ball"});
            const EmbreeScene embree(std::move(scene));
            CHECK(embree.unbounded_count() == 3);
            test::check_packet_queries_per_lane(embree, Vec3<T>{0, 0, 1}, 4.0, 63, 200);
        }
    }
}
