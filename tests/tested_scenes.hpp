#pragma once
// The lab scenes a test renders. The release build renders every fixed scene; the sanitizer
// build (WHITTED_TEST_ONE_SCALAR: one scalar type) renders one opaque and one glass scene that
// between them have every kind of object (marble, wood, mirror balls, the finite cone, glass),
// plus the CSG scene: the same code, in a fraction of the time under the sanitizers.

#include <string_view>
#include <vector>

#include "scenes/lab_scenes.hpp"

namespace whitted::test {

inline std::vector<std::string_view> tested_scene_names() {
#if defined(WHITTED_TEST_ONE_SCALAR)
    return {"lab-demo", "lab-full", "csg"};
#else
    return scenes::fixed_scene_names();
#endif
}

/// The opaque lab scene `name` at `time` in the scene type this build gives opaque
/// descriptions: their own, or the transmissive one where every description builds as that
/// (WHITTED_ONE_DESCRIBED_SCENE_TYPE, the sanitizer's build), so that a test instantiates no
/// scene type the programs do not.
template <class T>
auto opaque_lab_scene(std::string_view name, double time) {
    return scenes::lab_scene<T, !described_scene_types_by_transparency>(name, time);
}

/// Calls f(name, lab) with each tested scene built at `time`, in its own scene type.
template <class T, class F>
void for_each_tested_scene(double time, F&& f) {
    for (const std::string_view name : tested_scene_names()) scenes::with_fixed_lab_scene<T>(name, time, [&](auto lab) { f(name, lab); });
}

}  // namespace whitted::test
