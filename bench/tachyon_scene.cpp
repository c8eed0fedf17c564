// Writes the lab-full scene in Tachyon's own scene format (.dat), for the comparison of
// docs/performance.md: `whitted-tachyon-scene lab-full.dat [time] [width height]`, then
// `tachyon lab-full.dat -numthreads 2 -o out.tga` (bench/tachyon.sh times both renderers).
//
// The geometry and the camera come from the very scene whitted renders (examples/scenes), so
// the two stay in step. What Tachyon cannot say is approximated and listed here: it has no cone
// (the finite cone becomes a fan of smoothed triangles, 64 around, and a base disc), no
// refraction (the glass ball is a surface of opacity 0.12), and its marble and wood are its own
// procedural textures (TEXFUNC 3 and 4) in its own colours; reflection is its SPECULAR term.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <stdexcept>
#include <string>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"

namespace {

using namespace whitted;
using T = double;

void texture(std::FILE* f, const LightingProperties<T>& p, double opacity, int texfunc) {
    const double ambient = max_channel(p.ambient) / std::max(1e-9, max_channel(p.diffuse));
    std::fprintf(f, "  TEXTURE AMBIENT %.4f DIFFUSE %.4f SPECULAR %.4f OPACITY %.4f\n", std::min(ambient, 1.0), 0.8,
                 double(p.reflectivity), opacity);
    std::fprintf(f, "    PHONG PLASTIC %.3f PHONG_SIZE %.1f\n", std::min(1.0, max_channel(p.specular)), double(p.shininess));
    const Rgb<T> c = p.diffuse * (1.0 / std::max(1e-9, max_channel(p.diffuse)));
    std::fprintf(f, "    COLOR %.4f %.4f %.4f\n", double(c.r), double(c.g), double(c.b));
    if (texfunc == 0) std::fprintf(f, "    TEXFUNC 0\n");
    else std::fprintf(f, "    TEXFUNC %d CENTER 0 0 0 ROTATE 0 0 0 SCALE 1 1 1\n", texfunc);
}

/// Tachyon's frame is left-handed: every point, normal and direction is written with x negated,
/// so that its picture is ours, not our mirror image.
Vec3<T> mirrored(const Vec3<T>& v) { return {-v.x, v.y, v.z}; }

void vertex(std::FILE* f, const char* tag, const Vec3<T>& world) {
    const Vec3<T> v = mirrored(world);
    std::fprintf(f, " %s %.6f %.6f %.6f", tag, v.x, v.y, v.z);
}

/// The placed finite cone as triangles: the mantle as smoothed triangles (normals of the exact
/// cone), the base as a flat fan.
void cone_mesh(std::FILE* f, const Transformed<FiniteCone<T>>& cone, const LightingProperties<T>& p) {
    constexpr int segments = 64;
    const Transform<T>& xf = cone.to_world();
    const Vec3<T> apex = xf.point_to_world(Vec3<T>{0, 0, 0}), centre = xf.point_to_world(Vec3<T>{0, 0, 1});
    for (int i = 0; i < segments; ++i) {
        const double a0 = 2 * std::numbers::pi * i / segments, a1 = 2 * std::numbers::pi * (i + 1) / segments;
        const Vec3<T> r0{std::cos(a0), std::sin(a0), 1}, r1{std::cos(a1), std::sin(a1), 1};
        const Vec3<T> p0 = xf.point_to_world(r0), p1 = xf.point_to_world(r1);
        const Vec3<T> n0 = cone.normal(p0, 0), n1 = cone.normal(p1, 0);
        std::fprintf(f, "STRI");
        vertex(f, "V0", apex);
        vertex(f, "V1", p0);
        vertex(f, "V2", p1);
        vertex(f, "N0", normalize(n0 + n1));
        vertex(f, "N1", n0);
        vertex(f, "N2", n1);
        std::fprintf(f, "\n");
        texture(f, p, 1.0, 0);
        std::fprintf(f, "TRI");
        vertex(f, "V0", centre);
        vertex(f, "V1", p1);
        vertex(f, "V2", p0);
        std::fprintf(f, "\n");
        texture(f, p, 1.0, 0);
    }
}

}  // namespace

int write_scene(int argc, char** argv) {
    if (argc < 2) {
        std::fprintf(stderr, "usage: whitted-tachyon-scene OUT.dat [time] [width height]\n");
        return 2;
    }
    const double time = argc > 2 ? std::atof(argv[2]) : 0.35;
    const int width = argc > 4 ? std::atoi(argv[3]) : 640, height = argc > 4 ? std::atoi(argv[4]) : 480;
    std::FILE* f = std::fopen(argv[1], "w");
    if (!f) {
        std::perror(argv[1]);
        return 1;
    }
    const auto lab = scenes::lab_scene<T, true>("lab-full", time);
    const auto& s = lab.scene;
    const Vec3<T> eye = mirrored(lab.rig.position());
    const Vec3<T> view = normalize(mirrored(lab.rig.target) - eye);
    const Vec3<T> up = normalize(cross(cross(view, Vec3<T>{0, 0, 1}), view));
    // Tachyon's image plane spans ±0.5/zoom vertically at unit distance (with ASPECTRATIO 1, the
    // width follows the resolution's): seen side by side with whitted's picture, the same frame.
    const double zoom = 0.5 / std::tan(double(lab.rig.vertical_fov) / 2);
    std::fprintf(f, "BEGIN_SCENE\nRESOLUTION %d %d\n", width, height);
    std::fprintf(f, "CAMERA\n  ZOOM %.6f\n  ASPECTRATIO 1.0\n  ANTIALIASING 0\n  RAYDEPTH 5\n", zoom);
    std::fprintf(f, "  CENTER %.6f %.6f %.6f\n  VIEWDIR %.6f %.6f %.6f\n  UPDIR %.6f %.6f %.6f\nEND_CAMERA\n", eye.x, eye.y, eye.z,
                 view.x, view.y, view.z, up.x, up.y, up.z);
    std::fprintf(f, "BACKGROUND %.4f %.4f %.4f\n", s.background.r, s.background.g, s.background.b);
    for (const PointLight<T>& l : s.lights()) {
        const Vec3<T> at = mirrored(l.position);
        std::fprintf(f, "LIGHT CENTER %.6f %.6f %.6f RAD 0.0 COLOR %.4f %.4f %.4f\n", at.x, at.y, at.z, l.color.r, l.color.g,
                     l.color.b);
    }
    const SurfacePoint<T> anywhere{{0, 0, 0}, {0, 0, 0}, {0, 0, 1}};
    s.for_each_type([&]<std::size_t I>() {
        for (const auto& o : s.template objects<I>()) {
            using Shape = std::remove_cvref_t<decltype(o.shape)>;
            const LightingProperties<T> p = o.material.properties(anywhere, MaterialOptions{});
            const bool transparent = max_channel(p.transparency) > 0;
            const int texfunc = o.material.template is<Marble<T>>() ? 3 : o.material.template is<Wood<T>>() ? 4 : 0;
            if constexpr (std::is_same_v<Shape, Plane<T>>) {
                const Vec3<T> n = mirrored(o.shape.unit_normal());
                const Vec3<T> c = mirrored(o.shape.unit_normal() * o.shape.offset());
                std::fprintf(f, "PLANE CENTER %.6f %.6f %.6f NORMAL %.6f %.6f %.6f\n", c.x, c.y, c.z, n.x, n.y, n.z);
                texture(f, p, 1.0, texfunc);
            } else if constexpr (std::is_same_v<Shape, Sphere<T>>) {
                const Vec3<T> c = mirrored(o.shape.center());
                std::fprintf(f, "SPHERE CENTER %.6f %.6f %.6f RAD %.6f\n", c.x, c.y, c.z, o.shape.radius());
                texture(f, p, transparent ? 0.12 : 1.0, texfunc);
            } else if constexpr (std::is_same_v<Shape, Transformed<Sphere<T>>>) {
                const Vec3<T> c = mirrored(o.shape.to_world().point_to_world(Vec3<T>{0, 0, 0}));
                std::fprintf(f, "SPHERE CENTER %.6f %.6f %.6f RAD %.6f\n", c.x, c.y, c.z, o.shape.shape().radius());
                texture(f, p, 1.0, texfunc);
            } else if constexpr (std::is_same_v<Shape, Transformed<FiniteCone<T>>>) {
                cone_mesh(f, o.shape, p);
            } else {  // a run-time CSG tree: lab-full has none
                throw std::runtime_error("whitted-tachyon-scene: no Tachyon form for '" + o.name + "'");
            }
        }
    });
    std::fprintf(f, "END_SCENE\n");
    if (std::fclose(f) != 0) {
        std::perror(argv[1]);
        return 1;
    }
    return 0;
}

int main(int argc, char** argv) {
    try {
        return write_scene(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 1;
    }
}
