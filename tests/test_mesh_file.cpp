// Meshes from files: OBJ and PLY faces read exactly or refused at the place of the mistake,
// placed by a scene file's transform, glass only when closed, and the scene type a mesh takes.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include <whitted/scene_file/mesh_file.hpp>
#include <whitted/scene_file/scene_file.hpp>
#include <whitted/whitted.hpp>

#include "test_scalars.hpp"

using namespace whitted;
using scene_file::MeshArrays;
using scene_file::SceneFileError;

namespace {

/// The cube [-1, 1]^3 as six quads wound counter-clockwise seen from outside.
const std::string cube_obj = "# a cube\no cube\n"
                             "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
                             "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\n"
                             "usemtl grey\ns off\n"
                             "f 1 4 3 2\nf 5/1 6/2 7/3 8/1\nf 1//1 2//1 6//1 5//1\nf 3/1/1 4/2/1 8/3/1 7/1/1\nf -5 -8 -4 -1\nf 2 3 7 6\n";
const std::vector<std::array<std::uint32_t, 4>> cube_quads = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {3, 0, 4, 7}, {1, 2, 6, 5}};

MeshArrays obj(const std::string& text, std::vector<std::string>* warnings = nullptr) {
    std::vector<std::string> ignored;
    return scene_file::read_obj(text, "cube.obj", warnings ? *warnings : ignored);
}
std::string obj_error(const std::string& text) {
    try {
        obj(text);
    } catch (const SceneFileError& e) {
        return e.what();
    }
    FAIL("the OBJ text was read:\n" << text);
    return {};
}

/// The cube as a PLY file, ASCII or binary little-endian, its faces with `corner_type` indices.
std::string cube_ply(bool binary, const std::vector<std::array<std::uint32_t, 4>>& quads = cube_quads) {
    std::string head = std::string("ply\nformat ") + (binary ? "binary_little_endian" : "ascii") +
                       " 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\nproperty uchar flags\n"
                       "element face " + std::to_string(quads.size()) + "\nproperty list uchar int vertex_indices\nproperty float quality\nend_header\n";
    std::string body;
    for (int i = 0; i < 8; ++i) {
        const float p[3] = {(i == 1 || i == 2 || i == 5 || i == 6) ? 1.0f : -1.0f, (i == 2 || i == 3 || i == 6 || i == 7) ? 1.0f : -1.0f,
                            i >= 4 ? 1.0f : -1.0f};
        if (binary) {
            body.append(reinterpret_cast<const char*>(p), sizeof p);
            body += char(7);
        } else {
            body += std::to_string(int(p[0])) + " " + std::to_string(int(p[1])) + " " + std::to_string(int(p[2])) + " 7\n";
        }
    }
    for (const auto& q : quads) {
        if (binary) {
            body += char(4);
            for (const std::uint32_t v : q) {
                const std::int32_t i = std::int32_t(v);
                body.append(reinterpret_cast<const char*>(&i), sizeof i);
            }
            const float quality = 0.5f;
            body.append(reinterpret_cast<const char*>(&quality), sizeof quality);
        } else {
            body += "4 " + std::to_string(q[0]) + " " + std::to_string(q[1]) + " " + std::to_string(q[2]) + " " + std::to_string(q[3]) + " 0.5\n";
        }
    }
    return head + body;
}

MeshArrays ply(const std::string& bytes) {
    const auto* b = reinterpret_cast<const std::byte*>(bytes.data());
    return scene_file::read_ply_mesh(scene_file::PlyFile::parse({b, bytes.size()}, "cube.ply"));
}

/// The triangles a fan of the cube's quads gives.
std::vector<std::array<std::uint32_t, 3>> fan(const std::vector<std::array<std::uint32_t, 4>>& quads) {
    std::vector<std::array<std::uint32_t, 3>> out;
    for (const auto& q : quads) {
        out.push_back({q[0], q[1], q[2]});
        out.push_back({q[0], q[2], q[3]});
    }
    return out;
}

/// A scene file with `entry` among its objects; its data files served from `files`.
scene_file::LoadedScene load_scene(const std::string& entry, const std::map<std::string, std::string>& files,
                                   const std::string& material = "{phong: {diffuse: 0.7}}") {
    const std::string text = "camera: {target: [0, 0, 0], yaw: 0.3, pitch: 0.4, distance: 9}\n"
                             "lights:\n  - {position: [4, -5, 9]}\nmaterials:\n  shell: " + material + "\n"
                             "  floor: {phong: {diffuse: 0.6}}\nobjects:\n"
                             "  - {shape: {plane: {normal: [0, 0, 1], point: [0, 0, -3]}}, material: floor}\n  - " + entry + "\n";
    return scene_file::parse(text, "mesh.yaml", scene_file::detail::include_from_disk, [&](const std::string& name, const std::string&) {
        const auto it = files.find(name);
        if (it == files.end()) throw SceneFileError(name, 0, 0, "no such file");
        return scene_file::DataFile{name, scene_file::MappedFile::from_bytes(it->second)};
    });
}
std::string scene_error(const std::string& entry, const std::map<std::string, std::string>& files,
                        const std::string& material = "{phong: {diffuse: 0.7}}") {
    try {
        load_scene(entry, files, material);
    } catch (const SceneFileError& e) {
        return e.what();
    }
    FAIL("the scene loaded: " << entry);
    return {};
}

}  // namespace

TEST_CASE("an OBJ file's polygons become fans of triangles on its vertices, whatever form its corners take", "[mesh][scene_file]") {
    std::vector<std::string> warnings;
    const MeshArrays m = obj(cube_obj, &warnings);
    REQUIRE(m.vertices.size() == 8);
    CHECK(m.vertices[6] == Vec3<double>{1, 1, 1});
    // Corners v, v/vt, v//vn, v/vt/vn and negative ones (counted back from the last vertex) all
    // name the same vertices.
    CHECK(m.triangles == fan(cube_quads));
    CHECK(warnings.empty());  // grouping, smoothing and materials are passed over silently
}

TEST_CASE("an OBJ file's lines and points are reported once each, not drawn", "[mesh][scene_file]") {
    std::vector<std::string> warnings;
    const MeshArrays m = obj(cube_obj + "l 1 2\nl 2 3\np 4\ncurv 0 1 1 2\n", &warnings);
    CHECK(m.triangles.size() == 12);
    REQUIRE(warnings.size() == 3);
    CHECK(warnings[0] == "cube.obj:23:1: lines ('l') are not drawn (only faces are)");
    CHECK(warnings[1] == "cube.obj:25:1: points ('p') are not drawn (only faces are)");
    CHECK(warnings[2] == "cube.obj:26:1: 'curv' statements are not drawn (only faces are)");
}

TEST_CASE("a broken OBJ file is refused at the line and column of its mistake", "[mesh][scene_file]") {
    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    CHECK(obj_error(three + "f 1 2 4\n") == "cube.obj:4:7: vertex index 4 names none of the 3 read so far");
    CHECK(obj_error(three + "f 1 2 -4\n") == "cube.obj:4:7: vertex index -4 names none of the 3 read so far");
    CHECK(obj_error(three + "f 1 0 2\n") == "cube.obj:4:5: vertex index 0: OBJ counts from 1 (or back from -1)");
    CHECK(obj_error(three + "f 1 2\n") == "cube.obj:4:1: a face needs at least three corners (has 2)");
    CHECK(obj_error(three + "f 1/1 2 3\n") == "cube.obj:4:3: texture coordinate index 1 names none of the 0 read so far");
    CHECK(obj_error(three + "f 1//2 2 3\n") == "cube.obj:4:3: normal index 2 names none of the 0 read so far");
    CHECK(obj_error(three + "f 1/ 2 3\n") == "cube.obj:4:3: corner '1/' is not v, v/vt, v//vn or v/vt/vn");
    CHECK(obj_error(three + "f 1// 2 3\n") == "cube.obj:4:3: corner '1//' has a normal index missing after '//'");
    CHECK(obj_error(three + "f 1 2a 3\n") == "cube.obj:4:5: corner '2a' is not v, v/vt, v//vn or v/vt/vn");
    CHECK(obj_error("v 0 zero 0\n") == "cube.obj:1:5: coordinate 'zero' is not a number");
    CHECK(obj_error("v 0 0\n") == "cube.obj:1:1: a vertex needs three coordinates");
    CHECK(obj_error("v 0 0 1e300\n") == "cube.obj:1:7: the coordinate lies beyond 1e+15");
    CHECK(obj_error("v 0 0 nan\n") == "cube.obj:1:7: coordinate is not finite");
    CHECK(obj_error(three) == "cube.obj: has no faces (an OBJ mesh needs at least one triangle)");
}

TEST_CASE("a PLY file's faces become the same triangles in ASCII and in binary, other properties passed over", "[mesh][scene_file]") {
    const MeshArrays ascii = ply(cube_ply(false)), binary = ply(cube_ply(true)), from_obj = obj(cube_obj);
    CHECK(ascii.triangles == fan(cube_quads));
    CHECK(binary.triangles == ascii.triangles);
    CHECK(binary.vertices == from_obj.vertices);
    CHECK(ascii.vertices == from_obj.vertices);
}

TEST_CASE("a PLY face naming no vertex, or with fewer than three corners, is refused where it is", "[mesh][scene_file]") {
    auto error = [](const std::string& bytes) {
        try {
            ply(bytes);
        } catch (const SceneFileError& e) {
            return std::string(e.what());
        }
        return std::string("read");
    };
    auto quads = cube_quads;
    quads[2][3] = 8;
    CHECK_THAT(error(cube_ply(false, quads)), Catch::Contains("(face 2)") && Catch::Contains("corner 8 names none of the 8 vertices"));
    CHECK_THAT(error(cube_ply(true, quads)), Catch::Contains("(face 2)") && Catch::Contains("corner 8 names none of the 8 vertices"));
    std::string two_corners = cube_ply(false);
    two_corners.replace(two_corners.find("4 0 3 2 1"), 9, "2 0 3");
    CHECK_THAT(error(two_corners), Catch::Contains("(face 0)") && Catch::Contains("a face needs at least three corners (has 2)"));
    std::string no_faces = cube_ply(false);
    no_faces.replace(no_faces.find("element face"), 12, "element side");
    CHECK(error(no_faces) == "cube.ply: has no 'face' element (a mesh's faces; a particle set is read with 'spheres')");
}

TEST_CASE("a scene file's mesh is placed by its transform, and its material follows the file's coordinates", "[mesh][scene_file]") {
    const scene_file::LoadedScene loaded =
        load_scene("{name: box, mesh: {file: cube.obj, transform: {translate: [1, 2, 3], scale: 0.5}}, material: shell}", {{"cube.obj", cube_obj}});
    REQUIRE(loaded.scene.meshes.size() == 1);
    const MeshDescription& m = loaded.scene.meshes[0];
    CHECK(m.name == "box");
    CHECK(loaded.scene.materials.at(m.material).name == "shell");
    CHECK(m.mesh->triangle_count() == 12);
    CHECK(Vec3<double>(m.mesh->vertices()[6]) == Vec3<double>{1.5, 2.5, 3.5});  // (1, 1, 1) · 0.5 + (1, 2, 3)
    CHECK(Vec3<double>(m.mesh->vertices()[0]) == Vec3<double>{0.5, 1.5, 2.5});
    CHECK(loaded.scene.object_count() == 2);

    // The compiled scene: the mesh type, one mesh, its points in the file's coordinates.
    with_described_scene<double>(loaded.scene, 0.0, [](const auto& scene) {
        using SceneT = std::remove_cvref_t<decltype(scene)>;
        CHECK(std::is_same_v<SceneT, DescribedScene<double, true, true>>);
        CHECK(scene.mesh_count() == 1);
        using MeshObject = Object<TriangleMesh<double>, DescribedMaterial<double, true>>;
        if constexpr (SceneT::template holds<MeshObject>) {
            const Vec3<double> local = scene.template objects<MeshObject>().at(0).shape.local_point({1.5, 2.5, 3.5});
            CHECK(local.x == Approx(1.0));
            CHECK(local.y == Approx(1.0));
            CHECK(local.z == Approx(1.0));
        }
    });
}

TEST_CASE("a scene without a mesh compiles no mesh objects", "[mesh][scene_file]") {
    const scene_file::LoadedScene loaded = load_scene("{shape: {sphere: {radius: 1}}, material: shell}", {});
    with_described_scene<float>(loaded.scene, 0.0, [](const auto& scene) {
        using SceneT = std::remove_cvref_t<decltype(scene)>;
        CHECK(std::is_same_v<SceneT, DescribedScene<float, !described_scene_types_by_transparency, !described_scene_types_by_transparency>>);
        CHECK(scene.mesh_count() == 0);
    });
}

TEST_CASE("a glass mesh must be closed and consistently wound; an opaque one may be open", "[mesh][scene_file]") {
    const std::string glass = "{glass: {transparency: 0.8, reflectivity: 0.1}}";
    // Closed: loads, from OBJ and from PLY.
    CHECK(load_scene("{mesh: {file: cube.obj}, material: shell}", {{"cube.obj", cube_obj}}, glass).scene.meshes.size() == 1);
    CHECK(load_scene("{mesh: {file: cube.ply}, material: shell}", {{"cube.ply", cube_ply(true)}}, glass).scene.meshes.size() == 1);
    // A face left out: opaque loads, glass is refused naming an edge on one side only.
    auto five = cube_quads;
    five.pop_back();
    CHECK(load_scene("{mesh: {file: open.ply}, material: shell}", {{"open.ply", cube_ply(true, five)}}).scene.meshes.size() == 1);
    CHECK_THAT(scene_error("{mesh: {file: open.ply}, material: shell}", {{"open.ply", cube_ply(true, five)}}, glass),
               Catch::StartsWith("mesh.yaml:") && Catch::Contains("'open.ply': is not a closed surface") &&
                   Catch::Contains("has a triangle on one side only") && Catch::Contains("the edge from vertex "));
    // A face turned inside out: two triangles run along its edges the same way as their neighbours.
    auto flipped = cube_quads;
    flipped[1] = {7, 6, 5, 4};
    CHECK_THAT(scene_error("{mesh: {file: flipped.ply}, material: shell}", {{"flipped.ply", cube_ply(false, flipped)}}, glass),
               Catch::Contains("is not a closed surface") && Catch::Contains("has two triangles wound the same way along it"));
}

TEST_CASE("a mesh entry's mistakes are refused at their keys, the file's own at its line", "[mesh][scene_file]") {
    const std::map<std::string, std::string> files{{"cube.obj", cube_obj}, {"bad.obj", "v 0 0 0\nf 1 1 2\n"}, {"cube.stl", "solid"}};
    CHECK_THAT(scene_error("{mesh: {file: bad.obj}, material: shell}", files),
               Catch::Contains("objects[1].mesh.file") && Catch::Contains("'bad.obj': bad.obj:2:7: vertex index 2 names none of the 1 read so far"));
    CHECK_THAT(scene_error("{mesh: {file: gone.obj}, material: shell}", files), Catch::Contains("'gone.obj': gone.obj: no such file"));
    CHECK_THAT(scene_error("{mesh: {file: cube.stl}, material: shell}", files), Catch::Contains("its name must end in .obj or .ply"));
    CHECK_THAT(scene_error("{mesh: {file: cube.obj}}", files), Catch::Contains("needs the key 'material'"));
    CHECK_THAT(scene_error("{mesh: {file: cube.obj, material: shell}, material: shell}", files), Catch::Contains("has its material twice"));
    CHECK_THAT(scene_error("{mesh: {file: cube.obj, transform: {scale: 0}}, material: shell}", files), Catch::Contains("scale"));
    CHECK_THAT(scene_error("{mesh: {file: cube.obj, motion: {linear: {velocity: [1, 0, 0]}}}, material: shell}", files),
               Catch::Contains("motion"));
    CHECK_THAT(scene_error("{mesh: {file: cube.obj, transform: {translate: [1e300, 0, 0]}}, material: shell}", files),
               Catch::Contains("translate"));
}

TEST_CASE("the triangles of all meshes together are bounded by the scene-file limit 'triangles'", "[mesh][scene_file]") {
    const std::string text = "lights:\n  - {position: [4, -5, 9]}\nmaterials:\n  m: {phong: {diffuse: 0.7}}\nobjects:\n"
                             "  - {mesh: {file: cube.obj}, material: m}\n  - {mesh: {file: cube.obj}, material: m}\n";
    scene_file::LoadLimits limits;
    limits.triangles = 20;
    try {
        scene_file::parse(text, "two.yaml", scene_file::detail::include_from_disk, [&](const std::string& name, const std::string&) {
            return scene_file::DataFile{name, scene_file::MappedFile::from_bytes(cube_obj)};
        }, limits);
        FAIL("two cubes of 12 triangles loaded within a limit of 20");
    } catch (const SceneFileError& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("objects[1].mesh.file") && Catch::Contains("makes more than 8 triangles, what the scene-file limit 'triangles' leaves"));
    }
}

TEST_CASE("an OBJ file's vertex normals are kept for the faces that name them, flat for the others", "[mesh][scene_file]") {
    const MeshArrays m = obj(cube_obj);
    REQUIRE(m.normals.size() == 1);
    CHECK(m.normals[0] == Vec3<double>{0, 0, 1});
    REQUIRE(m.normal_triangles.size() == 12);
    // Faces 3 and 4 (triangles 4-7) name normal 1 at every corner; the others none.
    for (std::size_t t = 0; t < 12; ++t) {
        if (t >= 4 && t < 8) CHECK(m.normal_triangles[t] == std::array<std::uint32_t, 3>{0, 0, 0});
        else CHECK(m.normal_triangles[t][0] == MeshArrays::no_normal);
    }
    // A file without normals keeps none.
    const MeshArrays plain = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1 2 3\n");
    CHECK(plain.normals.empty());
    CHECK(plain.normal_triangles.empty());
    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\n";
    CHECK(obj_error(three + "f 1//1 2 3\n") == "cube.obj:5:3: gives normals for 1 of its 3 corners (all or none)");
    CHECK(obj_error(three + "vn 0 0 0\n") == "cube.obj:5:1: the normal is zero");
    CHECK(obj_error(three + "vn 0 1\n") == "cube.obj:5:1: a normal needs three coordinates");
}

TEST_CASE("a PLY file's vertex normals nx, ny, nz are kept, one per vertex", "[mesh][scene_file]") {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const MeshArrays m = ply(head + "property float nx\nproperty float ny\nproperty float nz\n" + faces +
                             "0 0 0 0 0 1\n1 0 0 0 0.6 0.8\n0 1 0 0 0 2\n3 0 1 2\n");
    REQUIRE(m.normals.size() == 3);
    CHECK(m.normals[1] == Vec3<double>{0, 0.6, 0.8});  // ASCII: the decimals as doubles
    CHECK(m.normal_triangles.empty());  // one per vertex
    try {
        ply(head + "property float nx\n" + faces + "0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n");
        FAIL("a vertex normal of one component was read");
    } catch (const SceneFileError& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("needs all of nx, ny and nz, or none"));
    }
    // Placed: unit length in float, kept in the file's coordinates.
    const std::shared_ptr<const TriangleMeshData> data = scene_file::placed(m, Transform<double>::scale(2.0), "m.ply");
    REQUIRE(data->has_normals());
    CHECK(double(length(Vec3<double>(data->normals()[2]))) == Approx(1.0).epsilon(1e-7));
    CHECK(Vec3<double>(data->vertices()[1]) == Vec3<double>{2, 0, 0});
}

TEST_CASE("an OBJ file's texture coordinates are kept for the faces that name them, none for the others", "[mesh][scene_file][texture]") {
    const MeshArrays m = obj(cube_obj);
    REQUIRE(m.uvs.size() == 3);
    CHECK(m.uvs[1] == TriangleMeshData::Uv{1, 0});
    REQUIRE(m.uv_triangles.size() == 12);
    // Face 2 (triangles 2, 3: "5/1 6/2 7/3 8/1") and face 4 (6, 7: "3/1/1 4/2/1 8/3/1 7/1/1")
    // name them, fanned as their vertices are; the others none.
    CHECK(m.uv_triangles[2] == std::array<std::uint32_t, 3>{0, 1, 2});
    CHECK(m.uv_triangles[3] == std::array<std::uint32_t, 3>{0, 2, 0});
    CHECK(m.uv_triangles[6] == std::array<std::uint32_t, 3>{0, 1, 2});
    for (const std::size_t t : {0u, 1u, 4u, 5u, 8u, 11u}) CHECK(m.uv_triangles[t][0] == MeshArrays::no_uv);
    // Placed, the mesh has them (and a file without any has none).
    const auto data = scene_file::placed(m, Transform<double>{}, "cube.obj");
    REQUIRE(data->has_texture_coordinates());
    CHECK(data->corner_uv(3, 1) == &data->uvs()[2]);
    CHECK(data->corner_uv(0, 0) == nullptr);
    CHECK(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1 2 3\n").uvs.empty());

    const std::string three = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0 0\n";
    CHECK(obj(three + "f 1/1 2/2 3/1\n").uvs.size() == 2);  // a w after u v is allowed
    CHECK(obj_error(three + "f 1/1 2 3\n") == "cube.obj:6:3: gives texture coordinates for 1 of its 3 corners (all or none)");
    CHECK(obj_error(three + "f 1/3 2/1 3/1\n") == "cube.obj:6:3: texture coordinate index 3 names none of the 2 read so far");
    CHECK(obj_error(three + "vt 0\n") == "cube.obj:6:1: a texture coordinate needs two numbers (u v)");
    CHECK(obj_error(three + "vt 0 1 0 4\n") == "cube.obj:6:10: a texture coordinate has at most three numbers");
    CHECK(obj_error(three + "vt 0 1e10\n") == "cube.obj:6:6: the texture coordinate lies beyond 1e9");
}

TEST_CASE("a PLY file's texture coordinates (u v, s t or texture_u texture_v) are kept, one pair per vertex", "[mesh][scene_file][texture]") {
    const std::string head = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n";
    const std::string faces = "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
    const std::string body = "0 0 0 0.25 0.5\n1 0 0 0.75 0.5\n0 1 0 0.25 1\n3 0 1 2\n";
    for (const std::string names : {"u v", "s t", "texture_u texture_v"}) {
        const std::string u = names.substr(0, names.find(' ')), v = names.substr(names.find(' ') + 1);
        const MeshArrays m = ply(head + "property float " + u + "\nproperty float " + v + "\n" + faces + body);
        REQUIRE(m.uvs.size() == 3);
        CHECK(m.uvs[1] == TriangleMeshData::Uv{0.75f, 0.5f});
        CHECK(m.uv_triangles.empty());  // one per vertex
    }
    // With normals before them.
    const MeshArrays both = ply(head + "property float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float v\n" + faces +
                                "0 0 0 0 0 1 0.25 0.5\n1 0 0 0 0 1 0.75 0.5\n0 1 0 0 0 1 0.25 1\n3 0 1 2\n");
    CHECK(both.uvs[2] == TriangleMeshData::Uv{0.25f, 1.0f});
    CHECK(both.normals[2] == Vec3<double>{0, 0, 1});
    try {
        ply(head + "property float u\n" + faces + "0 0 0 0\n1 0 0 0\n0 1 0 0\n3 0 1 2\n");
        FAIL("a texture coordinate without its pair was read");
    } catch (const SceneFileError& e) {
        CHECK_THAT(std::string(e.what()), Catch::Contains("element 'vertex' has 'u' without 'v'"));
    }
}
