// whitted-render: renders a lab scene to an image file (linear float EXR, or 8-bit sRGB PNG),
// a region of it, or a range of animation frames.

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#if defined(WHITTED_HAVE_EMBREE)
#include <whitted/embree/embree_scene.hpp>
#endif
#include <whitted/io/image_file.hpp>
#include <whitted/whitted.hpp>

#include "common/cancel_on_signal.hpp"
#include "common/command_line.hpp"
#include "common/frames_and_regions.hpp"
#include "common/image_formats.hpp"
#include "scenes/lab_scenes.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using whitted::cli::CancelOnSignal;
using whitted::cli::UsageError;

constexpr const char* program = "whitted-render";
// A still image is worth anti-aliasing: the renderer starts from the balanced preset.
constexpr std::string_view starting_preset = "balanced";
constexpr double default_fps = 24.0;

enum class ExplainFormat { text, json };
inline constexpr whitted::cli::Choices<ExplainFormat, 2> explain_format_choices{
    {{{"text", ExplainFormat::text}, {"json", ExplainFormat::json}}}};

struct Options {
    whitted::cli::CommonOptions common;
    std::string out;
    std::optional<whitted::cli::FrameRange> frames;
    double fps = default_fps;
    bool skip_existing = false;
    std::optional<whitted::cli::Region> region;
    bool quiet = false;
    std::optional<whitted::cli::Pixel> explain;
    ExplainFormat explain_format = ExplainFormat::text;
    double time_limit = 0;  ///< seconds per image; 0: none
};

/// The renderer's flags: the shared table and its own, writing into `o`.
void add_flags(CLI::App& app, Options& o, std::string& frame_range, std::string& region, std::string& explain) {
    whitted::cli::configure(app);
    whitted::cli::add_common_flags(app, o.common);
    app.add_option("-o,--out", o.out, "output image, required (.exr: linear float RGB; .png ...: 8-bit sRGB)");
    app.add_option("--frame-range", frame_range, "A:B[:STEP]: frames A, A+STEP, ... B, both included");
    app.add_option("--fps", o.fps, "frames per second of --frame-range")->check(whitted::cli::finite_number)->capture_default_str();
    app.add_flag("--skip-existing", o.skip_existing, "with --frame-range: leave frames whose file exists (resumable)");
    app.add_option("--region", region, "X,Y,W,H: only W x H pixels from (X, Y), to an EXR data window");
    app.add_flag("--quiet", o.quiet, "no progress line (there is none when stderr is not a terminal)");
    app.add_option("--time-limit", o.time_limit,
                   "SECONDS: stop taking tiles after this long and write the image with the rest black, saying so (0: none)")
        ->check(whitted::cli::finite_number)
        ->capture_default_str();
    app.add_option("--explain", explain, "X,Y: print how that pixel's colour came about (its ray tree); no image");
    whitted::cli::add_choice(app, "--explain-format", o.explain_format, explain_format_choices,
                             "the ray tree as indented text or as JSON");
    app.footer(
        "The output's directory and format are checked before rendering, and it is replaced only by a\n"
        "complete file. Frame k of --frame-range is the scene at time k / fps, written to --out with its\n"
        "%d or %0Nd field replaced by k (--out frame-%04d.exr). --region renders the same pixels as a\n"
        "full render of --width x --height, into an EXR whose data window is the region inside the full\n"
        "display window (docs/farm.md).\n\n" +
        whitted::cli::scene_list());
}

/// What the table cannot check one flag at a time: required flags, ranges, combinations.
void check(const CLI::App& app, Options& o, const std::string& frame_range, const std::string& region,
           const std::string& explain) {
    whitted::cli::validate(o.common);
    if (!explain.empty()) {
        o.explain = whitted::cli::parse_pixel("--explain", explain, o.common.width, o.common.height);
        for (const char* flag : {"--out", "--frame-range", "--region", "--skip-existing", "--fps"})
            if (app.count(flag) > 0)
                throw UsageError(std::string("--explain: prints one pixel's ray tree and renders no image; not with ") + flag);
        return;
    }
    if (app.count("--explain-format") > 0) throw UsageError("--explain-format: only with --explain");
    if (o.out.empty()) throw UsageError("--out FILE is required (see --help)");
    if (!frame_range.empty()) o.frames = whitted::cli::parse_frame_range(frame_range);
    if (!region.empty()) o.region = whitted::cli::parse_region(region, o.common.width, o.common.height);
    if (!(o.fps > 0.0 && o.fps <= 1e6)) throw UsageError("--fps: must lie in (0, 1000000]");
    if (!(o.time_limit >= 0.0 && o.time_limit <= 1e7)) throw UsageError("--time-limit: must lie in [0, 10000000] seconds");
    if (o.frames) {
        if (app.count("--time") > 0) throw UsageError("--time: not with --frame-range (frame k is at time k / fps)");
        whitted::cli::frame_path(o.out, 0);  // throws unless --out has one frame number field
    } else {
        if (app.count("--fps") > 0) throw UsageError("--fps: only with --frame-range");
        if (o.skip_existing) throw UsageError("--skip-existing: only with --frame-range");
    }
    try {
        whitted::image_format_has_windows(o.frames ? whitted::cli::frame_path(o.out, 0) : o.out, whitted::cli::image_formats());
    } catch (const whitted::ImageIoError& e) {
        throw UsageError(std::string("--out: ") + e.what());
    }
    if (o.region && !whitted::image_format_has_windows(o.frames ? whitted::cli::frame_path(o.out, 0) : o.out, whitted::cli::image_formats()))
        throw UsageError("--region: the output must be an .exr file (its data window holds the region)");
}

/// A single updating line on a terminal: percentage, primary rays per second, time left, and
/// what bounds the render (`bounds`: the ray budget's cut-off, a time limit), if anything.
/// Workers report finished tiles; whichever reports when the line is due prints it.
class Progress {
public:
    Progress(bool enabled, std::string label, long pixels, int samples_per_pixel, std::string bounds)
        : enabled_(enabled), label_(std::move(label)), bounds_(bounds.empty() ? "" : "  [" + bounds + "]"), pixels_(pixels),
          spp_(samples_per_pixel), start_(Clock::now()) {}

    void tile_done(int x0, int y0, int x1, int y1) {
        const long done = done_.fetch_add(long(x1 - x0) * (y1 - y0), std::memory_order_relaxed) + long(x1 - x0) * (y1 - y0);
        if (!enabled_) return;
        const long now_ms = std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - start_).count();
        long due = next_print_ms_.load(std::memory_order_relaxed);
        if (now_ms < due || !next_print_ms_.compare_exchange_strong(due, now_ms + 200)) return;
        const double seconds = double(now_ms) / 1000.0;
        const double fraction = double(done) / double(pixels_);
        const double rays_per_second = seconds > 0 ? double(done) * spp_ / seconds : 0.0;
        const double left = fraction > 0 ? seconds * (1.0 - fraction) / fraction : 0.0;
        std::fprintf(stderr, "\r%s%s: %5.1f%%  %.2f Mrays/s (primary)  %.0f s left%s\033[K", program, label_.c_str(),
                     100.0 * fraction, rays_per_second * 1e-6, left, bounds_.c_str());
    }

    long pixels_done() const { return done_.load(std::memory_order_relaxed); }

    /// Clears the line (the result is printed on stdout).
    ~Progress() {
        if (enabled_ && next_print_ms_.load() > first_print_ms) std::fprintf(stderr, "\r\033[K");
    }

private:
    bool enabled_;
    std::string label_;
    std::string bounds_;
    long pixels_;
    int spp_;
    Clock::time_point start_;
    std::atomic<long> done_{0};
    static constexpr long first_print_ms = 500;  // nothing for renders shorter than half a second
    std::atomic<long> next_print_ms_{first_print_ms};
};

/// What the ray budget does to these settings, for the user and the image; empty when it
/// leaves min_contribution as it is.
std::string ray_budget_note(const whitted::Settings& s) {
    if (!whitted::ray_budget_binds(s)) return {};
    char note[200];
    std::snprintf(note, sizeof note, "the ray budget (%lld rays per camera ray) raises min_contribution from %g to %.3g for max_depth %d",
                  static_cast<long long>(s.ray_budget), s.min_contribution, whitted::effective_min_contribution(s), s.max_depth);
    return note;
}

double milliseconds_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Prints the ray trees of the pixel `o.explain`, one per sample, and its colour, traced through
/// the same scene (Embree's or the object loop) as a render would be.
template <class T>
int explain_pixel(const Options& o) {
    return whitted::scenes::with_scene<T>(o.common.scene, o.common.described, o.common.time, [&](auto lab) {
        const auto camera = whitted::cli::apply_camera_overrides(lab.rig, o.common).camera(T(o.common.width) / T(o.common.height));
        const whitted::cli::Pixel p = *o.explain;
        auto print = [&](const auto& scene) {
            const auto explained =
                whitted::explain_pixel_samples(scene, camera, o.common.settings, o.common.width, o.common.height, p.x, p.y);
            const whitted::ExplainContext context{o.common.scene, o.common.time};
            if (o.explain_format == ExplainFormat::json)
                std::printf("%s\n", whitted::format_json(explained, o.common.settings, context).c_str());
            else
                std::printf("%s", whitted::format_text(explained, o.common.settings, context).c_str());
            return 0;
        };
        if (whitted::cli::use_embree(o.common, lab.scene.object_count(), lab.scene.mesh_count())) {
#if defined(WHITTED_HAVE_EMBREE)
            const typename whitted::EmbreeSceneFor<decltype(lab.scene)>::type embree(std::move(lab.scene));
            return print(embree);
#endif
        }
        return print(lab.scene);
    });
}

/// What an image records of how it was made: the program, the scene (a built-in scene's file
/// text is digested as a file's is), the settings and the camera.
template <class T>
whitted::Provenance provenance_of(const Options& o, const whitted::Camera<T>& camera) {
    whitted::Provenance p;
    p.software = std::string("whitted ") + WHITTED_VERSION_STRING + " (" + program + ", " + (sizeof(T) == 4 ? "float" : "double") + ")";
    p.scene = o.common.scene;
    if (!o.common.scene_digest.empty()) p.scene_digest = o.common.scene_digest;  // a scene file's
    else if (const auto* built_in = whitted::scenes::built_in_file(o.common.scene)) p.scene_digest = whitted::scene_digest(built_in->text);
    p.settings = whitted::settings_text(o.common.settings);
    whitted::set_camera(p, camera);
    return p;
}

/// The output file `path`, opened (checked) before its image is rendered. A destination that is
/// a device, FIFO or socket is bad usage, like an unknown format.
void open_output(std::optional<whitted::ImageFile>& file, const std::string& path) {
    try {
        file.emplace(path, whitted::cli::image_formats());
    } catch (const whitted::NotARegularFile& e) {
        throw UsageError(std::string("--out: ") + e.what());
    }
}

/// Renders every requested image of the scene (one, a region, or each frame of the range) and
/// writes it; returns the exit status (128 + N after signal N). It takes the scene file's
/// description out of `o` and frees it once the scene is built.
template <class T>
int render_to_files(Options& o) {
    const CancelOnSignal cancel_on_signal(program);
    const std::vector<int> frames = o.frames ? o.frames->frames() : std::vector<int>{};
    auto path_of = [&](int frame) { return o.frames ? whitted::cli::frame_path(o.out, frame) : o.out; };
    auto time_of = [&](int frame) { return o.frames ? double(frame) / o.fps : o.common.time; };
    const int width = o.region ? o.region->width : o.common.width;
    const int height = o.region ? o.region->height : o.common.height;
    const whitted::PictureWindow window = o.region ? o.region->window : whitted::PictureWindow{};
    const bool show_progress = !o.quiet && ::isatty(STDERR_FILENO);

    // Before any work: the format is known and the destination's directory takes a new file.
    std::optional<whitted::ImageFile> first_file;
    open_output(first_file, path_of(frames.empty() ? 0 : frames.front()));
    const double first_time = time_of(frames.empty() ? 0 : frames.front());

    const auto build_and_render = [&](auto build) {
        auto lab = build(first_time, CancelOnSignal::flag());
        // Later frames move the built scene: its description is not needed again, and freed
        // before Embree's build, whose peak it would add to.
        if constexpr (requires { build.release(); }) build.release();
        const auto rig = whitted::cli::apply_camera_overrides(lab.rig, o.common);
        const auto camera = rig.camera(T(o.common.width) / T(o.common.height));
        whitted::Image image(width, height);
        double lab_time = first_time;
        whitted::Provenance provenance_base = provenance_of(o, camera);
        // The ray budget raises the cut-off before anything is traced: said once, and recorded.
        const std::string budget_note = ray_budget_note(o.common.settings);
        if (!budget_note.empty()) {
            std::fprintf(stderr, "%s: %s\n", program, budget_note.c_str());
            provenance_base.limits = budget_note;
        }
        std::string progress_bounds;
        if (!budget_note.empty()) {
            char bound[64];
            std::snprintf(bound, sizeof bound, "ray budget: min_contribution %.3g", whitted::effective_min_contribution(o.common.settings));
            progress_bounds = bound;
        }
        if (o.time_limit > 0) {
            char bound[64];
            std::snprintf(bound, sizeof bound, "time limit %g s", o.time_limit);
            progress_bounds += (progress_bounds.empty() ? "" : ", ") + std::string(bound);
        }

        // A signal stopped the work for `file`: said, and the signal's exit status.
        auto interrupted = [&](const whitted::ImageFile& file) {
            std::fprintf(stderr, "%s: interrupted by a signal; '%s' was not written\n", program, file.path().string().c_str());
            return CancelOnSignal::exit_status();
        };

        // One image: renders the scene as it is now into `file`; 0, or the signal's exit status.
        auto render_one = [&](const auto& scene, whitted::ImageFile& file, const char* accel, double build_ms,
                              const std::string& label) {
            const auto start = Clock::now();
            bool complete = false;
            long rendered = 0;
            {
                Progress progress(show_progress, label, long(width) * height, o.common.settings.samples_per_pixel, progress_bounds);
                whitted::RenderOptions options{.threads = o.common.threads,
                                               .on_tile_done = [&](int x0, int y0, int x1, int y1) {
                                                   progress.tile_done(x0, y0, x1, y1);
                                               },
                                               .cancel = CancelOnSignal::flag(),
                                               .window = window};
                if (o.time_limit > 0) {
                    options.deadline = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.time_limit));
                    std::fill(image.pixels().begin(), image.pixels().end(), whitted::Rgb<float>(0.0f));  // what no tile reaches is black
                }
                complete = whitted::render(scene, camera, o.common.settings, image, options);
                rendered = progress.pixels_done();
            }
            const double ms = milliseconds_since(start);
            const Clock::time_point write_start = Clock::now();
            // A render the time limit cut is written, black where no tile was begun, and says so.
            std::string time_note;
            if (!complete && o.time_limit > 0 && !CancelOnSignal::raised()) {  // not a signal: the deadline
                char note[160];
                std::snprintf(note, sizeof note, "the time limit (%g s) cut the render: %.1f %% of the pixels rendered, the rest black",
                              o.time_limit, 100.0 * double(rendered) / (double(width) * height));
                time_note = note;
                std::fprintf(stderr, "%s:%s %s\n", program, label.c_str(), note);
            }
            if (!complete && time_note.empty()) return interrupted(file);
            try {
                whitted::Provenance provenance = provenance_base;
                provenance.scene_time = lab_time;
                provenance.render_seconds = ms / 1000.0;
                if (!time_note.empty()) provenance.limits += (provenance.limits.empty() ? "" : "; ") + time_note;
                file.write(image, CancelOnSignal::flag(), window, &provenance);
            } catch (const whitted::WriteCancelled&) {
                return interrupted(file);
            }
            std::printf("%s: %s %dx%d (%s, %s, build %.1f ms) in %.1f ms -> %s (written in %.1f ms%s)\n", program,
                        o.common.scene.c_str(), width, height, sizeof(T) == 4 ? "float" : "double", accel, build_ms, ms,
                        file.path().string().c_str(), milliseconds_since(write_start), time_note.empty() ? "" : "; cut by the time limit");
            std::fflush(stdout);
            return 0;
        };

        // Each image in turn, the scene moved to its time in place (rebuilt behind Embree, whose
        // BVH owns the objects).
        auto render_all = [&](auto&& render_scene) {
            if (frames.empty()) return render_scene(*first_file, "");
            for (std::size_t n = 0; n < frames.size(); ++n) {
                const int frame = frames[n];
                const std::string path = path_of(frame);
                if (o.skip_existing && std::filesystem::exists(path)) {
                    std::printf("%s: frame %d: %s exists, skipped\n", program, frame, path.c_str());
                    if (n == 0) first_file.reset();
                    continue;
                }
                std::optional<whitted::ImageFile> opened;
                if (n > 0) open_output(opened, path);
                whitted::ImageFile& file = n == 0 ? *first_file : *opened;
                if (n > 0) lab.set_time(time_of(frame));
                lab_time = time_of(frame);
                const std::string label = " frame " + std::to_string(frame);
                if (const int status = render_scene(file, label); status != 0) return status;
                if (CancelOnSignal::raised()) return CancelOnSignal::exit_status();
            }
            return 0;
        };

        if (whitted::cli::use_embree(o.common, lab.scene.object_count(), lab.scene.mesh_count())) {
#if defined(WHITTED_HAVE_EMBREE)
            using Embree = typename whitted::EmbreeSceneFor<decltype(lab.scene)>::type;
            return render_all([&](whitted::ImageFile& file, const std::string& label) {
                const auto start = Clock::now();
                // Embree takes the objects: a copy when later frames need the scene again. A
                // signal stops the build too.
                std::optional<Embree> embree;
                try {
                    embree.emplace(frames.size() > 1 ? decltype(lab.scene)(lab.scene) : std::move(lab.scene),
                                   std::make_shared<whitted::EmbreeDevice>(), CancelOnSignal::flag());
                } catch (const whitted::EmbreeBuildCancelled&) {
                    return interrupted(file);
                }
                return render_one(*embree, file, "embree", milliseconds_since(start), label);
            });
#endif
        }
        return render_all([&](whitted::ImageFile& file, const std::string& label) {
            return render_one(lab.scene, file, "brute force", 0.0, label);
        });
    };
    // A signal while the scene is built stops the build (ten million spheres take 0.4 s).
    try {
        return whitted::scenes::with_scene_builder<T>(o.common.scene, std::move(o.common.described), build_and_render);
    } catch (const whitted::SceneBuildCancelled&) {
        std::fprintf(stderr, "%s: interrupted by a signal; '%s' was not written\n", program, path_of(frames.empty() ? 0 : frames.front()).c_str());
        return CancelOnSignal::exit_status();
    }
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    o.common.settings = whitted::preset(starting_preset);
    std::string frame_range, region, explain;
    CLI::App app("Renders a scene to an image file, a region of it, or a range of animation frames.", program);
    add_flags(app, o, frame_range, region, explain);
    return whitted::cli::run_program(program, app, argc, argv, o.common, [&] {
        check(app, o, frame_range, region, explain);
        if (o.explain) return o.common.double_precision ? explain_pixel<double>(o) : explain_pixel<float>(o);
        return o.common.double_precision ? render_to_files<double>(o) : render_to_files<float>(o);
    });
}
