// Cost of one ray–shape test, hits and misses mixed as they come from random rays.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <whitted/whitted.hpp>

namespace {
using namespace whitted;

template <class T>
std::vector<Ray<T>> random_rays(std::size_t n) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<Ray<T>> rays(n);
    for (auto& r : rays) {
        r.origin = {T(u(rng) * 4), T(u(rng) * 4), T(3 + u(rng))};
        r.direction = normalize(Vec3<T>{T(u(rng)), T(u(rng)), T(-1.5)});
    }
    return rays;
}

template <class T, class ShapeT>
void run(benchmark::State& state, const ShapeT& shape) {
    const auto rays = random_rays<T>(4096);
    std::size_t i = 0, hits = 0;
    for (auto _ : state) {
        const ShapeHit<T> h = shape.intersect(rays[i++ & 4095], infinity<T>());
        hits += h.hit();
        benchmark::DoNotOptimize(h);
    }
    state.counters["hit_rate"] = double(hits) / double(state.iterations());
    state.SetItemsProcessed(std::int64_t(state.iterations()));
}

template <class T>
void BM_RaySphere(benchmark::State& state) { run<T>(state, Sphere<T>({0, 0, 0}, T(1.5))); }
template <class T>
void BM_RayPlane(benchmark::State& state) { run<T>(state, Plane<T>({0, 0, 1}, {0, 0, 0})); }
template <class T>
void BM_RayFiniteCone(benchmark::State& state) {
    run<T>(state, Intersection<Transformed<Cone<T>>, Plane<T>>(
                      Transformed<Cone<T>>(Cone<T>{}, Transform<T>::translation({0, 0, -1})), Plane<T>({0, 0, 1}, {0, 0, 0})));
}

BENCHMARK_TEMPLATE(BM_RaySphere, float);
BENCHMARK_TEMPLATE(BM_RaySphere, double);
BENCHMARK_TEMPLATE(BM_RayPlane, float);
BENCHMARK_TEMPLATE(BM_RayPlane, double);
BENCHMARK_TEMPLATE(BM_RayFiniteCone, float);
BENCHMARK_TEMPLATE(BM_RayFiniteCone, double);
}  // namespace
