#!/usr/bin/env python3
"""Writes scenes/textures/foliage.png: a 128 x 128 RGBA foliage card (a stem
with leaflets as ellipses), alpha 1 inside a leaf and 0 outside with a
one-texel soft edge, for the alpha-test and alpha-to-coverage cards of
scenes/transparency.json. Standard library only (zlib, struct)."""
import math, struct, sys, zlib

N = 128

def leaf_alpha(x, y):
    u, v = (x + 0.5) / N, (y + 0.5) / N  # v = 0 at the top
    a = 0.0
    if abs(u - 0.5) < 0.012 and v > 0.06:  # the stem
        a = 1.0
    for k in range(9):  # leaflets, alternating sides, larger toward the top
        cy = 0.14 + k * 0.095
        size = 0.06 + 0.012 * (8 - k)
        side = -1 if k % 2 else 1
        cx = 0.5 + side * size * 0.95
        ang = side * 0.6
        dx, dy = u - cx, v - cy
        rx = dx * math.cos(ang) + dy * math.sin(ang)
        ry = -dx * math.sin(ang) + dy * math.cos(ang)
        d = (rx / size) ** 2 + (ry / (size * 0.38)) ** 2
        a = max(a, min(1.0, max(0.0, (1.0 - d) * 6.0)))
    return a

rows = []
for y in range(N):
    row = bytearray([0])  # filter: none
    for x in range(N):
        a = leaf_alpha(x, y)
        g = 110 + int(60 * ((x * 7 + y * 3) % 13) / 13)
        row += bytes([40, g, 30, int(round(a * 255))])
    rows.append(bytes(row))
raw = b"".join(rows)

def chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", N, N, 8, 6, 0, 0, 0)) + \
      chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
out = sys.argv[1] if len(sys.argv) > 1 else "scenes/textures/foliage.png"
open(out, "wb").write(png)
print(out, len(png), "bytes")
