// The subset's YAML reader against libyaml: what the subset reads, libyaml reads into the same
// tree (kinds, scalars, marks); what it declines, libyaml reads or refuses as before; and the
// files programs generate are in the subset.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <whitted/scene_file/yaml_document.hpp>

#include "fuzz/yaml_agreement.hpp"

namespace {
using whitted::fuzz::libyaml_outcome;
using whitted::fuzz::subset_outcome;
using whitted::scene_file::YamlDocument;

bool agrees(const std::string& text, bool* declined = nullptr) {
    std::string trees;
    if (whitted::fuzz::subset_agrees(text, declined, &trees)) return true;
    UNSCOPED_INFO("text:\n" << text << "\n" << trees);
    return false;
}

std::string read_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}
}  // namespace

TEST_CASE("yaml subset: the forms generators write are read, and read as libyaml reads them", "[scene_file][yaml]") {
    const std::vector<std::string> in_subset = {
        "a: 1\n",
        "a: 1",
        "# a comment\n\na: [1, 2.5, -3e-4]  # after\nb: {c: d, e: 'f g', h: \"i\\\"j\\n\"}\n",
        "objects:\n  - {shape: {sphere: {centre: [1.0000, -2.5000, 0.3000], radius: 0.250}}, material: floor}\n"
        "  - {name: floor, shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n",
        "objects:\n- a: 1\n  b: [x, y]\n- c: ~\nnext: null\n",  // a sequence not indented under its key (PyYAML's)
        "a:\n  b:\n    c: 1\n  d: 2\ne: 3\n",
        "- - 1\n  - 2\n- 3\n",
        "a: {b: [1,\n      2], c: 3}\n",
        "'quoted key': 1\n\"other\": 'it''s'\n",
        "a : 1\nb:   x y  # z\n",
        "a: []\nb: {}\nc: [[], [{}]]\n",
        "url: http://example.com/a#b\n",
        "- x\n",
        "plain\n",
        "a: [1 2]\n",  // one scalar with a space in it
    };
    for (const std::string& text : in_subset) {
        INFO(text);
        bool declined = false;
        CHECK(agrees(text, &declined));
        CHECK_FALSE(declined);
    }
}

TEST_CASE("yaml subset: what lies outside it is declined, and libyaml reads it", "[scene_file][yaml]") {
    const std::vector<std::string> outside = {
        "a: &x 1\nb: *x\n",           // anchors and aliases
        "a: !!str 1\n",               // a tag
        "%YAML 1.1\n---\na: 1\n",     // a directive
        "---\na: 1\n",                // a document marker
        "a: |\n  text\n",             // a block scalar
        "? a\n: 1\n",                 // a complex key
        "a: one\n  two\n",            // a plain scalar on two lines
        "a: 'one\n  two'\n",          // a quoted one
        "a:\nb: 1\n",                 // an empty value
        "a: [1, 2, ]\n",              // a trailing comma
        "a:\t1\n",                    // a tab
        "a: 1\r\n",                   // CR LF
        "name: caf\xc3\xa9\n",        // UTF-8
        "a: \"\\u00e9\"\n",           // a Unicode escape
        "[a, b]: 1\n",                // a flow collection as a key
        "",                           // no document
        "# only a comment\n",
    };
    for (const std::string& text : outside) {
        INFO(text);
        CHECK_FALSE(YamlDocument::parse_subset(text));
        // parse() falls back on libyaml, which reads it as it always did.
        const std::string reference = libyaml_outcome(text);
        CHECK(*whitted::fuzz::yaml_outcome([&]() -> std::optional<std::string> { return whitted::fuzz::describe(YamlDocument::parse(text)); }) == reference);
    }
    CHECK(YamlDocument::parse("a: 1\n").reader() == YamlDocument::Reader::subset);
    CHECK(YamlDocument::parse("a: &x 1\n").reader() == YamlDocument::Reader::libyaml);
}

TEST_CASE("yaml subset: what is not YAML, or is YAML only in an odd form, is left to libyaml", "[scene_file][yaml]") {
    // Broken texts and edge forms (an empty entry, a flow mapping as a key): the subset's reader
    // gives neither a tree nor an error of its own, and parse() answers as libyaml does.
    const std::vector<std::string> broken = {
        "a: 1\n b: 2\n", "a: b: c\n", "a: [1, 2\n", "a: {b: 1\n", "- a\nb: 1\n", "a: 1\n- b\n", "a: \"x\n", "a: 'x",
        "a: ]\n", "a: }\n", "a: {b}\n", "a: [b: 1]\n", "a: 1 # c\n  b: 2\n", "a: [1]x\n", "a: \"b\"c\n",
        "key: -\n", "- - \n", "a:\n  - 1\n   - 2\n", "{a: 1}: 2\n",
    };
    for (const std::string& text : broken) {
        INFO(text);
        CHECK_FALSE(subset_outcome(text));
        CHECK(*whitted::fuzz::yaml_outcome([&]() -> std::optional<std::string> { return whitted::fuzz::describe(YamlDocument::parse(text)); }) ==
              libyaml_outcome(text));
    }
    // A repeated key is the tree's own error, the same from both readers.
    const std::string repeated = "a: 1\nb: 2\na: 3\n";
    CHECK(subset_outcome(repeated) == libyaml_outcome(repeated));
    CHECK(libyaml_outcome(repeated).rfind("error at 3:1", 0) == 0);
}

TEST_CASE("yaml subset: every example scene and every fuzz input is read alike or declined", "[scene_file][yaml]") {
    int read_by_subset = 0, inputs = 0;
    for (const char* dir : {WHITTED_EXAMPLE_SCENES, WHITTED_FUZZ_CORPUS, WHITTED_EXTEND_DIR}) {
        for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
            if (!entry.is_regular_file()) continue;
            const std::string text = read_file(entry.path());
            bool declined = false;
            INFO(entry.path().string());
            CHECK(agrees(text, &declined));
            read_by_subset += !declined;
            ++inputs;
        }
    }
    INFO(read_by_subset << " of " << inputs << " read by the subset");
    CHECK(inputs > 600);
    CHECK(read_by_subset > inputs / 4);  // the subset is not declining everything
}

TEST_CASE("yaml subset: texts mutated a character at a time are read alike or declined", "[scene_file][yaml]") {
    // Each seed document is changed by inserting, deleting or replacing one to three of YAML's
    // significant characters at random places; whatever the subset reads from the result,
    // libyaml must read into the same tree.
    const std::vector<std::string> seeds = {
        "camera: {target: [0, 0, 0], yaw: -1.2}\nlights:\n  - {position: [1, 2, 3], colour: 0.9}\n"
        "objects:\n  - {shape: {sphere: {centre: [1, 2, 3], radius: 0.5}}, material: {phong: {diffuse: [0.1, 0.2, 0.3]}}}\n",
        "materials:\n  floor:\n    phong:\n      diffuse: 0.5\n      specular: [1, 1, 1]\nobjects:\n- name: 'a b'\n  shape: {plane: {}}\n"
        "  material: floor\n- {shape: \"x\"}\n",
        "a:\n  - - 1\n    - [2, {b: c}]\n  - d: e\n    f: g # h\n",
    };
    const std::string alphabet = " \n-:,[]{}#'\"ab1.~";
    std::uint64_t state = 0x2545F4914F6CDD1Dull;
    const auto next = [&state](std::uint64_t n) {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return std::size_t(state % n);
    };
    int failures = 0, read_by_subset = 0, tried = 0;
    for (int round = 0; round < 20000; ++round) {
        std::string text = seeds[std::size_t(round) % seeds.size()];
        for (std::size_t edits = 1 + next(3); edits > 0; --edits) {
            const std::size_t at = next(text.size() + 1);
            const char c = alphabet[next(alphabet.size())];
            switch (next(3)) {
            case 0: text.insert(at, 1, c); break;
            case 1: if (at < text.size()) text.erase(at, 1); break;
            default: if (at < text.size()) text[at] = c; break;
            }
        }
        bool declined = false;
        if (!agrees(text, &declined) && ++failures > 5) break;
        read_by_subset += !declined;
        ++tried;
    }
    CHECK(failures == 0);
    INFO(read_by_subset << " of " << tried);
    CHECK(read_by_subset > tried / 10);
}

TEST_CASE("yaml document: items read while it is parsed leave a placeholder, and the rest reads on", "[scene_file][yaml]") {
    // Items of the root's `objects` that are collections go to the item reader as each ends;
    // those it takes are gone from the tree but for their mark, and what follows them (more
    // items, later keys, aliases to earlier anchors) reads as before, from either reader.
    const std::string body = "base: &b [1, 2, 3]\nobjects:\n  - {a: 1, b: [x, y]}\n  - plain\n  - {keep: *b}\n  - {c: 'q'}\n"
                             "after: {d: 4}\nalias: *b\n";
    for (const std::string& text : {body, body + "anchored: &z 1\n"}) {  // the second is libyaml's (an anchor after the items)
        std::vector<std::size_t> positions;
        int restarts = 0;
        const YamlDocument::ItemReader items{"objects",
                                             [&](const YamlDocument& d, YamlDocument::Index item, std::size_t position) {
                                                 positions.push_back(position);
                                                 return d.find(item, "keep") == YamlDocument::none;  // takes all but one
                                             },
                                             [&] {
                                                 positions.clear();
                                                 ++restarts;
                                             }};
        const YamlDocument d = YamlDocument::parse(text, {}, &items);
        INFO(text);
        CHECK(restarts == (d.reader() == YamlDocument::Reader::libyaml ? 1 : 0));
        CHECK(positions == std::vector<std::size_t>{0, 2, 3});  // the scalar item is not offered
        const YamlDocument::Index objects = d.find(d.root(), "objects");
        REQUIRE(d.node(objects).count == 4);
        CHECK(d.node(d.item(objects, 0)).kind == YamlDocument::Kind::taken);
        CHECK(d.node(d.item(objects, 0)).mark.line == 3);
        CHECK(d.node(d.item(objects, 0)).mark.column == 5);
        CHECK(d.scalar(d.item(objects, 1)) == "plain");
        const YamlDocument::Index kept = d.item(objects, 2);
        REQUIRE(d.node(kept).kind == YamlDocument::Kind::map);
        CHECK(d.scalar(d.item(d.find(kept, "keep"), 2)) == "3");
        CHECK(d.node(d.item(objects, 3)).kind == YamlDocument::Kind::taken);
        CHECK(d.scalar(d.find(d.find(d.root(), "after"), "d")) == "4");
        CHECK(d.scalar(d.item(d.find(d.root(), "alias"), 0)) == "1");
    }
    // An item with an anchor in it stays whole (a later alias may name what it holds).
    int offered = 0;
    const YamlDocument::ItemReader count{"objects", [&](const YamlDocument&, YamlDocument::Index, std::size_t) { return ++offered, true; }, {}};
    const YamlDocument d = YamlDocument::parse("objects:\n  - {a: &x [1]}\n  - {b: *x}\n", {}, &count);
    CHECK(offered == 1);
    CHECK(d.node(d.item(d.find(d.root(), "objects"), 0)).kind == YamlDocument::Kind::map);
    // Nodes forgotten are not counted as nodes aliases added: the alias limit holds as before.
    std::string many = "a: &a [1, 2, 3, 4, 5, 6, 7, 8, 9]\nobjects:\n";
    for (int i = 0; i < 50; ++i) many += "  - {x: [1, 2, 3, 4, 5, 6, 7, 8]}\n";
    many += "b: [*a, *a]\n";
    CHECK_NOTHROW(YamlDocument::parse(many, {128, 20}, &count));
    CHECK_THROWS_AS(YamlDocument::parse(many, {128, 19}, &count), whitted::scene_file::YamlSyntaxError);
}

namespace {
/// A root mapping whose `objects` holds `count` items, enough for several of the item
/// pipeline's batches: maps `{id: i, v: [...]}`, a scalar item now and then, a map to keep
/// (`keep: yes`) every 997th; `edit` may rewrite item i's text.
template <class Edit>
std::string many_items(int count, Edit&& edit) {
    std::string text = "head: {a: 1}\nobjects:\n";
    for (int i = 0; i < count; ++i) {
        std::string item = i % 1500 == 7 ? "plain " + std::to_string(i)
                                          : "{id: " + std::to_string(i) + ", v: [" + std::to_string(i % 13) + ", x]" +
                                                (i % 997 == 3 ? ", keep: yes" : "") + "}";
        edit(i, item);
        text += "  - " + item + "\n";
    }
    return text + "tail: [1, {b: 2}]\n";
}
std::string many_items(int count) {
    return many_items(count, [](int, std::string&) {});
}
std::string describe_key(const YamlDocument& d, std::string_view key) {
    std::string out;
    whitted::fuzz::describe(d, d.find(d.root(), key), out);
    return out;
}
}  // namespace

TEST_CASE("yaml document: items offered beside the parse come once, in order, and the declined stay whole", "[scene_file][yaml]") {
    // The subset's reader builds the items in batches that a second thread offers; libyaml's
    // path offers each as it ends, on the parsing thread. Both must give the same offers and
    // the same tree. An anchor at the end sends the second text to libyaml.
    const std::string text = many_items(7000);
    const std::thread::id parser = std::this_thread::get_id();
    std::vector<std::size_t> positions;
    std::size_t offered_elsewhere = 0;
    const YamlDocument::ItemReader items{"objects",
                                         [&](const YamlDocument& d, YamlDocument::Index item, std::size_t position) {
                                             positions.push_back(position);  // no Catch2 macros here: they are not thread-safe
                                             if (std::this_thread::get_id() != parser) ++offered_elsewhere;
                                             return d.find(item, "keep") == YamlDocument::none;
                                         },
                                         [&] { positions.clear(); }};
    const YamlDocument pipelined = YamlDocument::parse(text, {}, &items);
    const std::vector<std::size_t> pipelined_positions = positions;
    positions.clear();
    const YamlDocument in_order = YamlDocument::parse(text + "z: &z 1\n", {}, &items);
    REQUIRE(pipelined.reader() == YamlDocument::Reader::subset);
    REQUIRE(in_order.reader() == YamlDocument::Reader::libyaml);
    CHECK(offered_elsewhere > 4000);  // the pipeline was at work
    CHECK(pipelined_positions.size() == 7000 - 5);  // every map once, no scalar
    CHECK(pipelined_positions == positions);
    CHECK(std::is_sorted(pipelined_positions.begin(), pipelined_positions.end()));
    CHECK(describe_key(pipelined, "objects") == describe_key(in_order, "objects"));
    CHECK(describe_key(pipelined, "tail") == describe_key(in_order, "tail"));
    // What was kept is the item as written: item 3 (a map) and item 7 (a scalar).
    const YamlDocument::Index objects = pipelined.find(pipelined.root(), "objects");
    const YamlDocument::Index kept = pipelined.item(objects, 3);
    REQUIRE(pipelined.node(kept).kind == YamlDocument::Kind::map);
    CHECK(pipelined.scalar(pipelined.find(kept, "id")) == "3");
    CHECK(pipelined.scalar(pipelined.item(pipelined.find(kept, "v"), 1)) == "x");
    CHECK(pipelined.node(kept).mark.line == 6);
    CHECK(pipelined.scalar(pipelined.item(objects, 7)) == "plain 7");
    CHECK(pipelined.node(pipelined.item(objects, 8)).kind == YamlDocument::Kind::taken);
    // Declining everything leaves the tree a reader without an item reader builds.
    const YamlDocument::ItemReader none{"objects", [](const YamlDocument&, YamlDocument::Index, std::size_t) { return false; }, {}};
    CHECK(whitted::fuzz::describe(YamlDocument::parse(text, {}, &none)) == whitted::fuzz::describe(YamlDocument::parse(text)));
}

TEST_CASE("yaml document: an item's error is thrown before any error later in the text, wherever the item was offered", "[scene_file][yaml]") {
    struct ItemError : std::runtime_error {
        using std::runtime_error::runtime_error;
    };
    // Item `bad` is refused by the item reader; item `repeated` repeats a key (a syntax error
    // the parser finds). Whichever comes first in the text is the error.
    const auto outcome = [](int bad, int repeated) -> std::string {
        const std::string text = many_items(7000, [&](int i, std::string& item) {
            if (i == repeated) item = "{id: " + std::to_string(i) + ", id: 0}";
        });
        const YamlDocument::ItemReader items{"objects",
                                             [&](const YamlDocument& d, YamlDocument::Index item, std::size_t) {
                                                 const YamlDocument::Index id = d.find(item, "id");
                                                 if (id != YamlDocument::none && d.scalar(id) == std::to_string(bad))
                                                     throw ItemError("item " + std::to_string(bad));
                                                 return true;
                                             },
                                             {}};
        try {
            YamlDocument::parse(text, {}, &items);
            return "read";
        } catch (const ItemError& e) {
            return e.what();
        } catch (const whitted::scene_file::YamlSyntaxError& e) {
            return "syntax error at line " + std::to_string(e.mark.line);
        }
    };
    CHECK(outcome(100, 5000) == "item 100");    // offered by the worker while the parse went on
    CHECK(outcome(3000, 3001) == "item 3000");  // in the batch being filled when the parse failed
    CHECK(outcome(6999, -1) == "item 6999");    // in the last batch, offered once the text was read
    CHECK(outcome(5, -1) == "item 5");
    CHECK(outcome(4000, 10) == "syntax error at line 13");  // the repeated key comes first
    CHECK(outcome(3001, 3001) == "syntax error at line 3004");  // an item that did not parse is not offered
    CHECK(outcome(-1, -1) == "read");
}
