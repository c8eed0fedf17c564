// Cost of noise: one 3-D sample, a turbulence sum by octaves, and a lab-demo frame by octaves.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"

namespace {
using namespace whitted;

template <class T>
std::vector<Vec3<T>> random_points(std::size_t n) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-50.0, 50.0);
    std::vector<Vec3<T>> points(n);
    for (auto& p : points) p = {T(u(rng)), T(u(rng)), T(u(rng))};
    return points;
}

template <class T>
void BM_Noise3D(benchmark::State& state) {
    const PerlinNoise<T> noise(1);
    const auto points = random_points<T>(4096);
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(noise(points[i++ & 4095]));
    state.SetItemsProcessed(std::int64_t(state.iterations()));
}

template <class T>
void BM_Turbulence(benchmark::State& state) {
    const PerlinNoise<T> noise(1);
    const auto points = random_points<T>(4096);
    const Fractal<T> fractal{int(state.range(0)), T(2), T(0.5)};
    std::size_t i = 0;
    for (auto _ : state) benchmark::DoNotOptimize(turbulence(noise, points[i++ & 4095], fractal));
    state.SetItemsProcessed(std::int64_t(state.iterations()));
}

template <class T>
void BM_LabDemoOctaves(benchmark::State& state) {
    const auto lab = scenes::lab_scene<T>("lab-demo", 0.35);
    Image image(640, 480);
    const Camera<T> camera = lab.rig.camera(T(640) / T(480));
    Settings settings;
    settings.material.noise_octaves = int(state.range(0));
    for (auto _ : state) {
        render(lab.scene, camera, settings, image);
        benchmark::ClobberMemory();
    }
    state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_TEMPLATE(BM_Noise3D, float);
BENCHMARK_TEMPLATE(BM_Noise3D, double);
BENCHMARK_TEMPLATE(BM_Turbulence, float)->Arg(1)->Arg(2)->Arg(4)->Arg(8);
BENCHMARK_TEMPLATE(BM_LabDemoOctaves, float)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
