// Rendering a frame allocates nothing once the program runs: counted with a replaced global
// operator new (examples/allocation_counter; this test has its own executable so the
// replacement affects nothing else).
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <whitted/whitted.hpp>

#include "allocation_counter.hpp"
#include "scenes/lab_scenes.hpp"
#include "tested_scenes.hpp"

using namespace whitted;

TEST_CASE("rendering a frame allocates nothing after the first", "[render][allocations]") {
    const auto lab = scenes::lab_scene<float, true>("lab-glass", 0.3);
    const Camera<float> camera = lab.rig.camera(4.0f / 3.0f);
    Image image(64, 48);
    render(lab.scene, camera, Settings{}, image);  // warm-up: the shared thread pool starts here
    const auto before = diagnostics::heap_allocations();
    for (int frame = 0; frame < 5; ++frame) render(lab.scene, camera, Settings{}, image);
    CHECK(diagnostics::heap_allocations() - before == 0);
    // The counter works: a vector allocates. (Its storage escapes, or Clang elides the
    // allocation, as a new-expression whose memory is never observed may be.)
    const auto probe = diagnostics::heap_allocations();
    std::vector<int> v(10);
    int* volatile escaped = v.data();
    (void)escaped;
    CHECK(diagnostics::heap_allocations() - probe >= 1);
}

TEST_CASE("an animated frame in packets allocates nothing: the scene moves in place", "[render][allocations]") {
    auto lab = test::opaque_lab_scene<float>("lab-demo", 0.0);
    REQUIRE(lab.animated());
    const Camera<float> camera = lab.rig.camera(4.0f / 3.0f);
    Image image(64, 48), first(64, 48);
    render(lab.scene, camera, Settings{}, first);
    const auto before = diagnostics::heap_allocations();
    for (int frame = 1; frame <= 5; ++frame) {
        lab.set_time(0.1 * frame);
        render(lab.scene, camera, Settings{}, image);
    }
    CHECK(diagnostics::heap_allocations() - before == 0);
    // The balls did move: the scene rebuilt at the last time renders the same image.
    const auto rebuilt = test::opaque_lab_scene<float>("lab-demo", 0.5);
    Image expected(64, 48);
    render(rebuilt.scene, camera, Settings{}, expected);
    CHECK(expected.pixels() == image.pixels());
    CHECK(first.pixels() != image.pixels());
}

