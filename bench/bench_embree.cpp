// Scene vs EmbreeScene on spheres:N: build time, frame time (primary and shadow rays, 640x480,
// all cores), rays per second, and memory per sphere (objects + index tables + Embree's BVH);
// the same for a triangle mesh (an icosphere of 20·4^L triangles on a floor).
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>
#include <vector>

#include <whitted/embree/embree_scene.hpp>
#include <whitted/whitted.hpp>

#include "../tests/mesh_shapes.hpp"
#include "scenes/lab_scenes.hpp"

namespace {
using namespace whitted;
using T = float;
using Spheres = scenes::LabScene<scenes::SpheresScene<T>>;
using Accelerated = EmbreeSceneFor<scenes::SpheresScene<T>>::type;

/// One scene per N, built once for all benchmarks.
const Spheres& spheres(std::size_t n) {
    static std::map<std::size_t, std::unique_ptr<Spheres>> cache;
    auto& slot = cache[n];
    if (!slot) slot = std::make_unique<Spheres>(scenes::make_spheres<T>(n));
    return *slot;
}

Settings primary_and_shadow(bool shadows = true) {
    Settings s;
    s.reflections = false;
    s.shadows = shadows;
    return s;
}

template <class SceneT>
void frame(benchmark::State& state, const SceneT& scene, const OrbitRig<T>& rig, bool packets = true, bool shadows = true) {
    Image image(640, 480);
    const Camera<T> camera = rig.camera(T(640) / T(480));
    std::vector<RayCounter> counters;
    RayCounter total;
    RenderOptions options;
    options.packets = packets;
    for (auto _ : state) {
        render(scene, camera, primary_and_shadow(shadows), image, options, &counters);
        for (const auto& c : counters) total += c;
        benchmark::ClobberMemory();
    }
    state.counters["rays/s"] = benchmark::Counter(double(total.total()), benchmark::Counter::kIsRate);
}

void BM_SpheresBruteFrame(benchmark::State& state) {
    const Spheres& lab = spheres(std::size_t(state.range(0)));
    frame(state, lab.scene, lab.rig);
}

void BM_SpheresEmbreeFrame(benchmark::State& state) {
    const std::size_t n = std::size_t(state.range(0));
    const Spheres& lab = spheres(n);
    const Accelerated embree(lab.scene);
    frame(state, embree, lab.rig);
    state.counters["bytes/sphere"] = double(embree.memory_bytes()) / double(n);
}

/// Embree's packet traversal (rtcIntersect/rtcOccluded 8 or 16) against one ray at a time
/// (rtcIntersect1), same scene, same run: arguments N, packets.
void BM_SpheresEmbreeWidth(benchmark::State& state) {
    const std::size_t n = std::size_t(state.range(0));
    const Spheres& lab = spheres(n);
    const Accelerated embree(lab.scene);
    frame(state, embree, lab.rig, state.range(1) != 0);
}

/// BM_SpheresEmbreeWidth's frame without its shadow rays (arguments N, packets). Run beside it
/// (--benchmark_filter='SpheresEmbree(Width|Primary)'), the difference of the two frames is what
/// the shadow rays cost, so packets' gain on each kind of ray is a ratio from one run.
void BM_SpheresEmbreePrimary(benchmark::State& state) {
    const Spheres& lab = spheres(std::size_t(state.range(0)));
    const Accelerated embree(lab.scene);
    frame(state, embree, lab.rig, state.range(1) != 0, false);
}

void BM_SpheresEmbreeBuild(benchmark::State& state) {
    const std::size_t n = std::size_t(state.range(0));
    const Spheres& lab = spheres(n);
    std::size_t bytes = 0;
    for (auto _ : state) {
        state.PauseTiming();
        auto copy = lab.scene;
        state.ResumeTiming();
        const Accelerated embree(std::move(copy));
        bytes = embree.memory_bytes();
        benchmark::DoNotOptimize(&embree);
    }
    state.counters["bytes/sphere"] = double(bytes) / double(n);
}

/// What EmbreeScene<double> costs: float traversal, hits recomputed in double.
template <class U>
void BM_SpheresEmbreePrecision(benchmark::State& state) {
    auto lab = scenes::make_spheres<U>(std::size_t(state.range(0)));
    const typename EmbreeSceneFor<scenes::SpheresScene<U>>::type embree(std::move(lab.scene));
    Image image(640, 480);
    const Camera<U> camera = lab.rig.camera(U(640) / U(480));
    for (auto _ : state) {
        render(embree, camera, primary_and_shadow(), image);
        benchmark::ClobberMemory();
    }
}
BENCHMARK_TEMPLATE(BM_SpheresEmbreePrecision, float)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_TEMPLATE(BM_SpheresEmbreePrecision, double)->Arg(100000)->Unit(benchmark::kMillisecond)->UseRealTime();

/// An icosphere of 20·4^levels triangles on a floor, behind Embree: its build, a frame of
/// primary and shadow rays, and bytes per triangle (the mesh's arrays and Embree's BVH).
using MeshObject = Object<TriangleMesh<T>, SimpleMaterial<T>>;
using FloorObject = Object<Plane<T>, SimpleMaterial<T>>;
using MeshScene = Scene<T, MeshObject, FloorObject>;
void BM_MeshEmbree(benchmark::State& state) {
    const int levels = int(state.range(0));
    const test::MeshArrays arrays = test::icosphere(levels, 1.0, {0, 0, 1});
    MeshScene scene;
    LightingProperties<T> grey;
    grey.diffuse = Rgb<T>(T(0.6));
    scene.add(MeshObject{TriangleMesh<T>(arrays.vertices, arrays.triangles), SimpleMaterial<T>(grey), "ball"});
    scene.add(FloorObject{Plane<T>({0, 0, 1}, {0, 0, 0}), SimpleMaterial<T>(grey), "floor"});
    scene.add(PointLight<T>{{T(3), T(-4), T(6)}, Rgb<T>(T(1))});
    const auto start = std::chrono::steady_clock::now();
    const EmbreeScene<T, MeshObject, FloorObject> embree(scene);
    const double build = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const OrbitRig<T> rig{{0, 0, 1}, -1.2f, 0.35f, 4.0f, 0.8f};
    frame(state, embree, rig);
    state.counters["triangles"] = double(arrays.triangles.size());
    state.counters["build_ms"] = build * 1e3;
    state.counters["bytes/triangle"] = double(embree.memory_bytes()) / double(arrays.triangles.size());
}
BENCHMARK(BM_MeshEmbree)->Arg(2)->Arg(4)->Arg(6)->Arg(8)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK(BM_SpheresBruteFrame)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(100)->Arg(1000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SpheresEmbreeFrame)->Arg(1)->Arg(2)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SpheresEmbreeWidth)->ArgNames({"n", "packets"})->ArgsProduct({{100000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SpheresEmbreePrimary)->ArgNames({"n", "packets"})->ArgsProduct({{100000, 1000000}, {0, 1}})->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SpheresEmbreeBuild)->Arg(1)->Arg(10)->Arg(100)->Arg(1000)->Arg(10000)->Arg(100000)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
}  // namespace
