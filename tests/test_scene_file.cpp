// Scene files: the lab scenes as YAML render as their built-in twins; every kind of bad file is
// refused with file:line:column and the key path.
#include <catch2/catch.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <variant>
#include <vector>
#include <string>
#include <tuple>

#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "scenes/lab_scenes.hpp"
#include "test_scalars.hpp"
#include "tested_scenes.hpp"
#include "fuzz/scene_file_input.hpp"
#include "scene_file_errors.hpp"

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

TEST_CASE("the built-in scenes are the scene files beside them, and read the same from disk", "[scene_file]") {
    for (const std::string_view name : scenes::fixed_scene_names()) {
        INFO(name);
        const std::filesystem::path path = scene_dir / (std::string(name) + ".yaml");
        std::ifstream in(path, std::ios::binary);
        const std::string on_disk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        CHECK(on_disk == scenes::built_in_file(name)->text);
        // From disk, its includes come from the files beside it.
        const SceneDescription from_disk = scene_file::load(path).scene;
        const SceneDescription& built_in = *scenes::lab_description(name);
        REQUIRE(from_disk.objects.size() == built_in.objects.size());
        for (std::size_t i = 0; i < built_in.objects.size(); ++i) CHECK(from_disk.objects[i].name == built_in.objects[i].name);
        CHECK(from_disk.materials.size() == built_in.materials.size());
        CHECK(from_disk.lights.size() == 1);
        CHECK(from_disk.camera.distance == built_in.camera.distance);
    }
    // lab-glass is lab-demo with the glass ball, lab-full lab-glass with the cone: each includes
    // the one before, and all include the room with its marble floor.
    const auto names = [](std::string_view scene) {
        std::vector<std::string> out;
        for (const ObjectDescription& o : scenes::lab_description(scene)->objects) out.push_back(o.name);
        return out;
    };
    using V = std::vector<std::string>;
    CHECK(names("lab-demo") == V{"marble floor", "red ball", "blue ball", "wood ball"});
    CHECK(names("lab-glass") == V{"marble floor", "red ball", "blue ball", "wood ball", "glass ball"});
    CHECK(names("lab-full") == V{"marble floor", "red ball", "blue ball", "wood ball", "glass ball", "finite cone"});
    CHECK(names("csg") == V{"marble floor", "finite cone", "lens", "bitten sphere"});
    CHECK_THROWS_WITH(scenes::lab_description("lab-room"), Catch::Contains("unknown scene 'lab-room'") && Catch::Contains("lab-demo"));
    CHECK_NOTHROW(scenes::lab_room());
}

namespace {
const std::string one_object = "objects:\n  - {name: ball, shape: {sphere: {radius: 1}}, material: {phong: {diffuse: 0.5}}}\n";

/// A resolver over files held in memory, by name.
scene_file::IncludeResolver in_memory(std::map<std::string, std::string> files) {
    return [files = std::move(files)](const std::string& name, const std::string&) {
        const auto it = files.find(name);
        if (it == files.end()) throw scene_file::SceneFileError(name, 0, 0, "no such scene file");
        return scene_file::IncludedFile{it->first, it->second};
    };
}
}  // namespace

TEST_CASE("an included file adds its materials, lights and objects; the including file's camera and background win", "[scene_file]") {
    const auto resolve = in_memory({{"room.yaml", R"(
camera: {target: [0, 0, 0], distance: 5}
background: [0.1, 0.2, 0.3]
lights: [{position: [1, 2, 3]}]
materials:
  stone: {phong: {diffuse: 0.7}}
  veined: {marble: {map: [{at: 0, material: stone}, {at: 1, material: {phong: {diffuse: 0.1}}}]}}
objects:
  - {name: floor, shape: {plane: {normal: [0, 0, 1]}}, material: veined}
)"},
                                      {"props.yaml", "materials:\n  paint: {phong: {diffuse: [1, 0, 0]}}\n"}});
    const scene_file::LoadedScene s = scene_file::parse(R"(
include: [room.yaml, props.yaml]
camera: {target: [0, 0, 1], distance: 9}
lights: [{position: [4, 5, 6]}]
objects:
  - {name: ball, shape: {sphere: {radius: 1}}, material: stone}
  - {name: red ball, shape: {sphere: {centre: [2, 0, 0], radius: 1}}, material: paint}
)",
                                                        "scene.yaml", resolve);
    REQUIRE(s.scene.objects.size() == 3);
    CHECK(s.scene.objects[0].name == "floor");
    CHECK(s.scene.materials.at(s.scene.objects[1].material).name == "stone");
    CHECK(s.scene.materials.at(s.scene.objects[2].material).name == "paint");
    CHECK(std::holds_alternative<MarbleDescription>(s.scene.materials.at(s.scene.objects[0].material).model));
    CHECK(s.scene.lights.size() == 2);
    CHECK(s.scene.camera.distance == 9);
    CHECK(s.scene.background == Rgb<double>(0.1, 0.2, 0.3));
    CHECK(!s.has_settings);
}

TEST_CASE("a bad include is refused where it is written: missing, cyclic, too deep, or clashing", "[scene_file]") {
    const auto resolve = in_memory({{"loop.yaml", "include: loop2.yaml\n"},
                                    {"loop2.yaml", "include: loop.yaml\n"},
                                    {"paint.yaml", "materials:\n  paint: {phong: {}}\n"},
                                    {"settings.yaml", "settings: {max_depth: 3}\n"},
                                    {"broken.yaml", "materials: [\n"}});
    auto error_with = [&](const std::string& text) -> std::string {
        try {
            scene_file::parse(text + one_object, "scene.yaml", resolve);
        } catch (const scene_file::SceneFileError& e) {
            return e.what();
        }
        FAIL("the file loaded:\n" << text);
        return {};
    };
    CHECK_THAT(error_with("include: [paint.yaml, nowhere.yaml]\n"),
               Catch::StartsWith("scene.yaml:1:23: include[1] 'nowhere.yaml':") && Catch::Contains("no such scene file"));
    CHECK_THAT(error_with("include: loop.yaml\n"), Catch::StartsWith("loop2.yaml:1:10: include 'loop.yaml' includes the file that includes it"));
    CHECK_THAT(error_with("include: settings.yaml\n"), Catch::StartsWith("settings.yaml:1:11: settings belongs in the file rendered"));
    CHECK_THAT(error_with("include: broken.yaml\n"), Catch::StartsWith("broken.yaml:") && Catch::Contains("YAML syntax error"));
    CHECK_THAT(error_with("include: paint.yaml\nmaterials:\n  paint: {phong: {}}\n"),
               Catch::StartsWith("scene.yaml:3:3: materials.paint is defined twice"));
    CHECK_THAT(error_with("include: {file: paint.yaml}\n"), Catch::StartsWith("scene.yaml:1:10: include must be a list"));
    // A chain of distinct files deeper than the limit.
    const scene_file::IncludeResolver chain = [](const std::string& name, const std::string&) {
        return scene_file::IncludedFile{name, "include: " + name + "x\n"};
    };
    CHECK_THROWS_WITH(scene_file::parse("include: a\n" + one_object, "scene.yaml", chain),
                      Catch::Contains("nests includes more than 8 deep"));
    // From disk: a device is not read (it would never end), a directory is refused.
    CHECK_THROWS_WITH(scene_file::parse("include: /dev/zero\n" + one_object, "scene.yaml"), Catch::Contains("is not a regular file"));
    CHECK_THROWS_WITH(scene_file::parse("include: /\n" + one_object, "scene.yaml"), Catch::Contains("is a directory"));
}

// In double: the sanitizer's build (one scalar, float) does not instantiate it.
#if !defined(WHITTED_TEST_ONE_SCALAR)
TEST_CASE("a translated description renders the original's image from a translated camera", "[scene_file]") {
    const Vec3<double> by{16, -8, 4};
    for (const std::string_view name : test::tested_scene_names()) {
        INFO(name);
        // Textures are fields over each object's frame, so they move with it: marble and wood
        // included, the picture must not change.
        const SceneDescription d = *scenes::lab_description(name);
        const SceneDescription moved = translated(d, by);
        CHECK(moved.camera.target == d.camera.target + by);
        CHECK(moved.lights.front().position == d.lights.front().position + by);
        for (const double time : {0.0, 0.35}) {
            const Image here = with_described_scene<double>(d, time, [&](const auto& scene) {
                return render_at<double>(scene, rig_cast<double>(d.camera), 80, 60, Settings{});
            });
            const Image there = with_described_scene<double>(moved, time, [&](const auto& scene) {
                return render_at<double>(scene, rig_cast<double>(moved.camera), 80, 60, Settings{});
            });
            const ImageDifference diff = difference(here, there, 1e-4);
            INFO("time " << time << ": max " << diff.max << ", mean " << diff.mean << ", " << diff.above << " pixels above 1e-4");
            // The same picture up to rounding; a ray grazing a silhouette may land on its
            // other side in a pixel or two.
            CHECK(diff.mean < 1e-5);
            CHECK(diff.above <= 3);
        }
    }
}
#endif

namespace {
using test::scene_file_error;
const auto& error_of = scene_file_error;

const std::string good_object = "objects:\n  - name: ball\n    shape: {sphere: {radius: 1}}\n    material: {phong: {diffuse: 0.5}}\n";
}  // namespace

TEST_CASE("a bad scene file is refused with file:line:column, the key path and what is wrong, one case per kind", "[scene_file]") {
    REQUIRE_NOTHROW(scene_file::parse(good_object, "good.yaml"));
    // YAML syntax.
    CHECK_THAT(error_of("objects: [\n  - {sphere: 1\n"), Catch::StartsWith("bad.yaml:") && Catch::Contains("YAML syntax error"));
    // An unknown key, with the closest known one.
    CHECK(error_of("objects:\n  - name: ball\n    shape: {sphere: {radius: 1}}\n    materail: x\n") ==
          "bad.yaml:4:5: objects[0].materail is not a known key (did you mean 'material'? known: name, shape, material, motion, spheres, mesh)");
    CHECK_THAT(error_of(good_object + "camra: {yaw: 1}\n"), Catch::Contains("camra is not a known key (did you mean 'camera'?"));
    // A wrong type.
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: [1, 2]}}\n    material: {phong: {}}\n"),
               Catch::StartsWith("bad.yaml:2:30: objects[0].shape.sphere.radius must be a number"));
    CHECK_THAT(error_of("objects:\n  - shape: {sphere: {radius: big}}\n    material: {phong: {}}\n"),
               Catch::Contains("radius must be a number, not 'big'"));
    CHECK_THAT(error_of(good_object + "background: [1, 2]\n"), Catch::Contains("background must be a colour: one number (a grey) or a list of three"));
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
               Catch::Contains("bad.yaml:3:47: the alias *s is inside the collection it names (a cycle)"));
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

TEST_CASE("a key given twice in one mapping is an error naming both places", "[scene_file]") {
    // The command line lets the last of a repeated flag win; YAML forbids a repeated key, and a
    // reader that took either would render what the file's author did not mean.
    const std::string objects = "objects:\n  - {shape: {sphere: {radius: 1}}, material: {phong: {diffuse: 0.5}}}\n";
    CHECK(error_of(objects + "settings:\n  max_depth: 0\n  max_depth: 5\n") ==
          "bad.yaml:5:3: the key 'max_depth' is given twice in one mapping (first at line 4, column 3)");
    CHECK(error_of("objects:\n  - {shape: {sphere: {radius: 1, radius: 2}}, material: {phong: {diffuse: 0.5}}}\n") ==
          "bad.yaml:2:34: the key 'radius' is given twice in one mapping (first at line 2, column 23)");
    // A mapping of many keys (found by sorting them, not pair by pair).
    std::string materials = "materials:\n";
    for (int i = 0; i < 20; ++i) materials += "  m" + std::to_string(i) + ": {phong: {diffuse: 0.5}}\n";
    materials += "  m7: {phong: {diffuse: 0.1}}\n";
    CHECK(error_of(materials + objects) == "bad.yaml:22:3: the key 'm7' is given twice in one mapping (first at line 9, column 3)");
    // Equal values under different keys, and equal keys in different mappings, are fine.
    CHECK_NOTHROW(scene_file::parse(objects + "settings: {max_depth: 2, samples_per_pixel: 2}\n", "good.yaml"));
    CHECK_NOTHROW(scene_file::parse("objects:\n  - {shape: {sphere: {radius: 1}}, material: {phong: {diffuse: 0.5}}}\n"
                                    "  - {shape: {sphere: {radius: 1}}, material: {phong: {diffuse: 0.5}}}\n",
                                    "good.yaml"));
}

TEST_CASE("suggestions go by meaning where spelling misleads, and messages say what is accepted", "[scene_file]") {
    const std::string objects = "objects:\n  - {shape: {sphere: {radius: 1}}, material: {phong: {diffuse: 0.5}}}\n";
    // By edit distance `fov` is nearest `from`; it means the field of view.
    CHECK_THAT(error_of(objects + "camera: {fov: 1}\n"), Catch::Contains("camera.fov is not a known key (did you mean 'vertical_fov'?"));
    CHECK_THAT(error_of(objects + "settings: {depth: 3}\n"), Catch::Contains("(did you mean 'max_depth'?"));
    CHECK_THAT(error_of(objects + "lights: [{position: [0, 0, 5], color: 1}]\n"), Catch::Contains("(did you mean 'colour'?"));
    CHECK_THAT(error_of("objects:\n  - {shape: {sphere: {radius: 1}}, material: {phong: {transparency: 0.5}}}\n"),
               Catch::Contains("objects[0].material.phong.transparency is not a key of phong: a material that lets light through is {glass: {...}}"));
    // A colour is one number or three: the message says both.
    CHECK_THAT(error_of(objects + "background: [0.1, 0.2]\n"), Catch::Contains("background must be a colour: one number (a grey) or a list of three"));
    CHECK_NOTHROW(scene_file::parse(objects + "background: 0.2\n", "good.yaml"));
}

TEST_CASE("a scene file's camera takes an up vector, and refuses one along the view", "[scene_file][camera]") {
    const std::string objects = "objects:\n  - {shape: {sphere: {radius: 1}}, material: {phong: {diffuse: 0.5}}}\n";
    const SceneDescription rolled = scene_file::parse(objects + "camera: {from: [0, -5, 0], to: [0, 0, 0], up: [1, 0, 1]}\n").scene;
    CHECK(rolled.camera.up.x == Approx(std::sqrt(0.5)));
    CHECK(rolled.camera.up.z == Approx(std::sqrt(0.5)));
    // The picture's up is 45 degrees off +z, towards +x: the camera's film up is (1, 0, 1)/√2.
    const Camera<double> camera = rolled.camera.camera(1.0);
    const Vec3<double> up = normalize(camera.up());
    CHECK(up.x == Approx(std::sqrt(0.5)));
    CHECK(up.z == Approx(std::sqrt(0.5)));
    CHECK(scene_file::parse(objects).scene.camera.up == Vec3<double>{0, 0, 1});
    CHECK_THAT(test::scene_file_error(objects + "camera: {from: [0, -5, 0], to: [0, 0, 0], up: [0, 1, 0]}\n"),
               Catch::Contains("camera.up lies along the view"));
    CHECK_THAT(test::scene_file_error(objects + "camera: {up: [0, 0, 0]}\n"), Catch::Contains("camera.up must not be zero"));
}

TEST_CASE("a glass material that no object uses leaves the scene opaque and renderable", "[scene_file]") {
    const scene_file::LoadedScene loaded = scene_file::parse(
        "materials:\n  unused: {glass: {transparency: 0.5}}\n  stone: {phong: {diffuse: 0.7}}\n"
        "objects:\n  - {shape: {sphere: {radius: 1}}, material: stone}\n",
        "unused.yaml");
    CHECK_FALSE(loaded.scene.transmits());
    with_described_scene<float>(loaded.scene, 0.0, [](const auto& scene) {
        using SceneT = std::remove_cvref_t<decltype(scene)>;
        // Opaque, unless the build compiles one described scene type for all (the sanitizer's).
        CHECK(std::is_same_v<SceneT, DescribedScene<float, !described_scene_types_by_transparency, !described_scene_types_by_transparency>>);
        CHECK(scene.object_count() == 1);
    });
}

TEST_CASE("the decimal grammar of the stream fallback accepts exactly what from_chars reads whole", "[scene_file]") {
    // The fallback for libraries without floating-point from_chars checks the grammar itself;
    // where from_chars exists it is the truth the grammar must agree with.
    const std::vector<std::string> texts = {
        "0", "1", "-1", "1.", ".5", "-.5", "1.5e3", "1.5E-3", "1e+3", "1e", "1e+", "e3", ".", "-", "",
        "1.2.3", "1e3.5", "--1", "+1", " 1", "1 ", "0x10", "inf", "-INF", "Infinity", "infin", "nan",
        "NaN(abc_1)", "nan()", "nan(a-b)", "nan(", "1e-400", "4.9406564584124654e-324", "1e400", "00012", "1_000"};
    for (const std::string& t : texts) {
        INFO("'" << t << "'");
        bool whole = false;
#if defined(__cpp_lib_to_chars)
        double v = 0;
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
        whole = ec != std::errc::invalid_argument && end == t.data() + t.size() && !t.empty();
#else
        // No from_chars to compare with: the grammar's own rule, spelt out for each text.
        const std::vector<std::string> accepted = {"0", "1", "-1", "1.", ".5", "-.5", "1.5e3", "1.5E-3", "1e+3", "inf", "-INF",
                                                   "Infinity", "nan", "NaN(abc_1)", "nan()", "1e-400", "4.9406564584124654e-324",
                                                   "1e400", "00012"};
        whole = std::find(accepted.begin(), accepted.end(), t) != accepted.end();
#endif
        CHECK(scene_file::detail::is_decimal_syntax(t) == whole);
        // What is read is what the C library's strtod reads (the process is in the C locale).
        double read = 0;
        if (scene_file::detail::decode_decimal(t, read)) {
            const double expected = std::strtod(t.c_str(), nullptr);
            CHECK(std::signbit(read) == std::signbit(expected));
            if (std::isnan(expected)) CHECK(std::isnan(read));
            else CHECK(read == expected);
        }
    }
}

TEST_CASE("a number below double's smallest reads as zero, one above its largest as not finite", "[scene_file]") {
    const auto error = [](const std::string& radius) {
        try {
            scene_file::parse("objects:\n  - {shape: {sphere: {radius: " + radius + "}}, material: {phong: {}}}\n", "n.yaml");
        } catch (const scene_file::SceneFileError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK_THAT(error("1e-400"), Catch::Contains("objects[0].shape.sphere.radius must be greater than 0 (is 0)"));
    CHECK_THAT(error("-1e-400"), Catch::Contains("must be greater than 0 (is -0)"));
    CHECK_THAT(error("1e400"), Catch::Contains("radius must be a finite number"));
    CHECK(error("1e-3").empty());
    // An open lower end and an upper one: the message names the end that was crossed, not
    // double's largest.
    CHECK_THAT(error("2e15"), Catch::Contains("objects[0].shape.sphere.radius must be at most 1e+15 (is 2e+15)"));
    // 1e-300 is a double, but no float: refused as the float scene would refuse it.
    CHECK_THAT(error("1e-300"), Catch::Contains("radius cannot be built") || Catch::Contains("shape cannot be built"));
}

// --- files from strangers: what a file may ask of the reader is bounded ----------------------

namespace {

std::string limit_error(const std::string& text, const scene_file::LoadLimits& limits = {}) {
    try {
        scene_file::parse(text, "hostile.yaml", scene_file::detail::include_from_disk, scene_file::detail::data_from_disk, limits);
    } catch (const scene_file::SceneFileError& e) {
        return e.what();
    }
    return "";
}

const std::string one_ball = "materials: {m: {phong: {diffuse: 0.5}}}\nobjects:\n  - {material: m, shape: {sphere: {radius: 1}}}\n";

}  // namespace

TEST_CASE("aliases that would expand a file past the limit are refused while it is parsed, before any of it is read", "[scene_file][limits]") {
    // Seven levels of ten aliases each: 10^7 spheres if expanded, from under a kilobyte.
    std::string laughs = "materials: {m: {phong: {}}}\nobjects:\n  - {material: m, shape: &s0 {sphere: {radius: 1}}}\n";
    for (int level = 1; level <= 7; ++level) {
        std::string operands;
        for (int i = 0; i < 10; ++i) {
            operands += i ? ", *s" : "*s";
            operands += std::to_string(level - 1);
        }
        laughs += "  - {material: m, shape: &s" + std::to_string(level) + " {union: [" + operands + "]}}\n";
    }
    REQUIRE(laughs.size() < 1000);
    // Refused by the parser within the sixth level's list (line 9), where the aliases pass 10^6 nodes,
    // before any node is expanded: the message comes from YamlDocument, which expands nothing.
    CHECK_THAT(limit_error(laughs), Catch::Contains("hostile.yaml:9:") &&
                                        Catch::Contains("aliases expand the document by more than 1000000 nodes (the scene-file limit 'alias_nodes')"));
    // Within the limit an alias is the node it names; a lower limit refuses the same file.
    const std::string reused = "materials: {m: {phong: {}}}\nobjects:\n  - &o {material: m, shape: {sphere: {radius: 1}}}\n  - *o\n  - *o\n";
    CHECK(limit_error(reused).empty());
    scene_file::LoadLimits tight;
    tight.alias_nodes = 10;
    CHECK_THAT(limit_error(reused, tight), Catch::Contains("hostile.yaml:5:5: aliases expand the document by more than 10 nodes"));
    // An alias inside the collection it names would be a tree without end.
    CHECK_THAT(limit_error("objects:\n  - &c {material: m, shape: {union: [*c, *c]}}\n"),
               Catch::Contains("hostile.yaml:2:38: the alias *c is inside the collection it names (a cycle)"));
}

TEST_CASE("nesting deeper than the limit is refused where it crosses it", "[scene_file][limits]") {
    const std::string deep = "objects: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
    CHECK_THAT(limit_error(deep), Catch::Contains("hostile.yaml:1:137: nests collections more than 128 deep (the scene-file limit 'depth')"));
    std::string map = "objects:\n";
    for (int i = 0; i < 200; ++i) map += std::string(std::size_t(i), ' ') + "a:\n";
    CHECK_THAT(limit_error(map), Catch::Contains("more than 128 deep"));
    scene_file::LoadLimits shallower;
    shallower.depth = 20;
    CHECK_THAT(limit_error(deep, shallower), Catch::Contains("hostile.yaml:1:29: nests collections more than 20 deep"));
}

TEST_CASE("objects, lights and knots beyond their limits are refused at the first one too many", "[scene_file][limits]") {
    std::string lights = "materials: {m: {phong: {}}}\nlights:\n  - &l {position: [0, 0, 5]}\n";
    for (int i = 0; i < 1000; ++i) lights += "  - *l\n";
    lights += "objects:\n  - {material: m, shape: {sphere: {radius: 1}}}\n";
    CHECK_THAT(limit_error(lights), Catch::Contains("lights[1000] makes more than 1000 lights (the scene-file limit 'lights')"));
    scene_file::LoadLimits more;
    more.lights = 1001;
    CHECK(limit_error(lights, more).empty());
    scene_file::LoadLimits two;
    two.objects = 2;
    const std::string three = one_ball + "  - {material: m, shape: {sphere: {radius: 2}}}\n  - {material: m, shape: {sphere: {radius: 3}}}\n";
    CHECK_THAT(limit_error(three, two), Catch::Contains("hostile.yaml:5:5: objects[2] makes more than 2 objects (the scene-file limit 'objects')"));
    std::string knots = "objects:\n  - {shape: {sphere: {radius: 1}}, material: {marble: {map: [";
    for (int i = 0; i < 1025; ++i) {
        knots += i ? ", {at: " : "{at: ";
        knots += std::to_string(i) + ", material: {phong: {}}}";
    }
    knots += "]}}}\n";
    CHECK_THAT(limit_error(knots), Catch::Contains("map has more than 1024 knots (the scene-file limit 'knots')"));
}

TEST_CASE("a scene file larger than the limit, or not a regular file, is refused before it is read", "[scene_file][limits]") {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                      ("whitted-limits-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "ball.yaml") << one_ball;
    scene_file::LoadLimits small;
    small.file_bytes = 50;
    CHECK_THROWS_WITH(scene_file::load(dir / "ball.yaml", small),
                      Catch::Contains("ball.yaml: has " + std::to_string(one_ball.size()) + " bytes, more than 50 bytes (the scene-file limit 'file_bytes')"));
    CHECK(scene_file::load(dir / "ball.yaml").scene.objects.size() == 1);
    // An included file counts on its own.
    std::ofstream(dir / "includes.yaml") << "include: ball.yaml\n";
    CHECK_THROWS_WITH(scene_file::load(dir / "includes.yaml", small),
                      Catch::Contains("includes.yaml:1:10: include 'ball.yaml': ") &&
                          Catch::Contains("ball.yaml: has " + std::to_string(one_ball.size()) + " bytes, more than 50 bytes"));
    if (std::filesystem::exists("/dev/zero")) {
        std::filesystem::create_symlink("/dev/zero", dir / "zero.yaml");
        CHECK_THROWS_WITH(scene_file::load(dir / "zero.yaml"), Catch::Contains("zero.yaml: is not a regular file"));
    }
    std::filesystem::remove_all(dir);
}

TEST_CASE("values are checked in the precision the scene is built in: what float cannot hold is refused at its key", "[scene_file][limits]") {
    const std::string head = "materials: {m: {phong: {}}}\nobjects:\n  - {material: m, shape: ";
    CHECK_THAT(limit_error(head + "{sphere: {radius: 1e-300}}}\n"),
               Catch::Contains("hostile.yaml:3:26: objects[0].shape cannot be built: whitted::Sphere: radius must be positive and finite"));
    CHECK_THAT(limit_error(head + "{plane: {normal: [1e-40, 0, 1e-40]}}}\n"), Catch::Contains("objects[0].shape cannot be built: whitted::Plane"));
    CHECK_THAT(limit_error(head + "{transform: {scale: 1e12, shape: {transform: {scale: 1e12, shape: {sphere: {radius: 1}}}}}}}\n"),
               Catch::Contains("objects[0].shape cannot be built"));
    CHECK_THAT(limit_error("camera: {from: [1e-30, 0, 0], to: [0, 0, 0]}\n" + one_ball),
               Catch::Contains("hostile.yaml:1:9: camera cannot be built: whitted::Camera"));
    // A solid the CSG tree cannot hold is refused at its shape, not by the core when it is built.
    std::string spheres;
    for (int i = 0; i < 33; ++i) {
        spheres += i ? ", {sphere: {centre: [" : "{sphere: {centre: [";
        spheres += std::to_string(i) + ", 0, 0], radius: 0.4}}";
    }
    CHECK_THAT(limit_error(head + "{union: [" + spheres + "]}}\n"),
               Catch::Contains("objects[0].shape cannot be built: whitted::CsgTree: the solid could cross a line more than 32 times"));
}

TEST_CASE("a flat list of CSG operands is as deep as its logarithm, and hits where the operation's definition says", "[scene_file][csg]") {
    // 40 balls along x, intersected as one flat list.
    std::string flat;
    for (int i = 0; i < 40; ++i) {
        flat += i ? ", {sphere: {centre: [" : "{sphere: {centre: [";
        flat += std::to_string(0.01 * i) + ", 0, 0], radius: " + std::to_string(1 + 0.01 * i) + "}}";
    }
    const SceneDescription balanced = scene_file::parse("materials: {m: {phong: {}}}\nobjects:\n  - {material: m, shape: {intersection: [" + flat + "]}}\n").scene;
    const auto tree = DescribedSceneBuilder<double, true>::compiled_shape(balanced.objects.at(0).shape);
    const auto& csg = std::get<CsgTree<double>>(tree);
    CHECK(csg.depth() <= 7);  // 40 leaves: ceil(log2 40) + 1
    // Every ray's hit is the one the intersection's definition gives: the largest entry and the
    // smallest exit over the balls, from an independent computation.
    std::uint64_t state = 3;
    const auto uniform = [&](double lo, double hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
    };
    int hits = 0;
    for (int n = 0; n < 2000; ++n) {
        const Vec3<double> origin{uniform(-5, 5), uniform(-5, 5), -8};
        const Vec3<double> direction = normalize(Vec3<double>{0, 0, 0} - origin + Vec3<double>{uniform(-0.5, 0.5), uniform(-0.5, 0.5), 0});
        double enter = 0, leave = std::numeric_limits<double>::infinity();
        for (int i = 0; i < 40; ++i) {
            const Vec3<double> c{0.01 * i, 0, 0};
            const double r = 1 + 0.01 * i;
            const Vec3<double> oc = origin - c;
            const double b = dot(oc, direction), disc = b * b - (dot(oc, oc) - r * r);
            if (disc < 0) {
                leave = -1;
                break;
            }
            enter = std::max(enter, -b - std::sqrt(disc));
            leave = std::min(leave, -b + std::sqrt(disc));
        }
        const ShapeHit<double> hit = csg.intersect(Ray<double>{origin, direction}, std::numeric_limits<double>::infinity());
        if (enter < leave) {
            REQUIRE(hit.hit());
            CHECK(hit.t == Approx(enter).epsilon(1e-9));
            ++hits;
        } else {
            CHECK_FALSE(hit.hit());
        }
    }
    CHECK(hits > 200);
}

TEST_CASE("an error is one bounded line, whatever the file quotes back", "[scene_file][limits]") {
    const std::string huge(10'000'000, '7');
    const std::string message = limit_error("objects:\n  - {material: m, shape: {sphere: {radius: x" + huge + "}}}\n");
    CHECK_THAT(message, Catch::StartsWith("hostile.yaml:2:") && Catch::Contains("radius must be a number") && Catch::Contains("characters ...]"));
    CHECK(message.size() <= 420);
    const std::string key = limit_error("objects:\n  - {material: m, \"sha\\npe\": {sphere: {radius: 1}}}\n");
    CHECK(key.find('\n') == std::string::npos);
    CHECK_THAT(key, Catch::Contains("sha\\npe"));
}

TEST_CASE("plain spheres read while the file is parsed make the picture the same spheres make as objects", "[scene_file]") {
    // A sphere with a Phong or glass material written inline, and nothing else, is read as the
    // parse reaches it into a set of such spheres (a generated file holds millions: their tree
    // is never kept). The same spheres given names go the way of every other object; named as
    // the set names its spheres, the two files must render alike, bit for bit.
    std::string plain = "camera: {target: [0, 0, 0.5], yaw: 0.4, pitch: 0.35, distance: 7}\nlights:\n  - {position: [3, -4, 8]}\n"
                        "materials:\n  floor: {phong: {diffuse: 0.6, reflectivity: 0.2}}\nobjects:\n"
                        "  - {shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n";
    std::string named = plain;
    std::uint64_t state = 7;
    const auto uniform = [&state](double lo, double hi) {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return lo + (hi - lo) * double(state >> 11) * 0x1p-53;
    };
    for (int i = 1; i <= 30; ++i) {
        char shape[160], material[200];
        std::snprintf(shape, sizeof shape, "{sphere: {centre: [%.6f, %.6f, %.6f], radius: %.4f}}", uniform(-2, 2), uniform(-2, 2),
                      uniform(0.3, 1.2), uniform(0.1, 0.4));
        if (i % 5 == 0)
            std::snprintf(material, sizeof material, "{glass: {diffuse: %.3f, transparency: 0.7, reflectivity: 0.1, index_of_refraction: 1.4}}",
                          uniform(0, 0.2));
        else
            std::snprintf(material, sizeof material, "{phong: {diffuse: [%.3f, %.3f, %.3f], reflectivity: %.2f}}", uniform(0.1, 1),
                          uniform(0.1, 1), uniform(0.1, 1), uniform(0, 0.5));
        plain += std::string("  - {shape: ") + shape + ", material: " + material + "}\n";
        named += "  - {name: 'object [" + std::to_string(i) + "]', shape: " + shape + ", material: " + material + "}\n";
    }
    const scene_file::LoadedScene a = scene_file::parse(plain, "plain.yaml");
    const scene_file::LoadedScene b = scene_file::parse(named, "named.yaml");
    REQUIRE(a.scene.objects.size() == 1);
    REQUIRE(a.scene.sphere_sets.size() == 1);
    const SphereSetDescription& set = a.scene.sphere_sets[0];
    REQUIRE(set.size() == 30);
    CHECK(set.name_of(0) == "object [1]");
    CHECK(set.name_of(29) == "object [30]");
    REQUIRE(b.scene.objects.size() == 31);
    CHECK(b.scene.sphere_sets.empty());
    CHECK(a.scene.transmits());
    CHECK(a.scene.object_count() == b.scene.object_count());
    for (std::size_t i = 0; i < 30; ++i) {
        CHECK(set.centres[i] == b.scene.objects[i + 1].shape.centre);
        CHECK(set.radii[i] == b.scene.objects[i + 1].shape.radius);
    }
    const auto picture = [&]<class T>(const SceneDescription& d, std::type_identity<T>) {
        return with_described_scene<T>(d, 0.0, [&](const auto& scene) {
            Image image(64, 48);
            render(scene, rig_cast<T>(d.camera).camera(T(64) / T(48)), preset("balanced"), image, RenderOptions{.threads = 1});
            return image;
        });
    };
    const auto differing = [](const Image& p, const Image& q) { return difference(p, q).above; };  // pixels that differ at all
    const Image float_picture = picture(a.scene, std::type_identity<float>{});
    CHECK(differing(float_picture, picture(b.scene, std::type_identity<float>{})) == 0);
#if !defined(WHITTED_TEST_ONE_SCALAR)
    CHECK(differing(picture(a.scene, std::type_identity<double>{}), picture(b.scene, std::type_identity<double>{})) == 0);
#endif
    SceneDescription floor_only = a.scene;
    floor_only.sphere_sets.clear();
    CHECK(differing(float_picture, picture(floor_only, std::type_identity<float>{})) > std::size_t(64 * 48 / 10));  // the spheres are seen
}

TEST_CASE("plain spheres read during the parse are checked, counted and located as every object is", "[scene_file]") {
    const std::string head = "objects:\n  - {shape: {plane: {normal: [0, 0, 1]}}, material: {phong: {diffuse: 0.5}}}\n";
    const std::string ball = "  - {shape: {sphere: {radius: 0.5}}, material: {phong: {diffuse: 0.5}}}\n";
    CHECK(error_of(head + ball + "  - {shape: {sphere: {radius: -1}}, material: {phong: {diffuse: 0.5}}}\n") ==
          "bad.yaml:4:31: objects[2].shape.sphere.radius must be greater than 0 (is -1)");
    CHECK(error_of(head + "  - {shape: {sphere: {radius: 1}}, material: {glass: {transparency: 0.8, reflectivity: 0.5}}}\n") ==
          "bad.yaml:3:69: objects[1].material.glass.transparency plus reflectivity must not exceed 1 (a surface makes no light)");
    CHECK_THAT(error_of(head + "  - {shape: {sphere: {radius: 1}}, material: {phong: {difuse: 0.5}}}\n"),
               Catch::StartsWith("bad.yaml:3:55: objects[1].material.phong.difuse is not a known key (did you mean 'diffuse'?"));
    // In float a radius of 1e-300 is no sphere: refused at the shape, as for any object.
    CHECK_THAT(error_of(head + "  - {shape: {sphere: {radius: 1e-300}}, material: {phong: {diffuse: 0.5}}}\n"),
               Catch::StartsWith("bad.yaml:3:13: objects[1].shape cannot be built"));
    // The object limit counts them while the file is read.
    scene_file::LoadLimits limits;
    limits.objects = 3;
    std::string four = head;
    for (int i = 0; i < 3; ++i) four += ball;
    try {
        scene_file::parse(four, "bad.yaml", scene_file::detail::include_from_disk, scene_file::detail::data_from_disk, limits);
        FAIL("four objects loaded under a limit of three");
    } catch (const scene_file::SceneFileError& e) {
        CHECK(std::string(e.what()) == "bad.yaml:5:5: objects[3] makes more than 3 objects (the scene-file limit 'objects')");
    }
    // A named material, a motion, an anchor: not plain, read as objects from the tree; an alias
    // of an anchored sphere is the same sphere again.
    const scene_file::LoadedScene loaded = scene_file::parse(
        "materials:\n  red: {phong: {diffuse: [1, 0, 0]}}\nobjects:\n  - {shape: {sphere: {radius: 1}}, material: red}\n"
        "  - &s {shape: {sphere: {centre: [3, 0, 0], radius: 1}}, material: {phong: {diffuse: 0.5}}}\n  - *s\n" + ball,
        "good.yaml");
    CHECK(loaded.scene.objects.size() == 3);
    CHECK(loaded.scene.objects[2].shape.centre.x == 3);
    CHECK(loaded.scene.objects[2].name == "object [2]");
    REQUIRE(loaded.scene.sphere_sets.size() == 1);
    CHECK(loaded.scene.sphere_sets[0].name_of(0) == "object [3]");
    // A file the subset's reader declines late is read again by libyaml: its spheres once.
    std::string late = head;
    for (int i = 0; i < 5; ++i) late += ball;
    late += "background: &grey 0.2\n";
    CHECK(scene_file::parse(late, "late.yaml").scene.sphere_sets.at(0).size() == 5);
}
