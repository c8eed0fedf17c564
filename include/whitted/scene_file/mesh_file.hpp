#pragma once
// Triangle meshes from files: OBJ (obj.hpp) and PLY (ply.hpp), chosen by the file's extension,
// placed in the world, and checked closed where a scene needs them closed (glass).

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "../math/transform.hpp"
#include "../shape/triangle_mesh.hpp"
#include "obj.hpp"
#include "ply.hpp"
#include "value.hpp"

namespace whitted::scene_file {

/// The faces of a PLY file: its `vertex` element's x, y, z and its `face` element's
/// `vertex_indices` (or `vertex_index`) lists, each polygon the fan of triangles from its first
/// corner. Other elements and properties are passed over. Throws SceneFileError.
inline MeshArrays read_ply_mesh(const PlyFile& ply, std::uint64_t max_triangles = std::uint64_t(1) << 32) {
    const PlyFile::Element* vertex = ply.element("vertex");
    if (!vertex) throw SceneFileError(ply.file(), 0, 0, "has no 'vertex' element (a mesh's vertices)");
    const PlyFile::Element* face = ply.element("face");
    if (!face) throw SceneFileError(ply.file(), 0, 0, "has no 'face' element (a mesh's faces; a particle set is read with 'spheres')");
    std::vector<int> xyz;
    for (const char* name : {"x", "y", "z"}) xyz.push_back(ply.number_property(*vertex, name, true));
    int indices = face->find("vertex_indices");
    if (indices < 0) indices = face->find("vertex_index");
    if (indices < 0 || !face->properties[std::size_t(indices)].is_list)
        throw SceneFileError(ply.file(), face->header_line, 1, "element 'face' has no list property 'vertex_indices' (or 'vertex_index')");
    if (!ply_is_integer(face->properties[std::size_t(indices)].type))
        throw SceneFileError(ply.file(), face->header_line, 1, "a face's vertex indices must be integers");
    if (vertex->count >= std::numeric_limits<std::uint32_t>::max())
        throw SceneFileError(ply.file(), vertex->header_line, 1, "has more vertices than a mesh indexes (2^32 - 1)");

    // Vertex normals when the vertices have all of nx, ny, nz.
    int normal_columns = 0;
    for (const char* name : {"nx", "ny", "nz"})
        if (const int c = ply.number_property(*vertex, name, false); c >= 0) {
            xyz.push_back(c);
            ++normal_columns;
        }
    if (normal_columns != 0 && normal_columns != 3)
        throw SceneFileError(ply.file(), vertex->header_line, 1, "element 'vertex' needs all of nx, ny and nz, or none");
    // Texture coordinates when the vertices have a pair of them, by one of the names in use.
    int uv_columns = 0;
    for (const auto& [u_name, v_name] : {std::pair{"u", "v"}, std::pair{"s", "t"}, std::pair{"texture_u", "texture_v"}, std::pair{"texture_s", "texture_t"}}) {
        const int u = ply.number_property(*vertex, u_name, false), v = ply.number_property(*vertex, v_name, false);
        if (u < 0 && v < 0) continue;
        if (u < 0 || v < 0)
            throw SceneFileError(ply.file(), vertex->header_line, 1,
                                 std::string("element 'vertex' has '") + (u < 0 ? v_name : u_name) + "' without '" + (u < 0 ? u_name : v_name) + "'");
        xyz.push_back(u);
        xyz.push_back(v);
        uv_columns = 2;
        break;
    }

    MeshArrays out;
    out.vertices.reserve(std::size_t(vertex->count));
    if (normal_columns == 3) out.normals.reserve(std::size_t(vertex->count));
    if (uv_columns == 2) out.uvs.reserve(std::size_t(vertex->count));
    const auto within = [](const Vec3<double>& v) {
        return std::fabs(v.x) <= coordinate_limit && std::fabs(v.y) <= coordinate_limit && std::fabs(v.z) <= coordinate_limit;
    };
    ply.read(*vertex, xyz, [&](std::uint64_t i, const double* x) {
        const Vec3<double> p{x[0], x[1], x[2]};
        if (!within(p)) throw SceneFileError(ply.where(*vertex, i), 0, 0, "the vertex is not finite or lies beyond " + Value::shortest(coordinate_limit));
        out.vertices.push_back(p);
        if (normal_columns == 3) {
            const Vec3<double> n{x[3], x[4], x[5]};
            if (!within(n) || (n.x == 0 && n.y == 0 && n.z == 0))
                throw SceneFileError(ply.where(*vertex, i), 0, 0, "its normal is zero, not finite, or beyond " + Value::shortest(coordinate_limit));
            out.normals.push_back(n);
        }
        if (uv_columns == 2) {
            const double* uv = x + 3 + normal_columns;
            if (!(std::fabs(uv[0]) <= 1e9) || !(std::fabs(uv[1]) <= 1e9))
                throw SceneFileError(ply.where(*vertex, i), 0, 0, "its texture coordinates are not finite or lie beyond 1e9");
            out.uvs.push_back({float(uv[0]), float(uv[1])});
        }
    });
    if (face->count > max_triangles)
        throw SceneFileError(ply.file(), face->header_line, 1, "has more than " + std::to_string(max_triangles) + " faces, what the scene-file limit 'triangles' leaves for this mesh");
    out.triangles.reserve(std::size_t(face->count));
    const double vertex_count = double(out.vertices.size());
    ply.read_list(*face, indices, [&](std::uint64_t i, std::span<const double> corners) {
        const auto fail = [&](const std::string& message) { throw SceneFileError(ply.where(*face, i), 0, 0, message); };
        if (corners.size() < 3) fail("a face needs at least three corners (has " + std::to_string(corners.size()) + ")");
        for (const double c : corners)
            if (!(c >= 0 && c < vertex_count))
                fail("corner " + Value::shortest(c) + " names none of the " + std::to_string(out.vertices.size()) + " vertices (counted from 0)");
        if (out.triangles.size() + (corners.size() - 2) > max_triangles)
            fail("makes more than " + std::to_string(max_triangles) + " triangles, what the scene-file limit 'triangles' leaves for this mesh");
        for (std::size_t k = 1; k + 1 < corners.size(); ++k)
            out.triangles.push_back({std::uint32_t(corners[0]), std::uint32_t(corners[k]), std::uint32_t(corners[k + 1])});
    });
    if (out.triangles.empty()) throw SceneFileError(ply.file(), face->header_line, 1, "has no faces (a mesh needs at least one triangle)");
    return out;
}

/// Whether a name ends in `suffix`, in any case.
inline bool has_extension(std::string_view name, std::string_view suffix) {
    if (name.size() <= suffix.size()) return false;
    return std::equal(suffix.begin(), suffix.end(), name.end() - std::ptrdiff_t(suffix.size()),
                      [](char a, char b) { return a == (b >= 'A' && b <= 'Z' ? char(b - 'A' + 'a') : b); });
}

/// The mesh of a file by its extension, .obj or .ply. Throws SceneFileError.
inline MeshArrays read_mesh_file(std::span<const std::byte> bytes, const std::string& file, std::vector<std::string>& warnings,
                                 std::uint64_t max_triangles = std::uint64_t(1) << 32) {
    if (has_extension(file, ".obj"))
        return read_obj({reinterpret_cast<const char*>(bytes.data()), bytes.size()}, file, warnings, max_triangles);
    if (has_extension(file, ".ply")) return read_ply_mesh(PlyFile::parse(bytes, file), max_triangles);
    throw SceneFileError(file, 0, 0, "is not a mesh file this reader knows (its name must end in .obj or .ply)");
}

/// The mesh placed by `to_world` (in double), each vertex then rounded to float once.
/// Throws SceneFileError (naming `file`) if a placed vertex leaves float's range, or for what
/// TriangleMeshData refuses.
inline std::shared_ptr<const TriangleMeshData> placed(const MeshArrays& mesh, const Transform<double>& to_world, const std::string& file) {
    std::vector<Vec3<float>> vertices;
    vertices.reserve(mesh.vertices.size());
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const Vec3<float> v(to_world.point_to_world(mesh.vertices[i]));
        if (!is_finite(v)) throw SceneFileError(file, 0, 0, "vertex " + std::to_string(i) + ", placed, is not finite in float");
        vertices.push_back(v);
    }
    // Normals stay in the file's coordinates (the mesh's frame turns them), unit length in float.
    std::vector<Vec3<float>> normals;
    normals.reserve(mesh.normals.size());
    for (const Vec3<double>& n : mesh.normals) normals.push_back(Vec3<float>(normalize(n)));
    try {
        auto data = normals.empty() ? std::make_shared<TriangleMeshData>(std::move(vertices), mesh.triangles)
                                    : std::make_shared<TriangleMeshData>(std::move(vertices), mesh.triangles, std::move(normals), mesh.normal_triangles);
        if (!mesh.uvs.empty()) data->set_texture_coordinates(mesh.uvs, mesh.uv_triangles);
        return data;
    } catch (const std::invalid_argument& e) {
        throw SceneFileError(file, 0, 0, e.what());
    }
}

/// What is wrong with an edge of `triangles` that is not shared with exactly one other triangle
/// wound the other way round ("the edge from vertex a to vertex b (counted from 0) has ..."), or
/// empty if the mesh is closed and consistently oriented: what a glass mesh must be, for its
/// triangles to say inside from outside.
inline std::string open_edge(const std::vector<TriangleMeshData::Triangle>& triangles) {
    // Every directed edge a→b as one number; closed and oriented: each appears once, and so
    // does its reverse.
    std::vector<std::uint64_t> edges;
    edges.reserve(triangles.size() * 3);
    for (const TriangleMeshData::Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) edges.push_back(std::uint64_t(t[std::size_t(k)]) << 32 | t[std::size_t((k + 1) % 3)]);
    std::sort(edges.begin(), edges.end());
    const auto name = [](std::uint64_t e) {
        return "the edge from vertex " + std::to_string(e >> 32) + " to vertex " + std::to_string(e & 0xffffffffu) + " (counted from 0)";
    };
    for (std::size_t i = 0; i < edges.size(); ++i) {
        if (i + 1 < edges.size() && edges[i + 1] == edges[i]) return name(edges[i]) + " has two triangles wound the same way along it";
        const std::uint64_t reverse = (edges[i] & 0xffffffffu) << 32 | edges[i] >> 32;
        if (!std::binary_search(edges.begin(), edges.end(), reverse)) return name(edges[i]) + " has a triangle on one side only";
    }
    return {};
}

}  // namespace whitted::scene_file
