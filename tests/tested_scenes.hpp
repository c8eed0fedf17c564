#pragma once
// The built-in scenes a test renders with its own static type. The release build compiles
// every one; the sanitizer build (WHITTED_TEST_ONE_SCALAR: one scalar type) compiles one opaque
// and one glass scene that between them have every kind of object (marble, wood, mirror balls,
// the finite cone, glass) plus the CSG scene, so that its template-heavy tests compile in a
// fraction of the time. The sanitizer run checks memory and undefined behaviour of the same
// code; the release run checks every scene.

#include <algorithm>
#include <cstddef>
#include <string_view>
#include <tuple>

#include "scenes/lab_scenes.hpp"

namespace whitted::test {

#if defined(WHITTED_TEST_ONE_SCALAR)
using TestedScenes = std::tuple<scenes::LabDemoEntry, scenes::LabFullEntry, scenes::CsgEntry>;
#else
using TestedScenes = scenes::FixedScenes;
#endif

/// A scene's name as a template argument.
template <std::size_t N>
struct SceneName {
    char text[N];
    constexpr SceneName(const char (&name)[N]) { std::copy_n(name, N, text); }
    constexpr std::string_view view() const { return {text, N - 1}; }
};

/// Calls f(Entry{}) for each tested scene named in `Names` (every tested scene if none is).
/// The choice is made at compile time: f is not even compiled for the other scenes.
template <SceneName... Names, class F>
void for_each_tested_scene(F&& f) {
    std::apply(
        [&](auto... entry) {
            (([&](auto e) {
                 using Entry = decltype(e);
                 if constexpr (sizeof...(Names) == 0 || ((Entry::name == Names.view()) || ...)) f(e);
             }(entry)),
             ...);
        },
        TestedScenes{});
}

}  // namespace whitted::test
