#pragma once
// Whether the subset's YAML reader (scene_file/yaml_subset.hpp) and libyaml read a text alike:
// the tree of each as text, compared. Used by the fuzz input, so that every fuzz run and every
// corpus replay checks it, and by tests/test_yaml_subset.cpp.

#include <cstdint>
#include <optional>
#include <string>

#include <whitted/scene_file/yaml_document.hpp>

namespace whitted::fuzz {

/// The tree as text: every node's kind, mark and scalar, in order.
inline void describe(const scene_file::YamlDocument& d, scene_file::YamlDocument::Index i, std::string& out) {
    using Doc = scene_file::YamlDocument;
    const Doc::Node& n = d.node(i);
    out += std::to_string(n.mark.line) + ":" + std::to_string(n.mark.column) + " ";
    switch (n.kind) {
    case Doc::Kind::null: out += "~\n"; return;
    case Doc::Kind::taken: out += "taken\n"; return;
    case Doc::Kind::scalar: out += "'" + std::string(d.scalar(i)) + "'\n"; return;
    case Doc::Kind::sequence: out += "[\n"; break;
    case Doc::Kind::map: out += "{\n"; break;
    }
    for (std::uint32_t k = 0; k < n.count; ++k) describe(d, d.item(i, k), out);
    out += n.kind == Doc::Kind::map ? "}\n" : "]\n";
}
inline std::string describe(const scene_file::YamlDocument& d) {
    std::string out;
    if (d.root() != scene_file::YamlDocument::none) describe(d, d.root(), out);
    return out;
}

/// What a reader makes of a text: the tree, "error at L:C: message", or nothing (declined).
template <class Parse>
std::optional<std::string> yaml_outcome(Parse&& parse) {
    try {
        return parse();
    } catch (const scene_file::YamlSyntaxError& e) {
        return "error at " + std::to_string(e.mark.line) + ":" + std::to_string(e.mark.column) + ": " + e.what();
    }
}
inline std::optional<std::string> subset_outcome(const std::string& text) {
    return yaml_outcome([&]() -> std::optional<std::string> {
        const auto d = scene_file::YamlDocument::parse_subset(text);
        if (!d) return std::nullopt;
        return describe(*d);
    });
}
inline std::string libyaml_outcome(const std::string& text) {
    return *yaml_outcome([&]() -> std::optional<std::string> { return describe(scene_file::YamlDocument::parse_with_libyaml(text)); });
}

/// Whether the subset agrees with libyaml on `text`: it declines, or libyaml reads the same
/// tree; an error in both is agreement (the subset's errors are the tree builder's, a limit or
/// a repeated key; libyaml may find a syntax error in its lookahead first). `declined` and
/// `trees` (the subset's tree, then libyaml's, where they differ) are for messages.
inline bool subset_agrees(const std::string& text, bool* declined = nullptr, std::string* trees = nullptr) {
    const std::optional<std::string> subset = subset_outcome(text);
    if (declined) *declined = !subset;
    if (!subset) return true;
    const std::string reference = libyaml_outcome(text);
    if (subset->rfind("error", 0) == 0) return reference.rfind("error", 0) == 0;
    if (*subset == reference) return true;
    if (trees) *trees = "subset:\n" + *subset + "libyaml:\n" + reference;
    return false;
}

}  // namespace whitted::fuzz
