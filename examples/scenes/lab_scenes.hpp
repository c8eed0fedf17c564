#pragma once
// The lab's scenes, defined once for the renderer, the viewer, the tests and the benchmarks.
//
// Each scene is a function of time (the bouncing spheres) returning the scene and the orbit
// rig it is best seen from. `with_lab_scene` looks a scene up by name and hands it, with its
// own static type, to a generic callback.

#include <charconv>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include <whitted/whitted.hpp>

namespace whitted::scenes {

template <class SceneT>
struct LabScene {
    using T = typename SceneT::Scalar;
    SceneT scene;
    OrbitRig<T> rig;
    Vec3<T> origin{};
    /// Moves what moves in the scene to `time`, in place: nothing is allocated, so the viewer
    /// animates without touching the heap. Null for a still scene.
    void (*animate)(SceneT& scene, double time, const Vec3<T>& origin) = nullptr;

    bool animated() const { return animate != nullptr; }
    void set_time(double time) {
        if (animate) animate(scene, time, origin);
    }
};

/// Height above the floor of a ball bouncing with period `period` and peak height `peak`:
/// free fall between bounces, z = peak·4u(1 − u) for the phase u in [0, 1).
template <class T>
T bounce_height(double time, double period, double peak, double phase) {
    const double u = time / period + phase;
    const double f = u - std::floor(u);
    return T(peak * 4.0 * f * (1.0 - f));
}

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

/// The glossy marble floor: white stone with grey-blue veins, lightly reflective.
template <class T>
Marble<T> lab_marble() {
    LightingProperties<T> stone;
    stone.ambient = Rgb<T>(T(0.09), T(0.09), T(0.085));
    stone.diffuse = Rgb<T>(T(0.78), T(0.77), T(0.74));
    stone.specular = Rgb<T>(T(0.6));
    stone.shininess = T(90);
    stone.reflectivity = T(0.2);
    LightingProperties<T> grey = stone;
    grey.ambient = Rgb<T>(T(0.05), T(0.055), T(0.06));
    grey.diffuse = Rgb<T>(T(0.42), T(0.45), T(0.5));
    LightingProperties<T> vein = stone;
    vein.ambient = Rgb<T>(T(0.015), T(0.015), T(0.02));
    vein.diffuse = Rgb<T>(T(0.1), T(0.11), T(0.14));
    using Knot = typename PiecewiseLinearMap<T>::Knot;
    MarbleField<T> field;
    field.direction = normalize(Vec3<T>{T(1), T(0.35), T(0)});
    return Marble<T>(field, PiecewiseLinearMap<T>({Knot{T(0), stone}, Knot{T(0.6), stone}, Knot{T(0.85), grey},
                                                    Knot{T(1), vein}}));
}

/// Dark early wood and light late wood. Both are mostly diffuse, as unvarnished wood is; the
/// light wood is a little glossier (denser, smoother cell walls), the dark wood nearly matte.
template <class T>
Wood<T> lab_wood(const WoodParameters<T>& params = {}) {
    LightingProperties<T> dark;
    dark.ambient = Rgb<T>(T(0.035), T(0.018), T(0.008));
    dark.diffuse = Rgb<T>(T(0.33), T(0.16), T(0.06));
    dark.specular = Rgb<T>(T(0.08));
    dark.shininess = T(10);
    LightingProperties<T> light;
    light.ambient = Rgb<T>(T(0.08), T(0.055), T(0.03));
    light.diffuse = Rgb<T>(T(0.82), T(0.58), T(0.33));
    light.specular = Rgb<T>(T(0.22));
    light.shininess = T(30);
    return Wood<T>(dark, light, params);
}

template <class T>
using MirrorBall = Object<Sphere<T>, SimpleMaterial<T>>;
template <class T>
using MarbleFloor = Object<Plane<T>, Marble<T>>;
template <class T>
using WoodBall = Object<Transformed<Sphere<T>>, Wood<T>>;
template <class T>
using ConeObject = Object<Transformed<FiniteCone<T>>, SimpleMaterial<T>>;
template <class T>
using LensObject = Object<Intersection<Sphere<T>, Sphere<T>>, SimpleMaterial<T>>;
template <class T>
using BittenObject = Object<Difference<Sphere<T>, Sphere<T>>, SimpleMaterial<T>>;

template <class T>
using GlassBall = Object<Sphere<T>, GlassMaterial<T>>;

/// Mirror balls take their material type as a parameter, so that a benchmark can build the same
/// opaque scene with a transmissive material type and measure the cost of the refraction path.
template <class T, class BallMaterial = SimpleMaterial<T>>
using DemoScene = Scene<T, Object<Sphere<T>, BallMaterial>, MarbleFloor<T>, WoodBall<T>>;
template <class T>
using GlassScene = Scene<T, MirrorBall<T>, MarbleFloor<T>, WoodBall<T>, GlassBall<T>>;
template <class T>
using ConeScene = Scene<T, MarbleFloor<T>, ConeObject<T>>;
template <class T>
using FullScene = Scene<T, MirrorBall<T>, MarbleFloor<T>, WoodBall<T>, ConeObject<T>, GlassBall<T>>;
template <class T>
using CsgScene = Scene<T, MarbleFloor<T>, ConeObject<T>, LensObject<T>, BittenObject<T>>;

/// Floor, light and background common to every lab scene. Every lab scene takes an `origin`
/// that moves all of it (to measure what distance from the world origin does to precision).
template <class SceneT>
void add_lab_room(SceneT& s, const Vec3<typename SceneT::Scalar>& origin = {}) {
    using T = typename SceneT::Scalar;
    s.background = Rgb<T>(T(0.02), T(0.03), T(0.06));
    s.ambient_light = Rgb<T>(T(1));
    s.add(MarbleFloor<T>{Plane<T>({T(0), T(0), T(1)}, origin), lab_marble<T>(), "marble floor"});
    s.add(PointLight<T>{origin + Vec3<T>{T(4), T(-5), T(8)}, Rgb<T>(T(0.9))});
}

/// The two mirror balls at `time`: bouncing out of phase.
template <class T>
Sphere<T> demo_ball(int which, double time, const Vec3<T>& origin) {
    const T radius = T(1);
    if (which == 0) return Sphere<T>(origin + Vec3<T>{T(-1.4), T(0), radius + bounce_height<T>(time, 1.2, 1.5, 0.0)}, radius);
    return Sphere<T>(origin + Vec3<T>{T(1.4), T(0.4), radius + bounce_height<T>(time, 1.2, 1.5, 0.5)}, radius);
}

/// Moves the mirror balls added by add_demo_objects (the first two of their type) to `time`.
template <class SceneT, class BallMaterial = SimpleMaterial<typename SceneT::Scalar>>
void animate_demo_objects(SceneT& s, double time, const Vec3<typename SceneT::Scalar>& origin) {
    using T = typename SceneT::Scalar;
    using Ball = Object<Sphere<T>, BallMaterial>;
    for (int which = 0; which < 2; ++which) s.template object<Ball>(std::size_t(which)).shape = demo_ball<T>(which, time, origin);
}

/// The two mirror balls bouncing out of phase, and the wood ball resting behind them.
template <class SceneT, class BallMaterial = SimpleMaterial<typename SceneT::Scalar>>
void add_demo_objects(SceneT& s, double time, const Vec3<typename SceneT::Scalar>& origin = {}) {
    using T = typename SceneT::Scalar;
    using Ball = Object<Sphere<T>, BallMaterial>;
    s.add(Ball{demo_ball<T>(0, time, origin), BallMaterial(mirror_ball(Rgb<T>(T(0.9), T(0.25), T(0.2)))), "red ball"});
    s.add(Ball{demo_ball<T>(1, time, origin), BallMaterial(mirror_ball(Rgb<T>(T(0.2), T(0.4), T(0.9)))), "blue ball"});
    // The growth axis is tilted so that the rings show.
    const Transform<T> wood_place = Transform<T>::translation(origin + Vec3<T>{T(3.4), T(2.4), T(0.9)}) *
                                    Transform<T>::rotation({T(1), T(0.3), T(0)}, T(1.1));
    s.add(WoodBall<T>{Transformed<Sphere<T>>(Sphere<T>({}, T(0.9)), wood_place), lab_wood<T>(), "wood ball"});
}

/// The lab's finite cone of height 1, scaled by `size`, standing on its base with the apex up.
template <class T>
Transformed<FiniteCone<T>> standing_cone(const Vec3<T>& base_centre, T size) {
    const Transform<T> place = Transform<T>::translation(base_centre + Vec3<T>{T(0), T(0), size}) *
                               Transform<T>::rotation({T(1), T(0), T(0)}, std::numbers::pi_v<T>) *
                               Transform<T>::scale(size);
    return Transformed<FiniteCone<T>>(finite_cone<T>(T(1)), place);
}

template <class T>
LightingProperties<T> glazed(Rgb<T> colour, T reflectivity) {
    LightingProperties<T> p;
    p.ambient = colour * T(0.08);
    p.diffuse = colour * T(0.8);
    p.specular = Rgb<T>(T(0.5));
    p.shininess = T(60);
    p.reflectivity = reflectivity;
    return p;
}

template <class T>
void default_rig(OrbitRig<T>& rig, const Vec3<T>& origin = {}) {
    rig.target = origin + Vec3<T>{T(0), T(0.6), T(1)};
    rig.yaw = T(-1.2);
    rig.pitch = T(0.3);
    rig.distance = T(9);
    rig.vertical_fov = T(0.75);
}

template <class T, class BallMaterial = SimpleMaterial<T>>
LabScene<DemoScene<T, BallMaterial>> make_lab_demo(double time, const Vec3<T>& origin = {}) {
    LabScene<DemoScene<T, BallMaterial>> lab;
    lab.origin = origin;
    lab.animate = animate_demo_objects<DemoScene<T, BallMaterial>, BallMaterial>;
    add_lab_room(lab.scene, origin);
    add_demo_objects<DemoScene<T, BallMaterial>, BallMaterial>(lab.scene, time, origin);
    default_rig(lab.rig, origin);
    return lab;
}

/// Clear glass with a faint green tint (as soda-lime glass is), index 1.5; a small mirror
/// term and a sharp highlight, almost no diffuse.
template <class T>
LightingProperties<T> clear_glass(T ior = T(1.5)) {
    LightingProperties<T> p;
    p.ambient = Rgb<T>(T(0));
    p.diffuse = Rgb<T>(T(0.02));
    p.specular = Rgb<T>(T(0.9));
    p.shininess = T(300);
    p.reflectivity = T(0.06);  // with the greenest channel's 0.94: all the light, none made
    p.transparency = Rgb<T>(T(0.88), T(0.94), T(0.9));
    p.index_of_refraction = ior;
    return p;
}

template <class SceneT>
void add_glass_ball(SceneT& s, const Vec3<typename SceneT::Scalar>& origin = {}) {
    using T = typename SceneT::Scalar;
    s.add(GlassBall<T>{Sphere<T>(origin + Vec3<T>{T(0.6), T(-2.2), T(0.8)}, T(0.8)), GlassMaterial<T>(clear_glass<T>()), "glass ball"});
}

/// The lab's Figure 4: lab-demo with a transparent, refractive ball in front of the others.
template <class T>
LabScene<GlassScene<T>> make_lab_glass(double time, const Vec3<T>& origin = {}) {
    LabScene<GlassScene<T>> lab;
    lab.origin = origin;
    lab.animate = animate_demo_objects<GlassScene<T>>;
    add_lab_room(lab.scene, origin);
    add_demo_objects(lab.scene, time, origin);
    add_glass_ball(lab.scene, origin);
    default_rig(lab.rig, origin);
    return lab;
}

template <class T>
LabScene<ConeScene<T>> make_lab_cone(double, const Vec3<T>& origin = {}) {
    LabScene<ConeScene<T>> lab;
    add_lab_room(lab.scene, origin);
    lab.scene.add(ConeObject<T>{standing_cone<T>(origin, T(1.6)),
                                SimpleMaterial<T>(glazed(Rgb<T>(T(0.95), T(0.55), T(0.15)), T(0.15))), "finite cone"});
    lab.rig.target = origin + Vec3<T>{T(0), T(0), T(0.8)};
    lab.rig.yaw = T(-1.2);
    lab.rig.pitch = T(0.35);
    lab.rig.distance = T(6);
    lab.rig.vertical_fov = T(0.75);
    return lab;
}

template <class T>
LabScene<FullScene<T>> make_lab_full(double time, const Vec3<T>& origin = {}) {
    LabScene<FullScene<T>> lab;
    lab.origin = origin;
    lab.animate = animate_demo_objects<FullScene<T>>;
    add_lab_room(lab.scene, origin);
    add_demo_objects(lab.scene, time, origin);
    lab.scene.add(ConeObject<T>{standing_cone<T>(origin + Vec3<T>{T(-2.2), T(-2.0), T(0)}, T(1.0)),
                                SimpleMaterial<T>(glazed(Rgb<T>(T(0.95), T(0.55), T(0.15)), T(0.15))), "finite cone"});
    add_glass_ball(lab.scene, origin);
    default_rig(lab.rig, origin);
    return lab;
}

/// CSG solids side by side: the finite cone, a lens (two spheres intersected) and a sphere with
/// a bite taken out of it.
template <class T>
LabScene<CsgScene<T>> make_csg_gallery(double, const Vec3<T>& origin = {}) {
    LabScene<CsgScene<T>> lab;
    add_lab_room(lab.scene, origin);
    CsgScene<T>& s = lab.scene;
    s.add(ConeObject<T>{standing_cone<T>(origin + Vec3<T>{T(-2.4), T(0), T(0)}, T(1.4)),
                        SimpleMaterial<T>(glazed(Rgb<T>(T(0.95), T(0.55), T(0.15)), T(0.1))), "finite cone"});
    s.add(LensObject<T>{Intersection<Sphere<T>, Sphere<T>>(Sphere<T>(origin + Vec3<T>{T(-0.7), T(0), T(1.1)}, T(1.2)),
                                                           Sphere<T>(origin + Vec3<T>{T(0.7), T(0), T(1.1)}, T(1.2))),
                        SimpleMaterial<T>(glazed(Rgb<T>(T(0.3), T(0.8), T(0.5)), T(0.1))), "lens"});
    s.add(BittenObject<T>{Difference<Sphere<T>, Sphere<T>>(Sphere<T>(origin + Vec3<T>{T(2.4), T(0), T(1)}, T(1)),
                                                           Sphere<T>(origin + Vec3<T>{T(1.9), T(-0.7), T(1.5)}, T(0.75))),
                          SimpleMaterial<T>(glazed(Rgb<T>(T(0.4), T(0.5), T(0.95)), T(0.1))), "bitten sphere"});
    lab.rig.target = origin + Vec3<T>{T(0), T(0), T(0.9)};
    lab.rig.yaw = T(-1.45);
    lab.rig.pitch = T(0.3);
    lab.rig.distance = T(8);
    lab.rig.vertical_fov = T(0.7);
    return lab;
}

template <class T>
using SpheresScene = Scene<T, MirrorBall<T>, Object<Plane<T>, SimpleMaterial<T>>>;

/// `spheres:N`: N random reflective spheres over a plain floor, one light. Their density is the
/// same for every N (a square of side 2·sqrt(N)), so N measures scene size, not clutter.
template <class T>
LabScene<SpheresScene<T>> make_spheres(std::size_t count, std::uint64_t seed = 1) {
    LabScene<SpheresScene<T>> lab;
    SpheresScene<T>& s = lab.scene;
    s.background = Rgb<T>(T(0.02), T(0.03), T(0.06));
    const double side = 2.0 * std::sqrt(double(std::max<std::size_t>(count, 1)));
    // A fixed integer hash keeps the layout identical on every platform.
    std::uint64_t state = seed;
    auto uniform = [&state](double lo, double hi) {
        std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
        z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
        z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
        z ^= z >> 31;
        return lo + (hi - lo) * double(z >> 11) * 0x1p-53;
    };
    s.template reserve<MirrorBall<T>>(count);
    for (std::size_t i = 0; i < count; ++i) {
        const double r = uniform(0.15, 0.6);
        const Vec3<T> centre{T(uniform(-side / 2, side / 2)), T(uniform(-side / 2, side / 2)), T(r + uniform(0, 1.5))};
        LightingProperties<T> p;
        const Rgb<T> colour{T(uniform(0.2, 1)), T(uniform(0.2, 1)), T(uniform(0.2, 1))};
        p.ambient = colour * T(0.08);
        p.diffuse = colour * T(0.7);
        p.specular = Rgb<T>(T(0.5));
        p.shininess = T(60);
        p.reflectivity = T(0.3);
        s.add(MirrorBall<T>{Sphere<T>(centre, T(r)), SimpleMaterial<T>(p), "sphere"});
    }
    LightingProperties<T> floor;
    floor.ambient = Rgb<T>(T(0.06));
    floor.diffuse = Rgb<T>(T(0.55));
    floor.specular = Rgb<T>(T(0.1));
    floor.reflectivity = T(0.1);
    s.add(Object<Plane<T>, SimpleMaterial<T>>{Plane<T>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<T>(floor), "floor"});
    s.add(PointLight<T>{{T(side * 0.2), T(-side * 0.3), T(side * 0.5 + 10)}, Rgb<T>(T(0.9))});
    lab.rig.target = {T(0), T(0), T(0)};
    lab.rig.yaw = T(-1.2);
    lab.rig.pitch = T(0.5);
    lab.rig.distance = T(side * 0.35 + 6);
    lab.rig.vertical_fov = T(0.8);
    return lab;
}

/// The N of "spheres:N", or nothing if `name` is not of that form.
inline std::optional<std::size_t> spheres_count(std::string_view name) {
    constexpr std::string_view prefix = "spheres:";
    if (name.substr(0, prefix.size()) != prefix) return std::nullopt;
    const std::string_view digits = name.substr(prefix.size());
    std::size_t n = 0;
    const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), n);
    if (ec != std::errc{} || end != digits.data() + digits.size() || n < 1 || n > 50'000'000)
        throw std::invalid_argument("scene '" + std::string(name) + "': N must be a whole number in [1, 50000000]");
    return n;
}

// The registry: every scene by name, the one list the programs, tests, benchmarks and gallery
// loop over. A fixed scene is a type with its name, a line for --help and `build<T>(time,
// origin)`; `spheres:N` is the one family with a parameter.
struct LabDemoEntry {
    static constexpr std::string_view name = "lab-demo";
    static constexpr std::string_view summary = "two mirror balls bouncing on a glossy marble floor, a wood ball, one light";
    template <class T> static auto build(double time, const Vec3<T>& origin = {}) { return make_lab_demo<T>(time, origin); }
};
struct LabConeEntry {
    static constexpr std::string_view name = "lab-cone";
    static constexpr std::string_view summary = "the finite cone (an infinite cone cut by a half-space) on the marble floor";
    template <class T> static auto build(double time, const Vec3<T>& origin = {}) { return make_lab_cone<T>(time, origin); }
};
struct LabGlassEntry {
    static constexpr std::string_view name = "lab-glass";
    static constexpr std::string_view summary = "lab-demo with a glass ball in front (the lab's Figure 4)";
    template <class T> static auto build(double time, const Vec3<T>& origin = {}) { return make_lab_glass<T>(time, origin); }
};
struct LabFullEntry {
    static constexpr std::string_view name = "lab-full";
    static constexpr std::string_view summary = "lab-demo with the finite cone and the glass ball";
    template <class T> static auto build(double time, const Vec3<T>& origin = {}) { return make_lab_full<T>(time, origin); }
};
struct CsgEntry {
    static constexpr std::string_view name = "csg";
    static constexpr std::string_view summary = "CSG solids: the finite cone, a lens, a sphere with a bite taken out";
    template <class T> static auto build(double time, const Vec3<T>& origin = {}) { return make_csg_gallery<T>(time, origin); }
};
using FixedScenes = std::tuple<LabDemoEntry, LabConeEntry, LabGlassEntry, LabFullEntry, CsgEntry>;

inline constexpr std::string_view spheres_name = "spheres:N";
inline constexpr std::string_view spheres_summary = "N random reflective spheres over a floor, one light (e.g. spheres:100000)";

/// Calls f(Entry{}) for every fixed scene, in the registry's order.
template <class F>
void for_each_fixed_scene(F&& f) {
    std::apply([&](auto... entry) { (f(entry), ...); }, FixedScenes{});
}

/// Whether the scene `Entry` has transparent objects (its scene type can transmit).
template <class Entry>
inline constexpr bool has_glass = decltype(Entry::template build<float>(0.0).scene)::may_transmit;

struct SceneInfo {
    std::string_view name;
    std::string_view summary;
};

/// Every scene's name and summary, spheres:N last.
inline const std::vector<SceneInfo>& lab_scene_list() {
    static const std::vector<SceneInfo> list = [] {
        std::vector<SceneInfo> all;
        for_each_fixed_scene([&](auto entry) { all.push_back({entry.name, entry.summary}); });
        all.push_back({spheres_name, spheres_summary});
        return all;
    }();
    return list;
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

/// Calls f(build) with a callable `build(time) -> LabScene<...>` for the named scene, so that an
/// animation can rebuild the same scene type at every frame. Throws std::invalid_argument for
/// an unknown name.
template <class T, std::size_t I = 0, class F>
decltype(auto) with_lab_scene_builder(std::string_view name, F&& f) {
    if constexpr (I < std::tuple_size_v<FixedScenes>) {
        using Entry = std::tuple_element_t<I, FixedScenes>;
        if (name == Entry::name) return f([](double time) { return Entry::template build<T>(time); });
        return with_lab_scene_builder<T, I + 1>(name, std::forward<F>(f));
    } else {
        if (const auto n = spheres_count(name)) return f([n = *n](double) { return make_spheres<T>(n); });
        throw std::invalid_argument("unknown scene '" + std::string(name) + "' (known: " + lab_scene_names() + ")");
    }
}

/// Builds the named scene at `time` and calls f(lab) with it.
template <class T, class F>
decltype(auto) with_lab_scene(std::string_view name, double time, F&& f) {
    return with_lab_scene_builder<T>(name, [&](auto build) { return f(build(time)); });
}

}  // namespace whitted::scenes
