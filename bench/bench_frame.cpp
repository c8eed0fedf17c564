// One frame of the lab demo: ms per frame and rays per second, by kind, for the packet and the
// scalar path and for one and two threads. Compare variants within one run, ideally with
// --benchmark_enable_random_interleaving=true --benchmark_repetitions=N.
#include <benchmark/benchmark.h>

#include <type_traits>
#include <vector>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"

namespace {
using namespace whitted;

/// Renders one frame with a ray counter per thread, then times frames without one (as the
/// viewer renders): returns the rays of the counted frame. By default with the realtime preset:
/// the viewer's setting, and the one docs/performance.md quotes.
template <class SceneT>
RayCounter time_frames(benchmark::State& state, const SceneT& scene, const Camera<typename SceneT::Scalar>& camera,
                       Image& image, const RenderOptions& options, const Settings& settings = preset("realtime")) {
    std::vector<RayCounter> counters;
    render(scene, camera, settings, image, options, &counters);
    RayCounter rays;
    for (const auto& c : counters) rays += c;
    for (auto _ : state) {
        render(scene, camera, settings, image, options);
        benchmark::ClobberMemory();
    }
    return rays;
}

/// Fixed scene number state.range(0) of the registry (the benchmark labelled with its name) at
/// time 0.35, with its camera for a `width` × 3/4·width frame and an image of that size:
/// f(lab, camera, image).
template <class F>
void with_fixed_scene(benchmark::State& state, int width, F&& f) {
    const std::string_view name = scenes::lab_scene_list()[std::size_t(state.range(0))].name;
    state.SetLabel(std::string(name));
    const int height = width * 3 / 4;
    scenes::with_lab_scene<float>(name, 0.35, [&](const auto& lab) {
        const Camera<float> camera = lab.rig.camera(float(width) / float(height));
        Image image(width, height);
        f(lab, camera, image);
    });
}

/// Arguments: width, height, packets (1) or scalar (0), threads (0: all cores). Rays are
/// counted in one frame before the timed ones, which render as the viewer does, with no recorder.
template <class T>
void BM_LabDemoFrame(benchmark::State& state) {
    const int width = int(state.range(0)), height = int(state.range(1));
    const auto lab = scenes::lab_scene<T>("lab-demo", 0.35);
    const Camera<T> camera = lab.rig.camera(T(width) / T(height));
    Image image(width, height);
    RenderOptions options;
    options.packets = state.range(2) != 0;
    options.threads = int(state.range(3));
    const RayCounter rays = time_frames(state, lab.scene, camera, image, options);
    const double n = double(state.iterations());
    state.counters["rays/s"] = benchmark::Counter(double(rays.total()) * n, benchmark::Counter::kIsRate);
    state.counters["primary/frame"] = double(rays.primary);
    state.counters["reflection/frame"] = double(rays.reflection);
    state.counters["transmission/frame"] = double(rays.transmission);
    state.counters["shadow/frame"] = double(rays.shadow);
    state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}

/// What each ray kind costs: the 640×480 lab-demo frame (packets, all cores) with primary rays
/// only (0), plus shadow rays (1), plus reflections (2: the full frame). Differences of the
/// times over differences of the ray counts give seconds per ray of each kind.
void BM_LabDemoRayKinds(benchmark::State& state) {
    using T = float;
    const auto lab = scenes::lab_scene<T>("lab-demo", 0.35);
    const Camera<T> camera = lab.rig.camera(T(640) / T(480));
    Image image(640, 480);
    Settings settings;
    settings.shadows = state.range(0) >= 1;
    settings.reflections = state.range(0) >= 2;
    std::vector<RayCounter> counters;
    render(lab.scene, camera, settings, image, {}, &counters);
    RayCounter rays;
    for (const auto& c : counters) rays += c;
    for (auto _ : state) {
        render(lab.scene, camera, settings, image);
        benchmark::ClobberMemory();
    }
    state.counters["primary/frame"] = double(rays.primary);
    state.counters["reflection/frame"] = double(rays.reflection);
    state.counters["shadow/frame"] = double(rays.shadow);
    state.counters["rays/s"] = benchmark::Counter(double(rays.total()) * double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_LabDemoRayKinds)->ArgName("kinds")->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The opaque lab-demo with the transmission path compiled out (its own scene type) and
/// compiled in (the same description built as a transmissive scene type, nothing transparent):
/// the same image, so the ratio is the cost of carrying a path the scene does not need.
template <bool CompiledIn>
void BM_LabDemoTransmissionPath(benchmark::State& state) {
    using T = float;
    const auto lab = scenes::lab_scene<T, CompiledIn>("lab-demo", 0.35);
    static_assert(decltype(lab.scene)::may_transmit == CompiledIn);
    const Camera<T> camera = lab.rig.camera(T(640) / T(480));
    Image image(640, 480);
    for (auto _ : state) {
        render(lab.scene, camera, Settings{}, image);
        benchmark::ClobberMemory();
    }
}
BENCHMARK_TEMPLATE(BM_LabDemoTransmissionPath, false)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_LabDemoTransmissionPath, true)->Unit(benchmark::kMillisecond)->UseRealTime();

template <class T>
void BM_LabGlassFrame(benchmark::State& state) {
    const auto lab = scenes::lab_scene<T, true>("lab-glass", 0.35);
    const Camera<T> camera = lab.rig.camera(T(640) / T(480));
    Image image(640, 480);
    std::vector<RayCounter> counters;
    RayCounter total;
    Settings settings;
    settings.fresnel = FresnelModel(state.range(0));
    for (auto _ : state) {
        render(lab.scene, camera, settings, image, {}, &counters);
        for (const auto& c : counters) total += c;
        benchmark::ClobberMemory();
    }
    const double n = double(state.iterations());
    state.counters["transmission/frame"] = double(total.transmission) / n;
    state.counters["reflection/frame"] = double(total.reflection) / n;
}
BENCHMARK_TEMPLATE(BM_LabGlassFrame, float)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

/// One 640×480 realtime frame of each fixed scene of the registry (0 lab-demo, 1 lab-cone,
/// 2 lab-glass, 3 lab-full, 4 csg), packets (1) or one ray at a time (0), all cores: the table of
/// docs/performance.md. Rays are counted in one frame before the timed ones.
void BM_SceneFrame(benchmark::State& state) {
    with_fixed_scene(state, 640, [&](const auto& lab, const Camera<float>& camera, Image& image) {
        RenderOptions options;
        options.packets = state.range(1) != 0;
        const RayCounter rays = time_frames(state, lab.scene, camera, image, options);
        state.counters["rays/frame"] = double(rays.total());
        state.counters["transmission/frame"] = double(rays.transmission);
        // Lane occupancy by kind: rays per packet over the packet width.
        const double w = double(Lanes<Packet<float>>::size);
        auto occupancy = [&](std::uint64_t n, std::uint64_t packets) { return packets ? double(n) / (double(packets) * w) : 0.0; };
        if (options.packets) {
            state.counters["occ.primary"] = occupancy(rays.primary, rays.primary_packets);
            state.counters["occ.reflection"] = occupancy(rays.reflection, rays.reflection_packets);
            state.counters["occ.transmission"] = occupancy(rays.transmission, rays.transmission_packets);
            state.counters["occ.shadow"] = occupancy(rays.shadow, rays.shadow_packets);
        }
    });
}
BENCHMARK(BM_SceneFrame)
    ->ArgNames({"scene", "packets"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, int(scenes::fixed_scene_names().size()) - 1, 1), {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();

/// Lane occupancy by ray kind and depth (packets, 640×480, realtime preset, all cores): for every
/// (kind, depth) with rays, `occ.<kind>.<depth>` = rays / (packets × width) and `rays.<kind>.<depth>`
/// the rays of a frame. Scene index as in BM_SceneFrame. The frames are timed with the counting
/// recorder on (BM_SceneFrame times them without).
void BM_LaneOccupancy(benchmark::State& state) {
    with_fixed_scene(state, 640, [&](const auto& lab, const Camera<float>& camera, Image& image) {
        std::vector<LaneOccupancy> per_thread;  // render starts them afresh: the last frame's counts
        for (auto _ : state) {
            render(lab.scene, camera, preset("realtime"), image, RenderOptions{}, &per_thread);
            benchmark::ClobberMemory();
        }
        LaneOccupancy frame;
        for (const auto& o : per_thread) frame += o;
        constexpr int w = Lanes<Packet<float>>::size;
        for (const RayKind kind : {RayKind::primary, RayKind::reflection, RayKind::transmission, RayKind::shadow}) {
            for (int d = 0; d <= frame.deepest(); ++d) {
                const std::uint64_t rays = frame.rays[std::size_t(kind)][std::size_t(d)];
                if (rays == 0) continue;
                const std::string at = std::string(to_string(kind)) + "." + std::to_string(d);
                state.counters["occ." + at] = frame.occupancy(kind, d, w);
                state.counters["rays." + at] = double(rays);
            }
        }
    });
}
BENCHMARK(BM_LaneOccupancy)
    ->ArgName("scene")
    ->DenseRange(0, int(scenes::fixed_scene_names().size()) - 1, 1)->Unit(benchmark::kMillisecond)->UseRealTime();

/// What texture filtering costs or saves: the realtime frame of a fixed scene (index as in
/// BM_SceneFrame), packets, all cores, with filtering off (0) and on (1), at 320×240 and 640×480. Far and grazing floor stops summing octaves the
/// footprint fades; near floor pays for the fade weights.
void BM_TextureFilterFrame(benchmark::State& state) {
    Settings settings = preset("realtime");
    settings.material.texture_filter = state.range(1) != 0;
    with_fixed_scene(state, int(state.range(2)), [&](const auto& lab, const Camera<float>& camera, Image& image) {
        time_frames(state, lab.scene, camera, image, RenderOptions{}, settings);
    });
}
BENCHMARK(BM_TextureFilterFrame)
    ->ArgNames({"scene", "filter", "w"})
    ->ArgsProduct({benchmark::CreateDenseRange(0, int(scenes::fixed_scene_names().size()) - 1, 1), {0, 1}, {320, 640}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_TEMPLATE(BM_LabDemoFrame, float)
    ->ArgNames({"w", "h", "packets", "threads"})
    ->Args({640, 480, 1, 0})
    ->Args({640, 480, 0, 0})
    ->Args({1280, 720, 1, 0})
    ->Args({1280, 720, 0, 0})
    ->Args({640, 480, 1, 1})
    ->Args({640, 480, 0, 1})
    ->Args({1280, 720, 1, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_TEMPLATE(BM_LabDemoFrame, double)
    ->ArgNames({"w", "h", "packets", "threads"})
    ->Args({640, 480, 1, 0})
    ->Args({640, 480, 0, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
}  // namespace
