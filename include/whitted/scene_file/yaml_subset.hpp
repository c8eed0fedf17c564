#pragma once
// A reader of the plain subset of YAML that programs write when they generate a scene: block
// mappings and sequences, flow mappings and sequences, plain scalars on one line, and quoted
// scalars on one line with the common escapes, in printable ASCII with LF line ends. It builds
// a document with about a fifth of libyaml's instructions (docs/scene-format.md), which matters
// for a file of a million objects.
//
// It gives the events libyaml would give, with the same marks, or declines: anything outside
// the subset (anchors, aliases, tags, directives, block scalars, complex keys, multi-line plain
// or quoted scalars, empty values, tabs, CR, non-ASCII text) and anything that is not YAML
// makes `read` return false before the sink sees an event it would not see from libyaml, and
// the caller reads the text with libyaml instead, whose errors are the ones reported. So the
// subset never decides what a file means: it only reads faster what both read alike, which
// tests/test_yaml_subset.cpp checks against libyaml.

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>

namespace whitted::scene_file {

/// A place in a YAML text, as libyaml's events give it and the document keeps it.
struct Mark {
    int line = 0, column = 0;  ///< 1-based; 0: no position (the file as a whole)
};

namespace yaml_subset {

/// Reads `text` into `sink`, which has
///   document_start(Mark), open(bool map, Mark), close(bool map),
///   scalar(std::string_view value, bool plain, Mark);
/// the sink may throw (a limit, a repeated key). Returns false if the text is not in the subset
/// (the sink then holds part of a document, to be thrown away).
template <class Sink>
class Reader {
public:
    Reader(std::string_view text, Sink& sink) : p_(text.data()), end_(text.data() + text.size()), line_start_(p_), sink_(sink) {}

    bool read() {
        if (!printable_ascii(std::string_view(p_, std::size_t(end_ - p_)))) return false;
        try {
            skip_to_content();
            if (p_ == end_) return false;  // no document: libyaml's stream has none
            sink_.document_start(here());
            node(-1, true);
            skip_to_content();
            return p_ == end_;
        } catch (const Declined&) {
            return false;
        }
    }

private:
    struct Declined {};

    /// Whether every character is printable ASCII or LF; in blocks without an early exit, so
    /// that the compiler can vectorise it.
    static bool printable_ascii(std::string_view text) {
        for (std::size_t start = 0; start < text.size(); start += 4096) {
            const std::size_t end = std::min(text.size(), start + 4096);
            unsigned bad = 0;
            for (std::size_t i = start; i < end; ++i) {
                const auto c = static_cast<unsigned char>(text[i]);
                bad |= unsigned(c > 0x7e) | unsigned(c < 0x20 && c != '\n');
            }
            if (bad) return false;
        }
        return true;
    }

    /// The characters at which a plain scalar's scan must stop and look: in a block, a line end,
    /// ':', '#' and a space (which may end it); in a flow collection also ',', '[', ']', '{', '}'.
    struct StopTable {
        bool block[256] = {}, flow[256] = {};
        constexpr StopTable() {
            for (const char c : {'\n', ':', '#', ' '}) block[static_cast<unsigned char>(c)] = flow[static_cast<unsigned char>(c)] = true;
            for (const char c : {',', '[', ']', '{', '}'}) flow[static_cast<unsigned char>(c)] = true;
        }
    };
    static constexpr StopTable stops{};
    [[noreturn]] static void decline() { throw Declined{}; }

    struct Scalar {
        std::string_view value;
        bool plain;
        Mark at;
    };

    /// Collections nest at most this deep here (the reader recurses); deeper ones go to libyaml.
    static constexpr int max_depth = 256;

    char peek(std::ptrdiff_t k = 0) const { return end_ - p_ > k ? p_[k] : '\0'; }
    static bool blank_or_end(char c) { return c == ' ' || c == '\n' || c == '\0'; }
    int column0() const { return int(p_ - line_start_); }
    Mark here() const { return {line_, column0() + 1}; }
    void skip_spaces() {
        while (p_ != end_ && *p_ == ' ') ++p_;
    }
    void new_line() {  // at '\n'
        ++p_;
        ++line_;
        line_start_ = p_;
    }
    /// At the end of a line's content: nothing left on it but a comment after a space.
    bool at_line_end() const { return p_ == end_ || *p_ == '\n' || (*p_ == '#' && p_ != line_start_ && p_[-1] == ' '); }

    /// Over spaces, comments and line ends to the next content (or the end). A document marker
    /// at a line's start is outside the subset.
    void skip_to_content() {
        for (;;) {
            if (p_ == line_start_ && end_ - p_ >= 3 && ((p_[0] == '-' && p_[1] == '-' && p_[2] == '-') || (p_[0] == '.' && p_[1] == '.' && p_[2] == '.')) &&
                blank_or_end(peek(3)))
                decline();
            skip_spaces();
            if (p_ == end_) return;
            if (*p_ == '#') {
                if (p_ != line_start_ && p_[-1] != ' ') decline();
                while (p_ != end_ && *p_ != '\n') ++p_;
            }
            if (p_ == end_) return;
            if (*p_ != '\n') return;
            new_line();
        }
    }

    /// Inside a flow collection: over spaces, comments and line ends; a continued line must be
    /// indented deeper than the block collection around the flow one.
    void skip_in_flow(int block_indent) {
        for (;;) {
            skip_spaces();
            if (p_ == end_) decline();
            if (*p_ == '#') {
                if (p_[-1] != ' ') decline();
                while (p_ != end_ && *p_ != '\n') ++p_;
                if (p_ == end_) decline();
            }
            if (*p_ != '\n') return;
            new_line();
            skip_spaces();
            if (column0() <= block_indent && p_ != end_ && *p_ != '\n' && *p_ != '#') decline();
        }
    }

    void open(bool map, Mark at) {
        if (++depth_ > max_depth) decline();
        sink_.open(map, at);
    }
    void close(bool map) {
        --depth_;
        sink_.close(map);
    }

    /// A scalar at p_ (which is not a flow collection's or a block entry's start).
    Scalar scalar(bool flow) {
        const Mark at = here();
        const char c = *p_;
        if (c == '\'') return single_quoted(at);
        if (c == '"') return double_quoted(at);
        // Indicators that begin other things, or that YAML reserves; '-' only before a digit,
        // a letter or a point (a negative number, not an entry), and never '?' or ':'.
        switch (c) {
        case ',': case '[': case ']': case '{': case '}': case '#': case '&': case '*': case '!':
        case '|': case '>': case '%': case '@': case '`': case '?': case ':':
            decline();
        case '-': {
            const char n = peek(1);
            if (!((n >= '0' && n <= '9') || n == '.' || (n >= 'a' && n <= 'z') || (n >= 'A' && n <= 'Z'))) decline();
            break;
        }
        default: break;
        }
        const char* begin = p_;
        const char* last = p_;  // one past the last character that is not a space
        const bool* stop = flow ? stops.flow : stops.block;
        while (p_ != end_) {
            if (!stop[static_cast<unsigned char>(*p_)]) {  // the common case: a character of the scalar
                last = ++p_;
                continue;
            }
            const char d = *p_;
            if (d == '\n') break;
            if (d == ':' && blank_or_end(peek(1))) break;
            if (d == '#' && p_[-1] == ' ') break;
            if (flow) {
                if (d == ',' || d == '[' || d == ']' || d == '{' || d == '}') break;
                if (d == ':') decline();  // "x:y" in a flow collection: libyaml's rules there differ by version
            }
            ++p_;
            if (d != ' ') last = p_;
        }
        p_ = last;  // the spaces after it are not its
        return {std::string_view(begin, std::size_t(last - begin)), true, at};
    }

    Scalar single_quoted(Mark at) {
        ++p_;
        scratch_.clear();
        for (;;) {
            if (p_ == end_ || *p_ == '\n') decline();
            if (*p_ == '\'') {
                if (peek(1) != '\'') break;
                scratch_ += '\'';
                p_ += 2;
                continue;
            }
            scratch_ += *p_++;
        }
        ++p_;
        return {scratch_, false, at};
    }

    Scalar double_quoted(Mark at) {
        ++p_;
        scratch_.clear();
        for (;;) {
            if (p_ == end_ || *p_ == '\n') decline();
            const char c = *p_++;
            if (c == '"') break;
            if (c != '\\') {
                scratch_ += c;
                continue;
            }
            if (p_ == end_) decline();
            // The one-character escapes; \x, \u, \U and the Unicode breaks are left to libyaml.
            static constexpr std::string_view escaped = "\\\"/ 0abtnvfre", meant{"\\\"/ \0\a\b\t\n\v\f\r\x1b", 13};
            const std::size_t k = escaped.find(*p_++);
            if (k == std::string_view::npos) decline();
            scratch_ += meant[k];
        }
        return {scratch_, false, at};
    }

    void emit(const Scalar& s) { sink_.scalar(s.value, s.plain, s.at); }

    /// The node at p_, inside a block collection indented `parent` (-1: the document). A
    /// compact collection (a mapping or sequence beginning on this line) may begin here unless
    /// the node is a mapping's value written on its key's line.
    void node(int parent, bool compact) {
        const int indent = column0();
        const char c = *p_;
        if (c == '-' && blank_or_end(peek(1))) {
            if (!compact) decline();
            block_sequence(indent);
            return;
        }
        if (c == '[' || c == '{') {
            flow_collection(parent);
            skip_spaces();
            if (!at_line_end()) decline();  // a flow collection as a key, or text after it
            return;
        }
        const Scalar s = scalar(false);
        skip_spaces();
        if (p_ != end_ && *p_ == ':' && blank_or_end(peek(1))) {
            if (!compact || s.value.size() > 1000) decline();  // libyaml's simple keys: at most 1024 characters
            block_mapping(indent, s);
            return;
        }
        if (!at_line_end()) decline();
        emit(s);
    }

    /// A block mapping indented `indent`, whose first key has been read.
    void block_mapping(int indent, const Scalar& first_key) {
        open(true, first_key.at);
        emit(first_key);
        for (;;) {
            ++p_;  // ':'
            skip_spaces();
            if (at_line_end()) {  // the value on the lines below
                skip_to_content();
                if (p_ == end_) decline();  // an empty value
                const int k = column0();
                if (k > indent) node(indent, true);
                else if (k == indent && *p_ == '-' && blank_or_end(peek(1))) block_sequence(indent);  // not indented
                else decline();
            } else {
                node(indent, false);
            }
            skip_to_content();
            if (p_ == end_ || column0() < indent) break;
            if (column0() > indent) decline();
            if (*p_ == '[' || *p_ == '{' || (*p_ == '-' && blank_or_end(peek(1)))) decline();
            const Scalar key = scalar(false);
            skip_spaces();
            if (!(p_ != end_ && *p_ == ':' && blank_or_end(peek(1))) || key.value.size() > 1000) decline();
            emit(key);
        }
        close(true);
    }

    /// A block sequence whose entries' '-' stand in column `indent`.
    void block_sequence(int indent) {
        open(false, here());
        for (;;) {
            ++p_;  // '-'
            skip_spaces();
            if (at_line_end()) {
                skip_to_content();
                if (p_ == end_ || column0() <= indent) decline();  // an empty entry
            }
            node(indent, true);
            skip_to_content();
            if (p_ == end_ || column0() < indent) break;
            if (column0() > indent) decline();
            if (!(*p_ == '-' && blank_or_end(peek(1)))) break;  // a key of the mapping around it, or not YAML
        }
        close(false);
    }

    void flow_collection(int block_indent) {
        const bool map = *p_ == '{';
        const char closing = map ? '}' : ']';
        open(map, here());
        ++p_;
        skip_in_flow(block_indent);
        if (*p_ == closing) {
            ++p_;
            close(map);
            return;
        }
        for (;;) {
            if (map) {
                if (*p_ == '[' || *p_ == '{') decline();
                const Scalar key = scalar(true);
                skip_spaces();
                if (!(p_ != end_ && *p_ == ':' && blank_or_end(peek(1))) || key.value.size() > 1000) decline();
                emit(key);
                ++p_;
                skip_in_flow(block_indent);
            }
            flow_node(block_indent);
            skip_in_flow(block_indent);
            if (*p_ == ',') {
                ++p_;
                skip_in_flow(block_indent);
                if (*p_ == closing) decline();  // a trailing comma
                continue;
            }
            if (*p_ != closing) decline();
            ++p_;
            break;
        }
        close(map);
    }

    void flow_node(int block_indent) {
        if (*p_ == '[' || *p_ == '{') return flow_collection(block_indent);
        emit(scalar(true));
    }

    const char* p_;
    const char* end_;
    const char* line_start_;
    int line_ = 1;
    int depth_ = 0;
    std::string scratch_;
    Sink& sink_;
};

/// Reads `text` into `sink` if it is in the subset; false if not (see Reader).
template <class Sink>
bool read(std::string_view text, Sink& sink) {
    return Reader<Sink>(text, sink).read();
}

}  // namespace yaml_subset
}  // namespace whitted::scene_file
