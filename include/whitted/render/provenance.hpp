#pragma once
// How an image was made, as its file records it: the software, the scene and a digest of its
// text, the settings, the render time and the camera. io/image_io.hpp writes it as attributes
// (EXR) or text chunks (PNG and other 8-bit formats), so that a picture found later can be
// made again.
//
// The camera is given as OpenEXR's standard matrices (row vectors, p' = p · M, translation in
// the last row, as Imath's M44f): worldToCamera maps the world to a left-handed camera space
// whose x is the image's right, y its up and z the viewing direction; worldToNDC maps the world
// to the image plane, x to the right and y down, (0, 0) the top-left corner of the picture and
// (1, 1) its bottom-right (after the divide by w; the third coordinate is 0). These are the film
// coordinates (u, v) that Camera::ray takes.

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "../scene/camera.hpp"
#include "setting_table.hpp"
#include "settings.hpp"

namespace whitted {

/// A 4 × 4 matrix, row-major, for row vectors.
using Matrix44 = std::array<double, 16>;

struct Provenance {
    std::string software;       ///< "whitted 0.9.0"
    std::string scene;          ///< the scene's name or file
    std::string scene_digest;   ///< a digest of the scene file's text (scene_digest()); empty for none
    std::string settings;       ///< settings_text(): every knob, name=value
    double scene_time = 0;      ///< the animation time rendered
    double render_seconds = -1; ///< negative: not recorded
    std::string limits;         ///< what bounded the render (the ray budget, a time limit); empty: nothing
    bool has_camera = false;
    Matrix44 world_to_camera{}, world_to_ndc{};
};

/// A 64-bit FNV-1a digest of a scene file's text, as "fnv1a64:" and 16 hex digits: enough to
/// tell which version of a file made a picture (not a cryptographic hash).
inline std::string scene_digest(std::string_view text) {
    std::uint64_t h = 0xcbf29ce484222325ull;
    for (const char c : text) {
        h ^= std::uint64_t(static_cast<unsigned char>(c));
        h *= 0x100000001b3ull;
    }
    char out[32];
    std::snprintf(out, sizeof out, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
    return out;
}

/// The camera's matrices (see above).
template <class T>
void set_camera(Provenance& p, const Camera<T>& camera) {
    const Vec3<double> o(camera.position()), f(camera.forward());
    const Vec3<double> right(camera.right()), up(camera.up());  // the film's half extents
    const Vec3<double> r = normalize(right), u = normalize(up);
    p.world_to_camera = {r.x, u.x, f.x, 0,  //
                         r.y, u.y, f.y, 0,  //
                         r.z, u.z, f.z, 0,  //
                         -dot(o, r), -dot(o, u), -dot(o, f), 1};
    // Camera space (x, y, z) to the film: u = (1 + x / (z·|right|)) / 2, v = (1 − y / (z·|up|)) / 2,
    // as homogeneous (x', y', 0, w = z).
    const double sx = 0.5 / length(right), sy = -0.5 / length(up);
    const Matrix44 projection = {sx, 0, 0, 0,  //
                                 0, sy, 0, 0,  //
                                 0.5, 0.5, 0, 1,  //
                                 0, 0, 0, 0};
    Matrix44 m{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j)
            for (int k = 0; k < 4; ++k) m[std::size_t(4 * i + j)] += p.world_to_camera[std::size_t(4 * i + k)] * projection[std::size_t(4 * k + j)];
    p.world_to_ndc = m;
    p.has_camera = true;
}

/// A point through a matrix (row vector, divided by w).
inline Vec3<double> transform_point(const Matrix44& m, const Vec3<double>& p) {
    double out[4];
    for (int j = 0; j < 4; ++j)
        out[j] = p.x * m[std::size_t(j)] + p.y * m[std::size_t(4 + j)] + p.z * m[std::size_t(8 + j)] + m[std::size_t(12 + j)];
    return {out[0] / out[3], out[1] / out[3], out[2] / out[3]};
}

}  // namespace whitted
