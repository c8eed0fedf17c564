// Texture coordinates (shape/texture_coordinates.hpp, MappedSurface) against their definitions:
// a sphere's longitude and latitude, a plane's distances along its tangents, a mesh's corners
// interpolated; the footprint carried onto the map; and the integrator handing them to a
// Textured material (material/textured.hpp) at every hit, in packets as one ray at a time.

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <numbers>

#include <whitted/material/textured.hpp>
#include <whitted/whitted.hpp>

#include "test_main_helpers.hpp"

using namespace whitted;

namespace {

constexpr double pi = std::numbers::pi;

/// A texture whose colour says where it was looked up: u and v (a tenth of them around a half:
/// the floor's run from −5 to 5 in view), and whether a footprint came with them.
class WhereTexture final : public ColourTexture {
public:
    Rgb<float> colour(const TextureCoordinates<double>& at, bool) const override {
        return {float(0.5 + 0.1 * at.u), float(0.5 + 0.1 * at.v), at.du_dx != 0 || at.dv_dx != 0 ? 1.0f : 0.0f};
    }
};

/// Ambient light alone, ambient 1: a pixel's colour is the texture's colour at its hit.
template <class T>
Textured<T> where_material() {
    LightingProperties<T> base;
    base.ambient = Rgb<T>(T(1));
    base.diffuse = Rgb<T>(T(0));
    base.specular = Rgb<T>(T(0));
    return Textured<T>(base, std::make_shared<WhereTexture>());
}

}  // namespace

TEMPLATE_TEST_CASE("a sphere's map is the longitude and latitude of the point, its gradients their rates along the surface",
                   "[texture]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Vec3<double> c{1, -2, 3};
    const double r = 2.5;
    const Sphere<T> sphere{Vec3<T>(c), T(r)};
    const Sphere<double> exact{c, r};
    const auto at = [&](double longitude, double latitude) {
        return c + Vec3<double>{std::cos(latitude) * std::cos(longitude), std::cos(latitude) * std::sin(longitude), std::sin(latitude)} * r;
    };
    const double tolerance = std::is_same_v<T, float> ? 2e-6 : 1e-12;
    for (const double longitude : {-3.0, -1.2, 0.0, 0.7, 2.9}) {
        for (const double latitude : {-1.4, -0.3, 0.0, 0.9, 1.5}) {
            const Vec3<double> p = at(longitude, latitude);
            const MapPoint<T> m = sphere.map_point(Vec3<T>(p));
            CHECK(double(m.u) == Approx(0.5 + longitude / (2 * pi)).margin(tolerance));
            CHECK(double(m.v) == Approx(0.5 + latitude / pi).margin(tolerance));
            // The gradients against central differences of the map along the surface, in double.
            const double h = 1e-5;
            const Vec3<double> east = (at(longitude + h, latitude) - at(longitude - h, latitude)) * (1 / (2 * h));
            const Vec3<double> north = (at(longitude, latitude + h) - at(longitude, latitude - h)) * (1 / (2 * h));
            CHECK(double(dot(Vec3<double>(m.du_dp), east)) == Approx(1 / (2 * pi)).epsilon(1e-4));
            CHECK(double(dot(Vec3<double>(m.dv_dp), north)) == Approx(1 / pi).epsilon(1e-4));
            CHECK(double(dot(Vec3<double>(m.du_dp), north)) == Approx(0).margin(1e-5));
            CHECK(double(dot(Vec3<double>(m.dv_dp), east)) == Approx(0).margin(1e-5));
            CHECK(exact.map_point(p).u == Approx(double(m.u)).margin(tolerance));
        }
    }
    // The poles: every longitude meets there, and the gradients stay finite.
    const MapPoint<T> pole = sphere.map_point(Vec3<T>(c + Vec3<double>{0, 0, r}));
    CHECK(double(pole.v) == Approx(1.0));
    CHECK(is_finite(pole.du_dp));
}

TEMPLATE_TEST_CASE("a footprint on the map: the cone's width across the ray, stretched by 1/cos along its trace on the surface",
                   "[texture]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // The floor z = 0 mapped by u = x, v = y, seen from the south at an elevation.
    const MapPoint<T> m{T(1), T(2), {1, 0, 0}, {0, 1, 0}};
    for (const double elevation : {1.5, 0.6, 0.1, 0.005}) {
        const Vec3<T> view{T(0), T(std::cos(elevation)), T(-std::sin(elevation))};
        const TextureCoordinates<T> c = footprint_on_map(m, Vec3<T>{0, 0, 1}, view, T(0.01));
        CHECK(c.u == m.u);
        CHECK(c.v == m.v);
        // Across the ray (x in the map): the width itself; along it (y): over the sine of the
        // elevation, up to 50 widths at grazing.
        CHECK(std::fabs(double(c.du_dx)) == Approx(0.01).epsilon(1e-5));
        CHECK(double(c.dv_dx) == Approx(0).margin(1e-7));
        CHECK(double(c.du_dy) == Approx(0).margin(1e-7));
        CHECK(std::fabs(double(c.dv_dy)) == Approx(0.01 / std::max(std::sin(elevation), 0.02)).epsilon(1e-4));
    }
    // Head on, a circle; no width, a point.
    const TextureCoordinates<T> head_on = footprint_on_map(m, Vec3<T>{0, 0, 1}, Vec3<T>{0, 0, -1}, T(0.01));
    CHECK(double(head_on.du_dx * head_on.du_dx + head_on.dv_dx * head_on.dv_dx) == Approx(1e-4).epsilon(1e-4));
    CHECK(double(head_on.du_dy * head_on.du_dy + head_on.dv_dy * head_on.dv_dy) == Approx(1e-4).epsilon(1e-4));
    CHECK(footprint_on_map(m, Vec3<T>{0, 0, 1}, normalize(Vec3<T>{1, 1, -1}), T(0)) == TextureCoordinates<T>{m.u, m.v});
}

TEMPLATE_TEST_CASE("a plane's map is the distance along each tangent from its anchor; a placed shape maps in its own frame",
                   "[texture]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Plane<T> floor({0, 0, 1}, {0, 0, 0});
    const Vec3<T> p{T(3.25), T(-1.5), T(0)};
    const MapPoint<T> m = floor.map_point(p);
    CHECK(m.u == floor.local_point(p).x);
    CHECK(m.v == floor.local_point(p).y);
    CHECK(dot(m.du_dp, m.dv_dp) == T(0));

    // A unit sphere scaled by 2 and moved: the inner sphere's map at the point taken back, its
    // gradients halved (a world unit is half an inner one).
    const Transform<T> to_world = Transform<T>::translation({T(5), T(0), T(1)}) * Transform<T>::scale(T(2));
    const Transformed<Sphere<T>> placed(Sphere<T>({0, 0, 0}, T(1)), to_world);
    const Vec3<T> q = to_world.point_to_world(normalize(Vec3<T>{T(0.3), T(-0.8), T(0.5)}));
    const MapPoint<T> outer = placed.map_point(q, 0);
    const MapPoint<T> inner = Sphere<T>({0, 0, 0}, T(1)).map_point(to_world.point_to_local(q));
    CHECK(double(outer.u) == Approx(double(inner.u)).margin(1e-6));
    CHECK(double(outer.v) == Approx(double(inner.v)).margin(1e-6));
    CHECK(double(length(outer.du_dp)) == Approx(double(length(inner.du_dp)) / 2).epsilon(1e-5));
    CHECK(double(length(outer.dv_dp)) == Approx(double(length(inner.dv_dp)) / 2).epsilon(1e-5));
    CHECK(has_texture_coordinates(placed));
    STATIC_REQUIRE(!MappedSurface<Transformed<FiniteCone<T>>>);
}

TEMPLATE_TEST_CASE("a mesh's map interpolates its corners' coordinates; its gradients give their changes along the edges",
                   "[texture][mesh]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    // A triangle in a tilted plane, its corners' coordinates sheared on the map.
    const std::vector<Vec3<float>> corners{{0.5f, 0, 0}, {2, 0.5f, 1}, {0, 2, -0.5f}};
    const std::vector<TriangleMeshData::Uv> uvs{{0.25f, 0.5f}, {0.75f, 0.6f}, {0.3f, 1.0f}};
    auto data = std::make_shared<TriangleMeshData>(corners, std::vector<TriangleMeshData::Triangle>{{0, 1, 2}});
    REQUIRE_FALSE(TriangleMesh<T>(data).has_texture_coordinates());
    data->set_texture_coordinates(uvs);
    const TriangleMesh<T> mesh(data);
    REQUIRE(mesh.has_texture_coordinates());
    const Vec3<double> p0(corners[0]), p1(corners[1]), p2(corners[2]);
    const auto uv = [&](std::size_t corner, std::size_t axis) { return double(uvs[corner][axis]); };
    test::Rng rng(7);
    for (int i = 0; i < 50; ++i) {
        const double a = rng.uniform(0, 1), b = rng.uniform(0, 1 - a);
        const Vec3<double> p = p0 + (p1 - p0) * a + (p2 - p0) * b;
        const MapPoint<T> m = mesh.map_point(Vec3<T>(p), 0);
        CHECK(double(m.u) == Approx(uv(0, 0) + (uv(1, 0) - uv(0, 0)) * a + (uv(2, 0) - uv(0, 0)) * b).margin(1e-6));
        CHECK(double(m.v) == Approx(uv(0, 1) + (uv(1, 1) - uv(0, 1)) * a + (uv(2, 1) - uv(0, 1)) * b).margin(1e-6));
        for (int edge = 1; edge <= 2; ++edge) {
            const Vec3<double> e = (edge == 1 ? p1 : p2) - p0;
            CHECK(double(dot(Vec3<double>(m.du_dp), e)) == Approx(uv(std::size_t(edge), 0) - uv(0, 0)).margin(1e-5));
            CHECK(double(dot(Vec3<double>(m.dv_dp), e)) == Approx(uv(std::size_t(edge), 1) - uv(0, 1)).margin(1e-5));
        }
        const Vec3<double> n = cross(p1 - p0, p2 - p0);
        CHECK(double(dot(Vec3<double>(m.du_dp), n)) == Approx(0).margin(1e-5));  // in the triangle's plane
    }
    // Per-corner coordinates, and a triangle without any.
    auto two = std::make_shared<TriangleMeshData>(std::vector<Vec3<float>>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}},
                                                  std::vector<TriangleMeshData::Triangle>{{0, 1, 2}, {1, 3, 2}});
    two->set_texture_coordinates({{0, 0}, {1, 0}, {0, 1}}, {{0, 1, 2}, {TriangleMeshData::no_uv, 0, 0}});
    const TriangleMesh<T> half_mapped(two);
    CHECK(double(half_mapped.map_point({T(0.5), T(0.25), T(0)}, 0).u) == Approx(0.5));
    CHECK(half_mapped.map_point({T(0.75), T(0.75), T(0)}, 1).u == T(0));
    // What the data refuses, by name.
    CHECK_THROWS_WITH(two->set_texture_coordinates({{0, 0}}), Catch::Contains("1 vertex texture coordinates for 4 vertices"));
    CHECK_THROWS_WITH(two->set_texture_coordinates({{0, 0}}, {{0, 0, 1}, {0, 0, 0}}), Catch::Contains("names texture coordinate 1 of 1"));
    CHECK_THROWS_WITH(two->set_texture_coordinates({{0, std::nanf("")}, {0, 0}, {0, 0}, {0, 0}}), Catch::Contains("texture coordinate 0 is not finite"));
}

TEMPLATE_TEST_CASE("a material that reads texture coordinates is refused on a shape without a map, naming the object",
                   "[texture]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    Scene<T, Object<Transformed<FiniteCone<T>>, Textured<T>>, Object<TriangleMesh<T>, Textured<T>>> scene;
    CHECK_THROWS_WITH(scene.add(Object<Transformed<FiniteCone<T>>, Textured<T>>{Transformed<FiniteCone<T>>(finite_cone<T>(), Transform<T>{}),
                                                                                where_material<T>(), "hat"}),
                      Catch::Contains("object 'hat': its material reads texture coordinates"));
    const TriangleMesh<T> unmapped(std::vector<Vec3<float>>{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, std::vector<TriangleMeshData::Triangle>{{0, 1, 2}});
    CHECK_THROWS_WITH(scene.add(Object<TriangleMesh<T>, Textured<T>>{unmapped, where_material<T>(), "sheet"}),
                      Catch::Contains("object 'sheet'"));
    CHECK(scene.object_count() == 0);
}

TEMPLATE_TEST_CASE("every pixel's material is given the map at its hit, in packets and one ray at a time", "[texture][render]",
                   WHITTED_TEST_SCALARS) {
    using T = TestType;
    using Ball = Object<Sphere<T>, Textured<T>>;
    using Floor = Object<Plane<T>, Textured<T>>;
    Scene<T, Ball, Floor> scene;
    const Sphere<T> ball({0, 0, 1}, T(1));
    const Plane<T> floor({0, 0, 1}, {0, 0, 0});
    scene.add(Ball{ball, where_material<T>(), "ball"});
    scene.add(Floor{floor, where_material<T>(), "floor"});
    const Camera<T> camera({1, -5, 2.5}, {0, 0, 0.6}, T(0.7), T(4.0 / 3.0));
    Settings settings;
    settings.shadows = false;
    settings.reflections = false;
    const int width = 64, height = 48;
    Image image(width, height);
    REQUIRE(render(scene, camera, settings, image));
    int checked = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            // The pixel's centre ray, traced here by hand: which surface, and where.
            const Ray<T> ray = camera.ray((T(x) + T(0.5)) / T(width), (T(y) + T(0.5)) / T(height));
            const ShapeHit<T> on_ball = ball.intersect(ray, infinity<T>()), on_floor = floor.intersect(ray, infinity<T>());
            if (!on_ball.hit() && !on_floor.hit()) continue;
            const bool ball_first = on_ball.hit() && (!on_floor.hit() || on_ball.t < on_floor.t);
            const Vec3<T> p = ray.origin + ray.direction * (ball_first ? on_ball.t : on_floor.t);
            const MapPoint<T> m = ball_first ? ball.map_point(p) : floor.map_point(p);
            if (ball_first && std::fabs(double(m.u) - 0.5) > 0.49) continue;  // the seam: either side is right
            const Rgb<float> c = image.at(x, y);
            INFO("pixel " << x << ", " << y << (ball_first ? " on the ball" : " on the floor"));
            CHECK(double(c.r) == Approx(0.5 + 0.1 * double(m.u)).margin(1e-4));
            CHECK(double(c.g) == Approx(0.5 + 0.1 * double(m.v)).margin(1e-4));
            CHECK(c.b == 1.0f);  // a footprint was carried onto the map
            ++checked;
            // One ray at a time, as the viewer's click traces it: the same colour.
            if ((x + y) % 17 == 0) {
                RayTree<T> tree;
                Integrator<decltype(scene), T, RayTree<T>> integrator(scene, settings, tree);
                integrator.trace(ray, true, pixel_spread(camera.vertical_fov(), height, 1));
                REQUIRE(tree.root()->hit);
                const Rgb<T> ambient = tree.root()->hit->surface.ambient;
                CHECK(double(ambient.r) == Approx(double(c.r)).margin(1e-5));
                CHECK(double(ambient.g) == Approx(double(c.g)).margin(1e-5));
            }
        }
    }
    CHECK(checked > width * height / 2);
}
