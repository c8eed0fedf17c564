#pragma once
// Where a program's scene comes from: a built-in scene by name (lab_scenes.hpp), or a scene file
// the user gave (scene/scene_description.hpp). Both give the programs the same thing: a
// callable build(time) -> LabScene<SceneT>.

#include <memory>
#include <string_view>

#include <whitted/scene/scene_description.hpp>

#include "lab_scenes.hpp"

namespace whitted::scenes {

/// f(build) for the described scene if there is one, else for the built-in scene `name`.
template <class T, class F>
decltype(auto) with_scene_builder(std::string_view name, std::shared_ptr<const SceneDescription> described, F&& f) {
    if (described) return with_described_scene_builder<T>(std::move(described), std::forward<F>(f));
    return with_lab_scene_builder<T>(name, std::forward<F>(f));
}

/// f(lab) with the scene built at `time`.
template <class T, class F>
decltype(auto) with_scene(std::string_view name, const std::shared_ptr<const SceneDescription>& described, double time, F&& f) {
    return with_scene_builder<T>(name, described, [&](auto build) { return f(build(time)); });
}

}  // namespace whitted::scenes
