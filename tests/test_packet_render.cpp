// The packet walk of the integrator against the one-ray-at-a-time walk it must agree with: the
// same pictures, the same ray counts. (Apart from tests/test_packet.cpp so that the two, the
// heaviest files to compile, build side by side.)

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <type_traits>
#include <vector>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "test_main_helpers.hpp"
#include "tested_scenes.hpp"

using namespace whitted;
namespace scenes = whitted::scenes;

TEMPLATE_TEST_CASE("packets render the scalar path's image of every lab scene, glass included", "[packet][render]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // Otherwise render() would quietly take the scalar path twice and this test could not fail.
    static_assert(PacketTraceable<DescribedScene<T, false>> && PacketTraceable<DescribedScene<T, true>> &&
                  PacketTraceable<scenes::SpheresScene<T>>);
    auto check = [&](const char* name, const auto& lab, const Settings& settings, const char* what) {
        const Camera<T> camera = lab.rig.camera(T(160) / T(120));
        Image scalar(160, 120), packets(160, 120);
        RenderOptions options;
        options.packets = false;
        render(lab.scene, camera, settings, scalar, options);
        options.packets = true;
        render(lab.scene, camera, settings, packets, options);
        const ImageDifference d = difference(scalar, packets, 1e-3);
        INFO(name << " " << what << ": max difference " << d.max << ", mean " << d.mean << ", " << d.above << " pixels above 1e-3");
        // Same arithmetic, but the packet's sin and pow are polynomials and the tree's colours
        // are summed in another order: colours agree to ~1e-6, and a ray grazing a silhouette
        // may land on the other side of it in a pixel or two.
        CHECK(d.mean < 2e-5);
        CHECK(d.above <= scalar.pixels().size() / 2000);
    };
    // With the realtime preset the glass ball's reflectivity (0.06) is below the cut-off (0.1):
    // its packets spawn transmitted rays only, so the walk's spent entries are exercised too.
    const auto check_scene = [&](const std::string& name, const auto& lab) {
        for (RayOffset offset : {RayOffset::error_bound, RayOffset::fixed_epsilon}) {
            Settings settings = preset("realtime");
            settings.ray_offset = offset;
            check(name.c_str(), lab, settings, offset == RayOffset::error_bound ? "error-bound offsets" : "fixed offsets");
        }
        if constexpr (std::remove_cvref_t<decltype(lab.scene)>::may_transmit) {
            // Every Fresnel model, opaque shadows, and the reference's deep, barely cut tree.
            for (FresnelModel model : {FresnelModel::schlick, FresnelModel::exact}) {
                Settings settings = preset("realtime");
                settings.fresnel = model;
                check(name.c_str(), lab, settings, to_string(model).data());
            }
            Settings opaque = preset("realtime");
            opaque.tinted_shadows = false;
            check(name.c_str(), lab, opaque, "opaque shadows");
            Settings deep = preset("realtime");
            deep.max_depth = 24;
            deep.min_contribution = 1e-5;
            check(name.c_str(), lab, deep, "depth 24, min 1e-5");
        }
    };
    // Every scene of the registry (tests/tested_scenes.hpp), and spheres:N with N = 40.
    test::for_each_tested_scene<T>(0.35, [&](std::string_view name, const auto& lab) { check_scene(std::string(name), lab); });
    check_scene("spheres:40", scenes::make_spheres<T>(40));
}


TEST_CASE("lane occupancy by kind and depth adds up to the packet path's ray counts", "[packet][render]") {
    // lab-glass: reflections, refraction and tinted shadows down to the depth limit.
    const auto lab = scenes::lab_scene<float, true>("lab-glass", 0.35);
    const Camera<float> camera = lab.rig.camera(4.0f / 3.0f);
    constexpr int width = 64, height = 48;
    constexpr int lanes = Lanes<Packet<float>>::size;
    Image image(width, height);
    std::vector<RayCounter> counters;
    std::vector<LaneOccupancy> occupancies;
    render(lab.scene, camera, Settings{}, image, {.threads = 2}, &counters);
    render(lab.scene, camera, Settings{}, image, {.threads = 2}, &occupancies);
    RayCounter rays;
    for (const auto& c : counters) rays += c;
    LaneOccupancy occupancy;
    for (const auto& o : occupancies) occupancy += o;

    const std::pair<RayKind, std::array<std::uint64_t, 2>> by_kind[] = {
        {RayKind::primary, {rays.primary, rays.primary_packets}},
        {RayKind::reflection, {rays.reflection, rays.reflection_packets}},
        {RayKind::transmission, {rays.transmission, rays.transmission_packets}},
        {RayKind::shadow, {rays.shadow, rays.shadow_packets}}};
    for (const auto& [kind, counted] : by_kind) {
        INFO(to_string(kind));
        CHECK(occupancy.rays_of(kind) == counted[0]);
        CHECK(occupancy.packets_of(kind) == counted[1]);
        CHECK(counted[0] > 0u);
        for (int d = 0; d < LaneOccupancy::depths; ++d) {
            INFO("depth " << d);
            const std::uint64_t n = occupancy.rays[std::size_t(kind)][std::size_t(d)];
            const std::uint64_t p = occupancy.packets[std::size_t(kind)][std::size_t(d)];
            CHECK(n <= p * std::uint64_t(lanes));  // no packet holds more rays than lanes
            CHECK(n >= p);                         // nor is a packet traced with none alive
        }
    }
    // Camera rays fill their packets and are the only rays at depth 0 but the shadow rays of
    // what they hit. A ray at one depth has at most one reflected and one transmitted child at
    // the next, and a shadow ray per light; the tree ends at the depth limit.
    CHECK(occupancy.occupancy(RayKind::primary, 0, lanes) == 1.0);
    CHECK(occupancy.rays_of(RayKind::primary) == std::uint64_t(width * height));
    CHECK(occupancy.rays[std::size_t(RayKind::reflection)][0] == 0u);
    CHECK(occupancy.rays[std::size_t(RayKind::transmission)][0] == 0u);
    CHECK(occupancy.rays[std::size_t(RayKind::transmission)][1] > 0u);
    CHECK(occupancy.deepest() <= Settings{}.max_depth);
    const auto at = [&](RayKind kind, int d) { return occupancy.rays[std::size_t(kind)][std::size_t(d)]; };
    for (int d = 0; d + 1 < LaneOccupancy::depths; ++d) {
        INFO("depth " << d);
        const std::uint64_t parents = at(RayKind::primary, d) + at(RayKind::reflection, d) + at(RayKind::transmission, d);
        CHECK(at(RayKind::reflection, d + 1) <= parents);
        CHECK(at(RayKind::transmission, d + 1) <= parents);
        CHECK(at(RayKind::shadow, d) <= parents * lab.scene.lights().size());
    }
}

TEST_CASE("a glass ball filling the view keeps every lane of its transmitted packets", "[packet][render][refraction]") {
    // Every camera ray enters the ball and leaves it again (no total internal reflection at a
    // sphere's far side: the ray meets it at the angle it was refracted to), so the transmitted
    // packets inside the ball (depth 1) and out of it (depth 2) are full.
    using Ball = Object<Sphere<float>, GlassMaterial<float>>;
    Scene<float, Ball> scene;
    LightingProperties<float> glass;
    glass.ambient = glass.diffuse = glass.specular = Rgb<float>(0.0f);
    glass.reflectivity = 0.0f;
    glass.transparency = Rgb<float>(1.0f);
    glass.index_of_refraction = 1.5f;
    scene.add(Ball{Sphere<float>({0, 0, 0}, 2), GlassMaterial<float>(glass), "ball"});
    const Camera<float> camera({0, 0, -5}, {0, 0, 0}, 0.17f, 4.0f / 3.0f);  // 10°: the view's corners 0.7 off axis at the ball
    constexpr int width = 64, height = 48;
    constexpr int lanes = Lanes<Packet<float>>::size;
    Image image(width, height);
    std::vector<LaneOccupancy> occupancies;
    render(scene, camera, Settings{}, image, {.threads = 1}, &occupancies);
    const LaneOccupancy& occupancy = occupancies.front();
    const auto& transmitted = occupancy.rays[std::size_t(RayKind::transmission)];
    for (const int d : {1, 2}) {
        INFO("depth " << d);
        CHECK(transmitted[std::size_t(d)] == std::uint64_t(width * height));
        CHECK(occupancy.occupancy(RayKind::transmission, d, lanes) == 1.0);
    }
}
