#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "tested_scenes.hpp"
#include "test_main_helpers.hpp"

using namespace whitted;

namespace {

/// Records every ray and every refraction event, in the order the integrator casts them.
template <class T>
struct RayLog : NoRecorder {
    struct Event {
        RayKind kind;
        Ray<T> ray;
        int depth;
    };
    std::vector<Event> rays;
    std::vector<BoundaryRecord<T>> boundaries;

    void begin_ray(RayKind kind, const Ray<T>& ray, int depth, const Rgb<T>&, const Rgb<T>&) { rays.push_back({kind, ray, depth}); }
    void refraction(const BoundaryRecord<T>& b) { boundaries.push_back(b); }

    std::vector<Event> of_kind(RayKind kind) const {
        std::vector<Event> out;
        for (const auto& e : rays)
            if (e.kind == kind) out.push_back(e);
        return out;
    }
};

template <class T>
LightingProperties<T> pure_glass(T ior, Rgb<T> transparency = Rgb<T>(T(1))) {
    LightingProperties<T> p;
    p.ambient = Rgb<T>(T(0));
    p.diffuse = Rgb<T>(T(0));
    p.specular = Rgb<T>(T(0));
    p.reflectivity = T(0);
    p.transparency = transparency;
    p.index_of_refraction = ior;
    return p;
}

template <class T>
using Glass = Object<Sphere<T>, GlassMaterial<T>>;
template <class T>
using Slab = Object<Intersection<HalfSpace<T>, HalfSpace<T>>, GlassMaterial<T>>;
template <class T>
using Matte = Object<Plane<T>, SimpleMaterial<T>>;

template <class T>
T sin_between(const Vec3<T>& a, const Vec3<T>& n) {
    return length(cross(a, n));
}

}  // namespace

TEMPLATE_TEST_CASE("refracted rays obey Snell's law over the whole range of angles", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Vec3<T> n{0, 0, 1};
    const T tolerance = std::is_same_v<T, float> ? T(2e-6) : T(1e-14);
    for (auto [eta1, eta2] : {std::pair{T(1), T(1.5)}, {T(1.5), T(1)}, {T(1.33), T(2.4)}, {T(1), T(1.0001)}, {T(1), T(40)}}) {
        for (int i = 0; i <= 1000; ++i) {
            const T theta = T(1.5707) * T(i) / T(1000);
            const Vec3<T> incident{std::sin(theta), 0, -std::cos(theta)};
            const Refracted<T> r = refract(incident, n, eta1, eta2);
            const T sin_i = std::sin(theta);
            if (eta1 * sin_i > eta2) {
                CHECK(r.total_internal);
                continue;
            }
            REQUIRE_FALSE(r.total_internal);
            CHECK(length(r.direction) == Approx(1.0).epsilon(1e-6));
            CHECK(r.direction.z < T(0));  // it goes through
            const T sin_t = sin_between(r.direction, n);
            CHECK(std::fabs(eta1 * sin_i - eta2 * sin_t) <= tolerance * eta2 + tolerance);
            // In the plane of incidence, on the far side of the normal.
            CHECK(std::fabs(r.direction.y) <= tolerance);
            CHECK(r.direction.x >= T(0));
        }
    }
}

TEMPLATE_TEST_CASE("just below the critical angle the ray refracts, just above it reflects totally", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const T eta1 = T(1.5), eta2 = T(1);
    const T critical = std::asin(eta2 / eta1);
    const Vec3<T> n{0, 0, 1};
    auto at = [&](T theta) { return refract(Vec3<T>{std::sin(theta), 0, -std::cos(theta)}, n, eta1, eta2); };
    const T delta = std::is_same_v<T, float> ? T(1e-3) : T(1e-7);
    const Refracted<T> below = at(critical - delta);
    REQUIRE_FALSE(below.total_internal);
    CHECK(below.cos_transmitted < T(0.05));  // nearly grazing out of the surface
    CHECK(at(critical + delta).total_internal);
    CHECK(fresnel_reflectance(FresnelModel::none, at(critical + delta), eta1, eta2) == T(1));
}

TEMPLATE_TEST_CASE("Fresnel models agree at normal incidence and differ at grazing angles", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Vec3<T> n{0, 0, 1};
    const Refracted<T> normal = refract(Vec3<T>{0, 0, -1}, n, T(1), T(1.5));
    // R0 = ((1 − 1.5)/(1 + 1.5))² = 0.04 for both Schlick and the exact equations.
    CHECK(fresnel_reflectance(FresnelModel::schlick, normal, T(1), T(1.5)) == Approx(0.04));
    CHECK(fresnel_reflectance(FresnelModel::exact, normal, T(1), T(1.5)) == Approx(0.04));
    CHECK(fresnel_reflectance(FresnelModel::none, normal, T(1), T(1.5)) == T(0));
    // At 80° into n = 1.5: cos θi = 0.17365, cos θt = 0.75427 (sin θt = sin 80° / 1.5), so
    // Rs = ((0.17365 − 1.5·0.75427)/(0.17365 + 1.5·0.75427))² = 0.53858,
    // Rp = ((0.75427 − 1.5·0.17365)/(0.75427 + 1.5·0.17365))² = 0.23679, mean 0.38768.
    const T theta = T(80) * std::numbers::pi_v<T> / T(180);
    const Refracted<T> grazing = refract(Vec3<T>{std::sin(theta), 0, -std::cos(theta)}, n, T(1), T(1.5));
    CHECK(fresnel_reflectance(FresnelModel::exact, grazing, T(1), T(1.5)) == Approx(0.38768).epsilon(1e-4));
    CHECK(fresnel_reflectance(FresnelModel::schlick, grazing, T(1), T(1.5)) == Approx(0.04 + 0.96 * std::pow(1 - std::cos(double(theta)), 5)));
    // Equal indices: no reflection, no bend.
    const Refracted<T> same = refract(normalize(Vec3<T>{1, 2, -3}), n, T(1.3), T(1.3));
    CHECK(fresnel_reflectance(FresnelModel::exact, same, T(1.3), T(1.3)) == Approx(0.0).margin(1e-12));
    CHECK(length(same.direction - normalize(Vec3<T>{1, 2, -3})) <= T(1e-6));
}

TEMPLATE_TEST_CASE("a ray through the centre of a glass sphere goes straight through", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    Scene<T, Glass<T>> scene;
    scene.add(Glass<T>{Sphere<T>({0, 0, 0}, 1), GlassMaterial<T>(pure_glass<T>(T(1.5))), "glass"});
    RayLog<T> log;
    const Vec3<T> d = normalize(Vec3<T>{1, 2, 3});
    trace(scene, Ray<T>{d * T(-5), d}, Settings{}, log);
    const auto through = log.of_kind(RayKind::transmission);
    REQUIRE(through.size() == 2);  // in, then out
    for (const auto& e : through) CHECK(length(e.ray.direction - d) <= T(1e-5));
    REQUIRE(log.boundaries.size() == 2);
    CHECK(log.boundaries[0].eta_from == T(1));
    CHECK(log.boundaries[0].eta_to == T(1.5));
    CHECK(log.boundaries[1].eta_from == T(1.5));
    CHECK(log.boundaries[1].eta_to == T(1));
}

TEMPLATE_TEST_CASE("a glass slab displaces a ray sideways by the analytic amount", "[refraction][csg]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // The slab 0 <= z <= d as the intersection of two half-spaces.
    const T thickness = T(0.5), n = T(1.5);
    Scene<T, Slab<T>> scene;
    scene.add(Slab<T>{Intersection<HalfSpace<T>, HalfSpace<T>>(HalfSpace<T>({0, 0, 1}, {0, 0, thickness}),
                                                               HalfSpace<T>({0, 0, -1}, {0, 0, 0})),
                      GlassMaterial<T>(pure_glass<T>(n)), "slab"});
    for (T degrees : {T(10), T(30), T(50), T(70)}) {
        const T theta = degrees * std::numbers::pi_v<T> / T(180);
        const Vec3<T> d{std::sin(theta), 0, -std::cos(theta)};
        RayLog<T> log;
        trace(scene, Ray<T>{{0, 0, 2}, d}, Settings{}, log);
        const auto through = log.of_kind(RayKind::transmission);
        REQUIRE(through.size() == 2);
        const Ray<T> out = through[1].ray;
        CHECK(length(out.direction - d) <= T(1e-5));  // direction unchanged
        // Lateral shift between the incoming line and the outgoing one:
        // d·sin(θ − θt)/cos θt with sin θt = sin θ / n.
        const double th = double(theta), tt = std::asin(std::sin(th) / double(n));
        const double expected = double(thickness) * std::sin(th - tt) / std::cos(tt);
        const Vec3<double> o{double(out.origin.x), 0, double(out.origin.z)};
        const Vec3<double> dd{std::sin(th), 0, -std::cos(th)};
        const Vec3<double> from_line = o - Vec3<double>{0, 0, 2};
        const double shift = length(cross(from_line, dd));
        // Each of the two crossing rays starts offset from the surface along the normal; each
        // offset moves the outgoing line sideways by less than 1.5 offsets at these angles.
        // The fixed strategy's offsets are the larger of the two, so they bound both.
        using Traits = ScalarTraits<T>;
        const double offset = double(Traits::absolute_ray_offset + Traits::relative_ray_offset * T(2.5));
        CHECK(std::fabs(shift - expected) <= 3 * offset + 1e-9);
    }
}

TEMPLATE_TEST_CASE("a clear ball of index 1 changes the image only by its transparency weights", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const auto lab = test::opaque_lab_scene<T>("lab-demo", 0.3);
    SceneDescription described = *scenes::lab_description("lab-demo");
    ShapeDescription ball;
    ball.centre = {0.3, -1.5, 1};
    ball.radius = 0.9;
    described.objects.push_back({"air ball", ball, described.materials.size(), {}});
    described.materials.push_back({"air", pure_glass<double>(1)});
    const auto with = scenes::build_lab<T, true>(described, 0.3).scene;
    Settings settings;
    settings.max_depth = 12;  // two levels are spent going through the ball
    settings.min_contribution = 0;
    Image plain(48, 36), clear(48, 36);
    const Camera<T> cam = lab.rig.camera(T(48) / T(36));
    render(lab.scene, cam, settings, plain);
    render(with, cam, settings, clear);
    const ImageDifference d = difference(plain, clear, 1e-4);
    const double worst = d.max;
    INFO("pixels differing by more than 1e-4: " << d.above);
    // Only the offsets of the crossing rays differ: they move grazing rays at the ball's rim,
    // which float's larger offsets make visible in a few pixels there.
    CHECK(worst < (std::is_same_v<T, float> ? 1e-2 : 2e-3));
    CHECK(d.above <= plain.pixels().size() / 50);
}

TEMPLATE_TEST_CASE("nested media give the right pair of indices at each boundary", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    Scene<T, Glass<T>> scene;
    scene.add(Glass<T>{Sphere<T>({0, 0, 0}, 2), GlassMaterial<T>(pure_glass<T>(T(1.33))), "water"});
    scene.add(Glass<T>{Sphere<T>({0, 0, 0}, 1), GlassMaterial<T>(pure_glass<T>(T(1.5))), "glass"});
    RayLog<T> log;
    trace(scene, Ray<T>{{0, 0, -5}, {0, 0, 1}}, Settings{}, log);
    REQUIRE(log.boundaries.size() == 4);
    const T expected[4][2] = {{T(1), T(1.33)}, {T(1.33), T(1.5)}, {T(1.5), T(1.33)}, {T(1.33), T(1)}};
    for (int i = 0; i < 4; ++i) {
        CHECK(log.boundaries[std::size_t(i)].eta_from == expected[i][0]);
        CHECK(log.boundaries[std::size_t(i)].eta_to == expected[i][1]);
    }
    // An air bubble inside glass: glass → air → glass.
    Scene<T, Glass<T>> bubble;
    bubble.add(Glass<T>{Sphere<T>({0, 0, 0}, 2), GlassMaterial<T>(pure_glass<T>(T(1.5))), "glass"});
    bubble.add(Glass<T>{Sphere<T>({0, 0, 0}, T(0.5)), GlassMaterial<T>(pure_glass<T>(T(1))), "bubble"});
    RayLog<T> log2;
    trace(bubble, Ray<T>{{0, 0, -5}, {0, 0, 1}}, Settings{}, log2);
    REQUIRE(log2.boundaries.size() == 4);
    CHECK(log2.boundaries[1].eta_from == T(1.5));
    CHECK(log2.boundaries[1].eta_to == T(1));
    CHECK(log2.boundaries[2].eta_to == T(1.5));
}

TEST_CASE("a medium stack assigned or cleared shows only its own media", "[refraction]") {
    // A deep stack assigned a shallow one: the deep one's entries past the shallow one's depth
    // must not come back (leaving what is not there changes nothing, entering lands on top).
    MediumStack<double, 4> deep, shallow;
    deep.enter(1, 1.33);
    deep.enter(2, 1.5);
    deep.enter(3, 2.4);
    shallow.enter(7, 1.2);
    deep.assign(shallow);
    CHECK(deep.depth() == 1);
    CHECK(deep.current() == 1.2);
    CHECK(!deep.contains(2));
    CHECK(!deep.contains(3));
    deep.leave(3);
    CHECK(deep.current() == 1.2);
    deep.enter(8, 1.7);
    CHECK(deep.current() == 1.7);
    deep.leave(8);
    CHECK(deep.current() == 1.2);
    // The copy is the source's media, independent of it afterwards.
    shallow.enter(9, 1.9);
    CHECK(deep.current() == 1.2);
    CHECK(!deep.contains(9));
    deep.clear();
    CHECK(deep.depth() == 0);
    CHECK(deep.current() == 1.0);
    CHECK(!deep.contains(7));
    deep.leave(7);  // a ray that started inside: nothing changes
    CHECK(deep.depth() == 0);
}

TEMPLATE_TEST_CASE("touching media with equal indices do not bend the ray", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // Two glass hemispheres (a ball cut by a plane) of the same index, as two objects.
    using Half = Object<Intersection<Sphere<T>, HalfSpace<T>>, GlassMaterial<T>>;
    Scene<T, Half> scene;
    const Sphere<T> ball({0, 0, 0}, 1);
    scene.add(Half{Intersection<Sphere<T>, HalfSpace<T>>(ball, HalfSpace<T>({0, 0, 1}, {0, 0, 0})),
                   GlassMaterial<T>(pure_glass<T>(T(1.5))), "lower"});
    scene.add(Half{Intersection<Sphere<T>, HalfSpace<T>>(ball, HalfSpace<T>({0, 0, -1}, {0, 0, 0})),
                   GlassMaterial<T>(pure_glass<T>(T(1.5))), "upper"});
    const Vec3<T> d = normalize(Vec3<T>{T(0.3), T(0.1), 1});
    RayLog<T> log;
    trace(scene, Ray<T>{Vec3<T>{T(0.1), 0, -3}, d}, Settings{}, log);
    const auto through = log.of_kind(RayKind::transmission);
    REQUIRE(through.size() >= 3);
    // Inside the lower half and after the shared face the direction is the same.
    CHECK(length(through[1].ray.direction - through[0].ray.direction) <= T(1e-5));
}

TEMPLATE_TEST_CASE("a tinted shadow lets through the product of the transmissions", "[refraction][shadows]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    using Pane = Object<Sphere<T>, GlassMaterial<T>>;
    LightingProperties<T> white;
    white.ambient = Rgb<T>(T(0.1));
    white.diffuse = Rgb<T>(T(0.8));
    white.specular = Rgb<T>(T(0));
    Scene<T, Matte<T>, Pane> scene;
    scene.add(Matte<T>{Plane<T>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<T>(white), "floor"});
    const Rgb<T> t1{T(0.9), T(0.5), T(0.2)}, t2{T(0.5), T(0.8), T(1)};
    scene.add(Pane{Sphere<T>({0, 0, 3}, T(0.5)), GlassMaterial<T>(pure_glass<T>(T(1.5), t1)), "orange glass"});
    scene.add(Pane{Sphere<T>({0, 0, 5}, T(0.5)), GlassMaterial<T>(pure_glass<T>(T(1.5), t2)), "blue glass"});
    scene.add(PointLight<T>{{0, 0, 10}});
    // Look at the floor point right below both balls, from the side.
    const Ray<T> look{{4, 0, 1}, normalize(Vec3<T>{-4, 0, -1})};
    Settings tinted, unshadowed, opaque;
    unshadowed.shadows = false;
    opaque.tinted_shadows = false;
    const Rgb<T> lit = trace(scene, look, unshadowed), in_tint = trace(scene, look, tinted), dark = trace(scene, look, opaque);
    const Rgb<T> ambient = white.ambient;
    for (int c = 0; c < 3; ++c) {
        auto ch = [c](const Rgb<T>& x) { return c == 0 ? x.r : (c == 1 ? x.g : x.b); };
        CHECK(ch(in_tint) - ch(ambient) == Approx(ch(t1 * t2) * (ch(lit) - ch(ambient))).epsilon(1e-4));
        CHECK(ch(dark) == Approx(ch(ambient)));
    }
}

TEMPLATE_TEST_CASE("rays trapped by total internal reflection stop at max_depth", "[refraction]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    Scene<T, Glass<T>> scene;
    scene.add(Glass<T>{Sphere<T>({0, 0, 0}, 1), GlassMaterial<T>(pure_glass<T>(T(30))), "diamond-like"});
    scene.add(PointLight<T>{{0, 0, 5}});
    for (int depth : {4, 16, 64}) {
        Settings s;
        s.max_depth = depth;
        s.min_contribution = 0;
        RayLog<T> log;
        // Start inside, grazing: every hit is beyond the critical angle (asin(1/30) ≈ 1.9°).
        const Rgb<T> c = trace(scene, Ray<T>{{T(0.99), 0, 0}, {0, 1, 0}}, s, log);
        CHECK(is_finite(c));
        CHECK(int(log.rays.size()) == depth + 1);
        for (const auto& b : log.boundaries) CHECK(b.total_internal);
    }
}

TEST_CASE("an opaque material type rejects transparency", "[refraction]") {
    LightingProperties<double> glassy;
    glassy.transparency = Rgb<double>(0.5);
    CHECK_THROWS_WITH(SimpleMaterial<double>(glassy), Catch::Contains("opaque"));
    CHECK_NOTHROW(GlassMaterial<double>(glassy));
    glassy.index_of_refraction = 0;
    CHECK_THROWS_WITH(GlassMaterial<double>(glassy), Catch::Contains("index_of_refraction"));
}

TEST_CASE("only scenes with a transmissive material type compile the transmission path", "[refraction]") {
    static_assert(!DescribedScene<float, false>::may_transmit);
    static_assert(DescribedScene<float, true>::may_transmit);
    static_assert(!scenes::SpheresScene<float>::may_transmit);
    // A scene file with glass gets the transmissive type, one without it the opaque type.
    CHECK(scenes::with_fixed_lab_scene<float>("lab-glass", 0, [](const auto& lab) { return lab.scene.may_transmit; }));
    CHECK(scenes::with_fixed_lab_scene<float>("lab-demo", 0, [](const auto& lab) { return lab.scene.may_transmit; }) ==
          !described_scene_types_by_transparency);
    // Forcing the path on for the opaque lab-demo changes nothing in the image.
    const auto opaque = scenes::lab_scene<float, false>("lab-demo", 0.4);
    const auto forced = scenes::lab_scene<float, true>("lab-demo", 0.4);
    Image a(40, 30), b(40, 30);
    RenderOptions scalar;
    scalar.packets = false;  // compare scalar path with scalar path
    render(opaque.scene, opaque.rig.camera(4.0f / 3.0f), Settings{}, a, scalar);
    render(forced.scene, forced.rig.camera(4.0f / 3.0f), Settings{}, b);
    // Same arithmetic, compiled in another context: FMA contraction may differ in the last bit,
    // and a ray grazing a silhouette may then land on its other side in a pixel or two.
    int differing = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const bool same = a.pixels()[i].r == Approx(b.pixels()[i].r).epsilon(1e-5).margin(1e-6) &&
                          a.pixels()[i].b == Approx(b.pixels()[i].b).epsilon(1e-5).margin(1e-6);
        differing += !same;
    }
    CHECK(differing <= 2);
}
