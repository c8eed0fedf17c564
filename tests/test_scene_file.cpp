// Scene files: the lab scenes as YAML render as their built-in twins; every kind of bad file is
// refused with file:line:column and the key path.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>

#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "test_scalars.hpp"
#include "tested_scenes.hpp"
#include "fuzz/scene_file_input.hpp"

using namespace whitted;

namespace {

const std::filesystem::path scene_dir = WHITTED_EXAMPLE_SCENES;

template <class T, class SceneT>
Image render_at(const SceneT& scene, const OrbitRig<T>& rig, int width, int height, const Settings& settings) {
    Image image(width, height);
    render(scene, rig.camera(T(width) / T(height)), settings, image);
    return image;
}

}  // namespace

TEMPLATE_TEST_CASE("each lab scene's file renders the image of its built-in twin", "[scene_file]", WHITTED_TEST_SCALARS) {
    using T = TestType;
    const Settings settings;  // realtime: one sample, filtered textures
    // Every lab scene in the release build (tests/tested_scenes.hpp).
    test::for_each_tested_scene([&](auto twin) {
        using Entry = decltype(twin);
        const std::string name(Entry::name);
        INFO(name);
        const scene_file::LoadedScene loaded = scene_file::load(scene_dir / (name + ".yaml"));
        for (const double time : {0.0, 0.35, 0.9}) {
            INFO("time " << time);
            const auto lab = Entry::template build<T>(time);
            const Image built_in = render_at<T>(lab.scene, lab.rig, 160, 120, settings);
            const Image from_file = with_described_scene<T>(loaded.scene, time, [&](const auto& scene) {
                CHECK(std::remove_cvref_t<decltype(scene)>::may_transmit == scenes::has_glass<Entry>);
                return render_at<T>(scene, rig_cast<T>(loaded.scene.camera), 160, 120, settings);
            });
            const ImageDifference d = difference(from_file, built_in);
            INFO("max " << d.max << ", mean " << d.mean);
            CHECK(d.mean <= 1e-5);
        }
    });
}

namespace {
/// The message a bad file gets; fails the test if it loads.
std::string error_of(const std::string& text) {
    try {
        scene_file::parse(text, "bad.yaml");
    } catch (const scene_file::SceneFileError& e) {
        return e.what();
    }
    FAIL("the file loaded:\n" << text);
    return {};
}

const std::string good_object = "objects:\n  - name: ball\n    shape: {sphere: {radius: 1}}\n    material: {phong: {diffuse: 0.5}}\n";
}  // namespace

TEST_CASE("a bad scene file is refused with file:line:column, the key path and what is wrong, one case per kind", "[scene_file]") {
    REQUIRE_NOTHROW(scene_file::parse(good_object, "good.yaml"));
    // YAML syntax.
    CHECK_THAT(error_of("objects: [\n  - {sphere: 1\n"), Catch::StartsWith("bad.yaml:") && Catch::Contains("YAML syntax error"));
    // An unknown key, with the closest known one.
    CHECK(error_of("objects:\n  - name: ball\n    shape: {sphere: {radius: 1}}\n    materail: x\n") ==
          "bad.yaml:4:5: objects[0].materail is not a known key (did you mean 'material'? known: name, shape, material, motion)");
    CHECK_THAT(error_of(good_object + "camra: {yaw: 1}\n"), Catch::Contains("camra is not a known key (did you mean 'camera'?"));
    // A wrong type.
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: [1, 2]}}\n    material: {phong: {}}\n"),
               Catch::StartsWith("bad.yaml:2:30: objects[0].shape.sphere.radius must be a number"));
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: big}}\n    material: {phong: {}}\n"),
               Catch::Contains("radius must be a number, not 'big'"));
    CHECK_THAT(error_of(good_object + "background: [1, 2]\n"), Catch::Contains("background must be a list of three numbers"));
    // Out of range, and not finite.
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: 1}}\n    material: {glass: {transparency: 0.9, index_of_refraction: 500}}\n"),
               Catch::StartsWith("bad.yaml:3:64: objects[0].material.glass.index_of_refraction must lie in [0.001, 100] (is 500)"));
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: -1}}\n    material: {phong: {}}\n"),
               Catch::Contains("radius must be greater than 0"));
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: .nan}}\n    material: {phong: {}}\n"),
               Catch::Contains("radius must be a finite number"));
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {centre: [0, .inf, 0], radius: 1}}\n    material: {phong: {}}\n"),
               Catch::Contains("objects[0].shape.sphere.centre[1] must be a finite number"));
    CHECK_THAT(error_of(good_object + "settings: {max_depth: 100}\n"), Catch::Contains("settings.max_depth must lie in [0, 64]"));
    // An unknown material.
    CHECK_THAT(error_of("materials:\n  red: {phong: {}}\nobjects:\n  - shape: {sphere: {radius: 1}}\n    material: blue\n"),
               Catch::StartsWith("bad.yaml:5:15: objects[0].material names no material (defined: red)"));
    // A missing required key.
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {centre: [0, 0, 0]}}\n    material: {phong: {}}\n"),
               Catch::Contains("objects[0].shape.sphere needs the key 'radius'"));
    CHECK_THAT(error_of("lights: []\n"), Catch::Contains("needs the key 'objects'"));
    // A CSG tree too deep, and one made cyclic by an alias.
    std::string deep = "objects:\n  - material: {phong: {}}\n    shape: ";
    for (int i = 0; i < 40; ++i) deep += "{transform: {translate: [0, 0, 0], shape: ";
    deep += "{sphere: {radius: 1}}";
    for (int i = 0; i < 40; ++i) deep += "}}";
    CHECK_THAT(error_of(deep + "\n"), Catch::Contains("nests shapes more than 32 deep"));
    CHECK_THAT(error_of("objects:\n  - material: {phong: {}}\n    shape: &s {union: [{sphere: {radius: 1}}, *s]}\n"),
               Catch::Contains("more than 32 deep") || Catch::Contains("YAML"));
}

TEST_CASE("YAML anchors and aliases reuse materials and shapes", "[scene_file]") {
    const scene_file::LoadedScene s = scene_file::parse(R"(
materials:
  paint: &paint {phong: {diffuse: [0.2, 0.4, 0.6], reflectivity: 0.3}}
objects:
  - name: a
    shape: &ball {sphere: {centre: [0, 0, 1], radius: 0.5}}
    material: *paint
  - name: b
    shape: {transform: {translate: [2, 0, 0], shape: *ball}}
    material: paint
settings: {preset: balanced, max_depth: 7}
)");
    REQUIRE(s.scene.objects.size() == 2);
    CHECK(s.scene.objects[1].shape.children.at(0).radius == 0.5);
    const auto& inline_paint = std::get<LightingProperties<double>>(s.scene.materials.at(s.scene.objects[0].material).model);
    CHECK(inline_paint.reflectivity == 0.3);
    CHECK(s.scene.objects[1].material == 0);
    REQUIRE(s.has_settings);
    CHECK(s.settings.samples_per_pixel == 4);  // from the preset
    CHECK(s.settings.max_depth == 7);
}

TEST_CASE("the fuzz corpus loads or is refused cleanly, and what loads renders without NaN", "[scene_file][fuzz]") {
    // tests/fuzz/corpus: the example scenes and what libFuzzer kept (tests/fuzz/run.sh), the
    // inputs that once crashed among them. A crash, a sanitizer report or a NaN pixel (a trap
    // in run_scene_file_input) fails the run.
    int inputs = 0;
    for (const auto& entry : std::filesystem::directory_iterator(WHITTED_FUZZ_CORPUS)) {
        if (!entry.is_regular_file()) continue;
        std::ifstream in(entry.path(), std::ios::binary);
        const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        fuzz::run_scene_file_input(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
        ++inputs;
    }
    CHECK(inputs > 600);
}
