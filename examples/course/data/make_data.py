#!/usr/bin/env python3
"""make_data.py -- writes the data for ../textured-obj.glib (standard library only).

    python3 make_data.py          # writes barrel.obj and barrel.bmp next to this script

barrel.obj  A low-poly barrel (a cylinder that bulges in the middle), about
            the Y axis, y from -1 to +1, with per-vertex texture coordinates
            and normals: lines `v`, `vt`, `vn` and `f a/b/c` (1-based).
            The sides are mapped cylindrically: s runs once around (s = 0 and
            s = 1 meet at the back, s = .5 faces +Z, s grows to the right as
            seen from +Z), t runs from 0 at the bottom to 1 at the top.
            The two lids are mapped as disks onto a plank-only patch of the
            texture.  Faces are counter-clockwise seen from outside.

barrel.bmp  A 256 x 256 uncompressed 24-bit BMP: eight wooden staves with
            grain, two iron hoops with rivets, and a texture-coordinate
            "gizmo" on the front stave -- a red arrow pointing toward +s
            (right) and a green arrow pointing toward +t (up) from a white
            dot -- so a mirrored or upside-down texture is obvious at a
            glance.  As glman expects, the first pixel row in the file is the
            bottom of the image (t = 0).
"""

import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

# ---------------------------------------------------------------- the OBJ

SLICES = 20       # around the axis
STACKS = 6        # bottom to top
HALF_H = 1.0      # y from -HALF_H to +HALF_H
R_END = 0.60      # radius at the lids
R_MID = 0.72      # radius at the middle (the bulge)

# The lids use this part of the texture (a patch of staves, no hoops, no gizmo):
LID_CENTER = (0.19, 0.50)
LID_RADIUS = 0.12


def radius(y):
    """Radius of the barrel at height y: a parabola through the ends and the middle."""
    a = y / HALF_H
    return R_END + (R_MID - R_END) * (1.0 - a * a)


def dradius_dy(y):
    return (R_MID - R_END) * (-2.0 * y / (HALF_H * HALF_H))


def angle(s):
    # s = 0 at the back (-Z), s = .5 at the front (+Z); x grows with s there.
    return 2.0 * math.pi * s - math.pi


def make_obj():
    v, vt, vn, faces = [], [], [], []

    def add(lst, item):
        lst.append(item)
        return len(lst)  # OBJ indices are 1-based

    # --- the side: (STACKS+1) rings of SLICES positions; SLICES+1 texture columns
    ring_v = []       # ring_v[j][i]  position index
    ring_n = []       # ring_n[j][i]  normal index
    for j in range(STACKS + 1):
        y = -HALF_H + 2.0 * HALF_H * j / STACKS
        r = radius(y)
        drdy = dradius_dy(y)
        rv, rn = [], []
        for i in range(SLICES):
            th = angle(i / SLICES)
            x, z = r * math.sin(th), r * math.cos(th)
            # surface (r(y) sin th, y, r(y) cos th): normal ~ (sin th, -dr/dy, cos th)
            nx, ny, nz = math.sin(th), -drdy, math.cos(th)
            ln = math.sqrt(nx * nx + ny * ny + nz * nz)
            rv.append(add(v, (x, y, z)))
            rn.append(add(vn, (nx / ln, ny / ln, nz / ln)))
        ring_v.append(rv)
        ring_n.append(rn)
    side_t = []       # side_t[j][i] texture index, i = 0..SLICES (seam duplicated)
    for j in range(STACKS + 1):
        side_t.append([add(vt, (i / SLICES, j / STACKS)) for i in range(SLICES + 1)])

    for j in range(STACKS):
        for i in range(SLICES):
            i1 = (i + 1) % SLICES
            a = (ring_v[j][i], side_t[j][i], ring_n[j][i])
            b = (ring_v[j][i1], side_t[j][i + 1], ring_n[j][i1])
            c = (ring_v[j + 1][i1], side_t[j + 1][i + 1], ring_n[j + 1][i1])
            d = (ring_v[j + 1][i], side_t[j + 1][i], ring_n[j + 1][i])
            faces.append((a, b, c))
            faces.append((a, c, d))

    # --- the lids: a fan around a centre vertex, flat normals
    for top in (False, True):
        y = HALF_H if top else -HALF_H
        ring = ring_v[STACKS] if top else ring_v[0]
        n = add(vn, (0.0, 1.0 if top else -1.0, 0.0))
        cv = add(v, (0.0, y, 0.0))
        ct = add(vt, LID_CENTER)
        lid_t = []
        for i in range(SLICES):
            th = angle(i / SLICES)
            # seen from above, +x to the right and +z toward the viewer (down
            # in the image); from below, mirror x so the planks read the same.
            su = math.sin(th) * (1.0 if top else -1.0)
            sv = -math.cos(th)
            lid_t.append(add(vt, (LID_CENTER[0] + LID_RADIUS * su,
                                  LID_CENTER[1] + LID_RADIUS * sv)))
        for i in range(SLICES):
            i1 = (i + 1) % SLICES
            p = (ring[i], lid_t[i], n)
            q = (ring[i1], lid_t[i1], n)
            centre = (cv, ct, n)
            # the rings run counter-clockwise seen from above (+y), so the
            # bottom lid takes them reversed:
            faces.append((centre, p, q) if top else (centre, q, p))

    # --- sanity check: every face counter-clockwise seen from outside
    for f in faces:
        p = [v[k[0] - 1] for k in f]
        e1 = [p[1][m] - p[0][m] for m in range(3)]
        e2 = [p[2][m] - p[0][m] for m in range(3)]
        cr = (e1[1] * e2[2] - e1[2] * e2[1],
              e1[2] * e2[0] - e1[0] * e2[2],
              e1[0] * e2[1] - e1[1] * e2[0])
        nrm = vn[f[0][2] - 1]
        assert sum(cr[m] * nrm[m] for m in range(3)) > 0.0, "a face winds the wrong way"

    lines = ["# barrel.obj -- written by make_data.py",
             "# %d positions, %d texture coordinates, %d normals, %d triangles"
             % (len(v), len(vt), len(vn), len(faces))]
    def tidy(xs):  # no "-0.00000"
        return tuple(round(x, 5) + 0.0 for x in xs)
    lines += ["v %.5f %.5f %.5f" % tidy(p) for p in v]
    lines += ["vt %.5f %.5f" % tidy(t) for t in vt]
    lines += ["vn %.5f %.5f %.5f" % tidy(n) for n in vn]
    lines += ["f " + " ".join("%d/%d/%d" % c for c in f) for f in faces]
    path = os.path.join(HERE, "barrel.obj")
    with open(path, "w", newline="\n") as out:
        out.write("\n".join(lines) + "\n")
    return path, len(faces)


# ---------------------------------------------------------------- the BMP

W = H = 256


def hash2(ix, iy):
    """A repeatable pseudo-random number in [0, 1) for an integer lattice point."""
    h = (ix * 374761393 + iy * 668265263) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    return ((h ^ (h >> 16)) & 0xFFFF) / 65536.0


def value_noise(x, y):
    ix, iy = math.floor(x), math.floor(y)
    fx, fy = x - ix, y - iy
    fx, fy = fx * fx * (3 - 2 * fx), fy * fy * (3 - 2 * fy)
    a, b = hash2(ix, iy), hash2(ix + 1, iy)
    c, d = hash2(ix, iy + 1), hash2(ix + 1, iy + 1)
    return (a + (b - a) * fx) + ((c + (d - c) * fx) - (a + (b - a) * fx)) * fy


def clamp(x):
    return max(0, min(255, int(round(x))))


def in_arrow(px, py, x0, y0, dx, dy, length, shaft, head_len, head_w):
    """Is pixel (px, py) (y up) inside an arrow from (x0, y0) along unit (dx, dy)?"""
    rx, ry = px - x0, py - y0
    along = rx * dx + ry * dy
    across = abs(-rx * dy + ry * dx)
    if 0 <= along <= length - head_len and across <= shaft:
        return True
    if length - head_len <= along <= length:
        return across <= head_w * (length - along) / head_len
    return False


def make_bmp():
    staves = 8
    stave_w = W // staves
    # rows[y] is image row y counted from the BOTTOM (t = 0), as BMP stores them
    rows = []
    for y in range(H):
        t = (y + 0.5) / H
        row = bytearray()
        for x in range(W):
            s = (x + 0.5) / W
            k = x // stave_w
            tint = 0.85 + 0.3 * hash2(k, 7)              # each stave a little different
            # grain: wavy lines running along t (up the stave)
            g = value_noise(x / 6.0 + k * 13.1, y / 40.0) * 3.0
            grain = 0.5 + 0.5 * math.sin((x % stave_w) * 0.9 + g * 2.2)
            fine = value_noise(x / 2.0, y / 9.0)
            r = (150 + 45 * grain + 20 * fine) * tint
            gg = (95 + 30 * grain + 12 * fine) * tint
            b = (50 + 15 * grain) * tint
            # dark gaps between the staves
            if x % stave_w in (0, stave_w - 1):
                r, gg, b = r * 0.35, gg * 0.35, b * 0.35
            # iron hoops near the bottom and the top, with rivets
            for hc in (0.16, 0.84):
                if abs(t - hc) < 0.035:
                    shade = 0.75 + 0.25 * math.cos((t - hc) / 0.035 * math.pi / 2)
                    r, gg, b = 70 * shade, 72 * shade, 78 * shade
                    cx = (k + 0.5) * stave_w
                    if (x - cx) ** 2 + (y - hc * H) ** 2 < 9:
                        r, gg, b = 150, 150, 160
            # the gizmo on the front stave (s = .5 faces +Z): +s red, +t green
            ox, oy = 0.43 * W, 0.36 * H
            if in_arrow(x, y, ox, oy, 1, 0, 0.20 * W, 2.5, 10, 7):
                r, gg, b = 220, 30, 25
            if in_arrow(x, y, ox, oy, 0, 1, 0.34 * H, 2.5, 12, 8):
                r, gg, b = 30, 200, 40
            if (x - ox) ** 2 + (y - oy) ** 2 < 20:
                r, gg, b = 245, 245, 245
            row += bytes((clamp(b), clamp(gg), clamp(r)))   # BMP pixels are B, G, R
        while len(row) % 4:
            row.append(0)                                    # rows pad to 4 bytes
        rows.append(bytes(row))

    image = b"".join(rows)                                   # bottom row first
    header_size = 14 + 40
    file_header = struct.pack("<2sIHHI", b"BM", header_size + len(image), 0, 0, header_size)
    info_header = struct.pack("<IiiHHIIiiII", 40, W, H, 1, 24, 0, len(image),
                              2835, 2835, 0, 0)
    path = os.path.join(HERE, "barrel.bmp")
    with open(path, "wb") as out:
        out.write(file_header + info_header + image)
    return path


if __name__ == "__main__":
    obj, tris = make_obj()
    bmp = make_bmp()
    for p in (obj, bmp):
        print("wrote %s (%d bytes)" % (p, os.path.getsize(p)))
    print("%d triangles" % tris)
