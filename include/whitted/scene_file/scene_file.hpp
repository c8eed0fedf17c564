#pragma once
// Scene files: a scene described in YAML (docs/scene-format.md), read through libyaml into a
// SceneDescription (scene/scene_description.hpp) and the settings the file asks for.
//
// Every error is a SceneFileError whose message is `file:line:column: key.path message`, for a
// YAML syntax error, an unknown key (with the closest known key suggested), a wrong type, a
// value out of range or not finite, an unknown material, a missing required key, or a shape
// tree too deep (aliases that make it cyclic included). Nothing is built from a file that has
// an error.

#include <algorithm>
#include <charconv>
#include <deque>
#include <functional>
#include <memory>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <locale>
#include <map>
#include <numbers>
#include <set>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "../render/settings.hpp"
#include "../scene/scene_description.hpp"
#include "yaml_document.hpp"

namespace whitted::scene_file {

class SceneFileError : public std::runtime_error {
public:
    /// line 0: about the file as a whole (it cannot be read).
    SceneFileError(std::string file, int line, int column, const std::string& message)
        : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message
                                      : file + ": " + message),
          file_(std::move(file)), line_(line), column_(column) {}
    const std::string& file() const { return file_; }
    int line() const { return line_; }
    int column() const { return column_; }

private:
    std::string file_;
    int line_, column_;
};

/// What a scene file gives: the scene, and the settings it asks for (the defaults, or its
/// `settings` applied to its preset), which a program's command-line flags then adjust.
struct LoadedScene {
    SceneDescription scene;
    Settings settings;
    bool has_settings = false;  ///< the file had a `settings` key
};

/// Finds a file that a scene file includes: `name` as the including file `from` writes it.
/// Gives the included file's name for messages and its text; throws SceneFileError if it
/// cannot (the including file's reader adds where the include was written).
struct IncludedFile {
    std::string file, text;
};
using IncludeResolver = std::function<IncludedFile(const std::string& name, const std::string& from)>;

/// Includes nest at most this deep (a file that includes itself is refused before that).
inline constexpr int max_include_depth = 8;

/// The largest number of nested shapes (transforms and CSG operations) a file may have.
inline constexpr int max_shape_depth = 32;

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

inline std::string closest(std::string_view word, std::span<const std::string_view> known) {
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
            const std::string name(key.text());
            if (std::find(known.begin(), known.end(), name) == known.end())
                Value(*doc_, key.index_, this, name.c_str())
                    .fail("is not a known key (did you mean '" + closest(name, known) + "'? known: " + list(known) + ")");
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
        if (!is_map() || size() != 1)
            fail("must be a mapping with one key, its kind (one of " + list(std::span<const std::string_view>(kinds.begin(), kinds.size())) + ")");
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
        if (!(value >= lo && value <= hi)) fail("must lie in [" + shortest(lo) + ", " + shortest(hi) + "] (is " + shortest(value) + ")");
        return value;
    }
    /// A number greater than lo (an open lower end).
    double number_above(double lo, double hi) const {
        const double value = number(-std::numeric_limits<double>::max(), hi);
        if (!(value > lo)) fail("must be greater than " + shortest(lo) + " (is " + shortest(value) + ")");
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
        for (std::string_view inf : {".inf", ".Inf", ".INF", "+.inf", "+.Inf", "+.INF"})
            if (t == inf) return value = std::numeric_limits<double>::infinity(), true;
        for (std::string_view inf : {"-.inf", "-.Inf", "-.INF"})
            if (t == inf) return value = -std::numeric_limits<double>::infinity(), true;
        for (std::string_view nan : {".nan", ".NaN", ".NAN"})
            if (t == nan) return value = std::numeric_limits<double>::quiet_NaN(), true;
        if (!t.empty() && t[0] == '+') t.remove_prefix(1);
        if (t.empty() || t[0] == ' ') return false;
#if defined(__cpp_lib_to_chars)
        const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
        if (ec == std::errc::result_out_of_range) return value = t[0] == '-' ? -HUGE_VAL : HUGE_VAL, true;  // not finite
        return ec == std::errc{} && end == t.data() + t.size();
#else
        // A standard library without floating-point from_chars (libc++ before 17): a stream in
        // the classic locale, whatever the program's, consumed to the end.
        std::istringstream in{std::string(t)};
        in.imbue(std::locale::classic());
        in >> value;
        if (in.fail() && (std::isinf(value) || std::fabs(value) == std::numeric_limits<double>::max()))
            return value = t[0] == '-' ? -HUGE_VAL : HUGE_VAL, true;  // out of range: not finite
        return !in.fail() && in.peek() == std::char_traits<char>::eof();
#endif
    }

    const Doc* doc_;
    Doc::Index index_;
    const Value* parent_ = nullptr;  ///< outlives this value (values are read depth first)
    const char* key_ = nullptr;      ///< this value's key in its parent, or
    std::size_t position_ = 0;       ///< its position (when key_ is null)
    std::string root_;               ///< the path of a value without a parent
    const std::string* file_;
};

inline constexpr double coordinate_limit = 1e15;  ///< beyond this, float scenes lose all precision

inline std::string read_text(const std::filesystem::path& path) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw SceneFileError(path.string(), 0, 0, "no such scene file");
    if (std::filesystem::is_directory(path, ec)) throw SceneFileError(path.string(), 0, 0, "is a directory, not a scene file");
    // A device or a pipe could be read for ever.
    if (!std::filesystem::is_regular_file(path, ec)) throw SceneFileError(path.string(), 0, 0, "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneFileError(path.string(), 0, 0, "cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    if (in.bad()) throw SceneFileError(path.string(), 0, 0, "cannot be read");
    return text.str();
}

/// Files on disk, a name relative to the directory of the file that includes it.
inline IncludedFile include_from_disk(const std::string& name, const std::string& from) {
    const std::filesystem::path path = std::filesystem::path(from).parent_path() / name;
    return {path.lexically_normal().string(), read_text(path)};
}

class Reader {
public:
    Reader(std::string file, IncludeResolver resolve) : resolve_(std::move(resolve)) { files_.push_back(std::move(file)); }

    LoadedScene read(const YamlDocument& doc) {
        LoadedScene out;
        including_.push_back(files_.front());
        read_into(doc, files_.front(), 0, out);
        return out;
    }

private:
    /// Reads one file into `out`: first what it includes, in order, then its own keys, which
    /// add materials, lights and objects and replace the camera, background and ambient light.
    void read_into(const YamlDocument& doc, const std::string& file, int depth, LoadedScene& out) {
        const Value root(doc, doc.root(), "", &file);
        if (root.is_null()) root.fail("is empty: a scene needs at least 'objects'");
        root.expect_keys({"include", "camera", "background", "ambient_light", "lights", "materials", "objects", "settings"});
        if (root.has("include")) {
            const Value includes = root["include"];
            if (includes.is_scalar()) include(includes, file, depth, out);
            else {
                includes.expect_sequence();
                for (std::size_t i = 0; i < includes.size(); ++i) include(includes.at(i), file, depth, out);
            }
        }
        SceneDescription& s = out.scene;
        if (root.has("background")) s.background = root["background"].colour();
        if (root.has("ambient_light")) s.ambient_light = root["ambient_light"].colour();
        if (root.has("camera")) s.camera = camera(root["camera"]);
        if (root.has("lights")) {
            const Value lights = root["lights"];
            lights.expect_sequence();
            for (std::size_t i = 0; i < lights.size(); ++i) {
                const Value l = lights.at(i);
                l.expect_keys({"position", "colour"});
                s.lights.push_back({l.required("position").vec3(-coordinate_limit, coordinate_limit),
                                    l.has("colour") ? l["colour"].colour() : Rgb<double>(1)});
            }
        }
        if (root.has("materials")) {
            const Value materials = root["materials"];
            materials.expect_map();
            // Phong sets first, so that marble maps and wood can name them in any order.
            const std::size_t first = s.materials.size();
            for (std::size_t i = 0; i < materials.size(); ++i) {
                const Value key = materials.key_at(i);
                const std::string name = key.string();
                const Value m = materials.value_at(i).rooted("materials." + name);
                if (names_.contains(name)) key.rooted("materials." + name).fail("is defined twice");
                names_[name] = s.materials.size();
                s.materials.push_back({name, {}});
                pending_.push_back(m);
            }
            for (std::size_t i = first; i < pending_.size(); ++i) s.materials[i].model = material(pending_[i], s.materials);
        }
        // A file that others include may hold only materials; the file rendered needs objects,
        // its own or included ones.
        if (root.has("objects") || (depth == 0 && s.objects.empty())) {
            const Value objects = root.required("objects");
            objects.expect_sequence();
            if (objects.size() == 0) objects.fail("is empty: a scene needs at least one object");
            s.objects.reserve(s.objects.size() + objects.size());
            for (std::size_t i = 0; i < objects.size(); ++i) s.objects.push_back(object(objects.at(i), s.materials));
        }
        if (root.has("settings")) {
            if (depth > 0) root["settings"].fail("belongs in the file rendered, not in one it includes");
            out.settings = settings(root["settings"]);
            out.has_settings = true;
        }
    }

    void include(const Value& v, const std::string& from, int depth, LoadedScene& out) {
        const std::string name = v.string();
        if (depth + 1 >= max_include_depth) v.fail("nests includes more than " + std::to_string(max_include_depth) + " deep");
        IncludedFile included;
        try {
            included = resolve_(name, from);
        } catch (const SceneFileError& e) {
            v.fail("'" + name + "': " + e.what());
        }
        if (std::find(including_.begin(), including_.end(), included.file) != including_.end())
            v.fail("'" + name + "' includes the file that includes it");
        const std::string& file = files_.emplace_back(included.file);
        auto& doc = *documents_.emplace_back(std::make_unique<YamlDocument>());
        try {
            doc = YamlDocument::parse(included.text);
        } catch (const YamlSyntaxError& e) {
            throw SceneFileError(file, e.mark.line, e.mark.column, std::string("YAML syntax error: ") + e.what());
        }
        including_.push_back(included.file);
        read_into(doc, file, depth + 1, out);
        including_.pop_back();
    }

private:
    OrbitRig<double> camera(const Value& c) {
        c.expect_keys({"target", "yaw", "pitch", "distance", "from", "to", "vertical_fov"});
        OrbitRig<double> rig;
        if (c.has("vertical_fov")) rig.vertical_fov = c["vertical_fov"].number_above(0, 3.1);
        const bool look_at = c.has("from") || c.has("to");
        if (look_at) {
            for (const char* orbit_key : {"target", "yaw", "pitch", "distance"})
                if (c.has(orbit_key)) c[orbit_key].fail("cannot be given with 'from'/'to' (a camera is an orbit or a look-at)");
            const Vec3<double> from = c.required("from").vec3(-coordinate_limit, coordinate_limit);
            const Vec3<double> to = c.required("to").vec3(-coordinate_limit, coordinate_limit);
            const Vec3<double> d = from - to;
            const double distance = length(d);
            if (!(distance > 0)) c["from"].fail("must differ from 'to'");
            rig.target = to;
            rig.distance = distance;
            rig.yaw = std::atan2(d.y, d.x);
            rig.pitch = std::asin(std::clamp(d.z / distance, -1.0, 1.0));
            if (std::fabs(rig.pitch) > OrbitRig<double>::max_pitch)
                c["from"].fail("looks straight up or down (more than 86 degrees from the horizon; z is up)");
            return rig;
        }
        if (c.has("target")) rig.target = c["target"].vec3(-coordinate_limit, coordinate_limit);
        if (c.has("yaw")) rig.yaw = c["yaw"].number(-1e3, 1e3);
        if (c.has("pitch")) rig.pitch = c["pitch"].number(-OrbitRig<double>::max_pitch, OrbitRig<double>::max_pitch);
        if (c.has("distance")) rig.distance = c["distance"].number_above(0, coordinate_limit);
        return rig;
    }

    static LightingProperties<double> phong(const Value& v, bool glass) {
        if (glass) v.expect_keys({"ambient", "diffuse", "specular", "shininess", "reflectivity", "transparency", "index_of_refraction"});
        else v.expect_keys({"ambient", "diffuse", "specular", "shininess", "reflectivity"});
        LightingProperties<double> p;
        if (v.has("ambient")) p.ambient = v["ambient"].colour();
        if (v.has("diffuse")) p.diffuse = v["diffuse"].colour();
        if (v.has("specular")) p.specular = v["specular"].colour();
        if (v.has("shininess")) p.shininess = v["shininess"].number(0, 1e4);
        if (v.has("reflectivity")) p.reflectivity = v["reflectivity"].number(0, 1);
        if (glass) {
            p.transparency = v.required("transparency").colour(1);
            if (v.has("index_of_refraction")) p.index_of_refraction = v["index_of_refraction"].number(1e-3, 100);
            else p.index_of_refraction = 1.5;
            const double through = p.reflectivity + max_channel(p.transparency);
            if (through > 1 + 1e-12) v["transparency"].fail("plus reflectivity must not exceed 1 (a surface makes no light)");
        }
        return p;
    }

    /// A material: a name of one defined under `materials`, or a mapping with its kind.
    MaterialDescription::Model material(const Value& v, const std::vector<MaterialDescription>& defined) {
        const auto [kind, body] = v.single_key({"phong", "glass", "marble", "wood"});
        if (kind == "phong") return phong(body, false);
        if (kind == "glass") return phong(body, true);
        if (kind == "marble") return marble(body, defined);
        return wood(body, defined);
    }

    /// Phong properties given by name (a phong material defined under `materials`) or inline.
    LightingProperties<double> properties(const Value& v, const std::vector<MaterialDescription>& defined) {
        if (v.is_scalar()) {
            const std::string name = v.string();
            const auto it = names_.find(name);
            if (it == names_.end()) v.fail("names no material (defined: " + defined_names(defined) + ")");
            const std::size_t i = it->second;
            // Materials are read in order: a later one is read here, now.
            if (resolving_.contains(i)) v.fail("refers to itself through '" + name + "'");
            resolving_.insert(i);
            const MaterialDescription::Model m = material(pending_[i], defined);
            resolving_.erase(i);
            const auto* p = std::get_if<LightingProperties<double>>(&m);
            if (!p) v.fail("must name a phong material ('" + name + "' is not one)");
            return *p;
        }
        const auto [kind, body] = v.single_key({"phong"});
        return phong(body, false);
    }

    MarbleDescription marble(const Value& v, const std::vector<MaterialDescription>& defined) {
        v.expect_keys({"direction", "frequency", "distortion", "noise_scale", "gain", "seed", "map"});
        MarbleDescription m;
        if (v.has("direction")) {
            m.field.direction = v["direction"].vec3(-1e6, 1e6);
            if (!(length(m.field.direction) > 0)) v["direction"].fail("must not be zero");
            m.field.direction = normalize(m.field.direction);
        } else {
            m.field.direction = {1, 0, 0};
        }
        if (v.has("frequency")) m.field.frequency = v["frequency"].number(0, 1e6);
        if (v.has("distortion")) m.field.distortion = v["distortion"].number(0, 1e6);
        if (v.has("noise_scale")) m.field.noise_scale = v["noise_scale"].number_above(0, 1e6);
        if (v.has("gain")) m.field.gain = v["gain"].number(0, 1);
        if (v.has("seed")) m.seed = std::uint64_t(v["seed"].integer(0, 1ll << 62));
        const Value map = v.required("map");
        map.expect_sequence();
        if (map.size() == 0) map.fail("needs at least one knot");
        for (std::size_t i = 0; i < map.size(); ++i) {
            const Value knot = map.at(i);
            knot.expect_keys({"at", "material"});
            const double at = knot.required("at").number(-1e6, 1e6);
            if (!m.knots.empty() && !(at > m.knots.back().first)) knot["at"].fail("must be greater than the knot before it");
            m.knots.emplace_back(at, properties(knot.required("material"), defined));
        }
        return m;
    }

    WoodDescription wood(const Value& v, const std::vector<MaterialDescription>& defined) {
        v.expect_keys({"dark", "light", "ring_constant", "ring_exponent", "year_jitter", "grain_amplitude", "grain_frequency", "seed"});
        WoodDescription w;
        w.dark = properties(v.required("dark"), defined);
        w.light = properties(v.required("light"), defined);
        WoodParameters<double>& p = w.parameters;
        if (v.has("ring_constant")) p.ring_constant = v["ring_constant"].number_above(0, 1e6);
        if (v.has("ring_exponent")) p.ring_exponent = v["ring_exponent"].number_above(0, 4);
        if (v.has("year_jitter")) p.year_jitter = v["year_jitter"].number(0, WoodParameters<double>::max_year_jitter);
        if (v.has("grain_amplitude")) p.grain_amplitude = v["grain_amplitude"].number(0, 1e6);
        if (v.has("grain_frequency")) p.grain_frequency = v["grain_frequency"].number_above(0, 1e6);
        if (v.has("seed")) p.seed = std::uint64_t(v["seed"].integer(0, 1ll << 62));
        return w;
    }

    static std::string defined_names(const std::vector<MaterialDescription>& defined) {
        std::string out;
        for (const MaterialDescription& m : defined) out += (out.empty() ? "" : ", ") + m.name;
        return out.empty() ? "none" : out;
    }

    ObjectDescription object(const Value& v, std::vector<MaterialDescription>& materials) {
        v.expect_keys({"name", "shape", "material", "motion"});
        ObjectDescription o;
        o.name = v.has("name") ? v["name"].string() : "object " + v.path().substr(v.path().find('['));
        o.shape = shape(v.required("shape"), 0);
        const Value m = v.required("material");
        if (m.is_scalar()) {
            const std::string name = m.string();
            const auto it = names_.find(name);
            if (it == names_.end()) m.fail("names no material (defined: " + defined_names(materials) + ")");
            o.material = it->second;
        } else {
            o.material = materials.size();
            materials.push_back({o.name, material(m, materials)});
            pending_.push_back(m);  // keeps pending_[i] the Value of material i
        }
        if (v.has("motion")) o.motion = motion(v["motion"]);
        return o;
    }

    static MotionDescription motion(const Value& v) {
        const auto [kind, body] = v.single_key({"bounce", "linear"});
        MotionDescription m;
        if (kind == "bounce") {
            body.expect_keys({"period", "height", "phase", "up"});
            m.kind = MotionDescription::Kind::bounce;
            m.period = body.required("period").number_above(0, 1e9);
            m.height = body.required("height").number(0, coordinate_limit);
            if (body.has("phase")) m.phase = body["phase"].number(-1e9, 1e9);
            if (body.has("up")) {
                m.up = body["up"].vec3(-1e6, 1e6);
                if (!(length(m.up) > 0)) body["up"].fail("must not be zero");
                m.up = normalize(m.up);
            }
        } else {
            body.expect_keys({"velocity"});
            m.kind = MotionDescription::Kind::linear;
            m.velocity = body.required("velocity").vec3(-coordinate_limit, coordinate_limit);
        }
        return m;
    }

    ShapeDescription shape(const Value& v, int depth) {
        if (depth >= max_shape_depth)
            v.fail("nests shapes more than " + std::to_string(max_shape_depth) + " deep (or an alias makes the tree cyclic)");
        using K = ShapeDescription::Kind;
        const auto [kind, body] = v.single_key({"sphere", "plane", "half_space", "cone", "finite_cone", "transform", "union",
                                                "intersection", "difference"});
        ShapeDescription s;
        if (kind == "sphere") {
            body.expect_keys({"centre", "radius"});
            s.kind = K::sphere;
            if (body.has("centre")) s.centre = body["centre"].vec3(-coordinate_limit, coordinate_limit);
            s.radius = body.required("radius").number_above(0, coordinate_limit);
        } else if (kind == "plane" || kind == "half_space") {
            body.expect_keys({"normal", "point"});
            s.kind = kind == "plane" ? K::plane : K::half_space;
            s.normal = body.required("normal").vec3(-1e6, 1e6);
            if (!(length(s.normal) > 0)) body["normal"].fail("must not be zero");
            if (body.has("point")) s.point = body["point"].vec3(-coordinate_limit, coordinate_limit);
        } else if (kind == "cone") {
            if (!body.is_null()) body.expect_keys({});
            s.kind = K::cone;
        } else if (kind == "finite_cone") {
            if (!body.is_null()) body.expect_keys({"height"});
            s.kind = K::finite_cone;
            if (body.has("height")) s.height = body["height"].number_above(0, coordinate_limit);
        } else if (kind == "transform") {
            body.expect_keys({"translate", "rotate", "scale", "shape"});
            s.kind = K::transform;
            if (body.has("translate")) s.transform.translate = body["translate"].vec3(-coordinate_limit, coordinate_limit);
            if (body.has("rotate")) {
                const Value r = body["rotate"];
                r.expect_keys({"axis", "degrees", "radians"});
                s.transform.rotation_axis = r.required("axis").vec3(-1e6, 1e6);
                if (!(length(s.transform.rotation_axis) > 0)) r["axis"].fail("must not be zero");
                if (r.has("degrees") == r.has("radians")) r.fail("needs exactly one of 'degrees' and 'radians'");
                s.transform.rotation_angle = r.has("degrees") ? r["degrees"].number(-36000, 36000) * (std::numbers::pi / 180)
                                                              : r["radians"].number(-1000, 1000);
            }
            if (body.has("scale")) {
                const Value sc = body["scale"];
                s.transform.scale = sc.is_scalar() ? Vec3<double>(sc.number_above(0, 1e12)) : sc.vec3(-1e12, 1e12);
                const Vec3<double>& k = s.transform.scale;
                if (std::fabs(k.x) < 1e-12 || std::fabs(k.y) < 1e-12 || std::fabs(k.z) < 1e-12)
                    sc.fail("must not be zero in any direction (the transform must be invertible)");
            }
            s.children.push_back(shape(body.required("shape"), depth + 1));
        } else {
            s.kind = kind == "union" ? K::unite : kind == "intersection" ? K::intersect : K::subtract;
            body.expect_sequence();
            if (body.size() < 2) body.fail("needs at least two shapes");
            for (std::size_t i = 0; i < body.size(); ++i) s.children.push_back(shape(body.at(i), depth + 1));
        }
        return s;
    }

    /// The `settings` mapping: a preset, then the knobs of setting_table.hpp by their names.
    static Settings settings(const Value& v) {
        static const std::vector<std::string_view> keys = [] {
            std::vector<std::string_view> all{"preset"};
            for (const SettingRow& row : setting_rows) all.push_back(row.name);
            return all;
        }();
        v.expect_keys(keys);
        Settings s;
        if (v.has("preset")) {
            const std::string name = v["preset"].string();
            try {
                s = preset(name);
            } catch (const std::invalid_argument&) {
                v["preset"].fail("must be one of " + list(preset_names) + " (is '" + name + "')");
            }
        }
        for (const SettingRow& row : setting_rows) {
            const std::string key(row.name);
            if (!v.has(key.c_str())) continue;
            const Value value = v[key.c_str()];
            switch (row.kind) {
            case SettingKind::integer: row.set(s, double(value.integer((long long)row.low, (long long)row.high))); break;
            case SettingKind::number: row.set(s, value.number(row.low, row.high)); break;
            case SettingKind::toggle: row.set(s, value.boolean() ? 1.0 : 0.0); break;
            case SettingKind::choice: {
                const std::string name = value.string();
                const std::optional<double> chosen = row.value_named(name);
                if (!chosen) value.fail("must be one of " + row.values() + " (is '" + name + "')");
                row.set(s, *chosen);
                break;
            }
            }
        }
        return s;
    }

    IncludeResolver resolve_;
    std::deque<std::string> files_;  ///< every file read, for the messages of its Values
    std::vector<std::unique_ptr<YamlDocument>> documents_;  ///< the included files, alive while read
    std::vector<std::string> including_;  ///< the chain of includes being read
    std::map<std::string, std::size_t> names_;
    std::vector<Value> pending_;
    std::set<std::size_t> resolving_;
};

}  // namespace detail

/// Reads a scene from YAML text; `file` names it in messages, and `resolve` finds the files it
/// includes (by default on disk, relative to `file`'s directory).
inline LoadedScene parse(const std::string& text, const std::string& file = "<scene>",
                         const IncludeResolver& resolve = detail::include_from_disk) {
    YamlDocument doc;
    try {
        doc = YamlDocument::parse(text);
    } catch (const YamlSyntaxError& e) {
        throw SceneFileError(file, e.mark.line, e.mark.column, std::string("YAML syntax error: ") + e.what());
    }
    LoadedScene loaded = detail::Reader(file, resolve).read(doc);
    loaded.settings.validate();
    return loaded;
}

/// Reads a scene file.
inline LoadedScene load(const std::filesystem::path& path) { return parse(detail::read_text(path), path.string()); }

/// Whether a --scene argument names a file rather than a built-in scene.
inline bool is_scene_file_name(std::string_view name) {
    auto ends_with = [&](std::string_view suffix) {
        return name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
    };
    return ends_with(".yaml") || ends_with(".yml");
}

}  // namespace whitted::scene_file
