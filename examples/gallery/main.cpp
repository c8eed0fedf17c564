// whitted-gallery: renders the pictures in docs/ (run: whitted-gallery docs/images).

#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include <whitted/io/image_io.hpp>
#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"

namespace {
using namespace whitted;
namespace fs = std::filesystem;
using T = double;

constexpr int width = 320, height = 240;

template <class SceneT>
void shoot(const SceneT& scene, const OrbitRig<T>& rig, const fs::path& path, Settings settings = {}) {
    Image image(width, height);
    render(scene, rig.camera(T(width) / T(height)), settings, image);
    write_image(image, path);
    std::printf("wrote %s\n", path.string().c_str());
}

/// A lone wood ball on the marble floor, with the given ring parameters and orientation.
void wood_pictures(const fs::path& dir) {
    using WoodScene = Scene<T, scenes::MarbleFloor<T>, scenes::WoodBall<T>>;
    auto make = [](const WoodParameters<T>& params, const Transform<T>& orientation) {
        WoodScene s;
        scenes::add_lab_room(s);
        s.add(scenes::WoodBall<T>{Transformed<Sphere<T>>(Sphere<T>({}, T(1)), Transform<T>::translation({0, 0, 1}) * orientation),
                                  scenes::lab_wood<T>(params), "wood ball"});
        return s;
    };
    OrbitRig<T> rig;
    rig.target = {0, 0, 1};
    rig.distance = 4.2;
    rig.pitch = 0.35;
    rig.yaw = -1.2;
    rig.vertical_fov = 0.75;
    const Transform<T> tilted = Transform<T>::rotation({1, 0.3, 0}, 1.1);
    int view = 0;
    for (double yaw : {-1.2, 0.4, 2.0}) {
        rig.yaw = yaw;
        shoot(make(WoodParameters<T>{}, tilted), rig, dir / ("wood-view-" + std::to_string(view++) + ".png"));
    }
    rig.yaw = -1.2;
    for (auto [name, c] : {std::pair{"small", 3.0}, {"default", 10.0}, {"large", 30.0}}) {
        WoodParameters<T> params;
        params.ring_constant = c;
        shoot(make(params, tilted), rig, dir / (std::string("wood-c-") + name + ".png"));
    }
    // Looking down the growth axis: the rings are circles, narrower towards the pith.
    WoodParameters<T> clean;
    clean.grain_amplitude = 0;
    rig.pitch = 1.45;
    shoot(make(clean, Transform<T>{}), rig, dir / "wood-top-no-grain.png");
    shoot(make(WoodParameters<T>{}, Transform<T>{}), rig, dir / "wood-top.png");
}

void marble_picture(const fs::path& dir) {
    using FloorScene = Scene<T, scenes::MarbleFloor<T>>;
    FloorScene s;
    scenes::add_lab_room(s);
    OrbitRig<T> rig;
    rig.target = {0, 0, 0};
    rig.distance = 9;
    rig.pitch = 1.2;
    rig.yaw = -1.2;
    shoot(s, rig, dir / "marble-floor.png");
    for (int octaves : {1, 8}) {
        Settings settings;
        settings.material.noise_octaves = octaves;
        shoot(s, rig, dir / ("marble-octaves-" + std::to_string(octaves) + ".png"), settings);
    }
}

/// Raw 3-D noise on a 16 × 12 window at distance `offset` from the origin, in scalar type U.
template <class U>
void noise_picture(double offset, const fs::path& path) {
    const PerlinNoise<U> noise(1);
    Image image(width, height);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const U px = U(offset) + U(x) * U(16.0 / width);
            const U py = U(y) * U(12.0 / height);
            const float v = float(0.5 + 0.5 * double(noise(px, py, U(0.5))));
            image.at(x, y) = Rgb<float>(v * v * v);  // roughly perceptual grey after sRGB
        }
    write_image(image, path);
    std::printf("wrote %s\n", path.string().c_str());
}

/// Nested media, a glass cone, and the Fresnel models side by side.
void refraction_pictures(const fs::path& dir) {
    using GlassBall = Object<Sphere<T>, GlassMaterial<T>>;
    using GlassCone = Object<Transformed<FiniteCone<T>>, GlassMaterial<T>>;
    using RefractionScene = Scene<T, scenes::MarbleFloor<T>, scenes::WoodBall<T>, GlassBall, GlassCone>;
    OrbitRig<T> rig;
    rig.target = {0, 0, 1};
    rig.distance = 5.5;
    rig.pitch = 0.3;
    rig.yaw = -1.4;
    rig.vertical_fov = 0.75;
    auto room = [] {
        RefractionScene s;
        scenes::add_lab_room(s);
        // A wood ball behind the glass, so the bending shows.
        s.add(scenes::WoodBall<T>{Transformed<Sphere<T>>(Sphere<T>({}, T(0.8)), Transform<T>::translation({-0.3, 2.2, 0.8})),
                                  scenes::lab_wood<T>(), "wood ball"});
        return s;
    };
    {
        RefractionScene s = room();
        LightingProperties<T> water = scenes::clear_glass<T>(T(1.33));
        water.transparency = Rgb<T>(T(0.85), T(0.92), T(0.97));
        water.reflectivity = T(0.03);  // with the bluest channel's 0.97: all the light, none made
        s.add(GlassBall{Sphere<T>({0, 0, 1}, 1), GlassMaterial<T>(water), "water ball"});
        s.add(GlassBall{Sphere<T>({0, 0, 1}, T(0.45)), GlassMaterial<T>(scenes::clear_glass<T>(T(1.5))), "glass core"});
        shoot(s, rig, dir / "refraction-nested.png");
    }
    {
        RefractionScene s = room();
        // Lifted a little: a base coplanar with the floor makes the two surfaces fight.
        s.add(GlassCone{scenes::standing_cone<T>({0, 0, T(0.03)}, T(1.6)), GlassMaterial<T>(scenes::clear_glass<T>()), "glass cone"});
        shoot(s, rig, dir / "refraction-cone.png");
    }
    {
        RefractionScene s = room();
        s.add(GlassBall{Sphere<T>({0, 0, 1}, 1), GlassMaterial<T>(scenes::clear_glass<T>()), "glass ball"});
        for (FresnelModel model : {FresnelModel::none, FresnelModel::schlick, FresnelModel::exact}) {
            Settings settings;
            settings.fresnel = model;
            settings.max_depth = 8;
            shoot(s, rig, dir / ("refraction-fresnel-" + std::string(to_string(model)) + ".png"), settings);
        }
    }
}

/// Two reflective balls on a reflective floor, moved `distance` away from the world origin (the
/// camera with them), rendered in scalar type U: how far from the origin float keeps its shape.
template <class U>
Image far_from_origin(double distance, RayOffset offset, const fs::path& path) {
    using Ball = Object<Sphere<U>, SimpleMaterial<U>>;
    using Ground = Object<Plane<U>, SimpleMaterial<U>>;
    const Vec3<U> shift{U(distance), U(distance * 0.5), U(0)};
    Scene<U, Ball, Ground> s;
    LightingProperties<U> shiny;
    shiny.diffuse = Rgb<U>(U(0.6), U(0.3), U(0.2));
    shiny.reflectivity = U(0.5);
    LightingProperties<U> floor;
    floor.reflectivity = U(0.3);
    s.add(Ball{Sphere<U>(shift + Vec3<U>{0, 0, 1}, U(1)), SimpleMaterial<U>(shiny), "a"});
    s.add(Ball{Sphere<U>(shift + Vec3<U>{U(2.2), U(0.5), U(0.8)}, U(0.8)), SimpleMaterial<U>(shiny), "b"});
    s.add(Ground{Plane<U>({0, 0, 1}, shift), SimpleMaterial<U>(floor), "floor"});
    s.add(PointLight<U>{shift + Vec3<U>{3, -4, 6}});
    Settings settings;
    settings.ray_offset = offset;
    Image image(width, height);
    render(s, Camera<U>(shift + Vec3<U>{4, -6, 3}, shift + Vec3<U>{1, 0, 1}, U(0.7), U(width) / U(height)), settings, image);
    write_image(image, path);
    std::printf("wrote %s\n", path.string().c_str());
    return image;
}

void accuracy_pictures(const fs::path& dir) {
    const Image reference = far_from_origin<double>(0, RayOffset::error_bound, dir / "far-double-0.png");
    std::printf("distance, float error-bound max diff, float fixed max diff, double max diff (against double at the origin)\n");
    for (double distance : {1e2, 1e3, 1e4, 1e5}) {
        const std::string tag = std::to_string(int(std::lround(std::log10(distance))));
        const Image fe = far_from_origin<float>(distance, RayOffset::error_bound, dir / ("far-float-1e" + tag + ".png"));
        const Image ff = far_from_origin<float>(distance, RayOffset::fixed_epsilon, dir / ("far-float-fixed-1e" + tag + ".png"));
        const Image de = far_from_origin<double>(distance, RayOffset::error_bound, dir / ("far-double-1e" + tag + ".png"));
        auto diff = [&](const Image& a) {
            double worst = 0, sum = 0;
            for (std::size_t i = 0; i < a.pixels().size(); ++i) {
                const Rgb<float> x = a.pixels()[i], y = reference.pixels()[i];
                const double d = std::max({std::fabs(double(x.r - y.r)), std::fabs(double(x.g - y.g)), std::fabs(double(x.b - y.b))});
                worst = std::max(worst, d);
                sum += d > 0.02 ? 1 : 0;
            }
            return std::pair{worst, sum / double(a.pixels().size())};
        };
        const auto [fe_max, fe_frac] = diff(fe);
        const auto [ff_max, ff_frac] = diff(ff);
        const auto [de_max, de_frac] = diff(de);
        std::printf("1e%s: float error-bound %.4f (%.2f%% pixels off by > 0.02), float fixed %.4f (%.2f%%), double %.6f (%.2f%%)\n",
                    tag.c_str(), fe_max, 100 * fe_frac, ff_max, 100 * ff_frac, de_max, 100 * de_frac);
    }
}

/// Fraction of pixels of `a` that differ from `b` by more than 0.02 in some channel.
double fraction_off(const Image& a, const Image& b) {
    std::size_t off = 0;
    for (std::size_t i = 0; i < a.pixels().size(); ++i) {
        const Rgb<float> x = a.pixels()[i], y = b.pixels()[i];
        off += std::max({std::fabs(x.r - y.r), std::fabs(x.g - y.g), std::fabs(x.b - y.b)}) > 0.02f;
    }
    return double(off) / double(a.pixels().size());
}

/// Each lab scene moved 1e2 … 1e5 from the world origin, float against double at the same place.
void lab_scenes_far_from_origin(const fs::path& dir) {
    std::printf("scene, distance: pixels of float off double by > 0.02\n");
    auto sweep = [&](std::string_view name, auto make_float, auto make_double) {
        for (double distance : {0.0, 1e2, 1e3, 1e4, 1e5}) {
            const Vec3<double> origin{distance, distance * 0.5, 0};
            auto render_at = [&](auto lab) {
                using U = typename decltype(lab.scene)::Scalar;
                Image image(width, height);
                render(lab.scene, lab.rig.camera(U(width) / U(height)), Settings{}, image);
                return image;
            };
            const Image f = render_at(make_float(Vec3<float>(origin)));
            const Image d = render_at(make_double(origin));
            std::printf("%.*s, %g: %.2f %%\n", int(name.size()), name.data(), distance, 100 * fraction_off(f, d));
            if (name == scenes::LabDemoEntry::name && distance >= 1e3) {
                const std::string tag = std::to_string(int(std::lround(std::log10(distance))));
                write_image(f, dir / ("far-lab-demo-float-1e" + tag + ".png"));
            }
        }
    };
    scenes::for_each_fixed_scene([&](auto entry) {
        using Entry = decltype(entry);
        sweep(Entry::name, [](Vec3<float> o) { return Entry::template build<float>(0.2, o); },
              [](Vec3<double> o) { return Entry::template build<double>(0.2, o); });
    });
}

template <class SceneT>
void scene_picture(const scenes::LabScene<SceneT>& lab, const fs::path& path) {
    shoot(lab.scene, lab.rig, path);
}

}  // namespace

int main(int argc, char** argv) {
    try {
        if (argc != 2) {
            std::fprintf(stderr, "usage: whitted-gallery OUT_DIR\n");
            return 2;
        }
        const fs::path dir = argv[1];
        fs::create_directories(dir);
        wood_pictures(dir);
        marble_picture(dir);
        for (double offset : {0.0, 1e4, 1e6, 1e7}) {
            const std::string tag = offset == 0 ? "0" : std::to_string(int(std::log10(offset)));
            noise_picture<float>(offset, dir / ("noise-float-1e" + tag + ".png"));
            noise_picture<double>(offset, dir / ("noise-double-1e" + tag + ".png"));
        }
        refraction_pictures(dir);
        accuracy_pictures(dir);
        lab_scenes_far_from_origin(dir);
        scenes::for_each_fixed_scene([&](auto entry) {
            scene_picture(decltype(entry)::template build<T>(0.2), dir / (std::string(entry.name) + ".png"));
        });
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "whitted-gallery: %s\n", e.what());
        return 1;
    }
}
