#pragma once
// Command-line flags shared by whitted-render and whitted-viewer. Parsing is strict: a bad
// number, an unknown flag or a missing value is a one-line error naming the flag.

#include <charconv>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

#include <whitted/render/settings.hpp>

#include "scenes/lab_scenes.hpp"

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
};

#if defined(WHITTED_HAVE_EMBREE)
inline constexpr bool embree_available = true;
#else
inline constexpr bool embree_available = false;
#endif

/// Whether to trace a scene of `object_count` objects with Embree.
inline bool use_embree(const CommonOptions& o, std::size_t object_count) {
    if (o.accel == Accel::embree && !embree_available)
        throw UsageError("--accel embree: this program was built without Embree (install libembree-dev)");
    if (o.accel == Accel::automatic) return embree_available && object_count >= embree_crossover_objects;
    return o.accel == Accel::embree;
}

/// Help for the common flags; the defaults shown are those of `defaults`, the settings the
/// program starts from (the renderer's balanced preset, the viewer's realtime one).
inline std::string common_flags_help(const Settings& defaults) {
    const char* fresnel = defaults.fresnel == FresnelModel::none      ? "none"
                          : defaults.fresnel == FresnelModel::schlick ? "schlick"
                                                                      : "exact";
    char text[3072];
    std::snprintf(text, sizeof text,
        "  --scene NAME            scene to render (default lab-demo)\n"
        "  --preset NAME           realtime, balanced or reference settings (flags after it adjust them)\n"
        "  --width W, --height H   image size in pixels (default 640x480)\n"
        "  --time T                animation time in seconds (default 0)\n"
        "  --max-depth N           reflection bounces (default %d)\n"
        "  --min-contribution X    smallest weight of a secondary ray (default %g)\n"
        "  --octaves N             noise octaves of procedural materials (default %d)\n"
        "  --spp N                 stratified samples per pixel, averaged (default %d)\n"
        "  --no-shadows            light every point as if unblocked\n"
        "  --no-reflections        cast no reflected rays\n"
        "  --no-refraction         cast no transmitted rays through glass\n"
        "  --opaque-shadows        transparent objects cast black shadows (default: tinted)\n"
        "  --fresnel none|schlick|exact  split of reflected and transmitted light (default %s)\n"
        "  --offset error-bound|fixed  where secondary rays start (default %s)\n"
        "  --precision float|double  scalar type of the tracer (default float)\n"
        "  --threads N             worker threads (default: all cores)\n"
        "  --accel auto|brute|embree  traversal: Embree's BVH or a loop over objects (auto: Embree from\n"
        "                          %zu objects on)\n"
        "  --yaw R, --pitch R, --distance D   camera orbit around the scene's target (radians)\n",
        defaults.max_depth, defaults.min_contribution, defaults.material.noise_octaves, defaults.samples_per_pixel,
        fresnel, std::string(to_string(defaults.ray_offset)).c_str(), embree_crossover_objects);
    return text;
}

/// Consumes a common flag at args[i] (and its value), advancing i; false if it is not one.
inline bool parse_common_flag(std::span<const std::string_view> args, std::size_t& i, CommonOptions& o) {
    const std::string_view flag = args[i];
    auto value = [&]() -> std::string_view {
        if (i + 1 >= args.size()) throw UsageError(std::string(flag) + ": missing value");
        return args[++i];
    };
    if (flag == "--scene") o.scene = std::string(value());
    else if (flag == "--preset") {
        try {
            o.settings = preset(value());
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--preset: ") + e.what());
        }
    }
    else if (flag == "--width") o.width = parse_number<int>(flag, value());
    else if (flag == "--height") o.height = parse_number<int>(flag, value());
    else if (flag == "--time") o.time = parse_number<double>(flag, value());
    else if (flag == "--threads") o.threads = parse_number<int>(flag, value());
    else if (flag == "--max-depth") o.settings.max_depth = parse_number<int>(flag, value());
    else if (flag == "--min-contribution") o.settings.min_contribution = parse_number<double>(flag, value());
    else if (flag == "--octaves") o.settings.material.noise_octaves = parse_number<int>(flag, value());
    else if (flag == "--spp") o.settings.samples_per_pixel = parse_number<int>(flag, value());
    else if (flag == "--no-shadows") o.settings.shadows = false;
    else if (flag == "--no-reflections") o.settings.reflections = false;
    else if (flag == "--no-refraction") o.settings.refraction = false;
    else if (flag == "--opaque-shadows") o.settings.tinted_shadows = false;
    else if (flag == "--fresnel") {
        const std::string_view m = value();
        if (m == "none") o.settings.fresnel = FresnelModel::none;
        else if (m == "schlick") o.settings.fresnel = FresnelModel::schlick;
        else if (m == "exact") o.settings.fresnel = FresnelModel::exact;
        else throw UsageError("--fresnel: '" + std::string(m) + "' is not one of none, schlick, exact");
    }
    else if (flag == "--yaw") o.yaw = parse_number<double>(flag, value());
    else if (flag == "--pitch") o.pitch = parse_number<double>(flag, value());
    else if (flag == "--distance") o.distance = parse_number<double>(flag, value());
    else if (flag == "--offset") {
        const std::string_view m = value();
        if (m == "error-bound") o.settings.ray_offset = RayOffset::error_bound;
        else if (m == "fixed") o.settings.ray_offset = RayOffset::fixed_epsilon;
        else throw UsageError("--offset: '" + std::string(m) + "' is neither error-bound nor fixed");
    } else if (flag == "--accel") {
        const std::string_view a = value();
        if (a == "auto") o.accel = Accel::automatic;
        else if (a == "brute") o.accel = Accel::brute;
        else if (a == "embree") o.accel = Accel::embree;
        else throw UsageError("--accel: '" + std::string(a) + "' is not one of auto, brute, embree");
    } else if (flag == "--precision") {
        const std::string_view p = value();
        if (p == "float") o.double_precision = false;
        else if (p == "double") o.double_precision = true;
        else throw UsageError("--precision: '" + std::string(p) + "' is neither float nor double");
    } else {
        return false;
    }
    return true;
}

/// Checks what a single flag cannot: ranges and combinations.
inline void validate(const CommonOptions& o) {
    if (o.width < 1 || o.width > 16384 || o.height < 1 || o.height > 16384)
        throw UsageError("--width/--height: image size must lie in [1, 16384]");
    if (o.threads < 0 || o.threads > 1024) throw UsageError("--threads: must lie in [0, 1024]");
    if (!(o.time == o.time) || o.time > 1e9 || o.time < -1e9) throw UsageError("--time: must be a finite number");
    if (o.distance && !(*o.distance > 0.0)) throw UsageError("--distance: must be positive");
    try {
        o.settings.validate();
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    try {  // the scene name, before anything is built or opened
        scenes::with_lab_scene_builder<float>(o.scene, [](auto) {});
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
