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
#include <whitted/io/image_io.hpp>
#include <whitted/whitted.hpp>

#include "common/frame_budget.hpp"
#include "common/command_line.hpp"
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
                                    "hold this many ms per frame while moving; refine to 64 samples when still")
        ->check(cli::finite_number);
    app.add_flag("--paused", o.paused, "start with the animation paused at --time");
    app.add_option_function<int>("--frames", [&o](int n) { o.frames = n; },
                                 "render N frames, print frame-time statistics and exit");
    app.add_option("--screenshot", o.screenshot, "save the last frame to FILE (.exr or .png) on exit");
    app.add_flag("--stats", o.stats, "print frame statistics once per second");
    app.footer(
        "mouse: drag (left button) orbits, wheel zooms, click prints the ray tree of that pixel\n"
        "keys:  space pause   s shadows   r reflections   t refraction   h tinted shadows\n"
        "       f Fresnel model   [ ] max depth   - = min contribution   o noise octaves\n"
        "       b frame budget on/off (--budget, or 16.7 ms)\n"
        "       n next scene   p screenshot (EXR and PNG)   escape quit\n\n" +
        cli::scene_list());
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

/// Linear float to 8-bit sRGB through a 64 Ki-entry table: pow() per channel per pixel would
/// cost more than presenting the frame.
class SrgbTable {
public:
    SrgbTable() {
        for (std::size_t i = 0; i < table_.size(); ++i) table_[i] = linear_to_srgb8(float(i) / float(table_.size() - 1));
    }
    std::uint8_t operator()(float linear) const {
        const float clamped = linear > 0.0f ? (linear < 1.0f ? linear : 1.0f) : 0.0f;  // NaN → 0
        return table_[std::size_t(clamped * float(table_.size() - 1) + 0.5f)];
    }

private:
    std::array<std::uint8_t, 65536> table_{};
};

class Window {
public:
    explicit Window(const Options& o) : scale_(o.scale) {
        auto set = [](const char* name) {
            const char* v = SDL_getenv(name);
            return v && *v;
        };
        if (!set("SDL_VIDEODRIVER") && !set("DISPLAY") && !set("WAYLAND_DISPLAY"))
            throw std::runtime_error("no display found (DISPLAY and WAYLAND_DISPLAY are unset); for a headless run set SDL_VIDEODRIVER=dummy");
        if (SDL_Init(SDL_INIT_VIDEO) != 0)
            throw std::runtime_error(std::string("cannot open a window (") + SDL_GetError() +
                                     "); for a headless run set SDL_VIDEODRIVER=dummy");
        // With no display SDL silently falls back to drawing nowhere; only do that when asked.
        const char* driver = SDL_GetCurrentVideoDriver();
        const char* requested = SDL_getenv("SDL_VIDEODRIVER");
        if (driver && std::string_view(driver) == "offscreen" && !(requested && *requested)) {
            SDL_Quit();
            throw std::runtime_error("no display found; for a headless run set SDL_VIDEODRIVER=dummy");
        }
        window_ = SDL_CreateWindow(program, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, o.common.width, o.common.height,
                                   SDL_WINDOW_RESIZABLE);
        if (!window_) fail("cannot create a window");
        renderer_ = SDL_CreateRenderer(window_, -1, 0);
        if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
        if (!renderer_) fail("cannot create a renderer");
        resize(o.common.width, o.common.height);
    }
    ~Window() {
        if (texture_) SDL_DestroyTexture(texture_);
        if (renderer_) SDL_DestroyRenderer(renderer_);
        if (window_) SDL_DestroyWindow(window_);
        SDL_Quit();
    }
    Window(const Window&) = delete;
    Window& operator=(const Window&) = delete;

    /// A new window size: the internal image follows it, times the resolution scale.
    void resize(int window_width, int window_height) {
        window_width_ = std::max(1, window_width);
        window_height_ = std::max(1, window_height);
        const int w = std::max(1, int(std::lround(window_width_ * scale_)));
        const int h = std::max(1, int(std::lround(window_height_ * scale_)));
        if (w == image_.width() && h == image_.height() && texture_) return;
        // assign() keeps the buffers' capacity: returning to a size seen before allocates nothing.
        image_.resize(w, h);
        pixels_.assign(std::size_t(w) * std::size_t(h), 0u);
        accumulated_.assign(std::size_t(w) * std::size_t(h), Rgb<float>{});
        if (texture_) SDL_DestroyTexture(texture_);
        texture_ = SDL_CreateTexture(renderer_, SDL_PIXELFORMAT_ARGB8888, SDL_TEXTUREACCESS_STREAMING, w, h);
        if (!texture_) fail("cannot create a texture");
    }

    /// Internal resolution as a fraction of the window (the frame budget changes it).
    void set_scale(double scale) {
        if (scale == scale_) return;
        scale_ = scale;
        resize(window_width_, window_height_);
    }

    /// Accumulation of still frames: the next frame is sample `sample` of the average (0 starts
    /// it afresh); negative: frames are shown as rendered.
    void set_accumulation(int sample) { accumulation_sample_ = sample; }

    /// Converts a finished tile of the framebuffer to display pixels. Render workers call it,
    /// so the conversion (and the running average of still frames) runs in parallel on data
    /// still in cache.
    void convert_tile(int x0, int y0, int x1, int y1) {
        const int w = image_.width();
        if (accumulation_sample_ >= 0) {
            const float weight = 1.0f / float(accumulation_sample_ + 1);
            for (int y = y0; y < y1; ++y)
                for (int x = x0; x < x1; ++x) {
                    Rgb<float>& sum = accumulated_[std::size_t(y) * std::size_t(w) + std::size_t(x)];
                    sum = accumulation_sample_ == 0 ? image_.at(x, y) : sum + image_.at(x, y);
                    image_.at(x, y) = sum * weight;
                }
        }
        for (int y = y0; y < y1; ++y)
            for (int x = x0; x < x1; ++x) {
                const Rgb<float>& c = image_.at(x, y);
                pixels_[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
                    0xff000000u | (std::uint32_t(srgb_(c.r)) << 16) | (std::uint32_t(srgb_(c.g)) << 8) | std::uint32_t(srgb_(c.b));
            }
    }

    /// Shows the converted frame; returns the time it took in milliseconds.
    double present() {
        const auto start = Clock::now();
        SDL_UpdateTexture(texture_, nullptr, pixels_.data(), image_.width() * 4);
        SDL_RenderClear(renderer_);
        SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
        SDL_RenderPresent(renderer_);
        return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    }

    void set_title(const char* title) { SDL_SetWindowTitle(window_, title); }
    bool minimized() const { return (SDL_GetWindowFlags(window_) & SDL_WINDOW_MINIMIZED) != 0; }

    /// Window coordinates to a pixel of the internal image.
    std::pair<int, int> to_pixel(int x, int y) const {
        return {std::clamp(int(std::floor(double(x) * image_.width() / window_width_)), 0, image_.width() - 1),
                std::clamp(int(std::floor(double(y) * image_.height() / window_height_)), 0, image_.height() - 1)};
    }

    Image& image() { return image_; }

private:
    [[noreturn]] static void fail(const char* what) { throw std::runtime_error(std::string(what) + ": " + SDL_GetError()); }

    double scale_;
    int accumulation_sample_ = -1;
    std::vector<Rgb<float>> accumulated_;  ///< running sum of still frames
    SDL_Window* window_ = nullptr;
    SDL_Renderer* renderer_ = nullptr;
    SDL_Texture* texture_ = nullptr;
    int window_width_ = 1, window_height_ = 1;
    Image image_;
    std::vector<std::uint32_t> pixels_;
    SrgbTable srgb_;
};

/// Writes FILE.exr and FILE.png, or one file when a name with an extension is given. Failures
/// are reported and the viewer goes on.
bool save_screenshot(const Image& image, const std::filesystem::path& path) {
    try {
        write_image(image, path);
        std::printf("%s: saved %s\n", program, path.string().c_str());
        return true;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: screenshot failed: %s\n", program, e.what());
        return false;
    }
}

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

enum class Next { quit, next_scene };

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
};

template <class T, class Build>
Next run_scene(Window& window, Session& session, Build build) {
    auto lab = build(session.animation_time);
    OrbitRig<T> rig = cli::apply_camera_overrides(lab.rig, session.options.common);

    // The scene as traced: the objects themselves, or Embree's BVH over them (which then owns them).
    const std::size_t object_count = lab.scene.object_count();
    const bool embree = cli::use_embree(session.options.common, object_count);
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
    RenderOptions render_options{.threads = session.options.common.threads,
                                       .on_tile_done = [&window](int x0, int y0, int x1, int y1) { window.convert_tile(x0, y0, x1, y1); }};

    std::optional<cli::FrameBudget> budget;
    if (session.options.budget_ms) budget.emplace(*session.options.budget_ms);
    auto stop_budget = [&] {
        budget.reset();
        window.set_scale(session.options.scale);
        window.set_accumulation(-1);
        render_options.sample_pattern = 0;
    };

    bool dragging = false, pressed = false;
    int press_x = 0, press_y = 0;
    auto last_tick = Clock::now();
    auto stats_start = Clock::now();
    int stats_frames = 0;
    double stats_ms = 0;
    auto last_title = Clock::now() - std::chrono::seconds(1);

    for (;;) {
        // Events. Anything that changes the picture restarts the frame budget's refinement.
        bool view_changed = false;
        SDL_Event e;
        while (SDL_PollEvent(&e)) {
            switch (e.type) {
                case SDL_QUIT: return Next::quit;
                case SDL_WINDOWEVENT:
                    if (e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED) {
                        window.resize(e.window.data1, e.window.data2);
                        view_changed = true;
                    }
                    break;
                case SDL_MOUSEBUTTONDOWN:
                    if (e.button.button == SDL_BUTTON_LEFT) {
                        pressed = true;
                        dragging = false;
                        press_x = e.button.x;
                        press_y = e.button.y;
                        SDL_CaptureMouse(SDL_TRUE);  // keep receiving motion if the mouse leaves the window
                    }
                    break;
                case SDL_MOUSEMOTION:
                    if (pressed && !(e.motion.state & SDL_BUTTON_LMASK)) pressed = dragging = false;  // released outside
                    if (pressed) {
                        if (std::abs(e.motion.x - press_x) + std::abs(e.motion.y - press_y) > 3) dragging = true;
                        if (dragging) {
                            rig.orbit(T(-0.008) * T(e.motion.xrel), T(0.008) * T(e.motion.yrel));
                            view_changed = true;
                        }
                    }
                    break;
                case SDL_MOUSEBUTTONUP:
                    if (e.button.button == SDL_BUTTON_LEFT && pressed) {
                        SDL_CaptureMouse(SDL_FALSE);
                        if (!dragging) {
                            const auto [px, py] = window.to_pixel(e.button.x, e.button.y);
                            const Image& image = window.image();
                            const Camera<T> camera = rig.camera(T(image.width()) / T(image.height()));
                            RayTree<T> tree;
                            with_traced([&](const auto& scene) {
                                trace(scene, camera.ray((T(px) + T(0.5)) / T(image.width()), (T(py) + T(0.5)) / T(image.height())),
                                      session.settings, tree);
                            });
                            std::printf("pixel (%d, %d) of %dx%d, scene %s, time %.3f:\n%s", px, py, image.width(), image.height(),
                                        session.options.common.scene.c_str(), session.animation_time, tree.format().c_str());
                            std::fflush(stdout);
                        }
                        pressed = dragging = false;
                    }
                    break;
                case SDL_MOUSEWHEEL:
                    rig.zoom(e.wheel.y > 0 ? T(0.9) : T(1) / T(0.9));
                    view_changed = true;
                    break;
                case SDL_KEYDOWN: {
                    Settings& s = session.settings;
                    view_changed = true;
                    switch (e.key.keysym.sym) {
                        case SDLK_ESCAPE: return Next::quit;
                        case SDLK_SPACE: session.paused = !session.paused; break;
                        case SDLK_s: s.shadows = !s.shadows; break;
                        case SDLK_r: s.reflections = !s.reflections; break;
                        case SDLK_t: s.refraction = !s.refraction; break;
                        case SDLK_h: s.tinted_shadows = !s.tinted_shadows; break;
                        case SDLK_f: s.fresnel = FresnelModel((int(s.fresnel) + 1) % 3); break;
                        case SDLK_LEFTBRACKET: s.max_depth = std::max(0, s.max_depth - 1); break;
                        case SDLK_RIGHTBRACKET: s.max_depth = std::min(64, s.max_depth + 1); break;
                        case SDLK_MINUS: s.min_contribution = std::min(1.0, std::max(1e-4, s.min_contribution) * 2); break;
                        case SDLK_EQUALS: s.min_contribution = s.min_contribution / 2 < 1e-4 ? 0.0 : s.min_contribution / 2; break;
                        case SDLK_o: s.material.noise_octaves = s.material.noise_octaves >= 8 ? 1 : s.material.noise_octaves * 2; break;
                        case SDLK_b:
                            if (budget) stop_budget();
                            else budget.emplace(session.options.budget_ms.value_or(1000.0 / 60.0));
                            break;
                        case SDLK_n: return Next::next_scene;
                        case SDLK_p: {
                            const std::string stem = "whitted-" + session.options.common.scene + "-" + std::to_string(session.screenshots++);
                            save_screenshot(window.image(), stem + ".exr");
                            save_screenshot(window.image(), stem + ".png");
                            break;
                        }
                        default: break;
                    }
                    break;
                }
                default: break;
            }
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
            if (lab.animated()) view_changed = true;
            if (lab.animated()) {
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
            const cli::FrameBudget::Plan& plan = budget->plan_frame(view_changed, dt * 1000.0);
            if (plan.done) {
                if (session.options.frames) return Next::quit;  // the refined image is the last frame
                SDL_WaitEventTimeout(nullptr, 30);  // complete: nothing to render until something changes
                continue;
            }
            window.set_scale(budget->scale());
            frame_settings = budget->settings(session.settings);
            render_options.first_sample = plan.sample;
            render_options.sample_pattern = plan.accumulating ? cli::FrameBudget::pattern_samples : 0;
            window.set_accumulation(plan.accumulating ? int(plan.sample) : -1);
        }

        // Render and present.
        Image& image = window.image();
        const auto start = Clock::now();
        with_traced([&](const auto& scene) {
            render(scene, rig.camera(T(image.width()) / T(image.height())), frame_settings, image, render_options);
        });
        const double frame_ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        if (budget) budget->rendered(frame_ms);
        const double present_ms = window.present();
        ++session.frames_rendered;
        if (session.frames_rendered == 1) session.allocations_after_first_frame = heap_allocations();
        if (session.options.frames) {
            session.frame_ms.push_back(frame_ms);
            session.present_ms.push_back(present_ms);
        }

        // Title and statistics.
        ++stats_frames;
        stats_ms += frame_ms;
        if (Clock::now() - last_title > std::chrono::milliseconds(250)) {
            char title[512], quality[96] = "";
            if (budget) {
                const auto& plan = budget->plan();
                if (plan.accumulating)
                    std::snprintf(quality, sizeof quality, " - budget %.1f ms: refining, sample %u of %u", budget->budget_ms(),
                                  plan.sample + 1, cli::FrameBudget::pattern_samples);
                else
                    std::snprintf(quality, sizeof quality, " - budget %.1f ms: level %zu of %zu", budget->budget_ms(), plan.level,
                                  cli::quality_ladder.size() - 1);
            }
            std::snprintf(title, sizeof title, "whitted - %s - %dx%d - %.1f ms (%.0f FPS) - %s%s%s", session.options.common.scene.c_str(),
                          image.width(), image.height(), frame_ms, 1000.0 / std::max(frame_ms + present_ms, 1e-3),
                          settings_summary(frame_settings).data(), quality, session.paused ? " - paused" : "");
            window.set_title(title);
            last_title = Clock::now();
        }
        const double stats_elapsed = std::chrono::duration<double>(Clock::now() - stats_start).count();
        if (session.options.stats && stats_elapsed >= 1.0) {
            std::printf("%s: %d frames in %.2f s, mean render %.2f ms, %.1f FPS, %dx%d, %s\n", program, stats_frames, stats_elapsed,
                        stats_ms / stats_frames, stats_frames / stats_elapsed, image.width(), image.height(),
                        settings_summary(session.settings).data());
            std::fflush(stdout);
            stats_start = Clock::now();
            stats_frames = 0;
            stats_ms = 0;
        }
        if (session.options.frames && session.frames_rendered >= *session.options.frames) return Next::quit;
    }
}

/// Returns false if the screenshot asked for on the command line could not be written.
template <class T>
bool run(const Options& options) {
    Window window(options);
    Session session{options, options.common.settings, options.paused, options.common.time, 0, {}, {}, 0};
    if (options.frames) {
        session.frame_ms.reserve(std::size_t(*options.frames));
        session.present_ms.reserve(std::size_t(*options.frames));
    }
    const auto& list = scenes::lab_scene_list();
    for (;;) {
        const Next next = scenes::with_lab_scene_builder<T>(session.options.common.scene,
                                                            [&](auto build) { return run_scene<T>(window, session, build); });
        if (next == Next::quit) break;
        // Cycle to the next scene in the list.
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
    return options.screenshot.empty() || save_screenshot(window.image(), options.screenshot);
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    CLI::App app("Ray traces a scene in real time in a window.", program);
    add_flags(app, o);
    return cli::run_program(program, app, argc, argv, [&] {
        check(o);
        const bool ok = o.common.double_precision ? run<double>(o) : run<float>(o);
        return ok ? 0 : 1;
    });
}
