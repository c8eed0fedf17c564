#!/usr/bin/env python3
"""Writes the models of lab-mesh.yaml: vase.obj, a closed vase turned on a lathe (vertex normals
and texture coordinates: u around it, v up its profile), and tiles.png, the glaze it wears (a
blue-and-white tile pattern, 8-bit sRGB). Run it here to make them again; it needs only Python."""
import math
import struct
import zlib

# The profile, (radius, height) from the bottom's centre to the lid's, through a Catmull-Rom
# spline: a foot, a round belly, a narrow neck and a lip.
PROFILE = [(0.0, 0.0), (0.32, 0.0), (0.38, 0.06), (0.62, 0.45), (0.66, 0.75), (0.5, 1.15),
           (0.26, 1.45), (0.24, 1.6), (0.34, 1.72), (0.3, 1.78), (0.0, 1.78)]
AROUND, ALONG = 48, 40


def catmull_rom(points, t):
    """The point a fraction t of the way along the spline through `points`."""
    n = len(points) - 1
    x = min(t * n, n - 1e-9)
    i = int(x)
    f = x - i
    p0, p1, p2, p3 = (points[max(i - 1, 0)], points[i], points[i + 1], points[min(i + 2, n)])
    return tuple(0.5 * (2 * b + (-a + c) * f + (2 * a - 5 * b + 4 * c - d) * f * f + (-a + 3 * b - 3 * c + d) * f ** 3)
                 for a, b, c, d in zip(p0, p1, p2, p3))


def write_vase(path):
    ring = [catmull_rom(PROFILE, k / ALONG) for k in range(ALONG + 1)]
    ring[0], ring[-1] = (0.0, ring[0][1]), (0.0, ring[-1][1])  # closed at both poles
    # v: the fraction of the profile's length, so the glaze is not stretched where it is steep.
    lengths = [0.0]
    for a, b in zip(ring, ring[1:]):
        lengths.append(lengths[-1] + math.dist(a, b))
    lines = ["# vase.obj: a vase turned on a lathe (examples/scenes/models/make_models.py)"]
    for j in range(AROUND + 1):  # the seam's column twice: u runs 0 to 1
        phi = 2 * math.pi * j / AROUND
        for k, (r, z) in enumerate(ring):
            lines.append(f"v {r * math.cos(phi):.5f} {r * math.sin(phi):.5f} {z:.5f}")
    for j in range(AROUND + 1):
        for k in range(ALONG + 1):
            lines.append(f"vt {j / AROUND:.5f} {lengths[k] / lengths[-1]:.5f}")
    for j in range(AROUND + 1):
        phi = 2 * math.pi * j / AROUND
        for k in range(ALONG + 1):
            a, b = ring[max(k - 1, 0)], ring[min(k + 1, ALONG)]
            dr, dz = b[0] - a[0], b[1] - a[1]  # the profile's tangent; its normal points out
            nr, nz = dz, -dr
            norm = math.hypot(nr, nz)
            nr, nz = nr / norm, nz / norm
            lines.append(f"vn {nr * math.cos(phi):.4f} {nr * math.sin(phi):.4f} {nz:.4f}")
    index = lambda j, k: j * (ALONG + 1) + k + 1
    for j in range(AROUND):
        for k in range(ALONG):
            a, b, c, d = index(j, k), index(j + 1, k), index(j + 1, k + 1), index(j, k + 1)
            corner = lambda i: f"{i}/{i}/{i}"
            if k > 0:  # the bottom row's first triangle would be degenerate at the pole
                lines.append(f"f {corner(a)} {corner(b)} {corner(c)}")
            if k < ALONG - 1:  # and the top row's second
                lines.append(f"f {corner(a)} {corner(c)} {corner(d)}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def write_png(path, width, height, rgb):
    """An 8-bit RGB PNG from rows of (r, g, b) bytes."""
    raw = b"".join(b"\0" + bytes(row) for row in rgb)
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
                chunk(b"sRGB", b"\0") + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def write_tiles(path, width=512, height=256, tiles_around=12, tiles_up=6):
    """Blue-and-white tiles: a diamond in each, a ring around it, a thin grout line between."""
    white, blue, grout = (236, 232, 220), (28, 58, 142), (120, 120, 128)
    rows = []
    for y in range(height):
        row = []
        for x in range(width):
            tu, tv = x * tiles_around / width, y * tiles_up / height
            fu, fv = tu - int(tu) - 0.5, tv - int(tv) - 0.5  # -0.5 .. 0.5 across a tile
            r = math.hypot(fu, fv)
            if max(abs(fu), abs(fv)) > 0.47:
                c = grout
            elif abs(fu) + abs(fv) < 0.22 or 0.34 < r < 0.39:
                c = blue
            else:
                c = white
            row.extend(c)
        rows.append(row)
    write_png(path, width, height, rows)


if __name__ == "__main__":
    write_vase("vase.obj")
    write_tiles("tiles.png")
