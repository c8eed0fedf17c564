#pragma once
// A value of a scene file as its readers see it: a node of the YAML document and the key path
// that leads to it, with typed reads (numbers in a range, vectors, colours, one of some keys)
// that fail with a SceneFileError naming the file, line, column and path. The reader of the
// scene format (scene_file.hpp) and the readers of kinds a user registers (registry.hpp) read
// through it.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <locale>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "../material/rgb.hpp"
#include "../math/vec3.hpp"
#include "yaml_document.hpp"

namespace whitted::scene_file {

/// A message as one bounded line: control characters (a key with a newline in it) escaped, and
/// a message longer than `max` characters (a huge value quoted back) cut in its middle.
inline std::string one_line(std::string_view message, std::size_t max = 400) {
    std::string out;
    for (const char c : message) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else if (c == '\t') out += "\\t";
        else if (u < 0x20 || u == 0x7f) {
            const char hex[] = "0123456789abcdef";
            out += "\\x";
            out += hex[u >> 4];
            out += hex[u & 15];
        } else out += c;
    }
    if (out.size() <= max) return out;
    const std::size_t head = max / 2, tail = max / 3;  // the place and the path; what is wrong
    std::size_t cut = head;  // not inside a UTF-8 sequence
    while (cut > 0 && (static_cast<unsigned char>(out[cut]) & 0xc0) == 0x80) --cut;
    std::size_t from = out.size() - tail;
    while (from < out.size() && (static_cast<unsigned char>(out[from]) & 0xc0) == 0x80) ++from;
    return out.substr(0, cut) + " [... " + std::to_string(from - cut) + " characters ...] " + out.substr(from);
}

class SceneFileError : public std::runtime_error {
public:
    /// line 0: about the file as a whole (it cannot be read).
    SceneFileError(std::string file, int line, int column, const std::string& message)
        : std::runtime_error(one_line(line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message
                                               : file + ": " + message)),
          file_(std::move(file)), line_(line), column_(column) {}
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }

private:
    std::string file_;
    int line_, column_;
};

inline constexpr double coordinate_limit = 1e15;  ///< beyond this, float scenes lose all precision

namespace detail {

/// Levenshtein distance, for "did you mean" suggestions.
inline std::size_t edit_distance(std::string_view a, std::string_view b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

/// Words that name the same thing as a known key, for suggestions that go by meaning where
/// spelling does not help (`fov` is nearer `from` than `vertical_fov` by edit distance).
inline constexpr std::pair<std::string_view, std::string_view> synonyms[] = {
    {"fov", "vertical_fov"},       {"field_of_view", "vertical_fov"}, {"angle", "vertical_fov"},
    {"eye", "from"},               {"position", "from"},              {"look_at", "to"},
    {"lookat", "to"},              {"center", "centre"},              {"origin", "centre"},
    {"color", "colour"},           {"colors", "colour"},              {"r", "radius"},
    {"size", "radius"},            {"ior", "index_of_refraction"},    {"refraction_index", "index_of_refraction"},
    {"eta", "index_of_refraction"}, {"alpha", "transparency"},        {"opacity", "transparency"},
    {"mirror", "reflectivity"},     {"reflection", "reflectivity"},   {"exponent", "shininess"},
    {"gloss", "shininess"},         {"spp", "samples_per_pixel"},     {"samples", "samples_per_pixel"},
    {"depth", "max_depth"},         {"octaves", "noise_octaves"},     {"offset", "ray_offset"},
    {"move", "translate"},          {"translation", "translate"},     {"rotation", "rotate"},
    {"angle_degrees", "degrees"},   {"objects_list", "objects"},      {"light", "lights"},
    {"material_name", "material"},  {"geometry", "shape"},            {"type", "shape"},
};

inline std::string closest(std::string_view word, std::span<const std::string_view> known) {
    const auto is_known = [&](std::string_view k) { return std::find(known.begin(), known.end(), k) != known.end(); };
    for (const auto& [synonym, key] : synonyms)
        if (word == synonym && is_known(key)) return std::string(key);
    // A word that is one part of a known key (`fov` of `vertical_fov`, `depth` of `max_depth`).
    for (std::string_view k : known) {
        for (std::size_t start = 0; start <= k.size();) {
            const std::size_t end = std::min(k.find('_', start), k.size());
            if (k.substr(start, end - start) == word && k != word) return std::string(k);
            start = end + 1;
        }
    }
    std::string_view best;
    std::size_t best_distance = std::string_view::npos;
    for (std::string_view k : known) {
        const std::size_t d = edit_distance(word, k);
        if (d < best_distance) {
            best = k;
            best_distance = d;
        }
    }
    return std::string(best);
}

inline std::string list(std::span<const std::string_view> known) {
    std::string out;
    for (std::string_view k : known) {
        if (!out.empty()) out += ", ";
        out += k;
    }
    return out;
}

/// Whether `t` is a decimal number as from_chars reads one in its general format: a '-', digits
/// with at most one '.', at least one digit, then an optional exponent ('e' or 'E', a sign,
/// digits); or inf, infinity or nan (any case, nan with an optional "(chars)").
constexpr bool is_decimal_syntax(std::string_view t) {
    const auto lower_equal = [](std::string_view a, std::string_view b) {
        if (a.size() != b.size()) return false;
        for (std::size_t i = 0; i < a.size(); ++i)
            if ((a[i] >= 'A' && a[i] <= 'Z' ? char(a[i] - 'A' + 'a') : a[i]) != b[i]) return false;
        return true;
    };
    const auto digit = [](char c) { return c >= '0' && c <= '9'; };
    if (!t.empty() && t[0] == '-') t.remove_prefix(1);
    if (lower_equal(t, "inf") || lower_equal(t, "infinity") || lower_equal(t, "nan")) return true;
    if (t.size() > 4 && lower_equal(t.substr(0, 4), "nan(") && t.back() == ')') {
        for (char c : t.substr(4, t.size() - 5))
            if (!(digit(c) || c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'))) return false;
        return true;
    }
    std::size_t i = 0, digits = 0;
    while (i < t.size() && digit(t[i])) ++i, ++digits;
    if (i < t.size() && t[i] == '.') {
        ++i;
        while (i < t.size() && digit(t[i])) ++i, ++digits;
    }
    if (digits == 0) return false;
    if (i < t.size() && (t[i] == 'e' || t[i] == 'E')) {
        ++i;
        if (i < t.size() && (t[i] == '+' || t[i] == '-')) ++i;
        const std::size_t exponent_begin = i;
        while (i < t.size() && digit(t[i])) ++i;
        if (i == exponent_begin) return false;
    }
    return i == t.size();
}

/// A decimal or scientific number, all of `t` (no leading '+'), in the classic locale whatever
/// the program's; a magnitude beyond double's range gives ±infinity (which callers refuse as not
/// finite), one below its smallest ±0. Also reads what from_chars reads as nan and inf.
inline bool decode_decimal(std::string_view t, double& value) {
    if (t.empty()) return false;
#if defined(__cpp_lib_to_chars)
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
    if (ec == std::errc::result_out_of_range && end == t.data() + t.size()) {
        const std::size_t e = t.find_first_of("eE");
        const bool underflow = e != std::string_view::npos && e + 1 < t.size() && t[e + 1] == '-';
        const double sign = t[0] == '-' ? -1.0 : 1.0;
        value = underflow ? sign * 0.0 : sign * HUGE_VAL;
        return true;
    }
    return ec == std::errc{} && end == t.data() + t.size();
#else
    // A standard library without floating-point from_chars (libc++ before 17): a stream in the
    // classic locale, consumed to the end. The stream sets failbit both for text that is no
    // number and for a number out of range (where it keeps what strtod gave: ±HUGE_VAL, ±0 or
    // a subnormal), so the grammar is checked first and a range failure then keeps its value.
    if (!is_decimal_syntax(t)) return false;
    const bool negative = t[0] == '-';
    const char first = t[negative ? 1 : 0];
    if (first == 'i' || first == 'I') return value = negative ? -HUGE_VAL : HUGE_VAL, true;  // the stream reads no inf
    if (first == 'n' || first == 'N') return value = std::copysign(std::numeric_limits<double>::quiet_NaN(), negative ? -1.0 : 1.0), true;
    std::istringstream in{std::string(t)};
    in.imbue(std::locale::classic());
    in >> value;
    if (in.fail()) {
        if (std::isinf(value) || std::fabs(value) == std::numeric_limits<double>::max())
            return value = negative ? -HUGE_VAL : HUGE_VAL, true;  // overflow: not finite
        return std::isfinite(value) && std::fabs(value) < std::numeric_limits<double>::min();  // underflow
    }
    return in.peek() == std::char_traits<char>::eof();
#endif
}

/// A node of the document and the key path that leads to it, for messages. The path is kept as
/// links to the parent (a key or an index each) and spelled out only when a message needs it,
/// so that reading a large file builds no strings.
class Value {
public:
    using Doc = YamlDocument;

    Value(const Doc& doc, Doc::Index index, std::string root_path, const std::string* file)
        : doc_(&doc), index_(index), root_(std::move(root_path)), file_(file) {}

    std::string path() const {
        std::string p = parent_ ? parent_->path() : root_;
        if (key_) {
            if (!p.empty()) p += '.';
            p += key_;
        } else if (parent_) {
            p += '[';
            p += std::to_string(position_);
            p += ']';
        }
        return p;
    }

    /// Where the value is, or where its parent is for a key that is absent.
    Mark mark() const {
        if (index_ != Doc::none) return doc_->node(index_).mark;
        return parent_ ? parent_->mark() : Mark{1, 1};
    }

    [[noreturn]] void fail(const std::string& message) const {
        const Mark m = mark();
        const std::string where = path();
        throw SceneFileError(*file_, m.line, m.column, (where.empty() ? std::string("the document") : where) + " " + message);
    }

    /// The scene file the value is in (paths in it are relative to its directory).
    const std::string& file() const { return *file_; }

    /// The same node under a path of its own (a value kept after its parents are gone).
    Value rooted(std::string path) const { return Value(*doc_, index_, std::move(path), file_); }

    bool defined() const { return index_ != Doc::none; }
    Doc::Kind kind() const { return defined() ? doc_->node(index_).kind : Doc::Kind::null; }
    bool is_map() const { return kind() == Doc::Kind::map; }
    bool is_sequence() const { return kind() == Doc::Kind::sequence; }
    bool is_scalar() const { return kind() == Doc::Kind::scalar; }
    bool is_null() const { return kind() == Doc::Kind::null; }

    void expect_map() const {
        if (!is_map()) fail("must be a mapping (key: value lines)");
    }
    void expect_sequence() const {
        if (!is_sequence()) fail("must be a list");
    }
    /// The number of pairs of a map, of items of a list.
    std::size_t size() const {
        if (!defined()) return 0;
        const auto& n = doc_->node(index_);
        return n.kind == Doc::Kind::map ? n.count / 2 : n.count;
    }
    /// The text of pair i's key (a scalar's; empty for any other key).
    std::string_view key_text(std::size_t i) const { return key_at(i).text(); }
    /// Pair i of a map: its key (as a value) and its value.
    Value key_at(std::size_t i) const { return Value(*doc_, doc_->item(index_, std::uint32_t(2 * i)), this, i); }
    Value value_at(std::size_t i) const { return Value(*doc_, doc_->item(index_, std::uint32_t(2 * i + 1)), this, i); }

    /// Every key must be one of `known`; the first that is not fails, with the closest known key.
    void expect_keys(std::initializer_list<std::string_view> known) const {
        expect_keys(std::span<const std::string_view>(known.begin(), known.size()));
    }
    void expect_keys(std::span<const std::string_view> known) const {
        expect_map();
        for (std::size_t i = 0; i < size(); ++i) {
            const Value key = key_at(i);
            if (!key.is_scalar()) key.fail("has a key that is not a name");
            const std::string_view text = key.text();
            if (std::find(known.begin(), known.end(), text) == known.end()) {
                const std::string name(text);
                Value(*doc_, key.index_, this, name.c_str())
                    .fail("is not a known key (did you mean '" + closest(name, known) + "'? known: " + list(known) + ")");
            }
        }
    }
    bool has(const char* key) const { return is_map() && doc_->find(index_, key) != Doc::none; }
    Value operator[](const char* key) const { return Value(*doc_, is_map() ? doc_->find(index_, key) : Doc::none, this, key); }
    Value required(const char* key) const {
        expect_map();
        if (!has(key)) fail("needs the key '" + std::string(key) + "'");
        return (*this)[key];
    }
    Value at(std::size_t i) const { return Value(*doc_, doc_->item(index_, std::uint32_t(i)), this, i); }

    /// The one key of a mapping that names a kind (`{sphere: {...}}`), which must be one of
    /// `kinds` (whose text outlives the value returned).
    std::pair<std::string_view, Value> single_key(std::initializer_list<std::string_view> kinds) const {
        return single_key(std::span<const std::string_view>(kinds.begin(), kinds.size()));
    }
    std::pair<std::string_view, Value> single_key(std::span<const std::string_view> kinds) const {
        if (!is_map() || size() != 1) fail("must be a mapping with one key, its kind (one of " + list(kinds) + ")");
        expect_keys(kinds);
        const std::string_view kind = *std::find(kinds.begin(), kinds.end(), key_at(0).text());
        return {kind, Value(*doc_, value_at(0).index_, this, kind.data())};
    }

    std::string string() const {
        if (!is_scalar()) fail("must be a text");
        return std::string(text());
    }
    double number(double lo, double hi) const {
        if (!is_scalar()) fail("must be a number");
        double value = 0;
        if (!decode_number(text(), value)) fail("must be a number, not '" + std::string(text()) + "'");
        if (!std::isfinite(value)) fail("must be a finite number");
        // An end at double's largest is no end a reader needs to see ("at most 1e+15", not
        // "in [-1.79769e+308, 1e+15]").
        if (value >= lo && value <= hi) return value;
        constexpr double largest = std::numeric_limits<double>::max();
        const std::string is = " (is " + shortest(value) + ")";
        if (lo == -largest && hi != largest) fail("must be at most " + shortest(hi) + is);
        if (hi == largest && lo != -largest) fail("must be at least " + shortest(lo) + is);
        fail("must lie in [" + shortest(lo) + ", " + shortest(hi) + "]" + is);
    }
    /// A number greater than lo (an open lower end).
    double number_above(double lo, double hi) const {
        const double value = number(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
        if (!(value > lo)) fail("must be greater than " + shortest(lo) + " (is " + shortest(value) + ")");
        if (!(value <= hi)) fail("must be at most " + shortest(hi) + " (is " + shortest(value) + ")");
        return value;
    }
    long long integer(long long lo, long long hi) const {
        if (!is_scalar()) fail("must be a whole number");
        long long value = 0;
        const std::string_view t = text();
        const char* begin = t.data() + (!t.empty() && t[0] == '+' ? 1 : 0);
        const auto [end, ec] = std::from_chars(begin, t.data() + t.size(), value);
        if (ec != std::errc{} || end != t.data() + t.size()) fail("must be a whole number, not '" + std::string(t) + "'");
        if (value < lo || value > hi) fail("must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (is " + std::to_string(value) + ")");
        return value;
    }
    bool boolean() const {
        if (is_scalar()) {
            const std::string_view t = text();
            for (std::string_view yes : {"true", "True", "TRUE", "yes", "Yes", "YES", "on", "On", "ON"})
                if (t == yes) return true;
            for (std::string_view no : {"false", "False", "FALSE", "no", "No", "NO", "off", "Off", "OFF"})
                if (t == no) return false;
        }
        fail("must be true or false");
    }
    Vec3<double> vec3(double lo, double hi) const {
        if (!is_sequence() || size() != 3) fail("must be a list of three numbers");
        return {at(0).number(lo, hi), at(1).number(lo, hi), at(2).number(lo, hi)};
    }
    /// A colour: three numbers, or one for grey.
    Rgb<double> colour(double hi = 1e3) const {
        if (is_scalar()) return Rgb<double>(number(0, hi));
        if (!is_sequence() || size() != 3) fail("must be a colour: one number (a grey) or a list of three");
        const Vec3<double> v = vec3(0, hi);
        return {v.x, v.y, v.z};
    }

    static std::string shortest(double x) {
        std::ostringstream out;
        out << x;
        return out.str();
    }

private:
    Value(const Doc& doc, Doc::Index index, const Value* parent, const char* key)
        : doc_(&doc), index_(index), parent_(parent), key_(key), file_(parent->file_) {}
    Value(const Doc& doc, Doc::Index index, const Value* parent, std::size_t position)
        : doc_(&doc), index_(index), parent_(parent), position_(position), file_(parent->file_) {}

    std::string_view text() const { return is_scalar() ? doc_->scalar(index_) : std::string_view(); }

    /// YAML's numbers: decimal and scientific, a leading +, and .inf, -.inf, .nan in their three
    /// spellings (then refused as not finite, with that message).
    static bool decode_number(std::string_view t, double& value) {
        // The common case first: a digit, or '-' and a digit, is no special spelling.
        if (!t.empty() && ((t[0] >= '0' && t[0] <= '9') || (t[0] == '-' && t.size() > 1 && t[1] >= '0' && t[1] <= '9')))
            return decode_decimal(t, value);
        for (std::string_view inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})
            if (t == inf) return value = std::numeric_limits<double>::infinity(), true;
        for (std::string_view inf : {"-.inf", "-.Inf", "-.INF"})
            if (t == inf) return value = -std::numeric_limits<double>::infinity(), true;
        for (std::string_view nan : {".nan", ".NaN", ".NAN"})
            if (t == nan) return value = std::numeric_limits<double>::quiet_NaN(), true;
        if (!t.empty() && t[0] == '+') t.remove_prefix(1);
        if (t.empty() || t[0] == ' ') return false;
        return decode_decimal(t, value);
    }

    const Doc* doc_;
    Doc::Index index_;
    const Value* parent_ = nullptr;  ///< outlives this value (values are read depth first)
    const char* key_ = nullptr;      ///< this value's key in its parent, or
    std::size_t position_ = 0;       ///< its position (when key_ is null)
    std::string root_;               ///< the path of a value without a parent
    const std::string* file_;
};

}  // namespace detail

/// A value of a scene file (see detail::Value).
using Value = detail::Value;

}  // namespace whitted::scene_file
