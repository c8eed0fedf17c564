#!/usr/bin/env python3
"""Writes the torus-N scene: a closed torus of N triangles (rounded to a grid of quads) lying on
a floor, one light, as files for each renderer compared in bench/mesh_scenes.sh:

    torus-N.obj, torus-N.ply     the mesh (Wavefront OBJ; binary little-endian PLY)
    torus-N-obj.yaml, -ply.yaml  whitted scene files that place it
    torus-N.pov                  POV-Ray 3.7, the mesh as a mesh2
    torus-N.dat                  Tachyon, the mesh as TRI triangles

    bench/mesh_scene.py N OUT_DIR [--formats obj,ply,pov,dat] [--keep] [--normals]

It prints the files' common prefix (OUT_DIR/torus-N, N the grid's triangle count); --keep leaves
files that exist as they are; --normals gives the OBJ and PLY files the torus's vertex normals
(OUT_DIR/torus-N-smooth).

Every file holds the same vertices, printed with 7 significant digits (a float's), and the same
triangles, wound counter-clockwise seen from outside.
"""
import argparse
import math
import os
import struct
import sys

from spheres_scene import mirrored, tachyon_header

MAJOR, MINOR, LIFT = 1.0, 0.4, 0.45  # the torus's radii, and its centre's height above the floor
CAMERA = {"target": (0.0, 0.0, 0.3), "yaw": -1.2, "pitch": 0.5, "distance": 4.2, "vertical_fov": 0.8}
LIGHT = (3.0, -4.0, 6.0)
BACKGROUND = (0.02, 0.03, 0.06)
FLOOR = {"ambient": 0.06, "diffuse": 0.55, "specular": 0.1, "shininess": 20, "reflectivity": 0.1}
TORUS = {"ambient": 0.05, "diffuse": (0.7, 0.3, 0.2), "specular": 0.5, "shininess": 60, "reflectivity": 0.2}


def grid(n):
    """Quads around the tube (nv) and around the axis (nu = 2 nv): 2·nu·nv triangles ≈ n."""
    nv = max(3, round(math.sqrt(n / 4)))
    nu = max(3, round(n / (2 * nv)))
    return nu, nv


def vertices(nu, nv):
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            ring = MAJOR + MINOR * math.cos(v)
            yield float("%.7g" % (ring * math.cos(u))), float("%.7g" % (ring * math.sin(u))), float("%.7g" % (MINOR * math.sin(v) + LIFT))


def normals(nu, nv):
    """The torus's own normal at each vertex (for --normals)."""
    for i in range(nu):
        u = 2 * math.pi * i / nu
        for j in range(nv):
            v = 2 * math.pi * j / nv
            yield float("%.7g" % (math.cos(v) * math.cos(u))), float("%.7g" % (math.cos(v) * math.sin(u))), float("%.7g" % math.sin(v))


def triangles(nu, nv):
    """Zero-based, outward: ∂p/∂u × ∂p/∂v points away from the tube's axis."""
    for i in range(nu):
        i1 = (i + 1) % nu
        for j in range(nv):
            j1 = (j + 1) % nv
            a, b, c, d = i * nv + j, i1 * nv + j, i1 * nv + j1, i * nv + j1
            yield a, b, c
            yield a, c, d


def write_obj(nu, nv, path, smooth=False):
    with open(path, "w") as f:
        f.write("# torus of %d triangles (bench/mesh_scene.py)\no torus\n" % (2 * nu * nv))
        f.writelines("v %.7g %.7g %.7g\n" % p for p in vertices(nu, nv))
        if smooth:
            f.writelines("vn %.7g %.7g %.7g\n" % n for n in normals(nu, nv))
            f.writelines("f %d//%d %d//%d %d//%d\n" % (a + 1, a + 1, b + 1, b + 1, c + 1, c + 1) for a, b, c in triangles(nu, nv))
        else:
            f.writelines("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in triangles(nu, nv))


def write_ply(nu, nv, path, smooth=False):
    vs, ts = list(vertices(nu, nv)), list(triangles(nu, nv))
    head = ("ply\nformat binary_little_endian 1.0\ncomment torus (bench/mesh_scene.py)\nelement vertex %d\n"
            "property float x\nproperty float y\nproperty float z\n%selement face %d\n"
            "property list uchar int vertex_indices\nend_header\n"
            % (len(vs), "property float nx\nproperty float ny\nproperty float nz\n" if smooth else "", len(ts)))
    with open(path, "wb") as f:
        f.write(head.encode("ascii"))
        if smooth:
            vertex = struct.Struct("<ffffff").pack
            f.write(b"".join(vertex(*p, *n) for p, n in zip(vs, normals(nu, nv))))
        else:
            vertex = struct.Struct("<fff").pack
            f.write(b"".join(vertex(*p) for p in vs))
        face = struct.Struct("<Biii").pack
        f.write(b"".join(face(3, *t) for t in ts))


def colour(c):
    return "[%g, %g, %g]" % c if isinstance(c, tuple) else "%g" % c


def write_yaml(n_triangles, mesh_file, path):
    c = CAMERA
    with open(path, "w") as f:
        f.write("# torus-%d: the mesh read from %s\n" % (n_triangles, mesh_file))
        f.write("settings: {preset: realtime}\n")
        f.write("camera: {target: [%g, %g, %g], yaw: %g, pitch: %g, distance: %g, vertical_fov: %g}\n"
                % (*c["target"], c["yaw"], c["pitch"], c["distance"], c["vertical_fov"]))
        f.write("background: %s\n" % colour(BACKGROUND))
        f.write("lights:\n  - {position: [%g, %g, %g], colour: 0.9}\n" % LIGHT)
        f.write("materials:\n")
        for name, m in (("floor", FLOOR), ("torus", TORUS)):
            f.write("  %s: {phong: {%s}}\n" % (name, ", ".join("%s: %s" % (k, colour(v)) for k, v in m.items())))
        f.write("objects:\n  - {name: floor, shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n")
        f.write("  - {name: torus, mesh: {file: %s}, material: torus}\n" % mesh_file)


def eye():
    c = CAMERA
    d, yaw, pitch = c["distance"], c["yaw"], c["pitch"]
    t = c["target"]
    return (t[0] + d * math.cos(pitch) * math.cos(yaw), t[1] + d * math.cos(pitch) * math.sin(yaw), t[2] + d * math.sin(pitch))


def write_pov(nu, nv, path, width=640, height=480):
    """POV-Ray is left-handed: `right -x` makes its camera right-handed, as whitted's is."""
    e, t = eye(), CAMERA["target"]
    horizontal = 2 * math.degrees(math.atan(math.tan(CAMERA["vertical_fov"] / 2) * width / height))
    with open(path, "w") as f:
        f.write("#version 3.7;\nglobal_settings { assumed_gamma 1.0 max_trace_level 5 }\n")
        f.write("camera { perspective location <%g, %g, %g> sky <0, 0, 1> up <0, 0, 1> right <-%g, 0, 0>\n"
                "  look_at <%g, %g, %g> angle %g }\n" % (*e, width / height, *t, horizontal))
        f.write("background { rgb <%g, %g, %g> }\n" % BACKGROUND)
        f.write("light_source { <%g, %g, %g> color rgb 0.9 }\n" % LIGHT)
        fl = FLOOR
        f.write("plane { z, 0 texture { pigment { rgb 1 } finish { ambient %g diffuse %g phong %g phong_size %g reflection %g } } }\n"
                % (fl["ambient"], fl["diffuse"], fl["specular"], fl["shininess"], fl["reflectivity"]))
        f.write("mesh2 {\n  vertex_vectors { %d,\n" % (nu * nv))
        f.writelines("    <%.7g, %.7g, %.7g>,\n" % p for p in vertices(nu, nv))
        f.write("  }\n  face_indices { %d,\n" % (2 * nu * nv))
        f.writelines("    <%d, %d, %d>,\n" % tri for tri in triangles(nu, nv))
        to = TORUS
        f.write("  }\n  texture { pigment { rgb <%g, %g, %g> } finish { ambient %g diffuse 1 phong %g phong_size %g reflection %g } }\n}\n"
                % (*to["diffuse"], to["ambient"], to["specular"], to["shininess"], to["reflectivity"]))


def write_tachyon(nu, nv, path, width=640, height=480):
    """As bench/spheres_scene.py writes a Tachyon scene (x mirrored: Tachyon is left-handed)."""
    vs = list(vertices(nu, nv))
    with open(path, "w") as f:
        f.write(tachyon_header(eye(), CAMERA["target"], CAMERA["vertical_fov"], width, height))
        f.write("BACKGROUND %g %g %g\n" % BACKGROUND)
        f.write("LIGHT CENTER %g %g %g RAD 0.0 COLOR 0.9 0.9 0.9\n" % mirrored(LIGHT))
        fl, to = FLOOR, TORUS
        f.write("TEXDEF floor AMBIENT %g DIFFUSE %g SPECULAR %g OPACITY 1.0\n  COLOR 1 1 1\n  TEXFUNC 0\n"
                % (fl["ambient"], fl["diffuse"], fl["reflectivity"]))
        f.write("TEXDEF torus AMBIENT %g DIFFUSE 1 SPECULAR %g OPACITY 1.0\n  COLOR %g %g %g\n  TEXFUNC 0\n"
                % (to["ambient"], to["reflectivity"], *to["diffuse"]))
        f.write("PLANE CENTER 0 0 0 NORMAL 0 0 1 floor\n")
        # Vertices mirrored, so each triangle's winding is reversed to stay outward.
        for a, b, c in triangles(nu, nv):
            f.write("TRI V0 %.7g %.7g %.7g V1 %.7g %.7g %.7g V2 %.7g %.7g %.7g torus\n"
                    % (*mirrored(vs[a]), *mirrored(vs[c]), *mirrored(vs[b])))
        f.write("END_SCENE\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("triangles", type=int)
    parser.add_argument("out_dir")
    parser.add_argument("--formats", default="obj,ply,pov,dat")
    parser.add_argument("--keep", action="store_true", help="leave files that exist")
    parser.add_argument("--normals", action="store_true", help="vertex normals in the OBJ and PLY files (smooth shading)")
    args = parser.parse_args()
    if args.triangles < 18:
        sys.exit("mesh_scene.py: N must be at least 18 (a 3 x 3 grid)")
    nu, nv = grid(args.triangles)
    n = 2 * nu * nv
    os.makedirs(args.out_dir, exist_ok=True)
    base = os.path.join(args.out_dir, "torus-%d%s" % (n, "-smooth" if args.normals else ""))
    formats = set(args.formats.split(","))
    wanted = lambda path: not (args.keep and os.path.exists(path))
    for kind in ("obj", "ply"):
        if kind in formats:
            if wanted(base + "." + kind):
                (write_obj if kind == "obj" else write_ply)(nu, nv, base + "." + kind, args.normals)
            if wanted(base + "-" + kind + ".yaml"):
                write_yaml(n, os.path.basename(base) + "." + kind, base + "-" + kind + ".yaml")
    if "pov" in formats and wanted(base + ".pov"):
        write_pov(nu, nv, base + ".pov")
    if "dat" in formats and wanted(base + ".dat"):
        write_tachyon(nu, nv, base + ".dat")
    print(base)


if __name__ == "__main__":
    main()
