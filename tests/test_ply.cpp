// PLY files and the particle sets read from them: every type in every format read exactly, a
// header that does not match its data refused before anything is read, errors that name the
// file and where, and a sphere set that renders as the same spheres written out in YAML.
#include <catch2/catch.hpp>

#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <whitted/scene_file/ply.hpp>
#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

using namespace whitted;
using scene_file::PlyFile;
using scene_file::PlyType;
using scene_file::SceneFileError;

namespace {

struct Column {
    std::string name;
    PlyType type;
    std::vector<double> values;
};

void put(std::string& out, PlyType t, double v, bool big_endian) {
    unsigned char raw[8];
    auto store = [&]<class V>(V x) { std::memcpy(raw, &x, sizeof x); };
    switch (t) {
    case PlyType::int8: store(std::int8_t(v)); break;
    case PlyType::uint8: store(std::uint8_t(v)); break;
    case PlyType::int16: store(std::int16_t(v)); break;
    case PlyType::uint16: store(std::uint16_t(v)); break;
    case PlyType::int32: store(std::int32_t(v)); break;
    case PlyType::uint32: store(std::uint32_t(v)); break;
    case PlyType::float32: store(float(v)); break;
    case PlyType::float64: store(v); break;
    }
    const std::size_t n = scene_file::ply_size(t);
    if (big_endian != (std::endian::native == std::endian::big))
        for (std::size_t i = 0; i < n / 2; ++i) std::swap(raw[i], raw[n - 1 - i]);
    out.append(reinterpret_cast<const char*>(raw), n);
}

/// A PLY file of one element, `vertex`, with these columns, written by a writer independent of
/// the reader: `format` is ascii, binary_little_endian or binary_big_endian.
std::string ply_file(const std::string& format, const std::vector<Column>& columns, std::size_t declared = std::size_t(-1)) {
    const std::size_t rows = columns.empty() ? 0 : columns[0].values.size();
    std::string out = "ply\nformat " + format + " 1.0\ncomment written by test_ply.cpp\nelement vertex " +
                      std::to_string(declared == std::size_t(-1) ? rows : declared) + "\n";
    for (const Column& c : columns) out += "property " + std::string(scene_file::ply_name(c.type)) + " " + c.name + "\n";
    out += "end_header\n";
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t k = 0; k < columns.size(); ++k) {
            if (format == "ascii") {
                char number[64];
                std::snprintf(number, sizeof number, "%.17g", columns[k].values[r]);
                if (k) out += ' ';
                out += number;
            } else {
                put(out, columns[k].type, columns[k].values[r], format == "binary_big_endian");
            }
        }
        if (format == "ascii") out += "\n";
    }
    return out;
}

std::span<const std::byte> bytes_of(const std::string& s) { return {reinterpret_cast<const std::byte*>(s.data()), s.size()}; }

std::vector<std::vector<double>> read_all(const PlyFile& ply, const std::vector<std::string>& names) {
    const PlyFile::Element& e = *ply.element("vertex");
    std::vector<int> columns;
    for (const std::string& n : names) columns.push_back(e.find(n));
    std::vector<std::vector<double>> rows;
    ply.read(e, columns, [&](std::uint64_t, const double* v) { rows.emplace_back(v, v + columns.size()); });
    return rows;
}

std::string error_of(const std::string& file) {
    try {
        (void)PlyFile::parse(bytes_of(file), "t.ply");
    } catch (const SceneFileError& e) {
        return e.what();
    }
    return "";
}

const std::vector<std::string> formats = {"ascii", "binary_little_endian", "binary_big_endian"};

/// Every type at the ends of its range, and values between.
std::vector<Column> every_type() {
    return {
        {"a", PlyType::int8, {-128, 127, 0, -1}},
        {"b", PlyType::uint8, {0, 255, 17, 128}},
        {"c", PlyType::int16, {-32768, 32767, -300, 5}},
        {"d", PlyType::uint16, {0, 65535, 40000, 1}},
        {"e", PlyType::int32, {-2147483648.0, 2147483647.0, -70000, 3}},
        {"f", PlyType::uint32, {0, 4294967295.0, 3000000000.0, 9}},
        {"g", PlyType::float32, {double(std::numeric_limits<float>::denorm_min()), double(std::numeric_limits<float>::max()), double(-0.1f), double(1e-20f)}},
        {"h", PlyType::float64, {std::numeric_limits<double>::denorm_min(), -1e300, 0.1, 1.0 / 3}},
    };
}

}  // namespace

TEST_CASE("ply: every type reads exactly in ASCII and in both byte orders", "[ply]") {
    const std::vector<Column> columns = every_type();
    std::vector<std::string> names;
    for (const Column& c : columns) names.push_back(c.name);
    for (const std::string& format : formats) {
        INFO(format);
        const std::string file = ply_file(format, columns);
        const PlyFile ply = PlyFile::parse(bytes_of(file), "t.ply");
        REQUIRE(ply.element("vertex")->count == 4);
        const auto rows = read_all(ply, names);
        REQUIRE(rows.size() == 4);
        for (std::size_t r = 0; r < 4; ++r)
            for (std::size_t k = 0; k < columns.size(); ++k) {
                INFO("row " << r << ", " << columns[k].name);
                CHECK(rows[r][k] == columns[k].values[r]);
            }
    }
}

TEST_CASE("ply: properties are read by name in any order, and list properties and other elements are skipped", "[ply]") {
    // vertex: x, a list of indices, y; then a face element of lists; the same in each format.
    for (const std::string& format : formats) {
        INFO(format);
        std::string file = "ply\nformat " + format +
                           " 1.0\nelement vertex 2\nproperty float x\nproperty list uchar int tags\nproperty double y\n"
                           "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
        const bool big = format == "binary_big_endian";
        if (format == "ascii") {
            file += "1.5 2 7 8 -2.25\n3 0 4\n3 0 1 0\n";
        } else {
            put(file, PlyType::float32, 1.5, big);
            put(file, PlyType::uint8, 2, big);
            put(file, PlyType::int32, 7, big);
            put(file, PlyType::int32, 8, big);
            put(file, PlyType::float64, -2.25, big);
            put(file, PlyType::float32, 3, big);
            put(file, PlyType::uint8, 0, big);
            put(file, PlyType::float64, 4, big);
            put(file, PlyType::uint8, 3, big);
            for (int i : {0, 1, 0}) put(file, PlyType::int32, i, big);
        }
        const PlyFile ply = PlyFile::parse(bytes_of(file), "t.ply");
        const auto rows = read_all(ply, {"y", "x"});
        REQUIRE(rows.size() == 2);
        CHECK(rows[0] == std::vector<double>{-2.25, 1.5});
        CHECK(rows[1] == std::vector<double>{4, 3});
        CHECK(ply.element("face")->count == 1);
    }
}

TEST_CASE("ply: a header whose counts do not match its data is refused before anything is read", "[ply]") {
    const std::vector<Column> xyz = {{"x", PlyType::float32, {1, 2, 3}}, {"y", PlyType::float32, {4, 5, 6}}, {"z", PlyType::float32, {7, 8, 9}}};
    for (const std::string& format : formats) {
        INFO(format);
        // More items declared than the file holds, a count no file could hold, and fewer.
        CHECK_THAT(error_of(ply_file(format, xyz, 4)), Catch::Contains("element 'vertex' declares 4") && Catch::Contains("t.ply:"));
        CHECK_THAT(error_of(ply_file(format, xyz, 1000000000000000000)), Catch::Contains("declares 1000000000000000000"));
        CHECK_THAT(error_of(ply_file(format, xyz, 2)), Catch::Contains("after its last element"));
    }
    // Binary: every prefix of a file is refused (a truncated file), the whole file is not.
    const std::string whole = ply_file("binary_little_endian", xyz);
    for (std::size_t n = 0; n < whole.size(); ++n) {
        INFO("prefix of " << n << " bytes");
        CHECK_FALSE(error_of(whole.substr(0, n)).empty());
    }
    CHECK(error_of(whole).empty());
}

TEST_CASE("ply: a malformed header is refused naming its line", "[ply]") {
    const std::string tail = "element vertex 0\nproperty float x\nend_header\n";
    CHECK_THAT(error_of("plx\n"), Catch::Contains("is not a PLY file"));
    CHECK_THAT(error_of("ply\nformat ascii 2.0\n" + tail), Catch::Contains("t.ply:2:1: format version '2.0' is not 1.0"));
    CHECK_THAT(error_of("ply\nformat binary_middle_endian 1.0\n" + tail), Catch::Contains("t.ply:2:1: format 'binary_middle_endian'"));
    CHECK_THAT(error_of("ply\n" + tail), Catch::Contains("t.ply:2:1: declares an element before its format"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nproperty float x\nend_header\n"), Catch::Contains("t.ply:3:1: declares a property before any element"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 0\nproperty float128 x\nend_header\n"),
               Catch::Contains("t.ply:4:1: 'float128' is not a PLY type"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float x\nend_header\n"),
               Catch::Contains("t.ply:5:1: element 'vertex' declares the property 'x' twice"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 0\nproperty list float int i\nend_header\n"),
               Catch::Contains("count type must be an integer"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex x\nend_header\n"), Catch::Contains("t.ply:3:1: element 'vertex' count 'x'"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nelement vertex 0\n"), Catch::Contains("ends before end_header"));
    CHECK_THAT(error_of("ply\nformat ascii 1.0\nvertices 3\nend_header\n"), Catch::Contains("t.ply:3:1: 'vertices' is not a PLY header keyword"));
    CHECK(error_of("ply\r\nformat ascii 1.0\r\nelement vertex 1\r\nproperty float x\r\nend_header\r\n1\r\n").empty());  // CRLF is fine
}

TEST_CASE("ply: ASCII data that is not what its header says is refused naming its line and item", "[ply]") {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty uchar red\nend_header\n";
    auto read_error = [](const std::string& file) {
        try {
            const PlyFile ply = PlyFile::parse(bytes_of(file), "t.ply");
            read_all(ply, {"x", "red"});
        } catch (const SceneFileError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    CHECK(read_error(head + "1 2\n3 4\n").empty());
    CHECK_THAT(read_error(head + "1 2\nabc 4\n"), Catch::Contains("t.ply:8:1: (vertex 1) 'x' 'abc' is not a number"));
    CHECK_THAT(read_error(head + "1 256\n3 4\n"), Catch::Contains("t.ply:7:1: (vertex 0) 'red' '256' is not a uchar"));
    CHECK_THAT(read_error(head + "1 2.5\n3 4\n"), Catch::Contains("'red' '2.5' is not a uchar"));
    CHECK_THAT(read_error(head + "1\n3 4\n"), Catch::Contains("t.ply:7:1: (vertex 0) ends before its 'red'"));
    CHECK_THAT(read_error(head + "1 2 3\n3 4\n"), Catch::Contains("has 1 values more than its properties"));
}

TEST_CASE("ply: any single corrupted byte is refused or read, never a crash or an endless read", "[ply]") {
    const std::vector<Column> columns = every_type();
    for (const std::string& format : {std::string("ascii"), std::string("binary_big_endian")}) {
        INFO(format);
        const std::string whole = ply_file(format, columns);
        int read = 0, refused = 0;
        for (std::size_t i = 0; i < whole.size(); ++i)
            for (unsigned char flip : {0x01, 0x20, 0xff}) {
                std::string file = whole;
                file[i] = char(static_cast<unsigned char>(file[i]) ^ flip);
                try {
                    const PlyFile ply = PlyFile::parse(bytes_of(file), "t.ply");
                    std::uint64_t items = 0;
                    for (const PlyFile::Element& e : ply.elements()) {
                        std::vector<int> all;
                        for (std::size_t k = 0; k < e.properties.size(); ++k)
                            if (!e.properties[k].is_list) all.push_back(int(k));
                        ply.read(e, all, [&](std::uint64_t, const double*) { ++items; });
                        // What is read is what the header declares, and no more than the file holds.
                        CHECK(items <= file.size());
                    }
                    ++read;
                } catch (const SceneFileError& e) {
                    CHECK_THAT(e.what(), Catch::StartsWith("t.ply"));  // every refusal names the file
                    ++refused;
                }
            }
        // A header byte flipped breaks its keyword; a data byte flipped in binary is another value.
        CHECK(refused > 0);
        CHECK(read > 0);
    }
}

// --- particle sets in scene files ----------------------------------------------------------

namespace {

/// A scene file whose sphere set is `ply` (served from memory as atoms.ply).
scene_file::LoadedScene load_set(const std::string& spheres_entry, const std::string& ply,
                                 const std::string& material = "{phong: {ambient: 0.1, diffuse: 0.8, specular: 0.3, reflectivity: 0.2}}") {
    const std::string text = "camera: {target: [0, 0, 0], yaw: 0.3, pitch: 0.4, distance: 9}\n"
                             "lights:\n  - {position: [4, -5, 9]}\nmaterials:\n  atom: " + material + "\n"
                             "  floor: {phong: {diffuse: 0.6}}\nobjects:\n"
                             "  - {shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n  - " + spheres_entry + "\n";
    return scene_file::parse(text, "set.yaml", scene_file::detail::include_from_disk, [&](const std::string& name, const std::string&) {
        if (name != "atoms.ply") throw SceneFileError(name, 0, 0, "no such file");
        return scene_file::DataFile{"atoms.ply", scene_file::MappedFile::from_bytes(ply)};
    });
}

std::string load_error(const std::string& entry, const std::string& ply,
                       const std::string& material = "{phong: {diffuse: 0.8}}") {
    try {
        load_set(entry, ply, material);
    } catch (const SceneFileError& e) {
        return e.what();
    }
    return "";
}

/// n spheres on a grid above the floor, radii and colours varying.
std::vector<Column> atoms(int n, bool with_radius, bool with_colour, PlyType colour_type = PlyType::uint8) {
    std::vector<Column> c = {{"x", PlyType::float32, {}}, {"y", PlyType::float32, {}}, {"z", PlyType::float64, {}}};
    if (with_radius) c.push_back({"radius", PlyType::float32, {}});
    if (with_colour)
        for (const char* name : {"red", "green", "blue"}) c.push_back({name, colour_type, {}});
    for (int i = 0; i < n; ++i) {
        c[0].values.push_back(double(float((i % 5) - 2) * 1.1f));
        c[1].values.push_back(double(float((i / 5) % 5 - 2) * 1.1f));
        c[2].values.push_back(0.5 + 0.25 * (i / 25));
        std::size_t k = 3;
        if (with_radius) c[k++].values.push_back(double(0.2f + 0.05f * float(i % 4)));
        if (with_colour)
            for (int ch = 0; ch < 3; ++ch) c[k++].values.push_back(colour_type == PlyType::uint8 ? double((i * 37 + ch * 91) % 256) : ((i + ch) % 7) / 6.0);
    }
    return c;
}

}  // namespace

TEST_CASE("a sphere set reads a PLY file's vertices as spheres, its colours scaling the material's", "[ply][scene_file]") {
    for (const std::string& format : formats) {
        INFO(format);
        const std::vector<Column> c = atoms(30, true, true);
        const SceneDescription d = load_set("{spheres: {file: atoms.ply, material: atom}, name: atoms}", ply_file(format, c)).scene;
        REQUIRE(d.sphere_sets.size() == 1);
        const SphereSetDescription& set = d.sphere_sets[0];
        CHECK(set.name == "atoms");
        CHECK(d.object_count() == 31);
        REQUIRE(set.size() == 30);
        for (std::size_t i = 0; i < 30; ++i) {
            CHECK(set.centres[i] == Vec3<double>{c[0].values[i], c[1].values[i], c[2].values[i]});
            CHECK(set.radii[i] == c[3].values[i]);
            CHECK(set.colours[i].r == float(c[4].values[i] / 255));
            CHECK(set.colours[i].b == float(c[6].values[i] / 255));
        }
        CHECK(d.materials.at(set.material).name == "atom");
    }
    // Without radii in the file, the set's radius; without colours, the material's own.
    const SceneDescription d = load_set("{spheres: {file: atoms.ply, radius: 0.3, material: atom}}", ply_file("binary_little_endian", atoms(5, false, false))).scene;
    REQUIRE(d.sphere_sets.at(0).size() == 5);
    CHECK(d.sphere_sets[0].radii == std::vector<double>(5, 0.3));
    CHECK(d.sphere_sets[0].colours.empty());
    CHECK(d.sphere_sets[0].name == "spheres [1]");
}

TEST_CASE("a sphere set renders as the same spheres written as scene-file objects, bit for bit", "[ply][scene_file]") {
    const std::vector<Column> c = atoms(40, true, true);
    const scene_file::LoadedScene from_ply =
        load_set("{spheres: {file: atoms.ply, material: atom}}", ply_file("binary_big_endian", c),
                 "{glass: {ambient: 0.1, diffuse: 0.5, specular: 0.3, reflectivity: 0.1, transparency: 0.4}}");
    // The same spheres as objects, each with the product the set's colours give, in full precision.
    std::string yaml = "camera: {target: [0, 0, 0], yaw: 0.3, pitch: 0.4, distance: 9}\nlights:\n  - {position: [4, -5, 9]}\n"
                       "materials:\n  floor: {phong: {diffuse: 0.6}}\nobjects:\n  - {shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n";
    for (std::size_t i = 0; i < 40; ++i) {
        const Rgb<double> colour(Rgb<float>(float(c[4].values[i] / 255), float(c[5].values[i] / 255), float(c[6].values[i] / 255)));
        char line[512];
        std::snprintf(line, sizeof line,
                      "  - {shape: {sphere: {centre: [%.17g, %.17g, %.17g], radius: %.17g}}, material: {glass: {ambient: [%.17g, %.17g, %.17g], "
                      "diffuse: [%.17g, %.17g, %.17g], specular: 0.3, reflectivity: 0.1, transparency: 0.4}}}\n",
                      c[0].values[i], c[1].values[i], c[2].values[i], c[3].values[i], 0.1 * colour.r, 0.1 * colour.g, 0.1 * colour.b,
                      0.5 * colour.r, 0.5 * colour.g, 0.5 * colour.b);
        yaml += line;
    }
    const scene_file::LoadedScene from_yaml = scene_file::parse(yaml, "objects.yaml");
    // The plain spheres are read as a set too, with their own properties.
    REQUIRE(from_yaml.scene.objects.size() == 1);
    REQUIRE(from_yaml.scene.sphere_sets.size() == 1);
    REQUIRE(from_yaml.scene.sphere_sets[0].properties.size() == 40);
    Settings settings = preset("balanced");
    const auto picture = [&]<class T>(const SceneDescription& d, std::type_identity<T>) {
        return with_described_scene<T>(d, 0.0, [&](const auto& scene) {
            Image image(64, 48);
            render(scene, rig_cast<T>(d.camera).camera(T(64) / T(48)), settings, image, RenderOptions{.threads = 1});
            return image;
        });
    };
    const auto same = [](const Image& a, const Image& b) {
        int differing = 0;
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x) {
                const Rgb<float> p = a.at(x, y), q = b.at(x, y);
                differing += p.r != q.r || p.g != q.g || p.b != q.b;
            }
        return differing;
    };
    const Image ply_float = picture(from_ply.scene, std::type_identity<float>{});
    CHECK(same(ply_float, picture(from_yaml.scene, std::type_identity<float>{})) == 0);
#if !defined(WHITTED_TEST_ONE_SCALAR)  // the sanitizer build instantiates float only
    CHECK(same(picture(from_ply.scene, std::type_identity<double>{}), picture(from_yaml.scene, std::type_identity<double>{})) == 0);
#endif
    // The spheres are in the picture: it differs from the floor alone.
    const SceneDescription floor_only = [&] {
        SceneDescription d = from_ply.scene;
        d.sphere_sets.clear();
        return d;
    }();
    CHECK(same(ply_float, picture(floor_only, std::type_identity<float>{})) > 500);
}

TEST_CASE("a bad sphere set is refused at its key, naming the PLY file and where in it", "[ply][scene_file]") {
    const std::string good = ply_file("binary_little_endian", atoms(6, true, true));
    CHECK(load_error("{spheres: {file: atoms.ply, material: atom}}", good).empty());
    CHECK_THAT(load_error("{spheres: {file: missing.ply, material: atom}}", good),
               Catch::Contains("set.yaml:9:22: objects[1].spheres.file 'missing.ply': missing.ply: no such file"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply}}", good), Catch::Contains("objects[1].spheres needs the key 'material'"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}, material: atom}", good), Catch::Contains("has its material twice"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom, radius: 1}}", good),
               Catch::Contains("objects[1].spheres.radius is given by the file's vertex property 'radius' too"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", ply_file("ascii", atoms(3, false, false))),
               Catch::Contains("objects[1].spheres needs the key 'radius'"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom, colour: 1}}", good), Catch::Contains("is not a known key"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", good,
                          "{marble: {map: [{at: 0, material: {phong: {diffuse: 1}}}]}}"),
               Catch::Contains("must be a phong or glass material"));
    // In the file: no centres, a partial colour, colours of a type that says nothing of range.
    std::vector<Column> no_z = atoms(3, true, false);
    no_z.erase(no_z.begin() + 2);
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", ply_file("ascii", no_z)),
               Catch::Contains("'atoms.ply': atoms.ply:4:1: element 'vertex' has no property 'z'"));
    std::vector<Column> red_only = atoms(3, true, true);
    red_only.pop_back();
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", ply_file("ascii", red_only)), Catch::Contains("all of red, green and blue"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", ply_file("ascii", atoms(3, true, true, PlyType::int16))),
               Catch::Contains("colours must be uchar, ushort, float or double (are short)"));
    // A bad value names its item: the binary file by byte offset, the ASCII file by line.
    std::vector<Column> bad = atoms(6, true, true);
    bad[3].values[4] = -0.5;
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", ply_file("binary_little_endian", bad)),
               Catch::Contains("'atoms.ply': atoms.ply: byte ") && Catch::Contains("(vertex 4): its radius must lie in (0, 1e+15] (is -0.5)"));
    bad = atoms(6, true, true);
    bad[0].values[2] = std::numeric_limits<double>::quiet_NaN();
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", ply_file("ascii", bad)),
               Catch::Contains("atoms.ply:15:1 (vertex 2): its centre is not finite"));
    CHECK_THAT(load_error("{spheres: {file: atoms.ply, material: atom}}", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"),
               Catch::Contains("has no 'vertex' element"));
}

TEST_CASE("a sphere set's file is found beside the scene file on disk, and what is not a regular file is refused", "[ply][scene_file]") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / ("whitted-ply-" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    std::filesystem::create_directories(dir / "data");
    {
        std::ofstream(dir / "data" / "atoms.ply", std::ios::binary) << ply_file("binary_little_endian", atoms(7, true, false));
        std::ofstream(dir / "scene.yaml") << "materials: {atom: {phong: {diffuse: 0.8}}}\nobjects:\n"
                                              "  - {spheres: {file: data/atoms.ply, material: atom}}\n";
        std::ofstream(dir / "device.yaml") << "materials: {atom: {phong: {diffuse: 0.8}}}\nobjects:\n"
                                               "  - {spheres: {file: /dev/zero, material: atom}}\n";
    }
    CHECK(scene_file::load(dir / "scene.yaml").scene.sphere_sets.at(0).size() == 7);
    if (std::filesystem::exists("/dev/zero"))
        CHECK_THROWS_WITH(scene_file::load(dir / "device.yaml"), Catch::Contains("'/dev/zero': /dev/zero: is not a regular file"));
    std::filesystem::remove_all(dir);
}

TEST_CASE("a raised cancel flag stops a described scene's build, objects and sphere sets alike", "[ply][scene_file]") {
    // The programs raise it on a signal: ten million spheres take 0.4 s to build, and a render
    // farm's SIGTERM must not wait for them.
    SceneDescription d;
    d.materials.push_back({"paint", LightingProperties<double>{}});
    ShapeDescription ball;
    ball.radius = 0.5;
    d.objects.push_back({"ball", ball, 0, {}});
    SphereSetDescription set;
    set.name = "atoms";
    for (int i = 0; i < 10000; ++i) {
        set.centres.push_back({double(i), 0, 0});
        set.radii.push_back(0.25);
    }
    d.sphere_sets.push_back(set);
    using Builder = DescribedSceneBuilder<float, false>;
    std::atomic<bool> cancel{false};
    CHECK(Builder::build(d, 0.0, &cancel).object_count() == 10001);
    cancel = true;
    CHECK_THROWS_AS(Builder::build(d, 0.0, &cancel), SceneBuildCancelled);
    d.objects.clear();  // the sets' loop looks at the flag too
    CHECK_THROWS_AS(Builder::build(d, 0.0, &cancel), SceneBuildCancelled);
}
