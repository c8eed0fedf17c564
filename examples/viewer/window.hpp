#pragma once
// The viewer's window: SDL's window, renderer and texture, the internal image the frames are
// rendered into (the window's size times the resolution scale), the running average of still
// frames, and the conversion to display pixels that render workers run tile by tile.

#include <SDL.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <whitted/io/image_file.hpp>
#include <whitted/render/image.hpp>
#include <whitted/render/srgb.hpp>

namespace whitted::viewer {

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

/// The SDL window, the internal image rendered for it (its size times the resolution scale) and
/// the display pixels converted from that image.
class Window {
public:
    Window(const char* title, int width, int height, double scale) : scale_(scale) {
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
        window_ = SDL_CreateWindow(title, SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, SDL_WINDOW_RESIZABLE);
        if (!window_) fail("cannot create a window");
        renderer_ = SDL_CreateRenderer(window_, -1, 0);
        if (!renderer_) renderer_ = SDL_CreateRenderer(window_, -1, SDL_RENDERER_SOFTWARE);
        if (!renderer_) fail("cannot create a renderer");
        resize(width, height);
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

    /// Follows the window's size as SDL reports it now: a resize whose event was missed or
    /// coalesced still reaches the image. Returns whether the size changed.
    bool sync_size() {
        int w = 0, h = 0;
        SDL_GetWindowSize(window_, &w, &h);
        if (std::max(1, w) == window_width_ && std::max(1, h) == window_height_) return false;
        resize(w, h);
        return true;
    }
    int window_width() const { return window_width_; }
    int window_height() const { return window_height_; }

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
        const auto start = std::chrono::steady_clock::now();
        SDL_UpdateTexture(texture_, nullptr, pixels_.data(), image_.width() * 4);
        SDL_RenderClear(renderer_);
        SDL_RenderCopy(renderer_, texture_, nullptr, nullptr);
        SDL_RenderPresent(renderer_);
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }

    void set_title(const char* title) { SDL_SetWindowTitle(window_, title); }
    bool minimized() const { return (SDL_GetWindowFlags(window_) & SDL_WINDOW_MINIMIZED) != 0; }

    /// Window coordinates to a pixel of the internal image.
    std::pair<int, int> to_pixel(int x, int y) const {
        return {std::clamp(int(std::floor(double(x) * image_.width() / window_width_)), 0, image_.width() - 1),
                std::clamp(int(std::floor(double(y) * image_.height() / window_height_)), 0, image_.height() - 1)};
    }

    Image& image() { return image_; }
    const Image& image() const { return image_; }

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
inline bool save_screenshot(const char* program, const Image& image, const std::filesystem::path& path) {
    try {
        ImageFile(path).write(image);
        std::printf("%s: saved %s\n", program, path.string().c_str());
        return true;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s: screenshot failed: %s\n", program, e.what());
        return false;
    }
}

}  // namespace whitted::viewer
