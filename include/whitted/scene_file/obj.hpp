#pragma once
// Wavefront OBJ files: the triangles of their polygons, read where they lie.
//
// Read: `v x y z` (a fourth number, w, and three more, a colour, are allowed and not used),
// `vn x y z` (vertex normals, for smooth shading), `vt u v` (texture coordinates; a third number,
// w, is allowed and not used), and `f` with corners `v`, `v/vt`, `v//vn` or `v/vt/vn`, counted
// from 1 or, negative, back from the last one read; a polygon of n corners becomes the fan of
// n − 2 triangles from its first (OBJ polygons are convex). A face's corners give normals all or
// none, and texture coordinates all or none. Grouping and materials (`o`, `g`, `s`, `usemtl`, `mtllib`) are the
// scene file's business and are passed over; other geometry (`l`, `p`, free-form curves and
// surfaces) is not drawn, and each kind of it is reported once as a warning.
//
// Every error is a SceneFileError at `file:line:column`: a number that is not one, a corner that
// names no vertex (0, or past those read so far), a face of fewer than three corners, a vertex
// beyond the coordinate limit. Nothing is kept of a file with an error. tinyobjloader, Debian's
// OBJ reader, skips a face with a bad index and names only the file's last line in its warning.

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "../math/vec3.hpp"
#include "../shape/triangle_mesh.hpp"
#include "value.hpp"

namespace whitted::scene_file {

/// A mesh as a file gives it: vertices in the file's coordinates, triangles of vertex indices,
/// and vertex normals if it has them: `normals` with, for each triangle, the normals of its
/// corners (`normal_triangles`; a first index of `no_normal`: shaded flat), or with one normal
/// per vertex and no `normal_triangles`; texture coordinates the same way (`uvs`,
/// `uv_triangles`, `no_uv`).
struct MeshArrays {
    static constexpr std::uint32_t no_normal = TriangleMeshData::no_normal;
    static constexpr std::uint32_t no_uv = TriangleMeshData::no_uv;
    std::vector<Vec3<double>> vertices;
    std::vector<TriangleMeshData::Triangle> triangles;
    std::vector<Vec3<double>> normals;
    std::vector<TriangleMeshData::Triangle> normal_triangles;
    std::vector<TriangleMeshData::Uv> uvs;
    std::vector<TriangleMeshData::Triangle> uv_triangles;
};

namespace obj_detail {

class Reader {
public:
    Reader(std::string_view text, const std::string& file, std::vector<std::string>& warnings, std::uint64_t max_triangles)
        : text_(text), file_(file), warnings_(warnings), max_triangles_(max_triangles) {}

    MeshArrays read() {
        while (at_ < text_.size()) {
            ++line_;
            const std::size_t end = line_end();
            line_start_ = at_;
            statement(text_.substr(at_, end - at_));
            at_ = end < text_.size() ? end + 1 : end;
        }
        if (out_.triangles.empty()) throw SceneFileError(file_, 0, 0, "has no faces (an OBJ mesh needs at least one triangle)");
        if (!any_uvs_) {  // nor texture coordinates
            out_.uvs.clear();
            out_.uv_triangles.clear();
        }
        if (!any_normals_) {  // normals no face names are not kept
            out_.normals.clear();
            out_.normal_triangles.clear();
        }
        return std::move(out_);
    }

private:
    std::size_t line_end() const {
        const std::size_t n = text_.find('\n', at_);
        return n == std::string_view::npos ? text_.size() : n;
    }

    [[noreturn]] void fail(std::string_view at, const std::string& message) const {
        throw SceneFileError(file_, int(line_), int(at.data() - text_.data() - line_start_) + 1, message);
    }

    static bool space(char c) { return c == ' ' || c == '\t' || c == '\r'; }

    /// The next word of `rest`, taken off it; empty at the end of the line or at a comment.
    static std::string_view word(std::string_view& rest) {
        std::size_t i = 0;
        while (i < rest.size() && space(rest[i])) ++i;
        rest.remove_prefix(i);
        if (rest.empty() || rest[0] == '#') return {};
        std::size_t n = 0;
        while (n < rest.size() && !space(rest[n]) && rest[n] != '#') ++n;
        const std::string_view w = rest.substr(0, n);
        rest.remove_prefix(n);
        return w;
    }

    double number(std::string_view w, std::string_view what) const {
        double v = 0;
        if (!detail::decode_decimal(w, v)) fail(w, std::string(what) + " '" + std::string(w.substr(0, 40)) + "' is not a number");
        if (!std::isfinite(v)) fail(w, std::string(what) + " is not finite");
        return v;
    }

    void statement(std::string_view line) {
        std::string_view rest = line;
        const std::string_view keyword = word(rest);
        if (keyword.empty()) return;
        if (keyword == "v") return vertex(rest, keyword);
        if (keyword == "f") return face(rest, keyword);
        if (keyword == "vt") return texture_point(rest, keyword);
        if (keyword == "vn") return normal(rest, keyword);
        if (keyword == "o" || keyword == "g" || keyword == "s" || keyword == "usemtl" || keyword == "mtllib") return;
        for (const std::string& kind : ignored_)
            if (kind == keyword) return;
        ignored_.emplace_back(keyword);
        const std::string what = keyword == "l" ? "lines ('l')" : keyword == "p" ? "points ('p')" : "'" + std::string(keyword.substr(0, 40)) + "' statements";
        warnings_.push_back(file_ + ":" + std::to_string(line_) + ":1: " + what + " are not drawn (only faces are)");
    }

    /// The three coordinates of a `v` or `vn` statement (`what`: "a vertex", "a normal").
    Vec3<double> coordinates(std::string_view& rest, std::string_view keyword, const char* what) const {
        double c[3];
        for (int k = 0; k < 3; ++k) {
            const std::string_view w = word(rest);
            if (w.empty()) fail(keyword, std::string(what) + " needs three coordinates");
            c[k] = number(w, "coordinate");
            if (!(std::fabs(c[k]) <= coordinate_limit)) fail(w, "the coordinate lies beyond " + Value::shortest(coordinate_limit));
        }
        return {c[0], c[1], c[2]};
    }

    void vertex(std::string_view rest, std::string_view keyword) {
        const Vec3<double> c = coordinates(rest, keyword, "a vertex");
        for (int extra = 0; extra < 4; ++extra) {  // w, or a colour
            const std::string_view w = word(rest);
            if (w.empty()) break;
            number(w, "value");
        }
        if (const std::string_view w = word(rest); !w.empty()) fail(w, "a vertex has at most seven numbers (x y z and w, or a colour)");
        if (out_.vertices.size() == std::numeric_limits<std::uint32_t>::max()) fail(keyword, "is more vertices than a mesh indexes (2^32 - 1)");
        out_.vertices.push_back(c);
    }

    void texture_point(std::string_view rest, std::string_view keyword) {
        float c[2];
        for (int k = 0; k < 2; ++k) {
            const std::string_view w = word(rest);
            if (w.empty()) fail(keyword, "a texture coordinate needs two numbers (u v)");
            const double x = number(w, "texture coordinate");
            if (!(std::fabs(x) <= 1e9)) fail(w, "the texture coordinate lies beyond 1e9");
            c[k] = float(x);
        }
        if (const std::string_view w = word(rest); !w.empty()) {  // w, not used
            number(w, "texture coordinate");
            if (const std::string_view more = word(rest); !more.empty()) fail(more, "a texture coordinate has at most three numbers");
        }
        if (out_.uvs.size() == std::numeric_limits<std::uint32_t>::max() - 1) fail(keyword, "is more texture coordinates than a mesh indexes");
        out_.uvs.push_back({c[0], c[1]});
    }

    void normal(std::string_view rest, std::string_view keyword) {
        const Vec3<double> c = coordinates(rest, keyword, "a normal");
        if (const std::string_view w = word(rest); !w.empty()) fail(w, "a normal has three numbers");
        if (c == Vec3<double>{}) fail(keyword, "the normal is zero");
        if (out_.normals.size() == std::numeric_limits<std::uint32_t>::max() - 1) fail(keyword, "is more normals than a mesh indexes");
        out_.normals.push_back(c);
    }

    /// One index of a corner: 1..count, or -count..-1 counted back from the last.
    std::uint32_t index(std::string_view w, std::string_view whole, std::size_t count, const char* what) const {
        long long i = 0;
        bool negative = false;
        std::size_t k = 0;
        if (k < w.size() && w[k] == '-') negative = true, ++k;
        if (k == w.size()) fail(whole, std::string("corner '") + std::string(whole.substr(0, 40)) + "' has no " + what + " index");
        for (; k < w.size(); ++k) {
            if (w[k] < '0' || w[k] > '9') fail(whole, std::string("corner '") + std::string(whole.substr(0, 40)) + "' is not v, v/vt, v//vn or v/vt/vn");
            i = i * 10 + (w[k] - '0');
            if (i > (1ll << 40)) break;
        }
        if (i == 0) fail(whole, std::string(what) + " index 0: OBJ counts from 1 (or back from -1)");
        if (i > (long long)count)
            fail(whole, std::string(what) + " index " + (negative ? "-" : "") + std::to_string(i) + " names none of the " + std::to_string(count) +
                            " read so far");
        return std::uint32_t(negative ? (long long)count - i : i - 1);
    }

    void face(std::string_view rest, std::string_view keyword) {
        corners_.clear();
        corner_normals_.clear();
        corner_uvs_.clear();
        std::string_view first_corner;
        for (std::string_view w = word(rest); !w.empty(); w = word(rest)) {
            if (first_corner.empty()) first_corner = w;
            const std::size_t slash = w.find('/');
            corners_.push_back(index(w.substr(0, slash), w, out_.vertices.size(), "vertex"));
            if (slash == std::string_view::npos) continue;
            const std::string_view tail = w.substr(slash + 1);
            if (tail.empty()) fail(w, "corner '" + std::string(w.substr(0, 40)) + "' is not v, v/vt, v//vn or v/vt/vn");
            const std::size_t second = tail.find('/');
            const std::string_view vt = tail.substr(0, second);
            if (!vt.empty()) corner_uvs_.push_back(index(vt, w, out_.uvs.size(), "texture coordinate"));
            if (second == std::string_view::npos) continue;
            const std::string_view vn = tail.substr(second + 1);
            if (vn.empty() && vt.empty()) fail(w, "corner '" + std::string(w.substr(0, 40)) + "' has a normal index missing after '//'");
            if (!vn.empty()) corner_normals_.push_back(index(vn, w, out_.normals.size(), "normal"));
        }
        if (corners_.size() < 3) fail(keyword, "a face needs at least three corners (has " + std::to_string(corners_.size()) + ")");
        if (!corner_normals_.empty() && corner_normals_.size() != corners_.size())
            fail(first_corner, "gives normals for " + std::to_string(corner_normals_.size()) + " of its " + std::to_string(corners_.size()) +
                                   " corners (all or none)");
        if (!corner_uvs_.empty() && corner_uvs_.size() != corners_.size())
            fail(first_corner, "gives texture coordinates for " + std::to_string(corner_uvs_.size()) + " of its " +
                                   std::to_string(corners_.size()) + " corners (all or none)");
        if (out_.triangles.size() + (corners_.size() - 2) > max_triangles_)
            fail(keyword, "makes more than " + std::to_string(max_triangles_) + " triangles, what the scene-file limit 'triangles' leaves for this mesh");
        for (std::size_t k = 1; k + 1 < corners_.size(); ++k) {
            out_.triangles.push_back({corners_[0], corners_[k], corners_[k + 1]});
            if (corner_normals_.empty()) out_.normal_triangles.push_back({MeshArrays::no_normal, 0, 0});
            else out_.normal_triangles.push_back({corner_normals_[0], corner_normals_[k], corner_normals_[k + 1]});
            if (corner_uvs_.empty()) out_.uv_triangles.push_back({MeshArrays::no_uv, 0, 0});
            else out_.uv_triangles.push_back({corner_uvs_[0], corner_uvs_[k], corner_uvs_[k + 1]});
        }
        any_normals_ = any_normals_ || !corner_normals_.empty();
        any_uvs_ = any_uvs_ || !corner_uvs_.empty();
    }

    std::string_view text_;
    const std::string& file_;
    std::vector<std::string>& warnings_;
    std::uint64_t max_triangles_;
    std::size_t at_ = 0, line_start_ = 0, line_ = 0;
    bool any_normals_ = false, any_uvs_ = false;
    std::vector<std::uint32_t> corners_, corner_normals_, corner_uvs_;
    std::vector<std::string> ignored_;
    MeshArrays out_;
};

}  // namespace obj_detail

/// The triangles of the OBJ file `text` (named `file` in messages); warnings for what it holds
/// and is not drawn are added to `warnings`. Throws SceneFileError.
inline MeshArrays read_obj(std::string_view text, const std::string& file, std::vector<std::string>& warnings,
                           std::uint64_t max_triangles = std::uint64_t(1) << 32) {
    return obj_detail::Reader(text, file, warnings, max_triangles).read();
}

}  // namespace whitted::scene_file
