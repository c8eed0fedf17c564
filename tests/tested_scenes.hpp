#pragma once
// The built-in scenes a test renders with its own static type. The release build compiles
// every one; the sanitizer build (WHITTED_TEST_ONE_SCALAR: one scalar type) compiles one opaque
// and one glass scene that between them have every kind of object (marble, wood, mirror balls,
// the finite cone, glass) plus the CSG scene, so that its template-heavy tests compile in a
// fraction of the time. The sanitizer run checks memory and undefined behaviour of the same
// code; the release run checks every scene.

#include <string_view>
#include <tuple>

#include "scenes/lab_scenes.hpp"

namespace whitted::test {

#if defined(WHITTED_TEST_ONE_SCALAR)
using TestedScenes = std::tuple<scenes::LabDemoEntry, scenes::LabFullEntry, scenes::CsgEntry>;
#else
using TestedScenes = scenes::FixedScenes;
#endif

/// Calls f(Entry{}) for each tested scene whose name is in `names` (every tested scene if
/// `names` is empty).
template <class F>
void for_each_tested_scene(std::initializer_list<std::string_view> names, F&& f) {
    std::apply(
        [&](auto... entry) {
            (([&](auto e) {
                 using Entry = decltype(e);
                 bool wanted = names.size() == 0;
                 for (const std::string_view n : names) wanted = wanted || n == Entry::name;
                 if (wanted) f(e);
             }(entry)),
             ...);
        },
        TestedScenes{});
}

}  // namespace whitted::test
