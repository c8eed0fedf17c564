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

/// Calls f(name, lab) with each tested scene built at `time`, in its own scene type.
template <class T, class F>
void for_each_tested_scene(double time, F&& f) {
    for (const std::string_view name : tested_scene_names()) scenes::with_lab_scene<T>(name, time, [&](auto lab) { f(name, lab); });
}

}  // namespace whitted::test
