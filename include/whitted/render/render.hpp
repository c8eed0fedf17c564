#pragma once
// The render loop: the image is cut into square tiles that worker threads take one at a time
// from an atomic counter (dynamic scheduling: a tile full of reflections does not hold up the
// others). Each thread writes only its own tiles' pixels, and nothing is allocated per pixel.

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "../scene/camera.hpp"
#include "image.hpp"
#include "integrator.hpp"
#include "pixel_sample.hpp"
#include "thread_pool.hpp"

namespace whitted {

struct RenderOptions {
    int threads = 0;     ///< 0: one per hardware thread
    int tile_size = 16;  ///< pixels per tile side
    /// Called by the worker that finished the tile [x0, x1) × [y0, y1), while its pixels are
    /// still in that core's cache: the viewer converts them for display there.
    std::function<void(int x0, int y0, int x1, int y1)> on_tile_done{};
    /// Trace W rays at once in SIMD lanes where the scene and recorder allow it (brute-force
    /// and Embree scenes; no recorder, or a ray counter). False: one at a time (the same integrator at
    /// width 1).
    bool packets = true;
    /// Progressive rendering: when non-zero, the frame's samples are numbers first_sample …
    /// first_sample + spp − 1 of a pattern of `sample_pattern` samples per pixel, so that frames
    /// averaged together form that pattern (the viewer refines a still image this way).
    unsigned first_sample = 0;
    unsigned sample_pattern = 0;
    /// When given and raised (a signal handler may raise it: it is lock-free), workers stop
    /// before their next camera ray and render() returns false, the image only partly rendered.
    const std::atomic<bool>* cancel = nullptr;
    /// Workers take no tile once this time has come, and render() returns false: the tiles
    /// begun are finished, the others keep the image's pixels (a wall-clock limit for farms).
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
    /// The image is this window of a larger picture (default: the whole picture).
    PictureWindow window{};

    /// Position inside the pixel of this frame's sample s of spp.
    std::pair<double, double> sample_position(unsigned s, unsigned spp) const {
        if (sample_pattern == 0) return pixel_sample(s, spp);
        return pixel_sample((first_sample + s) % sample_pattern, sample_pattern);
    }
    /// The angle a camera ray's cone starts with: each sample stands for its share of the pixel,
    /// of this frame's samples or of the whole pattern a progressive render accumulates.
    template <class T>
    T sample_spread(const Camera<T>& camera, const Settings& settings, int picture_height) const {
        const int samples_shared = sample_pattern > 0 ? int(sample_pattern) : settings.samples_per_pixel;
        return pixel_spread(camera.vertical_fov(), picture_height, samples_shared);
    }
};

/// What stops a render early: a raised cancel flag (checked before each camera ray, so a
/// signal is answered within one ray tree, which the ray budget bounds) or a deadline (checked
/// before each tile).
struct RenderStop {
    const std::atomic<bool>* cancel = nullptr;
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();

    bool cancelled() const { return cancel && cancel->load(std::memory_order_relaxed); }
    bool before_tile() const {
        return cancelled() || (deadline != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= deadline);
    }
};

inline int resolve_thread_count(int requested) {
    if (requested > 0) return requested;
    return std::max(1, int(std::thread::hardware_concurrency()));
}

/// Runs body(tile_x0, tile_y0, tile_x1, tile_y1, thread_index) over all tiles of a
/// width × height image on `threads` threads (the calling thread is one of them). Returns
/// false when `stop` came before every tile was taken, or a body returned false (it stopped
/// inside its tile).
template <class Body>
bool parallel_for_tiles(int width, int height, int tile_size, int threads, Body&& body, const RenderStop& stop = {}) {
    const int tiles_x = (width + tile_size - 1) / tile_size;
    const int tiles_y = (height + tile_size - 1) / tile_size;
    const int tile_count = tiles_x * tiles_y;
    std::atomic<int> next{0};
    std::atomic<bool> cancelled{false};
    auto work = [&](int thread_index) {
        for (int tile = next.fetch_add(1, std::memory_order_relaxed); tile < tile_count;
             tile = next.fetch_add(1, std::memory_order_relaxed)) {
            if (stop.before_tile()) {
                cancelled.store(true, std::memory_order_relaxed);
                return;
            }
            const int x0 = (tile % tiles_x) * tile_size;
            const int y0 = (tile / tiles_x) * tile_size;
            const int x1 = std::min(x0 + tile_size, width), y1 = std::min(y0 + tile_size, height);
            if constexpr (std::is_same_v<decltype(body(x0, y0, x1, y1, thread_index)), bool>) {
                if (!body(x0, y0, x1, y1, thread_index)) {
                    cancelled.store(true, std::memory_order_relaxed);
                    return;
                }
            } else {
                body(x0, y0, x1, y1, thread_index);
            }
        }
    };
    threads = std::clamp(threads, 1, std::max(1, tile_count));
    ThreadPool& pool = ThreadPool::shared();
    if (threads <= pool.capacity()) {
        pool.run(threads, work);  // no thread is started and nothing is allocated per frame
        return !cancelled.load();
    }
    // More threads than the machine has: start them for this call.
    // Threads that join when the scope ends, however it ends (std::jthread's promise; libc++ 14
    // has no jthread).
    struct JoinedThreads {
        std::vector<std::thread> threads;
        ~JoinedThreads() {
            for (std::thread& t : threads) t.join();
        }
    };
    {
        JoinedThreads workers;
        workers.threads.reserve(std::size_t(threads - 1));
        for (int i = 1; i < threads; ++i) workers.threads.emplace_back(work, i);
        work(0);
    }
    return !cancelled.load();
}

struct NoThreadGuard {};

template <class SceneT>
auto thread_guard(const SceneT& scene) {
    if constexpr (requires { scene.render_thread_guard(); }) return scene.render_thread_guard();
    else return NoThreadGuard{};
}

/// Pixels of a packet: a block `packet_block_width` wide and width / packet_block_width tall,
/// so that neighbouring rays share a packet in both directions.
inline constexpr int packet_block_width = 4;

/// Renders the tile [x0, x1) × [y0, y1) in packets of W pixels (the same sample positions as
/// one ray at a time, sample_position(s) for s < spp, averaged the same way).
/// Returns false if `stop` was cancelled before the tile was done.
template <class SceneT, class Recorder, bool Transmission, class SamplePosition>
bool render_tile_packets(const SceneT& scene, const Camera<typename SceneT::Scalar>& camera, const Settings& settings,
                         Image& image, const PictureWindow& window, int x0, int y0, int x1, int y1, Recorder& recorder,
                         ScalarOf<typename SceneT::Scalar> spread, SamplePosition&& sample_position, const RenderStop& stop = {}) {
    using T = typename SceneT::Scalar;
    using P = Packet<T>;
    constexpr int width = Lanes<P>::size;
    constexpr int block_w = width < packet_block_width ? width : packet_block_width;
    constexpr int block_h = width / block_w;
    const P lane_x([](int i) { return T(i % block_w); });
    const P lane_y([](int i) { return T(i / block_w); });
    const unsigned spp = unsigned(settings.samples_per_pixel);
    const T inv_w = T(1) / T(window.full_width);
    const T inv_h = T(1) / T(window.full_height);
    Integrator<SceneT, P, Recorder, Transmission> integrator(scene, settings, recorder);
    for (int by = y0; by < y1; by += block_h)
        for (int bx = x0; bx < x1; bx += block_w) {
            const P px = P(T(bx)) + lane_x, py = P(T(by)) + lane_y;
            const MaskOf<P> inside = px < T(x1) && py < T(y1);
            // The lanes' pixels in the whole picture (integers, so exact).
            const P picture_x = px + T(window.x), picture_y = py + T(window.y);
            Rgb<P> sum(P(T(0)));
            for (unsigned s = 0; s < spp; ++s) {
                if (stop.cancelled()) return false;
                const auto [dx, dy] = sample_position(s);
                sum += integrator.trace(camera.ray((picture_x + T(dx)) * inv_w, (picture_y + T(dy)) * inv_h), inside, spread);
            }
            const Rgb<P> mean = sum * P(T(1) / T(spp));
            // Channels out through memory: cheaper than pulling 3·W lanes out of registers.
            alignas(64) T r[std::size_t(width)], g[std::size_t(width)], b[std::size_t(width)];
            store_lanes(mean.r, r);
            store_lanes(mean.g, g);
            store_lanes(mean.b, b);
            for (int i = 0; i < width; ++i) {
                const auto k = std::size_t(i);
                if (inside[k]) image.at(bx + i % block_w, by + i / block_w) = Rgb<float>(Rgb<T>(r[k], g[k], b[k]));
            }
        }
    return true;
}

/// Renders `settings.samples_per_pixel` stratified samples per pixel (one, at the centre, by
/// default) and stores their mean. `recorders[i]` (if given) observes thread i. Returns true
/// when every pixel was rendered, false when `options.cancel` or `options.deadline` stopped it.
template <class SceneT, class Recorder = NoRecorder, bool Transmission = SceneT::may_transmit>
bool render(const SceneT& scene, const Camera<typename SceneT::Scalar>& camera, const Settings& settings,
            Image& image, const RenderOptions& options = {}, std::vector<Recorder>* recorders = nullptr) {
    using T = typename SceneT::Scalar;
    settings.validate();
    const int threads = resolve_thread_count(options.threads);
    if (recorders) recorders->assign(std::size_t(threads), Recorder{});
    const unsigned spp = unsigned(settings.samples_per_pixel);
    const PictureWindow window = options.window.of(image.width(), image.height());
    const T inv_w = T(1) / T(window.full_width);
    const T inv_h = T(1) / T(window.full_height);
    const T spread = options.sample_spread(camera, settings, window.full_height);
    const RenderStop stop{options.cancel, options.deadline};
    return parallel_for_tiles(image.width(), image.height(), std::max(1, options.tile_size), threads,
                       [&](int x0, int y0, int x1, int y1, int thread_index) -> bool {
                           Recorder local;
                           Recorder& recorder = recorders ? (*recorders)[std::size_t(thread_index)] : local;
                           // A scene may ask for a floating-point mode while it is traced
                           // (Embree: flush-to-zero); the guard restores the thread's mode.
                           [[maybe_unused]] const auto mode = thread_guard(scene);
                           if constexpr (PacketScene<SceneT> && PacketRecorder<Recorder>) {
                               if (options.packets) {
                                   if (!render_tile_packets<SceneT, Recorder, Transmission>(
                                           scene, camera, settings, image, window, x0, y0, x1, y1, recorder, spread,
                                           [&](unsigned s) { return options.sample_position(s, spp); }, stop))
                                       return false;
                                   if (options.on_tile_done) options.on_tile_done(x0, y0, x1, y1);
                                   return true;
                               }
                           }
                           Integrator<SceneT, T, Recorder, Transmission> integrator(scene, settings, recorder);
                           for (int y = y0; y < y1; ++y)
                               for (int x = x0; x < x1; ++x) {
                                   const T picture_x = T(window.x + x), picture_y = T(window.y + y);
                                   Rgb<T> sum{T(0)};
                                   for (unsigned s = 0; s < spp; ++s) {
                                       if (stop.cancelled()) return false;
                                       const auto [dx, dy] = options.sample_position(s, spp);
                                       const Ray<T> ray = camera.ray((picture_x + T(dx)) * inv_w, (picture_y + T(dy)) * inv_h);
                                       sum += integrator.trace(ray, true, spread);
                                   }
                                   image.at(x, y) = Rgb<float>(sum * (T(1) / T(spp)));
                               }
                           if (options.on_tile_done) options.on_tile_done(x0, y0, x1, y1);
                           return true;
                       }, stop);
}

}  // namespace whitted
