#pragma once
// What whitted-render and whitted-viewer take from the command line (command_line.hpp parses it
// with CLI11), the checks of what one flag alone cannot say, and the error-to-exit-status rule.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <whitted/render/image.hpp>
#include <whitted/scene_file/scene_file.hpp>
#include <whitted/render/settings.hpp>

#include "scenes/scene_source.hpp"

namespace whitted::cli {

class UsageError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

template <class Number>
Number parse_number(std::string_view flag, std::string_view text) {
    Number value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc{} || end != text.data() + text.size())
        throw UsageError(std::string(flag) + ": '" + std::string(text) + "' is not a valid number");
    if constexpr (std::is_floating_point_v<Number>) {
        if (!std::isfinite(value)) throw UsageError(std::string(flag) + ": '" + std::string(text) + "' is not a finite number");
    }
    return value;
}

/// How a program traverses its scene: Scene's loops, Embree's BVH, or chosen by object count.
enum class Accel { automatic, brute, embree };

/// From this many objects on, `--accel auto` picks Embree: the crossover measured on the
/// project's machine (docs/embree.md).
inline constexpr std::size_t embree_crossover_objects = 10;

/// The flags both programs accept.
struct CommonOptions {
    std::string scene = "lab-demo";
    int width = 640;
    int height = 480;
    double time = 0.0;
    int threads = 0;
    bool double_precision = false;
    Settings settings{};
    std::optional<double> yaw, pitch, distance;  // override the scene's camera rig
    Accel accel = Accel::automatic;
    /// The scene read from `scene` when it names a scene file (else null: a built-in scene).
    std::shared_ptr<const SceneDescription> described;
    /// A digest of the scene file's text (the file named, not what it includes), for the images'
    /// provenance: the text itself is not kept (a generated file may be large).
    std::string scene_digest;
    /// What a scene file may ask of the reader (--scene-limit NAME=N).
    scene_file::LoadLimits scene_limits;
};

#if defined(WHITTED_HAVE_EMBREE)
inline constexpr bool embree_available = true;
#else
inline constexpr bool embree_available = false;
#endif

/// Whether to trace a scene of `object_count` objects, `mesh_count` of them triangle meshes,
/// with Embree: by default when it has many objects or any mesh.
inline bool use_embree(const CommonOptions& o, std::size_t object_count, std::size_t mesh_count = 0) {
    if (o.accel == Accel::embree && !embree_available)
        throw UsageError("--accel embree: this program was built without Embree (install libembree-dev)");
    if (o.accel == Accel::automatic) return embree_available && (object_count >= embree_crossover_objects || mesh_count > 0);
    return o.accel == Accel::embree;
}

/// Checks what a single flag cannot: ranges and combinations.
inline void validate(const CommonOptions& o) {
    if (o.width < 1 || o.width > Image::max_side || o.height < 1 || o.height > Image::max_side)
        throw UsageError("--width/--height: image size must lie in [1, " + std::to_string(Image::max_side) + "]");
    if (o.threads < 0 || o.threads > 1024) throw UsageError("--threads: must lie in [0, 1024]");
    if (!(o.time == o.time) || o.time > 1e9 || o.time < -1e9) throw UsageError("--time: must be a finite number");
    if (o.distance && !(*o.distance > 0.0)) throw UsageError("--distance: must be positive");
    try {
        o.settings.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    try {  // the scene name, before anything is built or opened
        if (!o.described) scenes::check_scene_name(o.scene);
    } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--scene: ") + e.what());
    }
}

/// Runs a program's body and turns what it throws into a one-line error: exit 2 for bad usage,
/// 1 for anything else. `body` returns the exit code.
template <class Body>
int guarded_main(const char* program, Body&& body) {
    try {
        return body();
    } catch (const UsageError& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: %s\n", program, e.what());
        return 1;
    }
}

/// The scene's rig with the command line's overrides applied.
template <class Rig>
Rig apply_camera_overrides(Rig rig, const CommonOptions& o) {
    using T = decltype(rig.yaw);
    if (o.yaw) rig.yaw = T(*o.yaw);
    if (o.pitch) rig.pitch = T(*o.pitch);
    if (o.distance) rig.distance = T(*o.distance);
    rig.orbit(T(0), T(0));  // clamps the pitch
    return rig;
}

}  // namespace whitted::cli
