// whitted-render: renders a lab scene to an image file (linear float EXR, or 8-bit sRGB PNG).

#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#if defined(WHITTED_HAVE_EMBREE)
#include <whitted/embree/embree_scene.hpp>
#endif
#include <whitted/io/image_io.hpp>
#include <whitted/version.hpp>
#include <whitted/whitted.hpp>

#include "common/cancel_on_signal.hpp"
#include "common/options.hpp"
#include "scenes/lab_scenes.hpp"

namespace {

constexpr const char* program = "whitted-render";
// A still image is worth anti-aliasing: the renderer starts from the balanced preset.
constexpr std::string_view starting_preset = "balanced";

void print_help() {
    std::printf("usage: %s --out FILE [options]\n\nRenders a scene to FILE: .exr is written as linear float RGB,\n"
                ".png (and other 8-bit formats) as sRGB.\n\noptions:\n"
                "  --out FILE              output image (required; its directory and format are checked\n"
                "                          before rendering, and it is replaced only by a complete file)\n%s"
                "  --version               the version\n"
                "  --help                  this text\n\nscenes:\n",
                program, whitted::cli::common_flags_help(whitted::preset(starting_preset)).c_str());
    for (const auto& info : whitted::scenes::lab_scene_list())
        std::printf("  %-22.*s  %.*s\n", int(info.name.size()), info.name.data(), int(info.summary.size()),
                    info.summary.data());
}

struct Options {
    whitted::cli::CommonOptions common;
    std::filesystem::path out;
    bool help = false;
    bool version = false;
};

Options parse(int argc, char** argv) {
    std::vector<std::string_view> args(argv + 1, argv + argc);
    Options o;
    o.common.settings = whitted::preset(starting_preset);
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (whitted::cli::parse_common_flag(args, i, o.common)) continue;
        if (args[i] == "--help" || args[i] == "-h") o.help = true;
        else if (args[i] == "--version") o.version = true;
        else if (args[i] == "--out") {
            if (i + 1 >= args.size()) throw whitted::cli::UsageError("--out: missing value");
            o.out = std::string(args[++i]);
        } else {
            throw whitted::cli::UsageError("unknown flag '" + std::string(args[i]) + "' (see --help)");
        }
    }
    if (o.help || o.version) return o;
    if (o.out.empty()) throw whitted::cli::UsageError("--out FILE is required (see --help)");
    whitted::cli::validate(o.common);
    return o;
}

/// Renders and writes the image; returns the exit status (128 + N after signal N).
template <class T>
int render_to_file(const Options& o) {
    using Clock = std::chrono::steady_clock;
    using whitted::cli::CancelOnSignal;
    const CancelOnSignal cancel_on_signal;
    // Before any work: the format is known and the destination's directory takes a new file.
    whitted::ImageFile file(o.out);
    return whitted::scenes::with_lab_scene<T>(o.common.scene, o.common.time, [&](auto lab) {
        const auto rig = whitted::cli::apply_camera_overrides(lab.rig, o.common);
        const auto camera = rig.camera(T(o.common.width) / T(o.common.height));
        whitted::Image image(o.common.width, o.common.height);
        auto render_and_write = [&](const auto& scene, const char* accel, double build_ms) {
            const auto start = Clock::now();
            const bool complete = whitted::render(scene, camera, o.common.settings, image,
                                                  {.threads = o.common.threads, .cancel = CancelOnSignal::flag()});
            const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
            try {
                if (!complete) throw whitted::WriteCancelled("cancelled");
                file.write(image, CancelOnSignal::flag());
            } catch (const whitted::WriteCancelled&) {
                std::fprintf(stderr, "%s: interrupted by a signal; '%s' was not written\n", program, o.out.string().c_str());
                return CancelOnSignal::exit_status();
            }
            std::printf("%s: %s %dx%d (%s, %s, build %.1f ms) in %.1f ms -> %s\n", program, o.common.scene.c_str(),
                        o.common.width, o.common.height, sizeof(T) == 4 ? "float" : "double", accel, build_ms, ms,
                        o.out.string().c_str());
            return 0;
        };
        if (whitted::cli::use_embree(o.common, lab.scene.object_count())) {
#if defined(WHITTED_HAVE_EMBREE)
            const auto start = Clock::now();
            const typename whitted::EmbreeSceneFor<decltype(lab.scene)>::type embree(std::move(lab.scene));
            return render_and_write(embree, "embree", std::chrono::duration<double, std::milli>(Clock::now() - start).count());
#endif
        }
        return render_and_write(lab.scene, "brute force", 0.0);
    });
}

}  // namespace

int main(int argc, char** argv) {
    return whitted::cli::guarded_main(program, [&] {
        const Options o = parse(argc, argv);
        if (o.help) {
            print_help();
            return 0;
        }
        if (o.version) {
            std::printf("%s %s\n", program, WHITTED_VERSION_STRING);
            return 0;
        }
        return o.common.double_precision ? render_to_file<double>(o) : render_to_file<float>(o);
    });
}
