#include <catch2/catch.hpp>

#include <whitted/version.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <sstream>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "json_reader.hpp"
#include "test_main_helpers.hpp"
#include "tested_scenes.hpp"

using namespace whitted;

namespace {
using test::Ball;
using test::Ground;

template <class T>
LightingProperties<T> matte(Rgb<T> colour, T reflectivity = 0) {
    LightingProperties<T> p;
    p.ambient = colour * T(0.1);
    p.diffuse = colour;
    p.specular = Rgb<T>(T(0.2));
    p.shininess = T(20);
    p.reflectivity = reflectivity;
    return p;
}

template <class T>
T luminance(const Rgb<T>& c) { return (c.r + c.g + c.b) / T(3); }
}  // namespace

TEMPLATE_TEST_CASE("a floor point behind a sphere as seen from the light is in shadow", "[integrator]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    Scene<T, Ball<T>, Ground<T>> scene;
    scene.add(Ball<T>{Sphere<T>({0, 0, 2}, 1), SimpleMaterial<T>(matte(Rgb<T>(1))), "ball"});
    scene.add(Ground<T>{Plane<T>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<T>(matte(Rgb<T>(1))), "floor"});
    scene.add(PointLight<T>{{0, 0, 10}});

    // Looking down at (0, 0.3, 0), straight below the sphere, from the side.
    const Ray<T> to_shadowed{{5, 0.3, 0.5}, normalize(Vec3<T>{-5, 0, -0.5})};
    Settings with, without;
    without.shadows = false;
    const T lit = luminance(trace(scene, to_shadowed, without));
    const T shadowed = luminance(trace(scene, to_shadowed, with));
    CHECK(shadowed < T(0.5) * lit);
    // What remains in the shadow is exactly the ambient term.
    CHECK(shadowed == Approx(0.1).epsilon(1e-4));
    // A floor point far from the sphere is lit the same either way.
    const Ray<T> to_lit{{5, 6, 0.5}, normalize(Vec3<T>{-5, 0, -0.5})};
    CHECK(luminance(trace(scene, to_lit, with)) == Approx(luminance(trace(scene, to_lit, without))));
}

TEMPLATE_TEST_CASE("a mirror sphere shows the other sphere, weighted by its reflectivity", "[integrator]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    Scene<T, Ball<T>> scene;
    const T kr = T(0.5);
    scene.add(Ball<T>{Sphere<T>({0, 0, 0}, 1), SimpleMaterial<T>(matte(Rgb<T>(1, 0, 0))), "red"});
    scene.add(Ball<T>{Sphere<T>({3, 0, 0}, 1), SimpleMaterial<T>(matte(Rgb<T>(0, 0, T(0.2)), kr)), "mirror"});
    scene.add(PointLight<T>{{T(1.5), -4, 4}});

    // From between the spheres towards the mirror: it reflects straight back onto the red one.
    const Ray<T> ray{{T(1.5), 0, 0}, {1, 0, 0}};
    Settings on, off;
    off.reflections = false;
    const Rgb<T> with = trace(scene, ray, on);
    const Rgb<T> without = trace(scene, ray, off);
    CHECK(with.r > without.r + T(0.01));
    // The difference is exactly kr times what the reflected ray sees.
    const Ray<T> reflected{{T(2) - T(1e-3), 0, 0}, {-1, 0, 0}};
    Settings one_bounce = off;
    const Rgb<T> seen = trace(scene, reflected, one_bounce);
    CHECK((with.r - without.r) == Approx(kr * seen.r).epsilon(1e-3));
}

TEMPLATE_TEST_CASE("max_depth 0 and a high min_contribution both switch reflections off", "[integrator]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = test::opaque_lab_scene<T>("lab-demo", 0.3);
    const Camera<T> cam = lab.rig.camera(T(4) / T(3));
    Settings none;
    none.reflections = false;
    Settings depth0;
    depth0.max_depth = 0;
    Settings cutoff;
    cutoff.min_contribution = 0.99;  // above every reflectivity in the scene
    Settings full;
    Image a(40, 30), b(40, 30), c(40, 30), d(40, 30);
    render(lab.scene, cam, none, a);
    render(lab.scene, cam, depth0, b);
    render(lab.scene, cam, cutoff, c);
    render(lab.scene, cam, full, d);
    CHECK(a.pixels() == b.pixels());
    CHECK(a.pixels() == c.pixels());
    CHECK(a.pixels() != d.pixels());
}

TEMPLATE_TEST_CASE("no pixel is NaN, infinite or negative for random cameras", "[integrator]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    test::Rng rng(6);
    Image image(24, 18);
    for (int i = 0; i < 40; ++i) {
        const auto lab = test::opaque_lab_scene<T>("lab-demo", rng.uniform(0, 10));
        OrbitRig<T> rig = lab.rig;
        rig.yaw = T(rng.uniform(-4, 4));
        rig.pitch = T(rng.uniform(-1.5, 1.5));
        rig.distance = T(rng.uniform(0.5, 40));
        rig.target = rng.in_box<T>(3);
        render(lab.scene, rig.camera(T(24) / T(18)), Settings{}, image, {.threads = 1});
        for (const Rgb<float>& p : image.pixels()) {
            REQUIRE(is_finite(p));
            REQUIRE(p.r >= 0.0f);
            REQUIRE(p.g >= 0.0f);
            REQUIRE(p.b >= 0.0f);
        }
    }
}

TEMPLATE_TEST_CASE("the image does not depend on the number of threads or the tile size", "[render]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = test::opaque_lab_scene<T>("lab-demo", 0.7);
    const Camera<T> cam = lab.rig.camera(T(4) / T(3));
    Image one(64, 48), many(64, 48);
    render(lab.scene, cam, Settings{}, one, {.threads = 1, .tile_size = 64});
    render(lab.scene, cam, Settings{}, many, {.threads = 3, .tile_size = 7});
    CHECK(one.pixels() == many.pixels());
}

TEST_CASE("ray counters see one primary ray per pixel and a shadow ray per lit light", "[render]") {
    const auto lab = test::opaque_lab_scene<float>("lab-demo", 0.0);
    Image image(32, 24);
    std::vector<RayCounter> counters;
    Settings no_reflections;
    no_reflections.reflections = false;
    render(lab.scene, lab.rig.camera(4.0f / 3.0f), no_reflections, image, {.threads = 2}, &counters);
    RayCounter total;
    for (const auto& c : counters) total += c;
    CHECK(total.primary == 32u * 24u);
    CHECK(total.reflection == 0u);
    CHECK(total.shadow > 0u);
    CHECK(total.shadow <= total.primary * lab.scene.lights().size());
}

TEST_CASE("an image rendered as a window of a picture equals that part of the whole, bit for bit", "[render]") {
    // Unaligned windows regroup the pixels into other packets and tiles; every pixel must still
    // be traced with the same rays, in packets and one ray at a time.
    const auto lab = scenes::lab_scene<float, true>("lab-glass", 0.3);
    const Camera<float> camera = lab.rig.camera(61.0f / 45.0f);
    Settings settings;
    settings.samples_per_pixel = 2;
    for (const bool packets : {true, false}) {
        INFO("packets " << packets);
        Image whole(61, 45);
        render(lab.scene, camera, settings, whole, {.packets = packets});
        for (const auto [x, y, w, h] : {std::array{0, 0, 61, 45}, std::array{5, 3, 17, 29}, std::array{37, 40, 24, 5}}) {
            Image part(w, h);
            render(lab.scene, camera, settings, part, {.packets = packets, .window = {x, y, 61, 45}});
            for (int j = 0; j < h; ++j)
                for (int i = 0; i < w; ++i) REQUIRE(part.at(i, j) == whole.at(x + i, y + j));
        }
    }
    Image outside(10, 10);
    CHECK_THROWS_WITH(render(lab.scene, camera, settings, outside, {.window = {55, 0, 61, 45}}),
                      Catch::Contains("does not lie inside its picture window"));
}

TEST_CASE("a raised cancel flag stops a render before its tiles, and render says so", "[render]") {
    const auto lab = test::opaque_lab_scene<float>("lab-demo", 0.0);
    Image image(64, 64);
    image.at(10, 10) = {7.0f, 7.0f, 7.0f};
    const std::atomic<bool> cancel{true};
    CHECK_FALSE(render(lab.scene, lab.rig.camera(1.0f), Settings{}, image, {.cancel = &cancel}));
    CHECK(image.at(10, 10) == Rgb<float>{7.0f, 7.0f, 7.0f});  // no tile was rendered
    const std::atomic<bool> go{false};
    CHECK(render(lab.scene, lab.rig.camera(1.0f), Settings{}, image, {.cancel = &go}));
    CHECK_FALSE(image.at(10, 10) == Rgb<float>{7.0f, 7.0f, 7.0f});
}

namespace {
/// A matte material that raises a cancel flag when it is first shaded: the signal arrives
/// while the tile is being traced.
template <class T>
struct CancellingMaterial {
    using Scalar = T;
    static std::string type_name() { return "cancelling"; }
    std::atomic<bool>* flag;
    LightingProperties<T> properties(const SurfacePoint<T>&, const MaterialOptions&) const {
        flag->store(true);
        return matte(Rgb<T>(T(0.5)));
    }
};
}  // namespace

TEST_CASE("a cancel raised inside a tile stops before the next camera ray, in packets and one ray at a time", "[render]") {
    std::atomic<bool> cancel{false};
    using Ball = Object<Sphere<float>, CancellingMaterial<float>>;
    Scene<float, Ball> scene;
    scene.add(Ball{Sphere<float>({0, 0, 0}, 1), CancellingMaterial<float>{&cancel}, "ball"});
    scene.add(PointLight<float>{{0, -5, 5}, {1, 1, 1}});
    const Camera<float> camera({0, -4, 0}, {0, 0, 0}, 0.8f, 1.0f);
    for (const bool packets : {true, false}) {
        INFO((packets ? "packets" : "one ray at a time"));
        cancel = false;
        Image image(64, 64);
        const Rgb<float> unset{7.0f, 7.0f, 7.0f};
        for (auto& p : image.pixels()) p = unset;
        // One tile: the whole image. The ball fills its middle, so the flag rises mid-tile.
        CHECK_FALSE(render(scene, camera, Settings{}, image, {.threads = 1, .tile_size = 64, .packets = packets, .cancel = &cancel}));
        const auto untouched = std::count(image.pixels().begin(), image.pixels().end(), unset);
        INFO(untouched << " of 4096 pixels untouched");
        CHECK(untouched > 1024);  // the rows after the ball's first hit
        CHECK(untouched < 4096);  // the rows before it were rendered
    }
}

TEST_CASE("a render stops taking tiles at its deadline, and says so", "[render]") {
    const auto lab = test::opaque_lab_scene<float>("lab-demo", 0.0);
    Image image(64, 64);
    image.at(10, 10) = {7.0f, 7.0f, 7.0f};
    const auto past = std::chrono::steady_clock::now() - std::chrono::seconds(1);
    CHECK_FALSE(render(lab.scene, lab.rig.camera(1.0f), Settings{}, image, {.deadline = past}));
    CHECK(image.at(10, 10) == Rgb<float>{7.0f, 7.0f, 7.0f});
    const auto later = std::chrono::steady_clock::now() + std::chrono::hours(1);
    CHECK(render(lab.scene, lab.rig.camera(1.0f), Settings{}, image, {.deadline = later}));
    CHECK_FALSE(image.at(10, 10) == Rgb<float>{7.0f, 7.0f, 7.0f});
}

TEST_CASE("invalid settings are rejected before rendering", "[render]") {
    const auto lab = test::opaque_lab_scene<float>("lab-demo", 0.0);
    Image image(4, 4);
    Settings bad;
    bad.max_depth = -1;
    CHECK_THROWS_WITH(render(lab.scene, lab.rig.camera(1.0f), bad, image), Catch::Contains("max_depth"));
}

namespace {

/// Largest per-channel difference of two colours.
template <class T>
double channel_gap(const Rgb<T>& a, const Rgb<T>& b) {
    return std::max({std::abs(double(a.r) - double(b.r)), std::abs(double(a.g) - double(b.g)), std::abs(double(a.b) - double(b.b))});
}

/// Whether a ray tree adds up: at every ray, colour = local + Σ children weight · colour, and at
/// every hit, local = ambient + Σ lights (diffuse + specular), one entry per light of the scene.
template <class T>
void check_sums(const typename RayTree<T>::Node& n, std::size_t light_count, int& rays) {
    ++rays;
    const double tolerance = std::is_same_v<T, float> ? 2e-6 : 1e-12;
    Rgb<T> sum = n.local;
    for (const auto& c : n.children) {
        CHECK(c->depth == n.depth + 1);
        CHECK(c->kind != RayKind::primary);
        sum += c->weight * c->color;
        // The path weight is the product of the weights from the pixel.
        CHECK(channel_gap(c->path_weight, n.path_weight * c->weight) <= tolerance);
        check_sums<T>(*c, light_count, rays);
    }
    CHECK(channel_gap(sum, n.color) <= tolerance * (1 + double(max_channel(n.color))));
    if (!n.hit) {
        CHECK(n.lights.empty());
        return;
    }
    CHECK(n.lights.size() == light_count);
    Rgb<T> local = n.hit->surface.ambient;
    for (const auto& l : n.lights) {
        local += l.record.diffuse + l.record.specular;
        if (!(l.record.n_dot_l > T(0))) {  // behind the surface: no shadow ray, no light
            CHECK_FALSE(l.record.shadow_ray_cast);
            CHECK(max_channel(l.record.diffuse + l.record.specular) == T(0));
        }
        if (light_status(l.record) == std::string_view("blocked")) CHECK_FALSE(l.blocker.empty());
    }
    CHECK(channel_gap(local, n.local) <= tolerance);
}

}  // namespace

TEMPLATE_TEST_CASE("the ray tree of a pixel adds up to the colour trace computes, ray by ray", "[render][ray_tree]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = scenes::lab_scene<T, true>("lab-glass", 0.3);
    const Camera<T> cam = lab.rig.camera(T(4) / T(3));
    test::Rng rng(40);
    int with_children = 0, internal_hits = 0, behind = 0;
    for (int i = 0; i < 200; ++i) {
        const Ray<T> ray = cam.ray(T(rng.uniform()), T(rng.uniform()));
        RayTree<T> tree;
        const Rgb<T> traced = trace(lab.scene, ray, Settings{}, tree);
        RayCounter counter;
        trace(lab.scene, ray, Settings{}, counter);
        REQUIRE(tree.root() != nullptr);
        CHECK(tree.root()->color == traced);
        CHECK(tree.root()->kind == RayKind::primary);
        CHECK(tree.root()->weight == Rgb<T>(T(1)));
        int rays = 0;
        check_sums<T>(*tree.root(), lab.scene.lights().size(), rays);
        // One node per ray the counter counts.
        CHECK(std::uint64_t(rays) == counter.primary + counter.reflection + counter.transmission);
        with_children += !tree.root()->children.empty();
        auto count = [&](auto&& self, const typename RayTree<T>::Node& n) -> void {
            if (n.hit && !n.hit->surface.entering) ++internal_hits;
            for (const auto& l : n.lights) behind += !(l.record.n_dot_l > T(0));
            for (const auto& c : n.children) self(self, *c);
        };
        count(count, *tree.root());

        // The text: a ray's line indented by its depth, its details deeper, its colour last at
        // its own indentation.
        const std::string text = format_text(tree);
        CHECK(text.rfind("primary ray", 0) == 0);
        std::istringstream lines(text);
        std::vector<int> open;  // indentation of the rays whose colour line has not come yet
        int ray_lines = 0;
        for (std::string line; std::getline(lines, line);) {
            const int indent = int(line.find_first_not_of(' '));
            const std::string_view body = std::string_view(line).substr(std::size_t(indent));
            if (body.find(" ray  origin ") != std::string_view::npos) {
                CHECK(indent == 4 * int(open.size()));
                open.push_back(indent);
                ++ray_lines;
            } else if (body.rfind("= colour ", 0) == 0) {
                REQUIRE_FALSE(open.empty());
                CHECK(indent == open.back());
                open.pop_back();
            } else {
                REQUIRE_FALSE(open.empty());
                CHECK(indent == open.back() + 2);  // a detail of the innermost open ray
            }
        }
        CHECK(open.empty());
        CHECK(ray_lines == rays);
        if (tree.root()->hit) CHECK(text.find("hit \"" + tree.root()->hit->object + "\"") != std::string::npos);
    }
    CHECK(with_children > 50);
    CHECK(internal_hits > 10);  // rays inside the glass ball
    CHECK(behind > 10);         // lights behind a surface seen from inside are reported, not dropped
}

TEMPLATE_TEST_CASE("an explained pixel's colour is the rendered pixel's", "[render][ray_tree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    for (const auto& [name, time] : {std::pair<std::string_view, double>{"lab-glass", 0.3}, {"lab-full", 0.7}, {"csg", 0.0}}) {
      scenes::with_fixed_lab_scene<T>(name, time, [&, name = name](const auto& lab) {
        const int w = 48, h = 36;
        const Camera<T> cam = lab.rig.camera(T(w) / T(h));
        Settings settings;  // one sample per pixel, at its centre
        for (const bool packets : {false, true}) {
            Image image(w, h);
            render(lab.scene, cam, settings, image, RenderOptions{.packets = packets});
            int off = 0;
            for (int y = 0; y < h; ++y)
                for (int x = 0; x < w; ++x) {
                    const RayTree<T> tree = explain_pixel(lab.scene, cam, settings, w, h, x, y);
                    const Rgb<float> explained(tree.root()->color);
                    const double d = channel_gap(explained, image.at(x, y));
                    // One ray at a time the explanation is the render's own computation; packets
                    // differ by rounding (and, rarely, a ray grazing a silhouette).
                    if (!packets) CHECK(d == 0.0);
                    off += d > 1e-5;
                }
            INFO(name << (packets ? " packets" : " one ray at a time") << ": " << off << " pixels off by more than 1e-5");
            CHECK(off <= (packets ? w * h / 200 : 0));
        }
      });
    }
    const auto lab = test::opaque_lab_scene<T>("lab-demo", 0.0);
    CHECK_THROWS_WITH(explain_pixel(lab.scene, lab.rig.camera(T(1)), Settings{}, 10, 10, 10, 3), Catch::Contains("outside the 10x10"));
}

TEMPLATE_TEST_CASE("an explained pixel has every sample, their mean is the pixel, and its JSON names what made it",
                   "[render][ray_tree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = scenes::lab_scene<T, true>("lab-glass", 0.3);
    const int w = 40, h = 30;
    const Camera<T> cam = lab.rig.camera(T(w) / T(h));
    Settings settings = preset("balanced");  // 4 samples per pixel
    REQUIRE(settings.samples_per_pixel == 4);
    Image one_at_a_time(w, h), packets(w, h);
    render(lab.scene, cam, settings, one_at_a_time, RenderOptions{.packets = false});
    render(lab.scene, cam, settings, packets);
    test::Rng rng(77);
    for (int i = 0; i < 40; ++i) {
        const int x = int(rng.uniform(0, w - 1e-9)), y = int(rng.uniform(0, h - 1e-9));
        INFO("pixel " << x << ", " << y);
        const PixelExplanation<T> e = explain_pixel_samples(lab.scene, cam, settings, w, h, x, y);
        REQUIRE(e.samples.size() == 4);
        // The samples' mean is the pixel one ray at a time computes, to the bit; `rendered` is the
        // pixel of the whole picture's render (in packets), to the bit.
        CHECK(Rgb<float>(e.mean) == one_at_a_time.at(x, y));
        CHECK(e.rendered == packets.at(x, y));
        Rgb<T> sum{T(0)};
        for (const auto& sample : e.samples) sum += sample.tree.root()->color;
        CHECK(sum * (T(1) / T(4)) == e.mean);
        // Four distinct positions, one in each quarter of the pixel's rows (a (0, 2)-sequence).
        for (std::size_t a = 0; a < 4; ++a)
            for (std::size_t b = a + 1; b < 4; ++b) CHECK(int(e.samples[a].dy * 4) != int(e.samples[b].dy * 4));
        const test::Json j = test::Json::parse(format_json(e, settings, ExplainContext{"lab-glass", 0.3}));
        CHECK(j["whitted"].string() == WHITTED_VERSION_STRING);
        CHECK(j["scene"].string() == "lab-glass");
        CHECK(j["pixel"][0].number() == x);
        CHECK(j["pixel"][1].number() == y);
        CHECK(j["picture"][0].number() == w);
        CHECK(j["settings"]["samples_per_pixel"].number() == 4);
        CHECK(j["settings"]["fresnel"].string() == "exact");
        CHECK(float(j["colour"][0].number()) == e.rendered.r);
        REQUIRE(j["samples"].array().size() == 4);
        CHECK(j["samples"][0]["tree"]["kind"].string() == "primary");
        const std::string text = format_text(e, settings, ExplainContext{"lab-glass", 0.3});
        CHECK(text.find("4 samples:") != std::string::npos);
        CHECK(text.find("sample 4 of 4 at") != std::string::npos);
        CHECK(text.find("settings: max_depth=") != std::string::npos);
    }
}

TEMPLATE_TEST_CASE("the ray tree's JSON reads back as the same tree", "[render][ray_tree]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = scenes::lab_scene<T, true>("lab-glass", 0.3);
    const Camera<T> cam = lab.rig.camera(T(4) / T(3));
    test::Rng rng(41);
    auto triple = [](const test::Json& j) {
        REQUIRE(j.array().size() == 3);
        return Rgb<T>(T(j[0].number()), T(j[1].number()), T(j[2].number()));
    };
    for (int i = 0; i < 60; ++i) {
        RayTree<T> tree;
        trace(lab.scene, cam.ray(T(rng.uniform()), T(rng.uniform())), Settings{}, tree);
        const test::Json root = test::Json::parse(format_json(tree));
        CHECK(root["kind"].string() == "primary");
        // Every number is written to read back exactly; colours add up as in the tree.
        auto walk = [&](auto&& self, const test::Json& j, const typename RayTree<T>::Node& n) -> void {
            for (const char* key : {"kind", "origin", "direction", "weight", "hit", "lights", "children", "colour", "local"})
                REQUIRE(j.has(key));
            CHECK(triple(j["colour"]) == n.color);
            CHECK(triple(j["weight"]) == n.weight);
            CHECK(j["hit"].is_null() == !n.hit);
            if (n.hit) {
                CHECK(j["hit"]["object"].string() == n.hit->object);
                CHECK(T(j["hit"]["distance"].number()) == n.hit->surface.distance);
            }
            REQUIRE(j["lights"].array().size() == n.lights.size());
            for (std::size_t l = 0; l < n.lights.size(); ++l)
                CHECK(j["lights"][l]["status"].string() == light_status(n.lights[l].record));
            REQUIRE(j["children"].array().size() == n.children.size());
            Rgb<T> sum = triple(j["local"]);
            for (std::size_t c = 0; c < n.children.size(); ++c) {
                sum += triple(j["children"][c]["weight"]) * triple(j["children"][c]["colour"]);
                self(self, j["children"][c], *n.children[c]);
            }
            CHECK(channel_gap(sum, triple(j["colour"])) <= 2e-6);
        };
        walk(walk, root, *tree.root());
    }
}

TEST_CASE("the image difference gives the largest, mean and RMS channel difference and counts pixels over a threshold",
          "[render][image]") {
    Image a(2, 1), b(2, 1);
    b.at(0, 0) = Rgb<float>(0.25f, 0.0f, 0.0f);
    b.at(1, 0) = Rgb<float>(0.0f, -0.125f, 0.0625f);
    const ImageDifference d = difference(a, b, 0.2);
    CHECK(d.max == 0.25);
    CHECK(d.mean == Approx((0.25 + 0.125) / 2));
    CHECK(d.rms == Approx(std::sqrt((0.0625 + 0.015625 + 0.00390625) / 6)));
    CHECK(d.above == 1);
    CHECK(difference(a, a).rms == 0.0);
    CHECK(difference(a, a).psnr() == 999.0);
    CHECK(difference(a, b).above == 2);
    CHECK_THROWS_WITH(difference(a, Image(1, 2)), Catch::Contains("a 2x1 image against a 1x2 one"));
}

TEST_CASE("pixel samples are stratified, deterministic and centred for one sample", "[render][spp]") {
    CHECK(pixel_sample(0, 1) == std::pair{0.5, 0.5});
    for (unsigned n : {4u, 16u, 64u}) {
        std::vector<int> rows(n, 0), cols(n, 0);
        for (unsigned i = 0; i < n; ++i) {
            const auto [x, y] = pixel_sample(i, n);
            REQUIRE(x >= 0.0);
            REQUIRE(x < 1.0);
            REQUIRE(y >= 0.0);
            REQUIRE(y < 1.0);
            ++cols[std::size_t(x * n)];
            ++rows[std::size_t(y * n)];
        }
        CHECK(std::all_of(rows.begin(), rows.end(), [](int c) { return c == 1; }));
        CHECK(std::all_of(cols.begin(), cols.end(), [](int c) { return c == 1; }));
    }
}

TEMPLATE_TEST_CASE("more samples per pixel converge towards the many-sample image", "[render][spp]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = test::opaque_lab_scene<T>("lab-demo", 0.3);
    const Camera<T> cam = lab.rig.camera(T(4) / T(3));
    auto image_with = [&](int spp) {
        Settings s;
        s.samples_per_pixel = spp;
        Image image(40, 30);
        render(lab.scene, cam, s, image);
        return image;
    };
    const Image reference = image_with(256);
    auto rmse = [&](const Image& a) { return difference(a, reference).rms; };
    const double e1 = rmse(image_with(1)), e4 = rmse(image_with(4)), e16 = rmse(image_with(16));
    CHECK(e4 < 0.8 * e1);
    CHECK(e16 < 0.8 * e4);
    // One sample is the pixel centre: the default image.
    Image centre(40, 30);
    render(lab.scene, cam, Settings{}, centre);
    CHECK(image_with(1).pixels() == centre.pixels());
}

TEST_CASE("presets are valid settings ordered from fast to accurate", "[render][presets]") {
    const Settings realtime = preset("realtime"), balanced = preset("balanced"), reference = preset("reference");
    CHECK_NOTHROW(realtime.validate());
    CHECK_NOTHROW(balanced.validate());
    CHECK_NOTHROW(reference.validate());
    CHECK(realtime.samples_per_pixel < balanced.samples_per_pixel);
    CHECK(balanced.samples_per_pixel < reference.samples_per_pixel);
    CHECK(reference.min_contribution < balanced.min_contribution);
    CHECK(reference.max_depth > balanced.max_depth);
    CHECK(reference.fresnel == FresnelModel::exact);
    CHECK_THROWS_WITH(preset("fast"), Catch::Contains("unknown preset 'fast'"));
}

namespace {
/// The largest ray tree (camera, reflected, transmitted and shadow rays) of any pixel centre of
/// a lab scene, and the largest difference of a pixel from a much deeper trace.
template <class Lab>
std::pair<std::uint64_t, double> worst_pixel(const Lab& lab, const Settings& settings, const Settings& deeper) {
    using T = typename decltype(lab.scene)::Scalar;
    const int w = 80, h = 60;
    const Camera<T> cam = lab.rig.camera(T(w) / T(h));
    std::uint64_t most = 0;
    double worst = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            const Ray<T> ray = cam.ray((T(x) + T(0.5)) / T(w), (T(y) + T(0.5)) / T(h));
            RayCounter counter;
            const Rgb<T> c = trace(lab.scene, ray, settings, counter);
            const Rgb<T> d = trace(lab.scene, ray, deeper);
            most = std::max(most, counter.total());
            worst = std::max({worst, double(std::fabs(c.r - d.r)), double(std::fabs(c.g - d.g)), double(std::fabs(c.b - d.b))});
        }
    }
    return {most, worst};
}
}  // namespace

TEST_CASE("the reference preset finishes: bounded ray trees, converged within half an 8-bit step", "[render][presets]") {
    // Nested glass without a cut-off grew the tree 1.62× per level (~1e7 rays per camera ray at
    // depth 32). With one, the weights of the rays at one depth add up to at most 1 per channel
    // (reflectivity + transparency <= 1), so at most 3/min_contribution rays per depth are cast.
    Settings reference = preset("reference");
    reference.material.noise_octaves = 4;  // the tree, not the noise, is under test
    Settings deeper = reference;
    deeper.max_depth = 40;
    deeper.min_contribution = 1e-8;
    deeper.ray_budget = 1'000'000'000'000'000;  // its floor 1.2e-13: the cut-off stays 1e-8
    REQUIRE_FALSE(ray_budget_binds(reference));
    REQUIRE_FALSE(ray_budget_binds(deeper));
    const double per_depth = 3.0 / reference.min_contribution;
#if defined(WHITTED_TEST_ONE_SCALAR)
    using S = float;  // the sanitizer's build instantiates float only
#else
    using S = double;  // the convergence, without float's rounding
#endif
    for (const auto& [name, result] : {std::pair{"lab-full", worst_pixel(scenes::lab_scene<S, true>("lab-full", 0.3), reference, deeper)},
                                        std::pair{"lab-glass", worst_pixel(scenes::lab_scene<S, true>("lab-glass", 0.3), reference, deeper)}}) {
        INFO(name << ": worst pixel " << result.first << " rays, largest difference from depth 40 / 1e-8 " << result.second);
        CHECK(double(result.first) <= (1.0 + reference.max_depth * per_depth) * 2.0);  // each traced ray: one shadow ray per light (one light)
        CHECK(result.first < 1000);  // measured 80 here, 204 at 160×120; without a cut-off 1207 at depth 20
        CHECK(result.second < 0.5 / 255.0);
    }
}

TEST_CASE("the ray budget's floor on min_contribution bounds the tree by the budget, and binds only beyond it", "[render][budget]") {
    // The bound 1 + 3·max_depth / m meets the budget exactly at the floor 3·max_depth / (budget - 1).
    Settings s;
    s.max_depth = 5;
    s.min_contribution = 0.01;
    s.ray_budget = 1501;
    CHECK(effective_min_contribution(s) == 0.01);
    CHECK_FALSE(ray_budget_binds(s));
    s.ray_budget = 1500;
    CHECK(effective_min_contribution(s) == Approx(15.0 / 1499.0));
    CHECK(ray_budget_binds(s));
    s.ray_budget = 1;  // the camera ray alone
    CHECK(effective_min_contribution(s) > 1.0);
    s.max_depth = 0;  // no secondary rays whatever the budget
    CHECK(effective_min_contribution(s) == 0.01);
    for (const char* name : {"realtime", "balanced", "reference"}) {
        INFO(name);
        CHECK_FALSE(ray_budget_binds(preset(name)));
    }
}

TEST_CASE("nested glass with no cut-off is bounded by the ray budget: every tree within it, packets as single rays", "[render][budget]") {
    // The hostile case: depth 64 and no cut-off grow the tree 1.62x per level without a budget.
    const auto lab = scenes::lab_scene<float, true>("lab-glass", 0.3);
    Settings s = preset("balanced");
    s.samples_per_pixel = 1;
    s.max_depth = Settings::max_depth_limit;
    s.min_contribution = 0;
    s.ray_budget = 2000;
    REQUIRE(ray_budget_binds(s));
    const int w = 48, h = 36;
    const Camera<float> cam = lab.rig.camera(float(w) / float(h));
    std::uint64_t most = 0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            RayCounter counter;
            const Rgb<float> c = trace(lab.scene, cam.ray((float(x) + 0.5f) / float(w), (float(y) + 0.5f) / float(h)), s, counter);
            CHECK(std::isfinite(c.r + c.g + c.b));
            most = std::max(most, counter.primary + counter.reflection + counter.transmission);
        }
    INFO("largest tree " << most << " rays");
    CHECK(most <= std::uint64_t(s.ray_budget));
    CHECK(most > 4);  // the glass is still traced through
    Image packets(w, h), single(w, h);
    REQUIRE(render(lab.scene, cam, s, packets, {.threads = 2}));
    REQUIRE(render(lab.scene, cam, s, single, {.threads = 2, .packets = false}));
    // As tests/test_packet.cpp holds them: colours to ~1e-6, a grazing ray or two apart.
    const ImageDifference d = difference(single, packets, 1e-3);
    CHECK(d.mean < 2e-5);
    CHECK(d.above <= 2);
}

// In the core binary, which the sanitizer build runs too (ThreadSanitizer-like races show there
// as ASan reports only if memory goes wrong, but the counts must hold under every build).
TEST_CASE("the thread pool runs every index once, and repeatedly", "[render][threads]") {
    ThreadPool pool(3);
    for (int round = 0; round < 200; ++round) {
        std::atomic<int> seen[4] = {0, 0, 0, 0};
        const int count = 1 + round % 4;
        auto job = [&](int i) { seen[i].fetch_add(1); };
        pool.run(count, job);
        for (int i = 0; i < 4; ++i) CHECK(seen[i].load() == (i < count ? 1 : 0));
    }
}
