// One frame of the lab demo on all cores: ms per frame and rays per second, by kind.
#include <benchmark/benchmark.h>

#include <vector>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"

namespace {
using namespace whitted;

template <class T>
void BM_LabDemoFrame(benchmark::State& state) {
    const int width = int(state.range(0)), height = int(state.range(1));
    const auto lab = scenes::make_lab_demo<T>(0.35);
    const Camera<T> camera = lab.rig.camera(T(width) / T(height));
    Image image(width, height);
    std::vector<RayCounter> counters;
    RayCounter total;
    for (auto _ : state) {
        render(lab.scene, camera, Settings{}, image, {}, &counters);
        for (const auto& c : counters) total += c;
        benchmark::ClobberMemory();
    }
    const double n = double(state.iterations());
    state.counters["rays/s"] = benchmark::Counter(double(total.total()), benchmark::Counter::kIsRate);
    state.counters["primary/frame"] = double(total.primary) / n;
    state.counters["reflection/frame"] = double(total.reflection) / n;
    state.counters["shadow/frame"] = double(total.shadow) / n;
    state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_LabDemoFrame, float)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_LabDemoFrame, double)->Args({640, 480})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
