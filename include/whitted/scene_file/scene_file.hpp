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
#include "mapped_file.hpp"
#include "mesh_file.hpp"
#include "ply.hpp"
#include "registry.hpp"
#include "value.hpp"
#include "yaml_document.hpp"

namespace whitted::scene_file {

/// What a scene file gives: the scene, and the settings it asks for. A `settings` block names
/// some knobs (and perhaps a preset); it changes only those, on top of whatever settings its
/// reader starts from (`settings_over`): a program's own, which its flags then adjust.
struct LoadedScene {
    SceneDescription scene;
    /// What a file's settings are read over by default: the balanced preset (whitted-render's own).
    static constexpr std::string_view default_base = "balanced";
    /// The file's settings over the default base: settings_over(preset(default_base)).
    Settings settings = preset(default_base);
    bool has_settings = false;  ///< the file had a `settings` key
    std::string settings_preset;  ///< the block's `preset`, or empty
    std::vector<std::pair<const SettingRow*, double>> setting_values;  ///< the knobs it names, in the table's order
    /// What the files hold and the scene does not use (a mesh file's lines or points), each
    /// "file:line:column: message", for the program to tell its user.
    std::vector<std::string> warnings;

    /// `base`, replaced by the block's preset if it names one, with the knobs it names set.
    Settings settings_over(Settings base) const {
        if (!settings_preset.empty()) base = preset(settings_preset);
        for (const auto& [row, value] : setting_values) row->set(base, value);
        return base;
    }
};

/// Finds a file that a scene file includes: `name` as the including file `from` writes it.
/// Gives the included file's name for messages and its text; throws SceneFileError if it
/// cannot (the including file's reader adds where the include was written).
struct IncludedFile {
    std::string file, text;
};
using IncludeResolver = std::function<IncludedFile(const std::string& name, const std::string& from)>;

/// Finds a data file that a scene file names (a sphere set's PLY file): `name` as the file
/// `from` writes it. Gives its name for messages and its bytes; throws SceneFileError if it
/// cannot.
struct DataFile {
    std::string file;
    MappedFile bytes;
};
using DataResolver = std::function<DataFile(const std::string& name, const std::string& from)>;

/// What a scene file may ask of its reader, so that a file from a stranger costs bounded time
/// and memory: each limit is checked while the file is read (the aliases' expansion while it is
/// parsed, before any of it is read) and a file beyond one is refused at the place that
/// crosses it, naming the limit. Programs raise them with --scene-limit NAME=N.
struct LoadLimits {
    std::uint64_t file_bytes = std::uint64_t(1) << 30;  ///< a scene file's (and each included file's) size
    std::uint64_t depth = 128;                          ///< collections nested in the YAML (a 32-deep CSG tree needs about 70)
    std::uint64_t alias_nodes = 1'000'000;              ///< nodes aliases add, expanded
    std::uint64_t objects = 50'000'000;                 ///< objects, each sphere of a sphere set one
    std::uint64_t lights = 1'000;
    std::uint64_t knots = 1'024;                        ///< of one marble's map
    std::uint64_t triangles = 100'000'000;              ///< of all the meshes together

    struct Entry {
        std::string_view name;
        std::uint64_t LoadLimits::*value;
        std::string_view what;
    };
    static constexpr Entry entries[] = {
        {"file_bytes", &LoadLimits::file_bytes, "bytes of a scene file"},
        {"depth", &LoadLimits::depth, "collections nested in a scene file"},
        {"alias_nodes", &LoadLimits::alias_nodes, "nodes that aliases add"},
        {"objects", &LoadLimits::objects, "objects, each sphere of a sphere set one"},
        {"lights", &LoadLimits::lights, "lights"},
        {"knots", &LoadLimits::knots, "knots of a marble's map"},
        {"triangles", &LoadLimits::triangles, "triangles of the meshes together"},
    };
    /// Sets the limit called `name`; false if there is none of that name.
    bool set(std::string_view name, std::uint64_t value) {
        for (const Entry& e : entries)
            if (e.name == name) return this->*e.value = value, true;
        return false;
    }
    YamlLimits yaml() const { return {int(std::min<std::uint64_t>(depth, 1u << 20)), alias_nodes}; }
};

/// "more than N <what> (the scene-file limit 'NAME')".
inline std::string beyond_limit(std::uint64_t limit, std::string_view what, std::string_view name) {
    return "more than " + std::to_string(limit) + " " + std::string(what) + " (the scene-file limit '" + std::string(name) + "')";
}
/// "has N bytes, more than M bytes (the scene-file limit 'file_bytes')".
inline std::string too_many_bytes(std::uint64_t size, std::uint64_t limit) {
    return "has " + std::to_string(size) + " bytes, " + beyond_limit(limit, "bytes", "file_bytes");
}

/// Includes nest at most this deep (a file that includes itself is refused before that).
inline constexpr int max_include_depth = 8;

/// The largest number of nested shapes (transforms and CSG operations) a file may have.
inline constexpr int max_shape_depth = 32;

namespace detail {

inline std::string read_text(const std::filesystem::path& path, std::uint64_t max_bytes = LoadLimits{}.file_bytes) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw SceneFileError(path.string(), 0, 0, "no such scene file");
    if (std::filesystem::is_directory(path, ec)) throw SceneFileError(path.string(), 0, 0, "is a directory, not a scene file");
    // A device or a pipe could be read for ever.
    if (!std::filesystem::is_regular_file(path, ec)) throw SceneFileError(path.string(), 0, 0, "is not a regular file");
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes)
        throw SceneFileError(path.string(), 0, 0, too_many_bytes(size, max_bytes));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneFileError(path.string(), 0, 0, "cannot be read");
    // Read into one string of the file's size (a stream's buffer and its copy would hold the
    // text twice), then on to the end in case the file grew.
    std::string text(ec ? 0 : std::size_t(size), '\0');
    in.read(text.data(), std::streamsize(text.size()));
    text.resize(std::size_t(in.gcount()));
    for (char chunk[1 << 16]; in.read(chunk, sizeof chunk) || in.gcount() > 0;) {
        text.append(chunk, std::size_t(in.gcount()));
        if (text.size() > max_bytes) throw SceneFileError(path.string(), 0, 0, too_many_bytes(text.size(), max_bytes));
    }
    if (in.bad()) throw SceneFileError(path.string(), 0, 0, "cannot be read");
    return text;
}

/// A scene file's text where it lies (mapped, not copied: a generated file of a million spheres
/// is 150 MB), with read_text's checks and messages.
inline MappedFile map_text(const std::filesystem::path& path, std::uint64_t max_bytes = LoadLimits{}.file_bytes) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw SceneFileError(path.string(), 0, 0, "no such scene file");
    if (std::filesystem::is_directory(path, ec)) throw SceneFileError(path.string(), 0, 0, "is a directory, not a scene file");
    try {
        MappedFile file(path);
        if (file.bytes().size() > max_bytes) throw SceneFileError(path.string(), 0, 0, too_many_bytes(file.bytes().size(), max_bytes));
        return file;
    } catch (const FileAccessError& e) {
        throw SceneFileError(path.string(), 0, 0, e.what());
    }
}
inline std::string_view as_text(const MappedFile& file) {
    return {reinterpret_cast<const char*>(file.bytes().data()), file.bytes().size()};
}

/// Files on disk, a name relative to the directory of the file that includes it, each at most
/// `max_bytes` long.
inline IncludeResolver includes_from_disk(std::uint64_t max_bytes) {
    return [max_bytes](const std::string& name, const std::string& from) {
        const std::filesystem::path path = std::filesystem::path(from).parent_path() / name;
        return IncludedFile{path.lexically_normal().string(), read_text(path, max_bytes)};
    };
}
inline IncludedFile include_from_disk(const std::string& name, const std::string& from) {
    return includes_from_disk(LoadLimits{}.file_bytes)(name, from);
}

/// Data files on disk, a name relative to the directory of the scene file that names it;
/// mapped, not copied.
inline DataFile data_from_disk(const std::string& name, const std::string& from) {
    const std::filesystem::path path = (std::filesystem::path(from).parent_path() / name).lexically_normal();
    try {
        return {path.string(), MappedFile(path)};
    } catch (const FileAccessError& e) {
        throw SceneFileError(path.string(), 0, 0, e.what());
    }
}

class Reader {
public:
    Reader(std::string file, IncludeResolver resolve, DataResolver data, const LoadLimits& limits)
        : resolve_(std::move(resolve)), data_(std::move(data)), limits_(limits) {
        files_.push_back(std::move(file));
    }

    /// The scene of the root file's text.
    LoadedScene read(std::string_view text) {
        SphereSetDescription taken;
        const YamlDocument doc = parse_document(text, files_.front(), taken);
        LoadedScene out;
        including_.push_back(files_.front());
        read_into(doc, files_.front(), 0, out, std::move(taken));
        return out;
    }

private:
    /// Parses a file's text. The plain spheres of its `objects` (a sphere, a Phong or glass
    /// material written inline, nothing else) are read as the parse reaches them, into `taken`,
    /// so that their tree is never held: a generated file of a million spheres would need
    /// about 600 MB for it. Every other object is read from the tree afterwards.
    YamlDocument parse_document(std::string_view text, const std::string& file, SphereSetDescription& taken) {
        const YamlDocument::ItemReader items{
            "objects",
            [&](const YamlDocument& doc, YamlDocument::Index item, std::size_t position) {
                return take_plain_sphere(Value(doc, item, "objects[" + std::to_string(position) + "]", &file), position, taken);
            },
            [&] { taken = SphereSetDescription{}; }};
        try {
            return YamlDocument::parse(text, limits_.yaml(), &items);
        } catch (const YamlSyntaxError& e) {
            throw SceneFileError(file, e.mark.line, e.mark.column, e.what());
        }
    }

    /// Reads `entry` into `taken` if it is a plain sphere, with the checks and errors object()
    /// would give it; false (nothing read) for any other object.
    bool take_plain_sphere(const Value& entry, std::size_t position, SphereSetDescription& taken) {
        if (!entry.is_map() || entry.size() != 2 || position > std::numeric_limits<std::uint32_t>::max()) return false;
        const Value shape_value = entry["shape"], material_value = entry["material"];
        // Built-in kinds: a user's kind cannot take their names (registry.hpp).
        const auto kind_of = [](const Value& v) { return v.is_map() && v.size() == 1 ? v.key_text(0) : std::string_view(); };
        const std::string_view material_kind = kind_of(material_value);
        if (kind_of(shape_value) != "sphere" || (material_kind != "phong" && material_kind != "glass")) return false;
        if (object_count_ + taken.size() >= limits_.objects) entry.fail("makes " + beyond_limit(limits_.objects, "objects", "objects"));
        const ShapeDescription sphere = shape(shape_value, 0);
        builds(shape_value, sphere);
        const LightingProperties<double> properties = phong(material_value.single_key({"phong", "glass"}).second, material_kind == "glass");
        taken.centres.push_back(sphere.centre);
        taken.radii.push_back(sphere.radius);
        taken.properties.push_back(properties);
        taken.positions.push_back(std::uint32_t(position));
        return true;
    }

    /// Reads one file into `out`: first what it includes, in order, then its own keys, which
    /// add materials, lights and objects and replace the camera, background and ambient light.
    /// `taken`: the plain spheres read while it was parsed.
    void read_into(const YamlDocument& doc, const std::string& file, int depth, LoadedScene& out, SphereSetDescription taken) {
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
        if (root.has("camera")) {
            s.camera = camera(root["camera"]);
            builds(root["camera"], s.camera);
        }
        if (root.has("lights")) {
            const Value lights = root["lights"];
            lights.expect_sequence();
            for (std::size_t i = 0; i < lights.size(); ++i) {
                const Value l = lights.at(i);
                if (s.lights.size() >= limits_.lights) l.fail("makes " + beyond_limit(limits_.lights, "lights", "lights"));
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
            s.objects.reserve(s.objects.size() + objects.size() - taken.size());
            for (std::size_t i = 0; i < objects.size(); ++i) {
                const Value entry = objects.at(i);
                if (object_count_ >= limits_.objects) entry.fail("makes " + beyond_limit(limits_.objects, "objects", "objects"));
                if (entry.kind() == YamlDocument::Kind::taken) {  // a plain sphere, in `taken`
                    ++object_count_;
                } else if (entry.has("mesh")) {
                    s.meshes.push_back(mesh(entry, s.materials, file, out.warnings));
                    ++object_count_;
                } else if (entry.has("spheres")) {
                    s.sphere_sets.push_back(sphere_set(entry, s.materials, file));
                    object_count_ += s.sphere_sets.back().size();
                    if (object_count_ > limits_.objects)
                        entry.fail("brings the scene to " + std::to_string(object_count_) + " objects, " +
                                   beyond_limit(limits_.objects, "objects", "objects"));
                } else {
                    s.objects.push_back(object(entry, s.materials));
                    ++object_count_;
                }
            }
            if (taken.size() > 0) {
                taken.name = "the plain spheres of " + file;
                s.sphere_sets.push_back(std::move(taken));
            }
        }
        if (root.has("settings")) {
            if (depth > 0) root["settings"].fail("belongs in the file rendered, not in one it includes");
            settings(root["settings"], out);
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
        if (included.text.size() > limits_.file_bytes)
            v.fail("'" + name + "' " + too_many_bytes(included.text.size(), limits_.file_bytes));
        auto& doc = *documents_.emplace_back(std::make_unique<YamlDocument>());
        SphereSetDescription taken;
        doc = parse_document(included.text, file, taken);
        including_.push_back(included.file);
        read_into(doc, file, depth + 1, out, std::move(taken));
        including_.pop_back();
    }

private:
    OrbitRig<double> camera(const Value& c) {
        c.expect_keys({"target", "yaw", "pitch", "distance", "from", "to", "vertical_fov", "up"});
        OrbitRig<double> rig;
        if (c.has("vertical_fov")) rig.vertical_fov = c["vertical_fov"].number_above(0, 3.1);
        if (c.has("up")) {
            rig.up = c["up"].vec3(-1e6, 1e6);
            if (!(length(rig.up) > 0)) c["up"].fail("must not be zero");
            rig.up = normalize(rig.up);
        }
        // The view must not run along up, or up says nothing about the picture's roll.
        const auto check_up = [&](const OrbitRig<double>& r) {
            if (!c.has("up")) return;
            if (length(cross(normalize(r.target - r.position()), r.up)) < 0.07)
                c["up"].fail("lies along the view (within 4 degrees): it cannot say which way is up in the picture");
        };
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
            check_up(rig);
            return rig;
        }
        if (c.has("target")) rig.target = c["target"].vec3(-coordinate_limit, coordinate_limit);
        if (c.has("yaw")) rig.yaw = c["yaw"].number(-1e3, 1e3);
        if (c.has("pitch")) rig.pitch = c["pitch"].number(-OrbitRig<double>::max_pitch, OrbitRig<double>::max_pitch);
        if (c.has("distance")) rig.distance = c["distance"].number_above(0, coordinate_limit);
        check_up(rig);
        return rig;
    }

    /// The shape must build in float and in double, as a scene will build it: a value that
    /// passes the checks above in double may not in float (a radius of 1e-300), and a CSG solid
    /// must fit the tree's limits. The core's reason becomes the error at the shape.
    static void builds(const Value& at, const ShapeDescription& shape) {
        try {
            (void)DescribedSceneBuilder<float, true>::compiled_shape(shape);
#if !defined(WHITTED_ONE_DESCRIBED_SCENE_TYPE)  // a build that must instantiate little checks float, the stricter
            (void)DescribedSceneBuilder<double, true>::compiled_shape(shape);
#endif
        } catch (const std::invalid_argument& e) {
            at.fail(std::string("cannot be built: ") + e.what());
        }
    }
    /// The camera, likewise, in float and in double.
    static void builds(const Value& at, const OrbitRig<double>& rig) {
        try {
            (void)rig_cast<float>(rig).camera(1.0f);
            (void)rig.camera(1.0);
        } catch (const std::invalid_argument& e) {
            at.fail(std::string("cannot be built: ") + e.what());
        }
    }

    static LightingProperties<double> phong(const Value& v, bool glass) {
        if (!glass && v.is_map())
            for (const char* key : {"transparency", "index_of_refraction"})
                if (v.has(key)) v[key].fail("is not a key of phong: a material that lets light through is {glass: {...}}");
        if (glass) v.expect_keys({"ambient", "diffuse", "specular", "shininess", "reflectivity", "transparency", "index_of_refraction"});
        else v.expect_keys({"ambient", "diffuse", "specular", "shininess", "reflectivity"});
        LightingProperties<double> p;
        // Each key looked up once: a generated file has a material per sphere.
        if (const Value x = v["ambient"]; x.defined()) p.ambient = x.colour();
        if (const Value x = v["diffuse"]; x.defined()) p.diffuse = x.colour();
        if (const Value x = v["specular"]; x.defined()) p.specular = x.colour();
        if (const Value x = v["shininess"]; x.defined()) p.shininess = x.number(0, 1e4);
        if (const Value x = v["reflectivity"]; x.defined()) p.reflectivity = x.number(0, 1);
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
        const auto [kind, body] = v.single_key(material_kinds().names());
        if (const MaterialKindReader* read = material_kinds().find(kind))
            return (*read)(body, [&](const Value& p) { return properties(p, defined); });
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
        if (map.size() > limits_.knots) map.fail("has " + beyond_limit(limits_.knots, "knots", "knots"));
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
        v.expect_keys({"name", "shape", "material", "motion", "spheres", "mesh"});
        ObjectDescription o;
        o.name = v.has("name") ? v["name"].string() : "object " + v.path().substr(v.path().find('['));
        o.shape = shape(v.required("shape"), 0);
        builds(v["shape"], o.shape);
        o.material = material_of(v.required("material"), o.name, materials);
        if (v.has("motion")) o.motion = motion(v["motion"]);
        return o;
    }

    /// The material an entry names or gives inline, as an index into `materials`.
    std::size_t material_of(const Value& m, const std::string& owner, std::vector<MaterialDescription>& materials) {
        if (m.is_scalar()) {
            const std::string name = m.string();
            const auto it = names_.find(name);
            if (it == names_.end()) m.fail("names no material (defined: " + defined_names(materials) + ")");
            return it->second;
        }
        materials.push_back({owner, material(m, materials)});
        pending_.push_back(m);  // keeps pending_[i] the Value of material i
        return materials.size() - 1;
    }

    /// The name of an entry whose body `v` lies under `kind` (spheres, mesh): the entry's or
    /// the body's `name`, else "kind [i]".
    static std::string name_of(const Value& entry, const Value& v, std::string_view kind) {
        if (entry.has("name") && v.has("name")) v["name"].fail("is given twice (beside '" + std::string(kind) + "' too)");
        return entry.has("name") ? entry["name"].string()
               : v.has("name")   ? v["name"].string()
                                 : std::string(kind) + " " + entry.path().substr(entry.path().find('['));
    }
    /// The material of such an entry, given inside its body or beside it (not both).
    Value material_value(const Value& entry, const Value& v, std::string_view kind) {
        if (entry.has("material") == v.has("material"))
            v.fail(entry.has("material") ? "has its material twice (inside '" + std::string(kind) + "' and beside it)" : "needs the key 'material'");
        return v.has("material") ? v["material"] : entry["material"];
    }
    /// The data file `file` names, read by `read`; its errors become errors at `file`.
    template <class Read>
    void read_data(const Value& file, const std::string& from, Read&& read) {
        const std::string name = file.string();
        DataFile data;
        try {
            data = data_(name, from);
        } catch (const SceneFileError& e) {
            file.fail("'" + name + "': " + e.what());
        }
        try {
            read(data);
        } catch (const SceneFileError& e) {
            file.fail("'" + name + "': " + e.what());
        }
    }

    /// `{spheres: {file: atoms.ply, material: m, radius: r, name: n}}`: a particle set, the
    /// centres (and radii and colours where the file has them) of a PLY file's vertices.
    SphereSetDescription sphere_set(const Value& entry, std::vector<MaterialDescription>& materials, const std::string& from) {
        entry.expect_keys({"spheres", "name", "material"});
        const Value v = entry["spheres"];
        v.expect_keys({"file", "material", "radius", "name"});
        SphereSetDescription set;
        set.name = name_of(entry, v, "spheres");
        const Value m = material_value(entry, v, "spheres");
        set.material = material_of(m, set.name, materials);
        if (!std::holds_alternative<LightingProperties<double>>(materials[set.material].model))
            m.fail("must be a phong or glass material (a sphere's colour in the file scales its ambient and diffuse colours)");
        read_data(v.required("file"), from, [&](const DataFile& data) { read_particles(PlyFile::parse(data.bytes.bytes(), data.file), v, set); });
        return set;
    }

    /// `{mesh: {file: model.obj, material: m, transform: {translate, rotate, scale}, name: n}}`:
    /// a triangle mesh, an OBJ or PLY file's faces placed by the transform.
    MeshDescription mesh(const Value& entry, std::vector<MaterialDescription>& materials, const std::string& from,
                         std::vector<std::string>& warnings) {
        entry.expect_keys({"mesh", "name", "material"});
        const Value v = entry["mesh"];
        v.expect_keys({"file", "material", "transform", "name"});
        MeshDescription m;
        m.name = name_of(entry, v, "mesh");
        const Value material = material_value(entry, v, "mesh");
        m.material = material_of(material, m.name, materials);
        if (v.has("transform")) {
            const Value t = v["transform"];
            t.expect_keys({"translate", "rotate", "scale"});
            m.frame = transform(t);
        }
        const Value file = v.required("file");
        read_data(file, from, [&](const DataFile& data) {
            const MeshArrays arrays = read_mesh_file(data.bytes.bytes(), data.file, warnings, limits_.triangles - triangle_count_);
            m.mesh = placed(arrays, m.frame.to_world<double>(), data.file);
        });
        triangle_count_ += m.mesh->triangle_count();
        if (materials[m.material].transmits())
            if (const std::string edge = open_edge(m.mesh->triangles()); !edge.empty())
                file.fail("'" + file.string() + "': is not a closed surface, as a mesh that lets light through must be (its triangles say inside from outside): " +
                          edge);
        return m;
    }

    /// The vertices of `ply` into `set`: x, y, z, and radius and red, green, blue if present.
    static void read_particles(const PlyFile& ply, const Value& v, SphereSetDescription& set) {
        const PlyFile::Element* vertex = ply.element("vertex");
        if (!vertex) throw SceneFileError(ply.file(), 0, 0, "has no 'vertex' element (the spheres' centres)");
        const auto column = [&](std::string_view property, bool required) { return ply.number_property(*vertex, property, required); };
        std::vector<int> columns{column("x", true), column("y", true), column("z", true)};
        const int radius = column("radius", false);
        const int red = column("red", false), green = column("green", false), blue = column("blue", false);
        const bool coloured = red >= 0 || green >= 0 || blue >= 0;
        if (coloured && (red < 0 || green < 0 || blue < 0))
            throw SceneFileError(ply.file(), vertex->header_line, 1, "element 'vertex' needs all of red, green and blue, or none");
        double uniform_radius = 0;
        if (radius >= 0) {
            if (v.has("radius")) v["radius"].fail("is given by the file's vertex property 'radius' too: keep one");
            columns.push_back(radius);
        } else {
            uniform_radius = v.required("radius").number_above(0, coordinate_limit);
        }
        // A colour's scale by its type: integers span their range, numbers are taken as they are.
        double colour_scale = 1;
        if (coloured) {
            const PlyType t = vertex->properties[std::size_t(red)].type;
            for (int c : {green, blue})
                if (vertex->properties[std::size_t(c)].type != t)
                    throw SceneFileError(ply.file(), vertex->header_line, 1, "vertex red, green and blue must have one type");
            if (t == PlyType::uint8) colour_scale = 1.0 / 255;
            else if (t == PlyType::uint16) colour_scale = 1.0 / 65535;
            else if (ply_is_integer(t))
                throw SceneFileError(ply.file(), vertex->header_line, 1, "vertex colours must be uchar, ushort, float or double (are " + std::string(ply_name(t)) + ")");
            for (int c : {red, green, blue}) columns.push_back(c);
        }
        const std::size_t n = std::size_t(vertex->count);  // checked against the file's size
        set.centres.reserve(n);
        set.radii.reserve(n);
        if (coloured) set.colours.reserve(n);
        ply.read(*vertex, columns, [&](std::uint64_t i, const double* x) {
            const auto fail = [&](const std::string& message) { throw SceneFileError(ply.where(*vertex, i), 0, 0, message); };
            const Vec3<double> c{x[0], x[1], x[2]};
            if (!is_finite(c)) fail("its centre is not finite");
            if (!(std::fabs(c.x) <= coordinate_limit && std::fabs(c.y) <= coordinate_limit && std::fabs(c.z) <= coordinate_limit))
                fail("its centre lies beyond " + Value::shortest(coordinate_limit));
            const double r = radius >= 0 ? x[3] : uniform_radius;
            if (!(r > 0 && r <= coordinate_limit)) fail("its radius must lie in (0, " + Value::shortest(coordinate_limit) + "] (is " + Value::shortest(r) + ")");
            set.centres.push_back(c);
            set.radii.push_back(r);
            if (coloured) {
                const double* rgb = x + (radius >= 0 ? 4 : 3);
                const Rgb<double> colour{rgb[0] * colour_scale, rgb[1] * colour_scale, rgb[2] * colour_scale};
                if (!(colour.r >= 0 && colour.g >= 0 && colour.b >= 0 && colour.r <= 1e3 && colour.g <= 1e3 && colour.b <= 1e3))
                    fail("its colour must lie in [0, 1000]");
                set.colours.push_back(Rgb<float>(colour));
            }
        });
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
        const auto [kind, body] = v.single_key(shape_kinds().names());
        ShapeDescription s;
        if (const ShapeKindReader* read = shape_kinds().find(kind)) {
            s.kind = K::custom;
            s.custom = (*read)(body);
        } else if (kind == "sphere") {
            body.expect_keys({"centre", "radius"});
            s.kind = K::sphere;
            if (const Value centre = body["centre"]; centre.defined()) s.centre = centre.vec3(-coordinate_limit, coordinate_limit);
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
            s.transform = transform(body);
            s.children.push_back(shape(body.required("shape"), depth + 1));
        } else {
            s.kind = kind == "union" ? K::unite : kind == "intersection" ? K::intersect : K::subtract;
            body.expect_sequence();
            if (body.size() < 2) body.fail("needs at least two shapes");
            for (std::size_t i = 0; i < body.size(); ++i) s.children.push_back(shape(body.at(i), depth + 1));
        }
        return s;
    }

    /// A transform's translate, rotate and scale (their keys checked by the caller).
    static TransformDescription transform(const Value& body) {
        TransformDescription t;
        if (body.has("translate")) t.translate = body["translate"].vec3(-coordinate_limit, coordinate_limit);
        if (body.has("rotate")) {
            const Value r = body["rotate"];
            r.expect_keys({"axis", "degrees", "radians"});
            t.rotation_axis = r.required("axis").vec3(-1e6, 1e6);
            if (!(length(t.rotation_axis) > 0)) r["axis"].fail("must not be zero");
            if (r.has("degrees") == r.has("radians")) r.fail("needs exactly one of 'degrees' and 'radians'");
            t.rotation_angle = r.has("degrees") ? r["degrees"].number(-36000, 36000) * (std::numbers::pi / 180) : r["radians"].number(-1000, 1000);
        }
        if (body.has("scale")) {
            const Value sc = body["scale"];
            t.scale = sc.is_scalar() ? Vec3<double>(sc.number_above(0, 1e12)) : sc.vec3(-1e12, 1e12);
            const Vec3<double>& k = t.scale;
            if (std::fabs(k.x) < 1e-12 || std::fabs(k.y) < 1e-12 || std::fabs(k.z) < 1e-12)
                sc.fail("must not be zero in any direction (the transform must be invertible)");
        }
        return t;
    }

    /// The `settings` mapping: a preset, then the knobs of setting_table.hpp by their names.
    static void settings(const Value& v, LoadedScene& out) {
        static const std::vector<std::string_view> keys = [] {
            std::vector<std::string_view> all{"preset"};
            for (const SettingRow& row : setting_rows) all.push_back(row.name);
            return all;
        }();
        v.expect_keys(keys);
        if (v.has("preset")) {
            const std::string name = v["preset"].string();
            if (std::find(preset_names.begin(), preset_names.end(), name) == preset_names.end())
                v["preset"].fail("must be one of " + list(preset_names) + " (is '" + name + "')");
            out.settings_preset = name;
        }
        for (const SettingRow& row : setting_rows) {
            const std::string key(row.name);
            if (!v.has(key.c_str())) continue;
            const Value value = v[key.c_str()];
            double chosen = 0;
            switch (row.kind) {
            case SettingKind::integer: chosen = double(value.integer((long long)row.low, (long long)row.high)); break;
            case SettingKind::number: chosen = value.number(row.low, row.high); break;
            case SettingKind::toggle: chosen = value.boolean() ? 1.0 : 0.0; break;
            case SettingKind::choice: {
                const std::string name = value.string();
                const std::optional<double> named = row.value_named(name);
                if (!named) value.fail("must be one of " + row.values() + " (is '" + name + "')");
                chosen = *named;
                break;
            }
            }
            out.setting_values.emplace_back(&row, chosen);
        }
        out.settings = out.settings_over(preset(LoadedScene::default_base));
    }

    IncludeResolver resolve_;
    DataResolver data_;
    LoadLimits limits_;
    std::deque<std::string> files_;  ///< every file read, for the messages of its Values
    std::vector<std::unique_ptr<YamlDocument>> documents_;  ///< the included files, alive while read
    std::vector<std::string> including_;  ///< the chain of includes being read
    std::map<std::string, std::size_t> names_;
    std::uint64_t object_count_ = 0;
    std::uint64_t triangle_count_ = 0;
    std::vector<Value> pending_;
    std::set<std::size_t> resolving_;
};

}  // namespace detail

/// Reads a scene from YAML text; `file` names it in messages, `resolve` finds the files it
/// includes and `data` the data files it names (by default on disk, relative to `file`'s
/// directory).
inline LoadedScene parse(std::string_view text, const std::string& file = "<scene>",
                         const IncludeResolver& resolve = detail::include_from_disk,
                         const DataResolver& data = detail::data_from_disk, const LoadLimits& limits = {}) {
    if (text.size() > limits.file_bytes)
        throw SceneFileError(file, 0, 0, too_many_bytes(text.size(), limits.file_bytes));
    LoadedScene loaded = detail::Reader(file, resolve, data, limits).read(text);
    loaded.settings.validate();
    return loaded;
}

/// Reads a scene file, and the files it includes, within `limits`.
inline LoadedScene load(const std::filesystem::path& path, const LoadLimits& limits = {}) {
    const MappedFile text = detail::map_text(path, limits.file_bytes);
    return parse(detail::as_text(text), path.string(), detail::includes_from_disk(limits.file_bytes), detail::data_from_disk, limits);
}

/// Whether a --scene argument names a file rather than a built-in scene.
inline bool is_scene_file_name(std::string_view name) {
    auto ends_with = [&](std::string_view suffix) {
        return name.size() > suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
    };
    return ends_with(".yaml") || ends_with(".yml");
}

}  // namespace whitted::scene_file
