#pragma once
// A YAML document as a compact read-only tree, parsed by libyaml (Debian's libyaml-dev, the
// reference C parser). Nodes sit in one array, their scalars in one string and their children
// in one index array, so a file of 100 000 objects costs a few allocations, not millions; libyaml
// itself reads about 30 MB/s here, seven times yaml-cpp's (docs/scene-format.md).
//
// Anchors and aliases work as YAML gives them: an alias is the anchored node itself. What aliases
// could make a reader do is bounded while the document is parsed, before any of it is read: the
// nodes the aliases add when expanded are counted without expanding them (each anchored node
// knows its expanded size), an alias inside the collection it names (a cycle) is refused, and
// so is nesting deeper than a limit (libyaml's cost grows with the square of the depth). Marks
// are 1-based lines and columns.

#include <yaml.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace whitted::scene_file {

struct Mark {
    int line = 0, column = 0;  ///< 1-based; 0: no position (the file as a whole)
};

/// A document that is not YAML, with libyaml's description (or a key given twice in one
/// mapping, which YAML forbids) and where it was found.
struct YamlSyntaxError : std::runtime_error {
    YamlSyntaxError(const std::string& message, Mark where) : std::runtime_error(message), mark(where) {}
    Mark mark;
};

/// What a document may ask of its reader (YamlDocument::parse).
struct YamlLimits {
    int depth = 128;                          ///< collections inside collections
    std::uint64_t alias_nodes = 1'000'000;    ///< nodes that aliases add to the document, expanded
};

class YamlDocument {
public:
    enum class Kind : std::uint8_t { null, scalar, sequence, map };
    using Index = std::uint32_t;
    static constexpr Index none = ~Index(0);

    struct Node {
        Kind kind = Kind::null;
        Mark mark;
        std::uint32_t first = 0, count = 0;  ///< scalar: text_ range; collections: items_ range (maps: key, value, …)
    };

    /// Parses the first document of `text`; throws YamlSyntaxError, also for a document beyond
    /// `limits` (the message names the limit).
    static YamlDocument parse(std::string_view text, const YamlLimits& limits = {}) {
        YamlDocument d;
        d.read(text, limits);
        return d;
    }

    /// The document's root, or `none` for an empty stream.
    Index root() const { return root_; }
    const Node& node(Index i) const { return nodes_[i]; }
    std::string_view scalar(Index i) const { return std::string_view(text_).substr(nodes_[i].first, nodes_[i].count); }
    /// A collection's i-th item (maps: keys at even, values at odd positions).
    Index item(Index node, std::uint32_t i) const { return items_[nodes_[node].first + i]; }
    /// The value of `key` in a map, or `none`.
    Index find(Index map, std::string_view key) const {
        const Node& m = nodes_[map];
        if (m.kind != Kind::map) return none;
        for (std::uint32_t i = 0; i + 1 < m.count; i += 2) {
            const Index k = items_[m.first + i];
            if (nodes_[k].kind == Kind::scalar && scalar(k) == key) return items_[m.first + i + 1];
        }
        return none;
    }

private:
    struct Open {
        Index node;
        std::size_t children_start;  ///< where this collection's children begin on the stack
        std::uint64_t expanded_before;  ///< the document's expanded node count when it began
        std::string anchor;             ///< its anchor, or empty
    };
    struct Anchor {
        Index node;
        std::uint64_t expanded;  ///< the nodes it stands for, aliases in it expanded; 0: still open
    };

    void read(std::string_view text, const YamlLimits& limits) {
        yaml_parser_t parser;
        if (!yaml_parser_initialize(&parser)) throw std::runtime_error("libyaml: out of memory");
        yaml_parser_set_input_string(&parser, reinterpret_cast<const unsigned char*>(text.data()), text.size());
        struct Guard {
            yaml_parser_t* p;
            ~Guard() { yaml_parser_delete(p); }
        } guard{&parser};
        std::vector<Open> open;
        std::vector<Index> children;
        std::map<std::string, Anchor, std::less<>> anchors;
        std::uint64_t expanded = 0;  ///< the document's nodes with its aliases expanded (nodes_ holds them unexpanded)
        int documents = 0;
        for (bool done = false; !done;) {
            yaml_event_t event;
            if (!yaml_parser_parse(&parser, &event)) {
                std::string message = std::string("YAML syntax error: ") + (parser.problem ? parser.problem : "unreadable YAML");
                if (parser.context) message += std::string(" ") + parser.context;
                throw YamlSyntaxError(message, {int(parser.problem_mark.line) + 1, int(parser.problem_mark.column) + 1});
            }
            struct EventGuard {
                yaml_event_t* e;
                ~EventGuard() { yaml_event_delete(e); }
            } event_guard{&event};
            const Mark mark{int(event.start_mark.line) + 1, int(event.start_mark.column) + 1};
            auto add = [&](Node n, const yaml_char_t* anchor) {
                const Index i = Index(nodes_.size());
                nodes_.push_back(n);
                ++expanded;
                const bool collection = n.kind == Kind::sequence || n.kind == Kind::map;
                // A scalar's expanded size is 1; a collection's is known when it ends.
                if (anchor) anchors[reinterpret_cast<const char*>(anchor)] = {i, collection ? 0u : 1u};
                if (open.empty()) root_ = i;
                else children.push_back(i);
                return i;
            };
            auto open_collection = [&](Kind kind, const yaml_char_t* anchor) {
                if (int(open.size()) >= limits.depth)
                    throw YamlSyntaxError("nests collections more than " + std::to_string(limits.depth) +
                                              " deep (the scene-file limit 'depth')", mark);
                const std::uint64_t before = expanded;
                open.push_back({add({kind, mark, 0, 0}, anchor), children.size(), before,
                                anchor ? reinterpret_cast<const char*>(anchor) : ""});
            };
            switch (event.type) {
            case YAML_DOCUMENT_START_EVENT:
                if (++documents > 1) throw YamlSyntaxError("YAML syntax error: a scene file holds one YAML document, this is a second", mark);
                break;
            case YAML_SCALAR_EVENT: {
                const std::string_view value(reinterpret_cast<const char*>(event.data.scalar.value), event.data.scalar.length);
                const bool plain = event.data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
                if (plain && (value.empty() || value == "~" || value == "null" || value == "Null" || value == "NULL")) {
                    add({Kind::null, mark, 0, 0}, event.data.scalar.anchor);
                } else {
                    add({Kind::scalar, mark, std::uint32_t(text_.size()), std::uint32_t(value.size())}, event.data.scalar.anchor);
                    text_ += value;
                }
                break;
            }
            case YAML_ALIAS_EVENT: {
                const auto it = anchors.find(reinterpret_cast<const char*>(event.data.alias.anchor));
                if (it == anchors.end()) throw YamlSyntaxError("YAML syntax error: an alias names no anchor defined before it", mark);
                if (it->second.expanded == 0)
                    throw YamlSyntaxError("the alias *" + it->first.substr(0, 64) + " is inside the collection it names (a cycle)", mark);
                expanded += it->second.expanded;
                if (expanded - nodes_.size() > limits.alias_nodes)
                    throw YamlSyntaxError("aliases expand the document by more than " + std::to_string(limits.alias_nodes) +
                                              " nodes (the scene-file limit 'alias_nodes')", mark);
                if (open.empty()) root_ = it->second.node;
                else children.push_back(it->second.node);
                break;
            }
            case YAML_SEQUENCE_START_EVENT: open_collection(Kind::sequence, event.data.sequence_start.anchor); break;
            case YAML_MAPPING_START_EVENT: open_collection(Kind::map, event.data.mapping_start.anchor); break;
            case YAML_SEQUENCE_END_EVENT:
            case YAML_MAPPING_END_EVENT: {
                const Open o = std::move(open.back());
                open.pop_back();
                if (!o.anchor.empty()) {  // unless a later node took the name over
                    Anchor& a = anchors[o.anchor];
                    if (a.node == o.node) a.expanded = expanded - o.expanded_before;
                }
                if (event.type == YAML_MAPPING_END_EVENT) refuse_repeated_keys(children, o.children_start);
                // Children were added after the collection: its node is still where it was.
                nodes_[o.node].first = std::uint32_t(items_.size());
                nodes_[o.node].count = std::uint32_t(children.size() - o.children_start);
                items_.insert(items_.end(), children.begin() + std::ptrdiff_t(o.children_start), children.end());
                children.resize(o.children_start);
                break;
            }
            case YAML_STREAM_END_EVENT: done = true; break;
            default: break;
            }
        }
    }

    /// A key given twice in one mapping (pairs from `start` in `children`) is an error at the
    /// second, naming the first: YAML forbids it, and a reader would silently take one of them.
    void refuse_repeated_keys(const std::vector<Index>& children, std::size_t start) const {
        const std::size_t pairs = (children.size() - start) / 2;
        if (pairs < 2) return;
        if (pairs <= 8) {  // the common case, without allocating: every pair of keys
            for (std::size_t j = start + 2; j + 1 < children.size(); j += 2)
                for (std::size_t i = start; i < j; i += 2)
                    if (nodes_[children[i]].kind == Kind::scalar && nodes_[children[j]].kind == Kind::scalar &&
                        scalar(children[i]) == scalar(children[j]))
                        repeated(children[i], children[j]);
            return;
        }
        std::vector<Index> keys;
        keys.reserve(pairs);
        for (std::size_t i = start; i + 1 < children.size(); i += 2)
            if (nodes_[children[i]].kind == Kind::scalar) keys.push_back(children[i]);
        // Stable by key, so that of equal keys the first written comes first.
        std::stable_sort(keys.begin(), keys.end(), [&](Index a, Index b) { return scalar(a) < scalar(b); });
        for (std::size_t i = 1; i < keys.size(); ++i) {
            if (scalar(keys[i]) == scalar(keys[i - 1])) repeated(keys[i - 1], keys[i]);
        }
    }
    [[noreturn]] void repeated(Index first, Index second) const {
        const Mark at = nodes_[first].mark;
        throw YamlSyntaxError("the key '" + std::string(scalar(second)) + "' is given twice in one mapping (first at line " +
                                  std::to_string(at.line) + ", column " + std::to_string(at.column) + ")",
                              nodes_[second].mark);
    }

    std::vector<Node> nodes_;
    std::vector<Index> items_;
    std::string text_;
    Index root_ = none;
};

}  // namespace whitted::scene_file
