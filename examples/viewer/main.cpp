// whitted-viewer: the lab scenes ray traced in real time in an SDL2 window.
//
// Drag with the left button to orbit, wheel to zoom, click a pixel to print how its colour came
// about. Keys are listed by --help. `--frames N` renders N frames and exits (with
// SDL_VIDEODRIVER=dummy it needs no display).

#include <SDL.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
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

#include "common/command_line.hpp"
#include "viewer/controls.hpp"
#include "viewer/frame_budget.hpp"
#include "viewer/scene_watch.hpp"
#include "viewer/window.hpp"
#if defined(WHITTED_COUNT_ALLOCATIONS)
#include "allocation_counter.hpp"
#endif
#include "scenes/lab_scenes.hpp"

namespace {

using namespace whitted;
using Clock = std::chrono::steady_clock;
constexpr const char* program = "whitted-viewer";

struct Options {
    cli::CommonOptions common;
    double scale = 1.0;
    std::optional<double> budget_ms;
    bool paused = false;
    std::optional<int> frames;
    std::string screenshot;
    bool stats = false;
};

/// The viewer's flags: the shared table and its own, writing into `o`.
void add_flags(CLI::App& app, Options& o) {
    cli::configure(app);
    cli::add_common_flags(app, o.common);
    app.add_option("--scale", o.scale, "internal resolution as a fraction of the window")
        ->check(cli::finite_number)
        ->capture_default_str();
    app.add_option_function<double>("--budget", [&o](double ms) { o.budget_ms = ms; },
                                    "hold this many ms per frame while moving; refine at your settings to 64 samples when still")
        ->check(cli::finite_number);
    app.add_flag("--paused", o.paused, "start with the animation paused at --time");
    app.add_option_function<int>("--frames", [&o](int n) { o.frames = n; },
                                 "render N frames, print frame-time statistics and exit");
    app.add_option("--screenshot", o.screenshot, "save the last frame to FILE (.exr or .png) on exit");
    app.add_flag("--stats", o.stats, "print frame statistics once per second");
    app.footer(std::string(viewer::controls_help) + "\n" + cli::scene_list());
}

/// What the table cannot check one flag at a time: ranges, and the screenshot's path.
void check(const Options& o) {
    cli::validate(o.common);
    if (!o.screenshot.empty()) {
        try {  // the format and the directory, before a window opens (the file is written on exit)
            const ImageFile probe(o.screenshot);
        } catch (const ImageIoError& e) {
            throw cli::UsageError(std::string("--screenshot: ") + e.what());
        }
    }
    if (!(o.scale > 0.05 && o.scale <= 1.0)) throw cli::UsageError("--scale: must lie in (0.05, 1]");
    if (o.frames && *o.frames < 1) throw cli::UsageError("--frames: must be at least 1");
    if (o.budget_ms && !(*o.budget_ms >= 1.0 && *o.budget_ms <= 10000.0))
        throw cli::UsageError("--budget: the frame time must lie in [1, 10000] ms");
}

/// Median, minimum and maximum of a list of durations in milliseconds.
struct FrameStats {
    double median = 0, min = 0, max = 0;
    static FrameStats of(std::vector<double> ms) {
        if (ms.empty()) return {};
        std::sort(ms.begin(), ms.end());
        return {ms[ms.size() / 2], ms.front(), ms.back()};
    }
};

/// The settings in a line, in a buffer of its own: the title is updated while frames run, and
/// a running viewer allocates nothing.
std::array<char, 256> settings_summary(const Settings& s) {
    std::array<char, 256> buffer{};
    const std::string_view fresnel = to_string(s.fresnel);
    std::snprintf(buffer.data(), buffer.size(),
                  "depth %d, min %.3g, octaves %d, shadows %s, reflections %s, refraction %s, tint %s, fresnel %.*s",
                  s.max_depth, s.min_contribution, s.material.noise_octaves, s.shadows ? "on" : "off",
                  s.reflections ? "on" : "off", s.refraction ? "on" : "off", s.tinted_shadows ? "on" : "off",
                  int(fresnel.size()), fresnel.data());
    return buffer;
}

enum class Next { quit, next_scene, reload };

#if defined(WHITTED_COUNT_ALLOCATIONS)
using diagnostics::heap_allocations;
#else
std::uint64_t heap_allocations() { return 0; }
#endif

/// State that outlives a scene switch.
struct Session {
    Options options;
    Settings settings;
    bool paused = false;
    double animation_time = 0;  ///< scene time shown in the current frame
    int frames_rendered = 0;
    std::vector<double> frame_ms, present_ms;  ///< kept for --frames statistics
    int screenshots = 0;
    std::uint64_t allocations_after_first_frame = 0;
    std::optional<viewer::SceneFileWatch> watch;  ///< when the scene is a file
    std::optional<OrbitRig<double>> kept_rig;     ///< the user's view, kept across a reload
};

/// The window title: scene, size, speed, the user's settings as they stand (a key shows at
/// once), and what the frame budget does with them.
std::array<char, 640> title(const Session& session, const viewer::Window& window, double frame_ms, double present_ms,
                            const std::optional<viewer::FrameBudget>& budget);

/// The budget's part of the title: how far it lowered the user's settings, or how far the
/// still view's refinement has come.
std::array<char, 128> budget_summary(const viewer::FrameBudget& budget) {
    std::array<char, 128> buffer{};
    const auto& plan = budget.plan();
    if (plan.accumulating) {
        std::snprintf(buffer.data(), buffer.size(), " - budget %.1f ms: %s, sample %u of %u", budget.budget_ms(),
                      plan.done ? "refined" : "refining", plan.sample + 1, viewer::FrameBudget::pattern_samples);
    } else if (plan.level == viewer::full_level) {
        std::snprintf(buffer.data(), buffer.size(), " - budget %.1f ms: full quality", budget.budget_ms());
    } else {
        const Settings s = budget.settings();
        std::snprintf(buffer.data(), buffer.size(), " - budget %.1f ms: level %zu of %zu while moving (scale %.2g, depth %d, octaves %d, min %.3g)",
                      budget.budget_ms(), plan.level, viewer::full_level, budget.scale(), s.max_depth, s.material.noise_octaves,
                      s.min_contribution);
    }
    return buffer;
}

/// Prints how the colour of the internal image's pixel under window point (x, y) came about.
template <class T, class SceneT>
void explain_click(const SceneT& scene, const Camera<T>& camera, const Settings& settings, const viewer::Window& window,
                   const Session& session, std::pair<int, int> at) {
    const auto [px, py] = window.to_pixel(at.first, at.second);
    const int w = window.image().width(), h = window.image().height();
    const RayTree<T> tree = explain_pixel(scene, camera, settings, w, h, px, py);
    std::printf("pixel (%d, %d) of %dx%d, scene %s, time %.3f, at the user's settings (the centre sample):\n%s", px, py, w, h,
                session.options.common.scene.c_str(), session.animation_time, format_text(tree).c_str());
    std::fflush(stdout);
}

template <class T, class Build>
Next run_scene(viewer::Window& window, Session& session, Build build) {
    auto lab = build(session.animation_time);
    OrbitRig<T> rig = cli::apply_camera_overrides(lab.rig, session.options.common);
    if (session.kept_rig) {
        rig = rig_cast<T>(*session.kept_rig);
        session.kept_rig.reset();
    }

    // The scene as traced: the objects themselves, or Embree's BVH over them (which then owns them).
    const std::size_t object_count = lab.scene.object_count();
    const bool embree = cli::use_embree(session.options.common, object_count, lab.scene.mesh_count());
#if defined(WHITTED_HAVE_EMBREE)
    using Accelerated = typename EmbreeSceneFor<decltype(lab.scene)>::type;
    std::unique_ptr<Accelerated> accelerated;
    auto commit = [&] {
        if (embree) accelerated = std::make_unique<Accelerated>(std::move(lab.scene));
    };
    auto with_traced = [&](auto&& f) {
        if (accelerated) f(*accelerated);
        else f(lab.scene);
    };
#else
    auto commit = [] {};
    auto with_traced = [&](auto&& f) { f(lab.scene); };
#endif
    commit();
    std::printf("%s: scene %s, %zu objects, %s\n", program, session.options.common.scene.c_str(),
                object_count, embree ? "Embree" : "brute force");

    viewer::Controls controls;
    viewer::FrameInterrupt interrupt(controls);
    RenderOptions render_options{.threads = session.options.common.threads,
                                 .on_tile_done = [&window, &interrupt](int x0, int y0, int x1, int y1) {
                                     window.convert_tile(x0, y0, x1, y1);
                                     interrupt.tile_done();
                                 },
                                 .cancel = interrupt.flag()};

    std::optional<viewer::FrameBudget> budget;
    auto start_budget = [&] {
        budget.emplace(session.options.budget_ms.value_or(1000.0 / 60.0), session.settings, session.options.scale);
    };
    auto stop_budget = [&] {
        budget.reset();
        window.set_scale(session.options.scale);
        window.set_accumulation(-1);
        render_options.sample_pattern = 0;
    };
    if (session.options.budget_ms) start_budget();

    auto last_tick = Clock::now();
    auto stats_start = Clock::now();
    int stats_frames = 0;
    double stats_ms = 0;
    auto last_title = Clock::now() - std::chrono::seconds(1);
    bool title_due = true;
    double last_frame_ms = 0, last_present_ms = 0;

    for (;;) {
        // Events. A moving view restarts the frame budget's refinement; a changed setting is the
        // budget's new ceiling at once.
        bool view_changed = window.sync_size();
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            const viewer::Action a = controls.handle(e, rig, session.settings);
            if (a.quit) return Next::quit;
            if (a.next_scene) return Next::next_scene;
            view_changed = view_changed || a.view_changed;
            if (a.settings_changed) {
                if (budget) budget->set_user_settings(session.settings);
                title_due = true;
            }
            if (a.toggle_pause) {
                session.paused = !session.paused;
                title_due = true;
            }
            if (a.toggle_budget) {
                if (budget) stop_budget();
                else start_budget();
                view_changed = title_due = true;
            }
            if (a.screenshot) {
                const std::string stem = "whitted-" + session.options.common.scene + "-" + std::to_string(session.screenshots++);
                viewer::save_screenshot(program, window.image(), stem + ".exr");
                viewer::save_screenshot(program, window.image(), stem + ".png");
            }
            if (a.explain) {
                const Image& image = window.image();
                const Camera<T> camera = rig.camera(T(image.width()) / T(image.height()));
                with_traced([&](const auto& scene) { explain_click(scene, camera, session.settings, window, session, *a.explain); });
            }
        }

        // The scene file changed: a scene that loads replaces this one (the view stays where the
        // user put it unless the file moved the camera); one that does not is reported and the
        // last good scene stays.
        if (session.watch) {
            const std::string previous_error = session.watch->error();
            if (auto loaded = session.watch->poll(Clock::now())) {
                const OrbitRig<double>& old_camera = session.options.common.described->camera;
                if (loaded->camera.target == old_camera.target && loaded->camera.yaw == old_camera.yaw &&
                    loaded->camera.pitch == old_camera.pitch && loaded->camera.distance == old_camera.distance &&
                    loaded->camera.vertical_fov == old_camera.vertical_fov)
                    session.kept_rig = rig_cast<double>(rig);
                session.options.common.described = std::move(loaded);
                std::printf("%s: %s reloaded\n", program, session.options.common.scene.c_str());
                std::fflush(stdout);
                return Next::reload;
            }
            if (session.watch->error() != previous_error) title_due = true;
        }

        // A minimised window has nothing to show: wait instead of spinning.
        if (window.minimized()) {
            SDL_WaitEventTimeout(nullptr, 100);
            last_tick = Clock::now();
            continue;
        }

        // Animation on wall-clock time.
        const auto now = Clock::now();
        const double dt = std::chrono::duration<double>(now - last_tick).count();
        last_tick = now;
        if (!session.paused) {
            session.animation_time += dt;
            if (lab.animated()) {
                view_changed = true;
                if (embree) {
                    // Embree's BVH owns the objects: rebuilt from the scene at the new time.
                    lab.scene = build(session.animation_time).scene;
                    commit();
                } else {
                    lab.set_time(session.animation_time);  // in place, nothing allocated
                }
            }
        }

        // The frame budget picks this frame's quality, or the sample of a still view's refinement.
        Settings frame_settings = session.settings;
        if (budget) {
            const viewer::FrameBudget::Plan& plan = budget->plan_frame(view_changed, dt * 1000.0);
            if (plan.done) {
                if (session.options.frames) return Next::quit;  // the refined image is the last frame
                if (title_due) window.set_title(title(session, window, last_frame_ms, last_present_ms, budget).data());
                title_due = false;
                SDL_WaitEventTimeout(nullptr, 30);  // complete: nothing to render until something changes
                continue;
            }
            window.set_scale(budget->scale());
            frame_settings = budget->settings();
            render_options.first_sample = plan.sample;
            render_options.sample_pattern = plan.accumulating ? viewer::FrameBudget::pattern_samples : 0;
            window.set_accumulation(plan.accumulating ? int(plan.sample) : -1);
        }

        // Render and present; a frame an event interrupted is neither shown nor measured.
        Image& image = window.image();
        const auto start = Clock::now();
        interrupt.start_frame();
        bool complete = true;
        with_traced([&](const auto& scene) {
            complete = render(scene, rig.camera(T(image.width()) / T(image.height())), frame_settings, image, render_options);
        });
        if (!complete) continue;
        const double frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        if (budget) budget->rendered(frame_ms);
        const double present_ms = window.present();
        last_frame_ms = frame_ms;
        last_present_ms = present_ms;
        ++session.frames_rendered;
        if (session.frames_rendered == 1) session.allocations_after_first_frame = heap_allocations();
        if (session.options.frames) {
            session.frame_ms.push_back(frame_ms);
            session.present_ms.push_back(present_ms);
        }

        // Title and statistics.
        ++stats_frames;
        stats_ms += frame_ms;
        if (title_due || Clock::now() - last_title > std::chrono::milliseconds(250)) {
            window.set_title(title(session, window, frame_ms, present_ms, budget).data());
            last_title = Clock::now();
            title_due = false;
        }
        const double stats_elapsed = std::chrono::duration<double>(Clock::now() - stats_start).count();
        if (session.options.stats && stats_elapsed >= 1.0) {
            std::printf("%s: %d frames in %.2f s, mean render %.2f ms, %.1f FPS, rendered %dx%d for a %dx%d window, frame settings: %s\n", program,
                        stats_frames, stats_elapsed, stats_ms / stats_frames, stats_frames / stats_elapsed, image.width(),
                        image.height(), window.window_width(), window.window_height(), settings_summary(frame_settings).data());
            std::fflush(stdout);
            stats_start = Clock::now();
            stats_frames = 0;
            stats_ms = 0;
        }
        if (session.options.frames && session.frames_rendered >= *session.options.frames) return Next::quit;
    }
}

std::array<char, 640> title(const Session& session, const viewer::Window& window, double frame_ms, double present_ms,
                            const std::optional<viewer::FrameBudget>& budget) {
    std::array<char, 640> buffer{};
    const Image& image = window.image();
    // A scene file that failed to reload says so first: the picture is the last good scene.
    const bool failed = session.watch && !session.watch->error().empty();
    std::snprintf(buffer.data(), buffer.size(), "%s%swhitted - %s - %dx%d - %.1f ms (%.0f FPS) - %s%s%s",
                  failed ? session.watch->error().c_str() : "", failed ? " - last good scene shown - " : "",
                  session.options.common.scene.c_str(), image.width(), image.height(), frame_ms,
                  frame_ms > 0 ? 1000.0 / std::max(frame_ms + present_ms, 1e-3) : 0.0, settings_summary(session.settings).data(),
                  budget ? budget_summary(*budget).data() : "", session.paused ? " - paused" : "");
    return buffer;
}

/// Returns false if the screenshot asked for on the command line could not be written.
template <class T>
bool run(const Options& options) {
    viewer::Window window(program, options.common.width, options.common.height, options.scale);
    Session session{options, options.common.settings, options.paused, options.common.time, 0, {}, {}, 0, 0, {}, {}};
    if (options.frames) {
        session.frame_ms.reserve(std::size_t(*options.frames));
        session.present_ms.reserve(std::size_t(*options.frames));
    }
    const auto& list = scenes::lab_scene_list();
    if (options.common.described) session.watch.emplace(options.common.scene, options.common.scene_limits);
    for (;;) {
        const Next next = scenes::with_scene_builder<T>(session.options.common.scene, session.options.common.described,
                                                        [&](auto build) { return run_scene<T>(window, session, build); });
        if (next == Next::quit) break;
        if (next == Next::reload) continue;
        // Cycle to the next scene in the list (from a scene file: to the list's first).
        session.options.common.described.reset();
        session.watch.reset();
        std::size_t i = 0;
        while (i < list.size() && list[i].name != session.options.common.scene) ++i;
        session.options.common.scene = std::string(list[(i + 1) % list.size()].name);
        std::printf("%s: scene %s\n", program, session.options.common.scene.c_str());
    }
    if (options.frames) {
        [[maybe_unused]] const std::uint64_t allocations = heap_allocations() - session.allocations_after_first_frame;
        const FrameStats render = FrameStats::of(session.frame_ms), present = FrameStats::of(session.present_ms);
        std::printf("%s: %d frames of %s at %dx%d (%s): render median %.2f ms (min %.2f, max %.2f), "
                    "present median %.3f ms (min %.3f, max %.3f)\n",
                    program, session.frames_rendered, session.options.common.scene.c_str(), window.image().width(),
                    window.image().height(), sizeof(T) == 4 ? "float" : "double", render.median, render.min, render.max,
                    present.median, present.min, present.max);
#if defined(WHITTED_COUNT_ALLOCATIONS)
        std::printf("%s: heap allocations after the first frame: %llu\n", program,
                    static_cast<unsigned long long>(allocations));
#endif
    }
    return options.screenshot.empty() || viewer::save_screenshot(program, window.image(), options.screenshot);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    o.common.settings = preset("realtime");  // the viewer's own settings, which a scene file's and the flags adjust
    CLI::App app("Ray traces a scene in real time in a window.", program);
    add_flags(app, o);
    return cli::run_program(program, app, argc, argv, o.common, [&] {
        check(o);
        const bool ok = o.common.double_precision ? run<double>(o) : run<float>(o);
        return ok ? 0 : 1;
    });
}
