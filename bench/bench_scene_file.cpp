// Scene files: how long a big file takes to read and to build (100 000 spheres).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <string>

#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

namespace {
using namespace whitted;

/// A file of `count` spheres in flow style, one per line, each with its own phong material
/// inline (as a generated file would have them), over a floor.
std::string spheres_file(int count) {
    std::string text = "camera: {target: [0, 0, 0], yaw: -1.2, pitch: 0.5, distance: 60}\nlights:\n  - {position: [20, -30, 80]}\n"
                       "materials:\n  floor: {phong: {diffuse: 0.55, reflectivity: 0.1}}\nobjects:\n"
                       "  - {name: floor, shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n";
    text.reserve(std::size_t(count) * 150);
    std::uint64_t state = 1;
    auto uniform = [&state](double lo, double hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
    };
    char line[256];
    for (int i = 0; i < count; ++i) {
        std::snprintf(line, sizeof line,
                      "  - {shape: {sphere: {centre: [%.4f, %.4f, %.4f], radius: %.3f}}, material: {phong: {diffuse: [%.3f, %.3f, %.3f], reflectivity: 0.3}}}\n",
                      uniform(-300, 300), uniform(-300, 300), uniform(0.6, 2), uniform(0.15, 0.6), uniform(0.2, 1), uniform(0.2, 1),
                      uniform(0.2, 1));
        text += line;
    }
    return text;
}

void BM_SceneFileParse(benchmark::State& state) {
    const std::string text = spheres_file(int(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(scene_file::parse(text, "spheres.yaml"));
    state.counters["MB"] = double(text.size()) / 1e6;
}
BENCHMARK(BM_SceneFileParse)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

/// The YAML part of reading: the document tree alone, without the scene format's checks, by
/// the subset's reader (which reads this file) and by libyaml, the reader of everything else.
void BM_SceneFileYamlOnly(benchmark::State& state) {
    const std::string text = spheres_file(int(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(scene_file::YamlDocument::parse(text));
    state.counters["MB/s"] = benchmark::Counter(double(text.size()) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SceneFileYamlOnly)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_SceneFileLibyamlOnly(benchmark::State& state) {
    const std::string text = spheres_file(int(state.range(0)));
    for (auto _ : state) benchmark::DoNotOptimize(scene_file::YamlDocument::parse_with_libyaml(text));
    state.counters["MB/s"] = benchmark::Counter(double(text.size()) / 1e6, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SceneFileLibyamlOnly)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

void BM_SceneFileBuild(benchmark::State& state) {
    const scene_file::LoadedScene loaded = scene_file::parse(spheres_file(int(state.range(0))), "spheres.yaml");
    for (auto _ : state)
        with_described_scene<float>(loaded.scene, 0.0, [](const auto& scene) { benchmark::DoNotOptimize(scene.object_count()); });
}
BENCHMARK(BM_SceneFileBuild)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
