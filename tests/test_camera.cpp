#include <catch2/catch.hpp>

#include <cmath>

#include <whitted/scene/camera.hpp>

#include "test_scalars.hpp"

using namespace whitted;

TEMPLATE_TEST_CASE("the centre ray looks at the target and rays are unit length", "[camera]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Camera<T> cam({4, -3, 2}, {0, 0, 1}, T(0.8), T(1.5));
    const Ray<T> centre = cam.ray(T(0.5), T(0.5));
    CHECK(dot(centre.direction, normalize(Vec3<T>{0, 0, 1} - Vec3<T>{4, -3, 2})) == Approx(1.0));
    CHECK(length(cam.ray(T(0.1), T(0.9)).direction) == Approx(1.0));
}

TEMPLATE_TEST_CASE("the film spans the vertical field of view and the aspect ratio", "[camera]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const T fov = T(0.9), aspect = T(2);
    const Camera<T> cam({0, -5, 0}, {0, 0, 0}, fov, aspect);
    const T vertical = std::acos(dot(cam.ray(T(0.5), T(0)).direction, cam.ray(T(0.5), T(1)).direction));
    CHECK(vertical == Approx(fov));
    // Horizontal half extent is aspect times the vertical one on the film plane.
    const Vec3<T> right = cam.ray(T(1), T(0.5)).direction;
    const Vec3<T> top = cam.ray(T(0.5), T(0)).direction;
    CHECK(std::tan(std::acos(right.y)) == Approx(aspect * std::tan(std::acos(top.y))));
    // Top of the film is up (+z), the right edge is +x when looking along +y.
    CHECK(top.z > T(0));
    CHECK(right.x > T(0));
}

TEMPLATE_TEST_CASE("the orbit rig keeps its distance and clamps its pitch", "[camera]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    OrbitRig<T> rig;
    rig.target = {1, 2, 3};
    rig.distance = 7;
    rig.orbit(T(0.4), T(10));
    CHECK(rig.pitch == OrbitRig<T>::max_pitch);
    CHECK(length(rig.position() - rig.target) == Approx(7.0));
    rig.zoom(T(0.5));
    CHECK(length(rig.position() - rig.target) == Approx(3.5));
    const Camera<T> cam = rig.camera(T(1));
    CHECK(dot(cam.forward(), normalize(rig.target - rig.position())) == Approx(1.0));
}

TEST_CASE("a degenerate camera is rejected", "[camera]") {
    CHECK_THROWS_WITH(Camera<double>({0, 0, 0}, {0, 0, 0}, 0.8, 1.0), Catch::Contains("position equals target"));
    CHECK_THROWS_WITH(Camera<double>({0, 0, 1}, {0, 0, 0}, 0.0, 1.0), Catch::Contains("field of view"));
    CHECK_THROWS_WITH(Camera<double>({0, 0, 1}, {0, 0, 0}, 0.8, -1.0), Catch::Contains("aspect"));
}

TEST_CASE("a camera looking straight down still has a valid frame", "[camera]") {
    const Camera<double> cam({0, 0, 5}, {0, 0, 0}, 0.8, 1.0);
    const Ray<double> corner = cam.ray(0.0, 0.0);
    CHECK(std::isfinite(corner.direction.x));
    CHECK(corner.direction.z < 0);
}
