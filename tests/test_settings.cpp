// The table of knobs (render/setting_table.hpp) against what it must drive: Settings' members,
// the presets, validation, the scene files' keys, the reference table in docs/scene-format.md
// and the fuzzer's dictionary.

#include <catch2/catch.hpp>

#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include <whitted/render/setting_table.hpp>
#include <whitted/scene_file/scene_file.hpp>

using namespace whitted;

namespace {

/// A value the row admits other than `current`.
double another_value(const SettingRow& row, double current) {
    switch (row.kind) {
    case SettingKind::integer:
    case SettingKind::number: return current == row.high ? row.low : row.high;
    case SettingKind::toggle: return current != 0 ? 0 : 1;
    case SettingKind::choice: return current + 1 < double(row.choice_count()) ? current + 1 : 0;
    }
    return current;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    REQUIRE(in);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The settings section's table, as docs/scene-format.md must hold it.
std::string markdown_table() {
    std::string out = "| key | flag | values | realtime | balanced | reference | what it does |\n|---|---|---|---|---|---|---|\n";
    for (const SettingRow& row : setting_rows) {
        std::string flag = row.flag();
        for (std::string_view alias : row.aliases)
            if (!alias.empty()) flag += "`, `" + std::string(alias);
        if (!row.off_flag.empty()) flag += "`, `" + std::string(row.off_flag);
        out += "| `" + std::string(row.name) + "` | `" + flag + "` | " + row.values();
        for (const double value : row.presets) out += " | " + row.text(value);
        out += " | " + std::string(row.help) + " |\n";
    }
    return out;
}

}  // namespace

TEST_CASE("each row of the settings table reads and writes its own member of Settings", "[settings]") {
    Settings changed;
    std::vector<double> written;
    for (const SettingRow& row : setting_rows) {
        INFO(row.name);
        const double before = row.get(changed);
        CHECK(row.admits(before));  // the defaults are valid
        const double value = another_value(row, before);
        REQUIRE(value != before);
        row.set(changed, value);
        CHECK(row.get(changed) == value);
        written.push_back(value);
    }
    // Every value survives the writes of the rows after it: no two rows share a member.
    for (std::size_t i = 0; i < setting_rows.size(); ++i) {
        INFO(setting_rows[i].name);
        CHECK(setting_rows[i].get(changed) == written[i]);
    }
    CHECK_NOTHROW(changed.validate());
    // The names are unique, and so are the flags they make.
    std::set<std::string_view> names;
    for (const SettingRow& row : setting_rows) CHECK(names.insert(row.name).second);
}

TEST_CASE("the presets are the table's columns, and each validates", "[settings]") {
    for (std::size_t p = 0; p < preset_names.size(); ++p) {
        INFO(preset_names[p]);
        const Settings s = preset(preset_names[p]);
        CHECK_NOTHROW(s.validate());
        for (const SettingRow& row : setting_rows) CHECK(row.get(s) == row.presets[p]);
    }
    // What the presets are documented to be (settings.hpp).
    CHECK(preset("realtime").min_contribution == 0.1);
    CHECK(preset("balanced").samples_per_pixel == 4);
    CHECK(preset("balanced").fresnel == FresnelModel::exact);
    CHECK(preset("reference").samples_per_pixel == 64);
    CHECK(preset("reference").max_depth == 24);
    CHECK_THROWS_WITH(preset("fast"), Catch::Contains("unknown preset 'fast'"));
}

TEST_CASE("validation refuses every knob outside its range, naming it", "[settings]") {
    for (const SettingRow& row : setting_rows) {
        INFO(row.name);
        std::vector<double> bad;
        switch (row.kind) {
        case SettingKind::integer: bad = {row.low - 1, row.high + 1}; break;
        case SettingKind::number: bad = {row.low - 0.5, row.high + 0.5, std::nan("")}; break;
        case SettingKind::toggle: break;  // a bool member holds nothing else
        case SettingKind::choice: bad = {double(row.choice_count())}; break;
        }
        for (const double value : bad) {
            Settings s;
            row.set(s, value);
            CHECK_THROWS_WITH(s.validate(), Catch::Contains("settings: " + std::string(row.name) + " must lie in " + row.values()));
        }
    }
}

TEST_CASE("a scene file's settings take every knob of the table by its name", "[settings][scene_file]") {
    const std::string object = "objects:\n  - {shape: {sphere: {radius: 1}}, material: {phong: {}}}\n";
    for (const SettingRow& row : setting_rows) {
        INFO(row.name);
        const double value = another_value(row, row.get(preset("realtime")));
        std::string text = row.kind == SettingKind::toggle ? (value != 0 ? "true" : "false") : row.text(value);
        const scene_file::LoadedScene loaded =
            scene_file::parse(object + "settings: {preset: realtime, " + std::string(row.name) + ": " + text + "}\n", "s.yaml");
        CHECK(row.get(loaded.settings) == value);
        if (row.kind == SettingKind::integer || row.kind == SettingKind::number) {
            CHECK_THROWS_WITH(scene_file::parse(object + "settings: {" + std::string(row.name) + ": " + row.text(row.high + 1) + "}\n", "s.yaml"),
                              Catch::Contains("settings." + std::string(row.name) + " must lie in"));
        }
    }
    CHECK_THROWS_WITH(scene_file::parse(object + "settings: {noise_octave: 2}\n", "s.yaml"), Catch::Contains("did you mean 'noise_octaves'"));
}

TEST_CASE("docs/scene-format.md's settings table is the table's, and the fuzzer knows every key", "[settings]") {
    const std::string docs = read_file(std::string(WHITTED_SOURCE_DIR) + "/docs/scene-format.md");
    const std::string expected = markdown_table();
    INFO("docs/scene-format.md should hold, under ### settings:\n" << expected);
    CHECK(docs.find(expected) != std::string::npos);
    const std::string dictionary = read_file(std::string(WHITTED_SOURCE_DIR) + "/tests/fuzz/scene.dict");
    for (const SettingRow& row : setting_rows) {
        INFO(row.name);
        std::string entry = "\"";  // appended: GCC 12 warns falsely of overlapping copies in "…" + string
        entry += row.name;
        entry += ":\"";
        CHECK(dictionary.find(entry) != std::string::npos);
    }
}
