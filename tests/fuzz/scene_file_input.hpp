#pragma once
// One fuzz input: a scene file's text read, and if it loads, built and traced at a few pixels.
// Shared by the libFuzzer target (scene_file_fuzz.cpp) and the corpus replay every build runs
// (replay.cpp), so that what the fuzzer found stays tested.

#include <cstddef>
#include <cstdint>
#include <string>

#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "yaml_agreement.hpp"

namespace whitted::fuzz {

/// Never throws anything but the loader's own errors (caught here); anything else, a crash, a
/// hang or a sanitizer report is a bug.
inline void run_scene_file_input(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    // The fast reader of YAML's plain subset must read what it reads as libyaml does.
    if (!subset_agrees(text)) __builtin_trap();
    // Includes come from memory, not from the disk: one file that includes nothing and one that
    // includes itself; every other name is refused as a missing file is.
    const scene_file::IncludeResolver resolve = [](const std::string& name, const std::string&) {
        if (name == "room.yaml")
            return scene_file::IncludedFile{"room.yaml", "materials:\n  stone: {phong: {diffuse: 0.7}}\n"
                                                         "objects:\n  - {shape: {plane: {normal: [0, 0, 1]}}, material: stone}\n"};
        if (name == "loop.yaml") return scene_file::IncludedFile{"loop.yaml", "include: loop.yaml\n"};
        throw scene_file::SceneFileError(name, 0, 0, "no such scene file");
    };
    // A sphere set's file too: one small PLY file; every other name is missing.
    const scene_file::DataResolver data_files = [](const std::string& name, const std::string&) {
        if (name == "atoms.ply")
            return scene_file::DataFile{"atoms.ply", scene_file::MappedFile::from_bytes(
                                                         "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                                         "property float z\nproperty float radius\nproperty uchar red\nproperty uchar green\n"
                                                         "property uchar blue\nend_header\n0 0 1 0.5 255 0 0\n1 0 1 0.25 0 255 0\n0 1 1 0.25 0 0 255\n")};
        throw scene_file::SceneFileError(name, 0, 0, "no such file");
    };
    scene_file::LoadedScene loaded;
    try {
        loaded = scene_file::parse(text, "fuzz.yaml", resolve, data_files);
    } catch (const scene_file::SceneFileError&) {
        return;  // refused with a message: what a bad file should get
    }
    // Keep one input's work bounded: a loaded file of many objects is traced no differently.
    if (loaded.scene.object_count() > 64) return;
    Settings settings = loaded.settings;
    settings.samples_per_pixel = 1;
    settings.max_depth = std::min(settings.max_depth, 4);
    try {
        with_described_scene<float>(loaded.scene, 0.5, [&](const auto& scene) {
            Image image(6, 4);
            render(scene, rig_cast<float>(loaded.scene.camera).camera(1.5f), settings, image, RenderOptions{.threads = 1});
            for (int y = 0; y < image.height(); ++y)
                for (int x = 0; x < image.width(); ++x) {
                    const Rgb<float> c = image.at(x, y);
                    if (!(c.r >= 0 && c.g >= 0 && c.b >= 0) || !std::isfinite(c.r + c.g + c.b)) __builtin_trap();  // a NaN pixel
                }
        });
    } catch (const std::invalid_argument&) {
        // A description the library's own checks refuse (a scalar type's range): a clear error too.
    }
}

}  // namespace whitted::fuzz
