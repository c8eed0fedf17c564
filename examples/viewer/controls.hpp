#pragma once
// The viewer's controls: what the mouse and the keys do to the camera and the settings, and the
// watch that stops a frame between two tiles when an event would change it.

#include <SDL.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <optional>
#include <thread>
#include <utility>

#include <whitted/scene/camera.hpp>
#include <whitted/render/settings.hpp>

namespace whitted::viewer {

/// The keys and the mouse, for --help.
inline constexpr const char* controls_help =
    "mouse: drag (left button) orbits, wheel zooms, click prints the ray tree of that pixel\n"
    "keys:  space pause   s shadows   r reflections   t refraction   h tinted shadows\n"
    "       f Fresnel model   [ ] max depth   - = min contribution   o noise octaves\n"
    "       b frame budget on/off (--budget, or 16.7 ms)\n"
    "       n next scene   p screenshot (EXR and PNG)   escape quit\n";

/// What one input event asks of the viewer.
struct Action {
    bool quit = false;
    bool next_scene = false;
    bool view_changed = false;      ///< the camera or the window: the picture moves
    bool settings_changed = false;  ///< a setting the user chose: the picture changes, it does not move
    bool toggle_pause = false;
    bool toggle_budget = false;
    bool screenshot = false;
    std::optional<std::pair<int, int>> explain;  ///< a click, in window coordinates
};

/// The mouse's drag-or-click state, and what each key does.
class Controls {
public:
    /// Applies `e` to the camera rig and the user's settings, and says what else it asks for.
    template <class T>
    Action handle(const SDL_Event& e, OrbitRig<T>& rig, Settings& s) {
        Action a;
        switch (e.type) {
            case SDL_QUIT: a.quit = true; break;
            // A resize needs no action here: the window reads its size back every frame.
            case SDL_MOUSEBUTTONDOWN:
                if (e.button.button == SDL_BUTTON_LEFT) {
                    pressed_ = true;
                    dragging_ = false;
                    press_x_ = e.button.x;
                    press_y_ = e.button.y;
                    SDL_CaptureMouse(SDL_TRUE);  // keep receiving motion if the mouse leaves the window
                }
                break;
            case SDL_MOUSEMOTION:
                if (pressed_ && !(e.motion.state & SDL_BUTTON_LMASK)) pressed_ = dragging_ = false;  // released outside
                if (pressed_) {
                    if (moved_beyond_click(e.motion.x, e.motion.y)) dragging_ = true;
                    if (dragging_) {
                        rig.orbit(T(-0.008) * T(e.motion.xrel), T(0.008) * T(e.motion.yrel));
                        a.view_changed = true;
                    }
                }
                break;
            case SDL_MOUSEBUTTONUP:
                if (e.button.button == SDL_BUTTON_LEFT && pressed_) {
                    SDL_CaptureMouse(SDL_FALSE);
                    if (!dragging_) a.explain = std::pair{e.button.x, e.button.y};
                    pressed_ = dragging_ = false;
                }
                break;
            case SDL_MOUSEWHEEL:
                rig.zoom(e.wheel.y > 0 ? T(0.9) : T(1) / T(0.9));
                a.view_changed = true;
                break;
            case SDL_KEYDOWN: a = key(e.key.keysym.sym, s); break;
            default: break;
        }
        return a;
    }

    /// Whether `e`, still waiting in the queue, changes the frame being rendered or ends it: a
    /// quit, a key (but the screenshot's, which wants the frame), a resize, the wheel, a drag.
    bool interrupts(const SDL_Event& e) const {
        switch (e.type) {
            case SDL_QUIT: return true;
            case SDL_KEYDOWN: return e.key.keysym.sym != SDLK_p;
            case SDL_WINDOWEVENT: return e.window.event == SDL_WINDOWEVENT_SIZE_CHANGED;
            case SDL_MOUSEWHEEL: return true;
            case SDL_MOUSEMOTION: return pressed_ && (dragging_ || moved_beyond_click(e.motion.x, e.motion.y));
            default: return false;
        }
    }

private:
    /// A press that moves more than this many pixels is a drag, not a click.
    static constexpr int click_slop = 3;
    bool moved_beyond_click(int x, int y) const { return std::abs(x - press_x_) + std::abs(y - press_y_) > click_slop; }

    static Action key(SDL_Keycode key, Settings& s) {
        Action a;
        a.settings_changed = true;
        switch (key) {
            case SDLK_s: s.shadows = !s.shadows; break;
            case SDLK_r: s.reflections = !s.reflections; break;
            case SDLK_t: s.refraction = !s.refraction; break;
            case SDLK_h: s.tinted_shadows = !s.tinted_shadows; break;
            case SDLK_f: s.fresnel = FresnelModel((int(s.fresnel) + 1) % 3); break;
            case SDLK_LEFTBRACKET: s.max_depth = std::max(0, s.max_depth - 1); break;
            case SDLK_RIGHTBRACKET: s.max_depth = std::min(Settings::max_depth_limit, s.max_depth + 1); break;
            case SDLK_MINUS: s.min_contribution = std::min(1.0, std::max(1e-4, s.min_contribution) * 2); break;
            case SDLK_EQUALS: s.min_contribution = s.min_contribution / 2 < 1e-4 ? 0.0 : s.min_contribution / 2; break;
            case SDLK_o: s.material.noise_octaves = s.material.noise_octaves >= 8 ? 1 : s.material.noise_octaves * 2; break;
            default:
                a.settings_changed = false;
                switch (key) {
                    case SDLK_ESCAPE: a.quit = true; break;
                    case SDLK_SPACE: a.toggle_pause = true; break;
                    case SDLK_b: a.toggle_budget = true; break;
                    case SDLK_n: a.next_scene = true; break;
                    case SDLK_p: a.screenshot = true; break;
                    default: break;
                }
        }
        return a;
    }

    bool pressed_ = false, dragging_ = false;
    int press_x_ = 0, press_y_ = 0;
};

/// Stops a frame between two tiles when an event would change it, so that a quit, a resize or
/// a key is answered within a tile's time rather than a frame's. SDL takes events on the thread
/// that made the window; that thread renders tiles too (the render's calling thread is one of
/// its workers), and between its tiles it looks at the queue — without taking anything from
/// it: the events are handled after the frame, in order, as always.
class FrameInterrupt {
public:
    explicit FrameInterrupt(const Controls& controls) : controls_(controls) {}

    /// Call before each frame, on the window's thread.
    void start_frame() {
        cancel_.store(false, std::memory_order_relaxed);
        window_thread_ = std::this_thread::get_id();
        next_look_ = std::chrono::steady_clock::now() + look_interval;
    }

    /// Call after each tile, from any render thread.
    void tile_done() {
        if (std::this_thread::get_id() != window_thread_ || cancel_.load(std::memory_order_relaxed)) return;
        const auto now = std::chrono::steady_clock::now();
        if (now < next_look_) return;  // pumping X11 events is not free: a few times per millisecond at most
        next_look_ = now + look_interval;
        SDL_PumpEvents();
        const int n = SDL_PeepEvents(queued_.data(), int(queued_.size()), SDL_PEEKEVENT, SDL_FIRSTEVENT, SDL_LASTEVENT);
        for (int i = 0; i < n; ++i)
            if (controls_.interrupts(queued_[std::size_t(i)])) {
                cancel_.store(true, std::memory_order_relaxed);
                return;
            }
    }

    /// The flag the render checks before taking each tile.
    const std::atomic<bool>* flag() const { return &cancel_; }

private:
    static constexpr std::chrono::microseconds look_interval{500};
    const Controls& controls_;
    std::atomic<bool> cancel_{false};
    std::thread::id window_thread_;
    std::chrono::steady_clock::time_point next_look_{};
    std::array<SDL_Event, 64> queued_{};
};

}  // namespace whitted::viewer
