#!/usr/bin/env python3
"""Make the bundled textures of data/textures/ (data/textures/README.md describes each).

Python 3 standard library only: the PNG files are written by hand (zlib + struct: signature,
IHDR, one IDAT of unfiltered rows, IEND; no gAMA / sRGB chunk, so 8-bit files read as sRGB and
16-bit files as linear values, libpng's defaults). Deterministic: the brick colours come from a
fixed-seed random.Random. Run from anywhere:  python3 scripts/make_textures.py [OUTDIR]
"""
import os
import random
import struct
import sys
import zlib


def write_png(path, width, height, channels, bits, rows):
    """rows: list of lists of integer samples (width * channels each), 8 or 16 bits."""
    color_type = {1: 0, 3: 2}[channels]
    fmt = ">%d%s" % (width * channels, "B" if bits == 8 else "H")
    raw = b"".join(b"\x00" + struct.pack(fmt, *row) for row in rows)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    ihdr = struct.pack(">IIBBBBB", width, height, bits, color_type, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def smoothstep(e0, e1, x):
    t = min(max((x - e0) / (e1 - e0), 0.0), 1.0)
    return t * t * (3 - 2 * t)


# Bricks: 256 x 256 px, 2 bricks of 128 x 64 px per row, 4 rows, odd rows shifted by 64 px, so the
# tile repeats; mortar joints 8 px wide (1/16 of a brick's width, shade::kMortar) centred on the
# cell borders. The same layout as the procedural "bricks" at scale (2, 2).
BRICK_W, BRICK_H, MORTAR = 128, 64, 8.0


def brick_cell(x, y):
    """Pixel centre (x + 1/2, y + 1/2): (row, column, distance to the cell's border in px)."""
    px, py = x + 0.5, y + 0.5
    row = int(py // BRICK_H)
    sx = px + (BRICK_W / 2 if row % 2 else 0)
    col = int(sx // BRICK_W) % (256 // BRICK_W)
    fx, fy = sx % BRICK_W, py % BRICK_H
    return row, col, min(fx, BRICK_W - fx, fy, BRICK_H - fy)


def bricks_color(size=256):
    rnd = random.Random(12)
    base = {(r, c): [rnd.uniform(0.85, 1.15) for _ in range(3)] for r in range(size // BRICK_H) for c in range(size // BRICK_W)}
    grain = random.Random(34)
    rows = []
    for y in range(size):
        row = []
        for x in range(size):
            r, c, d = brick_cell(x, y)
            if d < MORTAR / 2:
                rgb = (186, 180, 168)
            else:
                k, g = base[(r, c)], grain.uniform(-10, 10)
                rgb = (160 * k[0] + g, 72 * k[1] + g, 52 * k[2] + g)
            row += [max(0, min(255, int(round(v)))) for v in rgb]
        rows.append(row)
    return rows


def bricks_height(size=256):
    """0 in mortar, 1 on a brick farther than MORTAR/2 from the mortar, smoothstep between (16 bits)."""
    return [[int(round(65535 * smoothstep(MORTAR / 2, MORTAR, brick_cell(x, y)[2]))) for x in range(size)]
            for y in range(size)]


def test_pattern():
    """64 x 64 RGB: texel (x, y) = (4x, 4y, 255 on the odd squares of an 8 x 8-texel checker)."""
    return [sum(([4 * x, 4 * y, 255 * ((x // 8 + y // 8) % 2)] for x in range(64)), []) for y in range(64)]


def test_ramp16():
    """64 x 8 grey, 16 bits: texel (x, y) = 1024 x + 8 y."""
    return [[1024 * x + 8 * y for x in range(64)] for y in range(8)]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "textures")
    os.makedirs(out, exist_ok=True)
    write_png(os.path.join(out, "bricks_color.png"), 256, 256, 3, 8, bricks_color())
    write_png(os.path.join(out, "bricks_height.png"), 256, 256, 1, 16, bricks_height())
    write_png(os.path.join(out, "test_pattern.png"), 64, 64, 3, 8, test_pattern())
    write_png(os.path.join(out, "test_ramp16.png"), 64, 8, 1, 16, test_ramp16())
    print("wrote bricks_color.png, bricks_height.png, test_pattern.png, test_ramp16.png to", os.path.normpath(out))


if __name__ == "__main__":
    main()
