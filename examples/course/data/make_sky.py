#!/usr/bin/env python3
"""make_sky.py -- writes the six room images for ../skybox-room.glib (standard library only).

    python3 make_sky.py          # writes sky-px.bmp ... sky-nz.bmp next to this script

Each is a 64 x 64 uncompressed 24-bit BMP, first pixel row the bottom of the
image (t = 0), as glman reads a BMP.  The four walls share one layout so
that "up" is plain to see: a light sky colour over the top two thirds, a
dark band (the ground line) below it, and a floor-coloured strip at the
bottom; each wall has its own sky colour:

    sky-px.bmp  +x  red         sky-nx.bmp  -x  cyan
    sky-pz.bmp  +z  yellow      sky-nz.bmp  -z  blue
    sky-py.bmp  +y  pale sky with a white sun in the middle (the ceiling)
    sky-ny.bmp  -y  a grey checkerboard, 8 x 8 squares (the floor)

A two-texel white frame marks every image's edges, so the seams of the
room (and of the cube map the teapot reflects) show where the faces meet.
"""

import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))
N = 64

WALLS = {"px": (230, 70, 60), "nx": (60, 210, 220), "pz": (235, 215, 60), "nz": (70, 100, 230)}


def wall(colour):
    def texel(x, y):
        if y < N // 6:
            return (90, 85, 80)                      # the floor strip
        if y < N // 3:
            return tuple(c // 3 for c in colour)     # the ground line
        lift = (y - N // 3) / (N - N // 3)           # lighter toward the top
        return tuple(int(c + (255 - c) * 0.5 * lift) for c in colour)
    return texel


def ceiling(x, y):
    if (x - N / 2 + 0.5) ** 2 + (y - N / 2 + 0.5) ** 2 < 64:
        return (255, 255, 250)
    return (170, 200, 240)


def floor(x, y):
    return (200, 200, 200) if (x // 8 + y // 8) % 2 else (70, 70, 70)


def write_bmp(path, texel):
    rows = []
    for y in range(N):                               # bottom row first
        row = bytearray()
        for x in range(N):
            edge = min(x, y, N - 1 - x, N - 1 - y) < 2
            r, g, b = (255, 255, 255) if edge else texel(x, y)
            row += bytes((b, g, r))                  # BMP pixels are B, G, R
        rows.append(bytes(row))                      # 64 * 3 bytes: no padding
    image = b"".join(rows)
    header_size = 14 + 40
    file_header = struct.pack("<2sIHHI", b"BM", header_size + len(image), 0, 0, header_size)
    info_header = struct.pack("<IiiHHIIiiII", 40, N, N, 1, 24, 0, len(image), 2835, 2835, 0, 0)
    with open(path, "wb") as out:
        out.write(file_header + info_header + image)


if __name__ == "__main__":
    faces = {name: wall(c) for name, c in WALLS.items()}
    faces.update(py=ceiling, ny=floor)
    for name, texel in faces.items():
        path = os.path.join(HERE, "sky-%s.bmp" % name)
        write_bmp(path, texel)
        print("wrote %s (%d bytes)" % (path, os.path.getsize(path)))
