#pragma once
// The lab's scenes, for the renderer, the viewer, the tests and the benchmarks.
//
// The fixed scenes are the scene files beside this header (lab-demo.yaml, ...), built into the
// programs as text (lab_scene_files.hpp, generated from them): a scene exists once, as data.
// `spheres:N` is a generator. Each scene is a function of time (the bouncing balls) that gives
// the scene and the orbit rig it is best seen from; `with_lab_scene` looks a scene up by name
// and hands it, with its own static type, to a generic callback.

#include <atomic>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <whitted/scene/scene_description.hpp>
#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "scenes/lab_scene_files.hpp"

namespace whitted::scenes {

template <class SceneT>
struct LabScene {
    using T = typename SceneT::Scalar;
    SceneT scene;
    OrbitRig<T> rig;
    /// Moves what moves in the scene to `time`, in place: nothing is allocated, so the viewer
    /// animates without touching the heap. Null for a still scene.
    void (*animate)(SceneT& scene, double time) = nullptr;

    bool animated() const { return animate != nullptr; }
    void set_time(double time) {
        if (animate) animate(scene, time);
    }
};

// --- the fixed scenes: built-in scene files ---------------------------------------------------

/// The built-in file `name` (without .yaml), or null.
inline const BuiltInSceneFile* built_in_file(std::string_view name) {
    for (const BuiltInSceneFile& f : built_in_scene_files)
        if (f.name == name) return &f;
    return nullptr;
}

/// Reads a built-in scene file; what it includes comes from the built-in files too.
inline scene_file::LoadedScene read_built_in(const BuiltInSceneFile& file) {
    auto file_name = [](std::string_view name) { return std::string(name) + ".yaml (built in)"; };
    return scene_file::parse(std::string(file.text), file_name(file.name), [&](const std::string& name, const std::string&) {
        const std::string_view stem = std::string_view(name).substr(0, name.ends_with(".yaml") ? name.size() - 5 : name.size());
        const BuiltInSceneFile* included = built_in_file(stem);
        if (!included) throw scene_file::SceneFileError(name, 0, 0, "is not a built-in scene file");
        return scene_file::IncludedFile{file_name(included->name), std::string(included->text)};
    });
}

inline constexpr std::string_view spheres_name = "spheres:N";
inline constexpr std::string_view spheres_summary = "N random reflective spheres over a floor, one light (e.g. spheres:100000)";

struct SceneInfo {
    std::string_view name;
    std::string_view summary;
};

/// Every scene's name and summary, in the registry's order (examples/scenes/CMakeLists.txt),
/// spheres:N last.
inline const std::vector<SceneInfo>& lab_scene_list() {
    static const std::vector<SceneInfo> list = [] {
        std::vector<SceneInfo> all;
        for (const BuiltInSceneFile& f : built_in_scene_files)
            if (f.listed) all.push_back({f.name, f.summary});
        all.push_back({spheres_name, spheres_summary});
        return all;
    }();
    return list;
}

/// The fixed scenes' names, in the registry's order.
inline std::vector<std::string_view> fixed_scene_names() {
    std::vector<std::string_view> names;
    for (const SceneInfo& info : lab_scene_list())
        if (info.name != spheres_name) names.push_back(info.name);
    return names;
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

/// The description a built-in file gives, read once per process.
inline std::shared_ptr<const SceneDescription> built_in_description(const BuiltInSceneFile& file) {
    static std::mutex mutex;
    static std::map<std::string_view, std::shared_ptr<const SceneDescription>> read;
    const std::lock_guard lock(mutex);
    auto& slot = read[file.name];
    if (!slot) slot = std::make_shared<const SceneDescription>(read_built_in(file).scene);
    return slot;
}

/// The description of the fixed scene `name`. Throws std::invalid_argument for a name that is
/// not a fixed scene.
inline std::shared_ptr<const SceneDescription> lab_description(std::string_view name) {
    const BuiltInSceneFile* file = built_in_file(name);
    if (!file || !file->listed)
        throw std::invalid_argument("unknown scene '" + std::string(name) + "' (known: " + lab_scene_names() +
                                    "; a scene file's name ends in .yaml or .yml)");
    return built_in_description(*file);
}

/// The room every lab scene stands in (lab-room.yaml): the marble floor, the light and the
/// background, for scenes of one's own.
inline std::shared_ptr<const SceneDescription> lab_room() { return built_in_description(*built_in_file("lab-room")); }

/// A described scene built at `time`, with its rig, animated when something in it moves.
/// Transmissive chooses the scene type (true compiles the refraction path even for an opaque
/// description; false refuses a transparent one).
template <class T, bool Transmissive, bool Meshes = false>
LabScene<DescribedScene<T, Transmissive, Meshes>> build_lab(const SceneDescription& d, double time, const std::atomic<bool>* cancel = nullptr) {
    using SceneT = DescribedScene<T, Transmissive, Meshes>;
    LabScene<SceneT> lab;
    lab.scene = DescribedSceneBuilder<T, Transmissive, Meshes>::build(d, time, cancel);
    lab.rig = rig_cast<T>(d.camera);
    if (lab.scene.animated()) lab.animate = [](SceneT& s, double t) { s.set_time(t); };
    return lab;
}

/// The fixed scene `name` at `time`, everything in it moved by `origin` (to measure what
/// distance from the world origin does to precision), in the opaque scene type by default.
template <class T, bool Transmissive = false>
LabScene<DescribedScene<T, Transmissive>> lab_scene(std::string_view name, double time = 0, const Vec3<double>& origin = {}) {
    const std::shared_ptr<const SceneDescription> d = lab_description(name);
    if (origin == Vec3<double>{}) return build_lab<T, Transmissive>(*d, time);
    return build_lab<T, Transmissive>(translated(*d, origin), time);
}

/// build(time, cancel = nullptr) -> LabScene of a described scene. It holds the description;
/// release() lets it go, for a program that builds once and would otherwise keep it alive
/// beside the scene (a million spheres' description is 150 MB).
template <class T, bool Transmissive, bool Meshes = false>
class DescribedLabBuilder {
public:
    explicit DescribedLabBuilder(std::shared_ptr<const SceneDescription> d) : d_(std::move(d)) {}

    LabScene<DescribedScene<T, Transmissive, Meshes>> operator()(double time, const std::atomic<bool>* cancel = nullptr) const {
        if (!d_) throw std::logic_error("DescribedLabBuilder: the description was released");
        return build_lab<T, Transmissive, Meshes>(*d_, time, cancel);
    }
    void release() { d_.reset(); }

private:
    std::shared_ptr<const SceneDescription> d_;
};

/// f(build) with a DescribedLabBuilder of the scene type with_described_scene_type chooses (the
/// refraction path only if a material is transparent, mesh objects only if it has a mesh). A
/// raised cancel flag stops the build (SceneBuildCancelled).
template <class T, class F>
decltype(auto) with_described_scene_builder(std::shared_ptr<const SceneDescription> d, F&& f) {
    const SceneDescription& described = *d;
    return with_described_scene_type(described, [&](auto transmissive, auto meshes) -> decltype(auto) {
        return f(DescribedLabBuilder<T, decltype(transmissive)::value, decltype(meshes)::value>(std::move(d)));
    });
}

// --- spheres:N: a generator ---------------------------------------------------------------------

template <class T>
using MirrorBall = Object<Sphere<T>, SimpleMaterial<T>>;

template <class T>
using SpheresScene = Scene<T, MirrorBall<T>, Object<Plane<T>, SimpleMaterial<T>>>;

/// `spheres:N`: N random reflective spheres over a plain floor, one light. Their density is the
/// same for every N (a square of side 2·sqrt(N)), so N measures scene size, not clutter.
template <class T>
LabScene<SpheresScene<T>> make_spheres(std::size_t count, std::uint64_t seed = 1, const std::atomic<bool>* cancel = nullptr) {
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
        if (cancel && i % 4096 == 0 && cancel->load(std::memory_order_relaxed)) throw SceneBuildCancelled();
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

// --- by name ------------------------------------------------------------------------------------

/// Throws std::invalid_argument, naming the known scenes, unless `name` is a scene's.
inline void check_scene_name(std::string_view name) {
    if (!spheres_count(name)) lab_description(name);
}

/// Calls f(build) with a callable `build(time) -> LabScene<...>` for the named scene, so that an
/// animation can rebuild the same scene type at every frame. Throws std::invalid_argument for
/// an unknown name.
template <class T, class F>
decltype(auto) with_lab_scene_builder(std::string_view name, F&& f) {
    if (const auto n = spheres_count(name))
        return f([n = *n](double, const std::atomic<bool>* cancel = nullptr) { return make_spheres<T>(n, 1, cancel); });
    return with_described_scene_builder<T>(lab_description(name), std::forward<F>(f));
}

/// Builds the named scene at `time` and calls f(lab) with it.
template <class T, class F>
decltype(auto) with_lab_scene(std::string_view name, double time, F&& f) {
    return with_lab_scene_builder<T>(name, [&](auto build) { return f(build(time)); });
}

/// Builds the fixed scene `name` (a built-in scene file, never spheres:N) at `time` and calls
/// f(lab) with it, in the scene type its description takes: f is not compiled for the
/// generator's scene type, as it is by with_lab_scene.
template <class T, class F>
decltype(auto) with_fixed_lab_scene(std::string_view name, double time, F&& f) {
    return with_described_scene_builder<T>(lab_description(name), [&](auto build) { return f(build(time)); });
}

}  // namespace whitted::scenes
