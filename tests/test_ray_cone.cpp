// Ray cones (render/ray_cone.hpp) against the independent truth of two neighbouring rays traced
// exactly: the cone's width where it meets a surface is their separation there, and its spread
// after a curved mirror or lens the angle between their reflected or refracted directions.

#include <catch2/catch.hpp>

#include <cmath>

#include <whitted/whitted.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

namespace {

struct Neighbours {
    double width;   ///< separation of the two hits, across the first ray
    double spread;  ///< angle between the two rays after the surface
    double t;       ///< distance to the first hit
    bool ok = false;
};

/// Two rays from `origin` an angle `delta` apart meet the sphere; each is reflected or refracted
/// (from index 1 into `eta`) there.
Neighbours trace_pair(const Sphere<double>& sphere, const Vec3<double>& origin, const Vec3<double>& aim,
                      const Vec3<double>& across, double delta, bool refract_into, double eta) {
    Neighbours n;
    Vec3<double> hit[2], out[2];
    for (int i = 0; i < 2; ++i) {
        const Vec3<double> d = normalize(aim + across * (i == 0 ? 0.0 : std::tan(delta)));
        const ShapeHit<double> h = sphere.intersect(Ray<double>{origin, d}, infinity<double>());
        if (!h.hit()) return n;
        hit[i] = origin + d * h.t;
        const Vec3<double> normal = sphere.normal(hit[i]);
        if (refract_into) {
            const Refracted<double> r = refract(d, normal, 1.0, eta);
            if (r.total_internal) return n;
            out[i] = r.direction;
        } else {
            out[i] = reflect(d, normal);
        }
        if (i == 0) n.t = h.t;
    }
    const Vec3<double> d0 = normalize(aim);
    const Vec3<double> gap = hit[1] - hit[0];
    n.width = length(gap - d0 * dot(gap, d0));
    n.spread = std::acos(std::clamp(dot(out[0], out[1]), -1.0, 1.0));
    n.ok = true;
    return n;
}

}  // namespace

TEST_CASE("a ray cone's width and spread through a mirror sphere match two neighbouring rays", "[ray_cone]") {
    const double radius = 1.5;
    const Sphere<double> sphere({0, 0, 0}, radius);
    const double delta = 1e-4;  // the neighbour's angle: a pixel of a ~1000-pixel picture
    for (const double offset : {0.0, 0.1, 0.2, 0.3}) {  // where the rays meet the sphere, in radii
        const Vec3<double> origin{0, -8, 0};
        const Vec3<double> aim = normalize(Vec3<double>{offset * radius, 0, 0} - origin);
        const Vec3<double> across = normalize(cross(aim, Vec3<double>{1, 0, 0}));  // perpendicular to the offset
        const Neighbours truth = trace_pair(sphere, origin, aim, across, delta, false, 1.0);
        REQUIRE(truth.ok);
        const RayCone<double> camera{0.0, delta};
        const RayCone<double> reflected = camera.reflected(truth.t, 1.0 / radius);
        INFO("offset " << offset << ": width " << truth.width << " vs " << camera.width_at(truth.t) << ", spread "
                       << truth.spread << " vs " << reflected.spread);
        CHECK(camera.width_at(truth.t) == Approx(truth.width).epsilon(0.02));
        // Paraxial: exact at normal incidence, the isotropic cone off by cos terms obliquely.
        CHECK(reflected.spread == Approx(truth.spread).epsilon(0.12));
        // A flat mirror leaves the spread as it was: 8 times smaller than this sphere's.
        CHECK(camera.reflected(truth.t, 0.0).spread < truth.spread / 8);
    }
}

TEST_CASE("a ray cone entering a glass sphere narrows as two neighbouring refracted rays do", "[ray_cone]") {
    const double radius = 1.0, eta = 1.5;
    const Sphere<double> sphere({0, 0, 0}, radius);
    const double delta = 1e-4;
    for (const double offset : {0.0, 0.1, 0.2}) {
        const Vec3<double> origin{0, -6, 0};
        const Vec3<double> aim = normalize(Vec3<double>{offset * radius, 0, 0} - origin);
        const Vec3<double> across = normalize(cross(aim, Vec3<double>{1, 0, 0}));
        const Neighbours truth = trace_pair(sphere, origin, aim, across, delta, true, eta);
        REQUIRE(truth.ok);
        const RayCone<double> camera{0.0, delta};
        const RayCone<double> inside = camera.refracted(truth.t, 1.0 / radius, 1.0, eta);
        INFO("offset " << offset << ": spread " << truth.spread << " vs " << inside.spread);
        // The rays converge inside (a ball lens): the cone's spread turns negative.
        CHECK(inside.spread < 0);
        CHECK(std::fabs(inside.spread) == Approx(truth.spread).epsilon(0.12));
    }
}

TEMPLATE_TEST_CASE("the integrator carries footprints: a mirror ball widens what the floor sees in it", "[ray_cone]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    // A camera ray hitting a mirror ball and then the floor: the recorded footprint at the floor
    // is the cone reflected by the ball, far wider than the floor seen directly at that distance.
    Scene<T, Object<Sphere<T>, SimpleMaterial<T>>, Object<Plane<T>, SimpleMaterial<T>>> scene;
    LightingProperties<T> mirror;
    mirror.reflectivity = T(0.9);
    scene.add(Object<Sphere<T>, SimpleMaterial<T>>{Sphere<T>({0, 0, 1}, T(1)), SimpleMaterial<T>(mirror), "ball"});
    scene.add(Object<Plane<T>, SimpleMaterial<T>>{Plane<T>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<T>({}), "floor"});
    scene.add(PointLight<T>{{0, -5, 10}, Rgb<T>(T(1))});
    const Camera<T> camera({0, -6, 1.5}, {0, 0, 0.8}, T(0.6), T(1));
    const T spread = pixel_spread(camera.vertical_fov(), 200, 1);
    RayTree<T> tree;
    const Settings settings;  // (the integrator keeps a reference)
    Integrator<decltype(scene), T, RayTree<T>> integrator(scene, settings, tree);
    integrator.trace(camera.ray(T(0.5), T(0.56)), true, spread);
    const auto* root = tree.root();
    INFO(format_text(tree));
    REQUIRE(root->hit);
    REQUIRE(root->hit->object == "ball");
    // At the ball: the camera cone's width there, over √cos of the angle of incidence.
    const auto& at_ball = root->hit->surface;
    const double cos_incidence = std::fabs(double(dot(at_ball.normal, normalize(root->ray.direction))));
    CHECK(double(at_ball.footprint) ==
          Approx(double(spread) * double(at_ball.distance) / std::sqrt(cos_incidence)).epsilon(1e-4));
    REQUIRE(root->children.size() == 1);
    const auto& bounce = *root->children[0];
    REQUIRE(bounce.hit);
    CHECK(bounce.hit->object == "floor");
    const double direct = double(spread) * (double(root->hit->surface.distance) + double(bounce.hit->surface.distance));
    CHECK(double(bounce.hit->surface.footprint) > 3 * direct);  // the convex mirror spread the cone
}

TEMPLATE_TEST_CASE("a footprint reaches the material in the placed shape's own frame", "[ray_cone]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // The same ball twice: a sphere of radius 2, and a unit sphere scaled by 2. The world cone is
    // the same; the scaled one's material, which works in its local frame, sees half the width.
    using Ball = Object<Sphere<T>, SimpleMaterial<T>>;
    using PlacedBall = Object<Transformed<Sphere<T>>, SimpleMaterial<T>>;
    const Camera<T> camera({0, -8, 0}, {0, 0, 0}, T(0.6), T(1));
    const T spread = pixel_spread(camera.vertical_fov(), 200, 1);
    const Settings settings;
    auto footprint_seen = [&](const auto& scene) {
        RayTree<T> tree;
        Integrator<std::remove_cvref_t<decltype(scene)>, T, RayTree<T>> integrator(scene, settings, tree);
        integrator.trace(camera.ray(T(0.52), T(0.47)), true, spread);
        REQUIRE(tree.root()->hit);
        return double(tree.root()->hit->surface.footprint);
    };
    Scene<T, Ball> plain;
    plain.add(Ball{Sphere<T>({0, 0, 0}, T(2)), SimpleMaterial<T>({}), "ball"});
    Scene<T, PlacedBall> placed;
    placed.add(PlacedBall{Transformed<Sphere<T>>(Sphere<T>({0, 0, 0}, T(1)), Transform<T>::scale(T(2))), SimpleMaterial<T>({}), "ball"});
    const double world = footprint_seen(plain);
    CHECK(world > 0);
    CHECK(footprint_seen(placed) == Approx(world / 2).epsilon(1e-4));
}
