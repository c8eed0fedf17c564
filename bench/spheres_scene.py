#!/usr/bin/env python3
"""Writes the spheres-N scene (whitted's built-in `spheres:N`, the same layout from the same
seed) as files for each reader: a whitted scene file (YAML, one sphere per line with its own
material, as a generator writes it), a binary PLY particle set with a scene file that refers to
it, and a Tachyon scene (.dat).

    bench/spheres_scene.py N OUT_DIR [--formats yaml,ply,dat]
"""
import argparse
import math
import os
import struct
import sys

MASK = (1 << 64) - 1


class Layout:
    """The splitmix64 stream of examples/scenes/lab_scenes.hpp's make_spheres."""

    def __init__(self, seed=1):
        self.state = seed

    def uniform(self, lo, hi):
        self.state = (self.state + 0x9E3779B97F4A7C15) & MASK
        z = self.state
        z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
        z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
        z ^= z >> 31
        return lo + (hi - lo) * (z >> 11) * 2.0**-53


def spheres(n):
    side = 2.0 * math.sqrt(max(n, 1))
    layout = Layout()
    for _ in range(n):
        r = layout.uniform(0.15, 0.6)
        x = layout.uniform(-side / 2, side / 2)
        y = layout.uniform(-side / 2, side / 2)
        z = r + layout.uniform(0, 1.5)
        colour = (layout.uniform(0.2, 1), layout.uniform(0.2, 1), layout.uniform(0.2, 1))
        yield (x, y, z), r, colour


def view(n):
    side = 2.0 * math.sqrt(max(n, 1))
    return {
        "light": (side * 0.2, -side * 0.3, side * 0.5 + 10),
        "distance": side * 0.35 + 6,
    }


def header(n, objects_comment):
    v = view(n)
    lx, ly, lz = v["light"]
    return (
        f"# spheres-{n}: {objects_comment}\n"
        "settings: {preset: realtime}\n"
        f"camera: {{target: [0, 0, 0], yaw: -1.2, pitch: 0.5, distance: {v['distance']:.6g}, vertical_fov: 0.8}}\n"
        "background: [0.02, 0.03, 0.06]\n"
        f"lights:\n  - {{position: [{lx:.6g}, {ly:.6g}, {lz:.6g}], colour: 0.9}}\n"
        "materials:\n"
        "  floor: {phong: {ambient: 0.06, diffuse: 0.55, specular: 0.1, reflectivity: 0.1}}\n"
    )


def write_yaml(n, path):
    with open(path, "w") as f:
        f.write(header(n, "every sphere with its own material"))
        f.write("objects:\n  - {name: floor, shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n")
        for (x, y, z), r, (cr, cg, cb) in spheres(n):
            f.write(
                f"  - {{shape: {{sphere: {{centre: [{x:.4f}, {y:.4f}, {z:.4f}], radius: {r:.3f}}}}}, "
                f"material: {{phong: {{diffuse: [{cr * 0.7:.3f}, {cg * 0.7:.3f}, {cb * 0.7:.3f}], reflectivity: 0.3}}}}}}\n"
            )


def write_ply(n, path, scene_path):
    body = bytearray()
    pack = struct.Struct("<ffffBBB").pack
    for (x, y, z), r, (cr, cg, cb) in spheres(n):
        body += pack(x, y, z, r, round(cr * 255), round(cg * 255), round(cb * 255))
    head = (
        "ply\nformat binary_little_endian 1.0\ncomment spheres-%d\nelement vertex %d\n"
        "property float x\nproperty float y\nproperty float z\nproperty float radius\n"
        "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n" % (n, n)
    )
    with open(path, "wb") as f:
        f.write(head.encode("ascii"))
        f.write(body)
    with open(scene_path, "w") as f:
        f.write(header(n, "the spheres in a binary PLY particle set"))
        f.write("  sphere: {phong: {ambient: 0.08, diffuse: 0.7, specular: 0.5, shininess: 60, reflectivity: 0.3}}\n")
        f.write("objects:\n  - {name: floor, shape: {plane: {normal: [0, 0, 1]}}, material: floor}\n")
        f.write(f"  - {{spheres: {{file: {os.path.basename(path)}, material: sphere}}}}\n")


def mirrored(p):
    """Tachyon is left-handed: a point of whitted's world with x mirrored."""
    return (-p[0], p[1], p[2])


def tachyon_header(eye, target, vertical_fov, width, height):
    """BEGIN_SCENE, the resolution and the camera of a Tachyon scene that frames what whitted's
    camera at `eye` looking at `target` frames (z up)."""
    look = tuple(b - a for a, b in zip(eye, target))
    norm = math.sqrt(sum(c * c for c in look))
    look = tuple(c / norm for c in look)
    right = (look[1], -look[0], 0.0)  # view × +z
    up = (right[1] * look[2] - right[2] * look[1], right[2] * look[0] - right[0] * look[2], right[0] * look[1] - right[1] * look[0])
    norm = math.sqrt(sum(c * c for c in up))
    up = tuple(c / norm for c in up)
    zoom = 0.5 / math.tan(vertical_fov / 2)  # the image plane spans ±0.5/zoom vertically (checked against whitted's frame)
    return ("BEGIN_SCENE\nRESOLUTION %d %d\n" % (width, height) +
            "CAMERA\n  ZOOM %.6f\n  ASPECTRATIO 1.0\n  ANTIALIASING 0\n  RAYDEPTH 5\n" % zoom +
            "  CENTER %.6f %.6f %.6f\n  VIEWDIR %.6f %.6f %.6f\n  UPDIR %.6f %.6f %.6f\nEND_CAMERA\n"
            % (*mirrored(eye), *mirrored(look), *mirrored(up)))


def write_tachyon(n, path, width=640, height=480):
    """As bench/tachyon_scene.cpp writes a scene."""
    v = view(n)
    yaw, pitch, d, fov = -1.2, 0.5, v["distance"], 0.8
    eye = (d * math.cos(pitch) * math.cos(yaw), d * math.cos(pitch) * math.sin(yaw), d * math.sin(pitch))
    lx, ly, lz = v["light"]
    with open(path, "w") as f:
        f.write(tachyon_header(eye, (0.0, 0.0, 0.0), fov, width, height))
        f.write("BACKGROUND 0.02 0.03 0.06\n")
        f.write("LIGHT CENTER %.6f %.6f %.6f RAD 0.0 COLOR 0.9 0.9 0.9\n" % (-lx, ly, lz))
        f.write("PLANE CENTER 0 0 0 NORMAL 0 0 1\n  TEXTURE AMBIENT 0.06 DIFFUSE 0.55 SPECULAR 0.1 OPACITY 1.0\n"
                "    COLOR 1 1 1\n    TEXFUNC 0\n")
        for (x, y, z), r, (cr, cg, cb) in spheres(n):
            f.write("SPHERE CENTER %.4f %.4f %.4f RAD %.3f\n  TEXTURE AMBIENT 0.08 DIFFUSE 0.7 SPECULAR 0.3 OPACITY 1.0\n"
                    "    COLOR %.3f %.3f %.3f\n    TEXFUNC 0\n" % (-x, y, z, r, cr, cg, cb))
        f.write("END_SCENE\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("count", type=int)
    parser.add_argument("out_dir")
    parser.add_argument("--formats", default="yaml,ply,dat")
    args = parser.parse_args()
    if args.count < 1:
        sys.exit("spheres_scene.py: N must be at least 1")
    os.makedirs(args.out_dir, exist_ok=True)
    base = os.path.join(args.out_dir, f"spheres-{args.count}")
    formats = set(args.formats.split(","))
    if "yaml" in formats:
        write_yaml(args.count, base + ".yaml")
    if "ply" in formats:
        write_ply(args.count, base + ".ply", base + "-ply.yaml")
    if "dat" in formats:
        write_tachyon(args.count, base + ".dat")


if __name__ == "__main__":
    main()
