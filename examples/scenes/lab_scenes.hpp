#pragma once
// The lab's scenes, defined once for the renderer, the viewer, the tests and the benchmarks.
//
// Each scene is a function of time (the bouncing spheres) returning the scene and the orbit
// rig it is best seen from. `with_lab_scene` looks a scene up by name and hands it, with its
// own static type, to a generic callback.

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <whitted/whitted.hpp>

namespace whitted::scenes {

template <class SceneT>
struct LabScene {
    SceneT scene;
    OrbitRig<typename SceneT::Scalar> rig;
};

struct SceneInfo {
    std::string_view name;
    std::string_view summary;
};

inline const std::vector<SceneInfo>& lab_scene_list() {
    static const std::vector<SceneInfo> list = {
        {"lab-demo", "two reflective spheres bouncing on a glossy floor, one light"},
    };
    return list;
}

/// Height above the floor of a ball bouncing with period `period` and peak height `peak`:
/// free fall between bounces, z = peak·4u(1 − u) for the phase u in [0, 1).
template <class T>
T bounce_height(double time, double period, double peak, double phase) {
    const double u = time / period + phase;
    const double f = u - std::floor(u);
    return T(peak * 4.0 * f * (1.0 - f));
}

template <class T>
using DemoScene = Scene<T, Object<Sphere<T>, SimpleMaterial<T>>, Object<Plane<T>, SimpleMaterial<T>>>;

template <class T>
LightingProperties<T> mirror_ball(Rgb<T> tint) {
    LightingProperties<T> p;
    p.ambient = tint * T(0.05);
    p.diffuse = tint * T(0.25);
    p.specular = Rgb<T>(T(0.8));
    p.shininess = T(120);
    p.reflectivity = T(0.6);
    return p;
}

template <class T>
LabScene<DemoScene<T>> make_lab_demo(double time) {
    using Ball = Object<Sphere<T>, SimpleMaterial<T>>;
    using Floor = Object<Plane<T>, SimpleMaterial<T>>;
    LabScene<DemoScene<T>> lab;
    DemoScene<T>& s = lab.scene;
    s.background = Rgb<T>(T(0.02), T(0.03), T(0.06));
    s.ambient_light = Rgb<T>(T(1));

    const T radius = T(1);
    s.add(Ball{Sphere<T>({T(-1.3), T(0), radius + bounce_height<T>(time, 1.2, 1.5, 0.0)}, radius),
               SimpleMaterial<T>(mirror_ball(Rgb<T>(T(0.9), T(0.25), T(0.2)))), "red ball"});
    s.add(Ball{Sphere<T>({T(1.3), T(0.4), radius + bounce_height<T>(time, 1.2, 1.5, 0.5)}, radius),
               SimpleMaterial<T>(mirror_ball(Rgb<T>(T(0.2), T(0.4), T(0.9)))), "blue ball"});

    LightingProperties<T> floor;
    floor.ambient = Rgb<T>(T(0.08));
    floor.diffuse = Rgb<T>(T(0.6));
    floor.specular = Rgb<T>(T(0.5));
    floor.shininess = T(60);
    floor.reflectivity = T(0.25);
    s.add(Floor{Plane<T>({T(0), T(0), T(1)}, {T(0), T(0), T(0)}), SimpleMaterial<T>(floor), "floor"});

    s.add(PointLight<T>{{T(4), T(-5), T(8)}, Rgb<T>(T(0.9))});

    lab.rig.target = {T(0), T(0), T(1)};
    lab.rig.yaw = T(-1.2);
    lab.rig.pitch = T(0.28);
    lab.rig.distance = T(8);
    lab.rig.vertical_fov = T(0.75);
    return lab;
}

/// Names of all scenes, for --help and error messages.
inline std::string lab_scene_names() {
    std::string names;
    for (const SceneInfo& info : lab_scene_list()) {
        if (!names.empty()) names += ", ";
        names += info.name;
    }
    return names;
}

/// Builds the named scene at `time` and calls f(lab) with it. Throws std::invalid_argument for
/// an unknown name.
template <class T, class F>
decltype(auto) with_lab_scene(std::string_view name, double time, F&& f) {
    if (name == "lab-demo") return f(make_lab_demo<T>(time));
    throw std::invalid_argument("unknown scene '" + std::string(name) + "' (known: " + lab_scene_names() + ")");
}

}  // namespace whitted::scenes
