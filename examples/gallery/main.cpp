// whitted-gallery: renders the pictures in docs/ (run: whitted-gallery docs/images).

#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <numbers>
#include <string_view>
#include <variant>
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

/// The material `name` of the built-in scene `scene`.
MaterialDescription lab_material(std::string_view scene, std::string_view name) {
    const auto d = scenes::lab_description(scene);
    return d->materials[d->material_index(name)];
}

/// Adds an object of `shape` in `material` (appended to the scene's materials).
void add(SceneDescription& d, std::string name, ShapeDescription shape, MaterialDescription material) {
    d.objects.push_back({std::move(name), std::move(shape), d.materials.size(), {}});
    d.materials.push_back(std::move(material));
}

ShapeDescription sphere(Vec3<double> centre, double radius) {
    ShapeDescription s;
    s.kind = ShapeDescription::Kind::sphere;
    s.centre = centre;
    s.radius = radius;
    return s;
}

ShapeDescription placed(ShapeDescription child, const TransformDescription& transform) {
    ShapeDescription s;
    s.kind = ShapeDescription::Kind::transform;
    s.transform = transform;
    s.children.push_back(std::move(child));
    return s;
}

template <class Edit>
MaterialDescription edited_wood(Edit edit) {
    MaterialDescription wood = lab_material("lab-demo", "wood");
    edit(std::get<WoodDescription>(wood.model).parameters);
    return wood;
}

void shoot(const SceneDescription& d, const OrbitRig<T>& rig, const fs::path& path, Settings settings = {}) {
    with_described_scene<T>(d, 0.0, [&](const auto& scene) { shoot(scene, rig, path, settings); });
}

/// A lone wood ball on the marble floor, with the given ring parameters and orientation.
void wood_pictures(const fs::path& dir) {
    auto make = [](const MaterialDescription& wood, const TransformDescription& orientation) {
        SceneDescription d = *scenes::lab_room();
        TransformDescription place = orientation;
        place.translate = {0, 0, 1};
        add(d, "wood ball", placed(sphere({}, 1), place), wood);
        return d;
    };
    OrbitRig<T> rig;
    rig.target = {0, 0, 1};
    rig.distance = 4.2;
    rig.pitch = 0.35;
    rig.yaw = -1.2;
    rig.vertical_fov = 0.75;
    const MaterialDescription wood = lab_material("lab-demo", "wood");
    TransformDescription tilted;
    tilted.rotation_axis = {1, 0.3, 0};
    tilted.rotation_angle = 1.1;
    int view = 0;
    for (double yaw : {-1.2, 0.4, 2.0}) {
        rig.yaw = yaw;
        shoot(make(wood, tilted), rig, dir / ("wood-view-" + std::to_string(view++) + ".png"));
    }
    rig.yaw = -1.2;
    for (auto [name, c] : {std::pair{"small", 3.0}, {"default", 10.0}, {"large", 30.0}}) {
        shoot(make(edited_wood([c = c](WoodParameters<double>& p) { p.ring_constant = c; }), tilted), rig,
              dir / (std::string("wood-c-") + name + ".png"));
    }
    // Looking down the growth axis: the rings are circles, narrower towards the pith.
    rig.pitch = 1.45;
    shoot(make(edited_wood([](WoodParameters<double>& p) { p.grain_amplitude = 0; }), {}), rig, dir / "wood-top-no-grain.png");
    shoot(make(wood, {}), rig, dir / "wood-top.png");
}

void marble_picture(const fs::path& dir) {
    const SceneDescription& room = *scenes::lab_room();
    OrbitRig<T> rig;
    rig.target = {0, 0, 0};
    rig.distance = 9;
    rig.pitch = 1.2;
    rig.yaw = -1.2;
    shoot(room, rig, dir / "marble-floor.png");
    for (int octaves : {1, 8}) {
        Settings settings;
        settings.material.noise_octaves = octaves;
        shoot(room, rig, dir / ("marble-octaves-" + std::to_string(octaves) + ".png"), settings);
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
    OrbitRig<T> rig;
    rig.target = {0, 0, 1};
    rig.distance = 5.5;
    rig.pitch = 0.3;
    rig.yaw = -1.4;
    rig.vertical_fov = 0.75;
    const MaterialDescription glass = lab_material("lab-glass", "clear glass");
    auto room = [] {
        SceneDescription d = *scenes::lab_room();
        // A wood ball behind the glass, so the bending shows.
        add(d, "wood ball", sphere({-0.3, 2.2, 0.8}, 0.8), lab_material("lab-demo", "wood"));
        return d;
    };
    {
        SceneDescription d = room();
        MaterialDescription water = glass;
        auto& p = std::get<LightingProperties<double>>(water.model);
        p.index_of_refraction = 1.33;
        p.transparency = {0.85, 0.92, 0.97};
        p.reflectivity = 0.03;  // with the bluest channel's 0.97: all the light, none made
        add(d, "water ball", sphere({0, 0, 1}, 1), water);
        add(d, "glass core", sphere({0, 0, 1}, 0.45), glass);
        shoot(d, rig, dir / "refraction-nested.png");
    }
    {
        SceneDescription d = room();
        // The finite cone of height 1.6 standing on its base, lifted a little: a base coplanar
        // with the floor makes the two surfaces fight.
        ShapeDescription cone;
        cone.kind = ShapeDescription::Kind::finite_cone;
        TransformDescription stand;
        stand.translate = {0, 0, 0.03 + 1.6};
        stand.rotation_axis = {1, 0, 0};
        stand.rotation_angle = std::numbers::pi;
        stand.scale = Vec3<double>(1.6);
        add(d, "glass cone", placed(cone, stand), glass);
        shoot(d, rig, dir / "refraction-cone.png");
    }
    {
        SceneDescription d = room();
        add(d, "glass ball", sphere({0, 0, 1}, 1), glass);
        for (FresnelModel model : {FresnelModel::none, FresnelModel::schlick, FresnelModel::exact}) {
            Settings settings;
            settings.fresnel = model;
            settings.max_depth = 8;
            shoot(d, rig, dir / ("refraction-fresnel-" + std::string(to_string(model)) + ".png"), settings);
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
    for (const std::string_view name : scenes::fixed_scene_names()) {
        for (double distance : {0.0, 1e2, 1e3, 1e4, 1e5}) {
            const auto moved = std::make_shared<const SceneDescription>(
                translated(*scenes::lab_description(name), Vec3<double>{distance, distance * 0.5, 0}));
            auto render_in = [&]<class U>() {
                return scenes::with_described_scene_builder<U>(moved, [&](auto build) {
                    const auto lab = build(0.2);
                    Image image(width, height);
                    render(lab.scene, lab.rig.camera(U(width) / U(height)), Settings{}, image);
                    return image;
                });
            };
            const Image f = render_in.template operator()<float>();
            const Image d = render_in.template operator()<double>();
            std::printf("%.*s, %g: %.2f %%\n", int(name.size()), name.data(), distance, 100 * fraction_off(f, d));
            if (name == "lab-demo" && distance >= 1e3) {
                const std::string tag = std::to_string(int(std::lround(std::log10(distance))));
                write_image(f, dir / ("far-lab-demo-float-1e" + tag + ".png"));
            }
        }
    }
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
        for (const std::string_view name : scenes::fixed_scene_names())
            scenes::with_fixed_lab_scene<T>(name, 0.2, [&](const auto& lab) { shoot(lab.scene, lab.rig, dir / (std::string(name) + ".png")); });
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "whitted-gallery: %s\n", e.what());
        return 1;
    }
}
