#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Regenerates the bundled OBJ/MTL files (run from scenes/). Kept so the meshes are
reproducible; the generated files are committed.

vase.obj      surface of revolution, quads, NO normals (the loader estimates them)
mushroom.obj  cap + stem with analytic normals (f v//vn) and two MTL materials
amphora.obj   surface of revolution with texture coordinates (f v/vt, the seam's vertices
              duplicated), no normals, and a material whose map_Kd is amphora.png: a painted
              band pattern, 96 x 48 texels (not a power of two: the general sampling path)
"""
import math
import struct
import zlib

def ring_point(r, y, phi):
    # same orientation as the built-in sphere: phi counter-clockwise seen from +y
    return (r * math.cos(phi), y, -r * math.sin(phi))

def fmt(v):
    return " ".join("%.6f" % c for c in v)

def vase():
    seg = 24
    prof = []  # (radius, y) from top to bottom
    rings = 12
    for i in range(rings):
        t = i / (rings - 1)
        y = 1.0 - 2.0 * t
        r = 0.45 + 0.28 * math.sin(math.pi * (0.15 + 0.95 * t)) - 0.12 * math.sin(3.0 * math.pi * t) * (1 - t)
        prof.append((r, y))
    lines = ["# vase: surface of revolution, 24 segments x 12 rings, quads, closed, no normals",
             "o vase"]
    for r, y in prof:
        for j in range(seg):
            lines.append("v " + fmt(ring_point(r, y, 2 * math.pi * j / seg)))
    top = len(prof) * seg + 1
    lines.append("v " + fmt((0.0, prof[0][1], 0.0)))
    lines.append("v " + fmt((0.0, prof[-1][1], 0.0)))
    bot = top + 1
    idx = lambda i, j: 1 + i * seg + (j % seg)
    for j in range(seg):
        lines.append("f %d %d %d" % (top, idx(0, j), idx(0, j + 1)))
    for i in range(len(prof) - 1):
        for j in range(seg):
            lines.append("f %d %d %d %d" % (idx(i, j), idx(i + 1, j), idx(i + 1, j + 1), idx(i, j + 1)))
    for j in range(seg):
        lines.append("f %d %d %d" % (bot, idx(len(prof) - 1, j + 1), idx(len(prof) - 1, j)))
    open("vase.obj", "w").write("\n".join(lines) + "\n")

def mushroom():
    seg = 20
    v, n, f = [], [], []
    def add(p, nn):
        v.append(p)
        l = math.sqrt(sum(c * c for c in nn))
        n.append(tuple(c / l for c in nn))
        return len(v)
    # cap: upper half of an ellipsoid a = 1.2 (x, z), b = 0.7 (y), on y = 0.2
    a, b, y0 = 1.2, 0.7, 0.2
    stacks = 7
    cap = []
    top = add((0.0, y0 + b, 0.0), (0, 1, 0))
    for i in range(1, stacks + 1):
        th = (math.pi / 2) * i / stacks
        row = []
        for j in range(seg):
            phi = 2 * math.pi * j / seg
            x, y, z = ring_point(a * math.sin(th), y0 + b * math.cos(th), phi)
            row.append(add((x, y, z), (x / a ** 2, (y - y0) / b ** 2, z / a ** 2)))
        cap.append(row)
    capf = []
    for j in range(seg):
        capf.append((top, cap[0][j], cap[0][(j + 1) % seg]))
    for i in range(stacks - 1):
        for j in range(seg):
            p, q = cap[i], cap[i + 1]
            capf.append((p[j], q[j], q[(j + 1) % seg]))
            capf.append((p[j], q[(j + 1) % seg], p[(j + 1) % seg]))
    # underside of the cap: a flat annulus facing −y, from the rim to the stem radius
    rs = 0.32
    rim = [add(ring_point(a, y0, 2 * math.pi * j / seg), (0, -1, 0)) for j in range(seg)]
    inner = [add(ring_point(rs, y0, 2 * math.pi * j / seg), (0, -1, 0)) for j in range(seg)]
    for j in range(seg):
        k = (j + 1) % seg
        capf.append((rim[j], inner[k], rim[k]))
        capf.append((rim[j], inner[j], inner[k]))
    # stem: a slightly tapered cylinder from y0 down to −1, with a bottom disc
    stemf = []
    levels = 4
    rows = []
    for i in range(levels + 1):
        t = i / levels
        y = y0 - (y0 + 1.0) * t
        r = rs + 0.08 * t
        rows.append([add(ring_point(r, y, 2 * math.pi * j / seg),
                         (math.cos(2 * math.pi * j / seg), 0.08 / (y0 + 1.0), -math.sin(2 * math.pi * j / seg)))
                     for j in range(seg)])
    for i in range(levels):
        for j in range(seg):
            p, q, k = rows[i], rows[i + 1], (j + 1) % seg
            stemf.append((p[j], q[j], q[k]))
            stemf.append((p[j], q[k], p[k]))
    rb = rs + 0.08
    base = [add(ring_point(rb, -1.0, 2 * math.pi * j / seg), (0, -1, 0)) for j in range(seg)]
    centre = add((0.0, -1.0, 0.0), (0, -1, 0))
    for j in range(seg):
        stemf.append((centre, base[(j + 1) % seg], base[j]))
    lines = ["# mushroom: cap and stem with per-vertex normals and two materials", "mtllib mushroom.mtl", "o mushroom"]
    lines += ["v " + fmt(p) for p in v]
    lines += ["vn " + fmt(p) for p in n]
    lines.append("usemtl cap")
    lines += ["f %d//%d %d//%d %d//%d" % (a_, a_, b_, b_, c_, c_) for a_, b_, c_ in capf]
    lines.append("usemtl stem")
    lines += ["f %d//%d %d//%d %d//%d" % (a_, a_, b_, b_, c_, c_) for a_, b_, c_ in stemf]
    open("mushroom.obj", "w").write("\n".join(lines) + "\n")
    open("mushroom.mtl", "w").write(
        "# Ka Kd Ks Ns map to ambient, diffuse, specular, n_shiny; Ke to emission\n"
        "newmtl cap\nKa 0.60 0.10 0.08\nKd 0.75 0.12 0.10\nKs 0.60 0.60 0.60\nKe 0 0 0\nNs 60\n\n"
        "newmtl stem\nKa 0.55 0.50 0.42\nKd 0.80 0.75 0.62\nKs 0.10 0.10 0.10\nKe 0.05 0.05 0.04\nNs 5\n")

def write_png(path, w, h, rgb):
    """rgb: h rows (top first) of w (r, g, b) byte triples; 8-bit RGB, no interlace."""
    raw = b"".join(b"\x00" + bytes(c for px in row for c in px) for row in rgb)
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    open(path, "wb").write(png)

def amphora():
    seg, rings = 32, 16
    prof = []  # (radius, y) from top to bottom
    for i in range(rings):
        t = i / (rings - 1)
        y = 1.0 - 2.0 * t
        r = 0.28 + 0.42 * math.sin(math.pi * (0.1 + 0.85 * t)) ** 1.5 - 0.1 * math.sin(2.0 * math.pi * t) * (1 - t)
        prof.append((r, y))
    lines = ["# amphora: surface of revolution, 32 segments x 16 rings, texture coordinates, no normals",
             "mtllib amphora.mtl", "o amphora"]
    for r, y in prof:
        for j in range(seg + 1):  # column seg repeats column 0 with u = 1: the seam
            lines.append("v " + fmt(ring_point(r, y, 2 * math.pi * (j % seg) / seg)))
    for i in range(rings):
        for j in range(seg + 1):
            lines.append("vt %.6f %.6f" % (j / seg, 1.0 - i / (rings - 1)))
    lines.append("usemtl painted")
    cols = seg + 1
    for i in range(rings - 1):
        for j in range(seg):
            a, b = i * cols + j + 1, i * cols + j + 2
            c, d = (i + 1) * cols + j + 2, (i + 1) * cols + j + 1
            lines.append("f %d/%d %d/%d %d/%d %d/%d" % (a, a, d, d, c, c, b, b))
    open("amphora.obj", "w").write("\n".join(lines) + "\n")
    open("amphora.mtl", "w").write(
        "# the texture modulates the lit colour (Kd 1: the texel's own colour under white light)\n"
        "newmtl painted\nKa 0.9 0.9 0.9\nKd 1 1 1\nKs 0.35 0.35 0.3\nNs 30\nmap_Kd amphora.png\n")
    w, h = 96, 48
    terracotta, black, cream = (196, 98, 52), (28, 20, 18), (232, 210, 170)
    img = []
    for yy in range(h):  # row 0 is the image's top (v = 1, the amphora's rim)
        row = []
        for xx in range(w):
            c = terracotta
            if 10 <= yy < 13 or 35 <= yy < 38:
                c = black
            elif 14 <= yy < 34:  # a band of meanders and figures
                wave = 24 + 7 * math.sin(2 * math.pi * xx / 24)
                c = black if abs(yy - wave) < 2.2 or (xx % 24 < 3 and 16 <= yy < 32) else cream
            elif yy < 8 and (xx // 4 + yy // 4) % 2 == 0:
                c = black
            row.append(c)
        img.append(row)
    write_png("amphora.png", w, h, img)

vase()
mushroom()
amphora()
