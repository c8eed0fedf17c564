// Rendering a frame allocates nothing once the program runs: counted with a replaced global
// operator new (this test has its own executable so the replacement affects nothing else).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>

#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t size) {
    allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    allocations.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(size ? size : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

using namespace whitted;

TEST_CASE("rendering a frame allocates nothing after the first", "[render][allocations]") {
    const auto lab = scenes::make_lab_glass<float>(0.3);
    const Camera<float> camera = lab.rig.camera(4.0f / 3.0f);
    Image image(64, 48);
    render(lab.scene, camera, Settings{}, image);  // warm-up: the shared thread pool starts here
    const long before = allocations.load();
    for (int frame = 0; frame < 5; ++frame) render(lab.scene, camera, Settings{}, image);
    CHECK(allocations.load() - before == 0);
    // The counter works: a vector allocates.
    const long probe = allocations.load();
    std::vector<int> v(10);
    CHECK(allocations.load() - probe >= 1);
}

TEST_CASE("the thread pool runs every index once, and repeatedly", "[render][threads]") {
    ThreadPool pool(3);
    for (int round = 0; round < 200; ++round) {
        std::atomic<int> seen[4] = {0, 0, 0, 0};
        const int count = 1 + round % 4;
        auto job = [&](int i) { seen[i].fetch_add(1); };
        pool.run(count, job);
        for (int i = 0; i < 4; ++i) CHECK(seen[i].load() == (i < count ? 1 : 0));
    }
}
