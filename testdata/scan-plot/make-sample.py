#!/usr/bin/env python3
"""make-sample.py: a small synthetic scan for scan-plot's golden tests and the docs pictures.

A block with a roof ridge (upper bend at x = 20), a groove (lower bends) and a plate (z <= 0,
the ∞-region) scanned by raster paths along x. Writes, in OUTDIR:
  raw.txt      path stream x y z inf, with deterministic noise (the "before filter" stream)
  paths.txt    path stream x y z inf feature value av cv uv nv (a bend-detect-like output)
  mesh.ply     our PLY mesh stream: the paths' points triangulated between neighbouring
               paths, path / ∞ / feature edges tagged
Usage: make-sample.py OUTDIR [NPATHS] [NPOINTS]
Deterministic: the noise is a fixed hash of the indices (no RNG state).
"""
import math, os, sys

out = sys.argv[1]
npaths = int(sys.argv[2]) if len(sys.argv) > 2 else 12
npts = int(sys.argv[3]) if len(sys.argv) > 3 else 60
os.makedirs(out, exist_ok=True)
X0, X1, Y0, Y1 = 0.0, 50.0, 0.0, 30.0

def height(x, y):
    if x < 4 or x > 46:
        return -1.0                    # plate (∞)
    z = 8.0 - 0.35 * abs(x - 20.0)     # roof, ridge at x = 20
    if 30 <= x <= 34:                  # groove
        z -= 2.0
    return z + 0.02 * y

def noise(i, j):
    h = (i * 73856093 ^ j * 19349663) & 0xffffff
    return (h / 0xffffff - 0.5) * 0.06

def fmt(v):
    s = repr(round(v, 6))
    return s[:-2] if s.endswith('.0') else s

def fbig(a):  # F_bigangle, degrees
    a = abs(a)
    return 0.0 if a <= 10 else (a - 10) / 55 if a < 65 else 1.0

def oplus(r, s):
    return r + s - r * s

rows = []  # per path: list of (x, y, z, inf)
for j in range(npaths):
    y = Y0 + (Y1 - Y0) * j / max(1, npaths - 1)
    pts = []
    for i in range(npts):
        x = X0 + (X1 - X0) * i / (npts - 1)
        if j % 2:
            x = X1 - (x - X0)          # zig-zag order
        z = height(x, y)
        pts.append((x, y, z, 1 if z <= -0.5 else 0))
    rows.append(pts)

def header(cols):
    return ("# scanpath-paths v1\n# columns: " + cols + "\n"
            "# stats: units=mm phi=0.85 z_plate=-0.5\n# history: make-sample.py\n")

with open(os.path.join(out, "raw.txt"), "w") as f:
    f.write(header("x y z inf"))
    for j, pts in enumerate(rows):
        f.write("> path=%d\n" % j)
        for i, (x, y, z, inf) in enumerate(pts):
            f.write("%s %s %s %d\n" % (fmt(x), fmt(y), fmt(z + (0 if inf else noise(i, j))), inf))

features = {}
with open(os.path.join(out, "paths.txt"), "w") as f:
    f.write(header("x y z inf feature value av cv uv nv"))
    for j, pts in enumerate(rows):
        f.write("> path=%d\n" % j)
        n = len(pts)
        w = [0.0]
        for i in range(1, n):
            w.append(w[-1] + math.hypot(pts[i][0] - pts[i-1][0], pts[i][1] - pts[i-1][1]))
        ang = [0.0] * n
        for i in range(1, n - 1):
            a1 = math.atan2(pts[i][2] - pts[i-1][2], w[i] - w[i-1])
            a2 = math.atan2(pts[i+1][2] - pts[i][2], w[i+1] - w[i])
            ang[i] = math.degrees(a1 - a2)      # > 0: upper (convex) bend
        av = [min(0.9, fbig(a)) for a in ang]
        cv = [min(0.8, fbig(max(abs(ang[k]) for k in range(max(0, i-1), min(n, i+2)))) * 0.8)
              for i in range(n)]
        uv = [min(0.8, abs(a) / 90) for a in ang]
        v = [oplus(oplus(av[i], cv[i]), uv[i]) for i in range(n)]
        nv = []
        for i in range(n):
            s = 0.0
            for k in range(n):
                if k != i and (ang[k] > 0) == (ang[i] > 0):
                    s = oplus(s, v[k] * 0.63 * math.exp(-0.231 * (w[k] - w[i]) ** 2))
            nv.append(oplus(v[i], s))
        feat = [0] * n
        for i in range(1, n - 1):
            if nv[i] >= 0.5 and abs(ang[i]) >= max(abs(ang[i-1]), abs(ang[i+1])) and abs(ang[i]) > 5:
                feat[i] = 1 if ang[i] > 0 else -1
                features[(j, i)] = feat[i]
        for i, (x, y, z, inf) in enumerate(pts):
            val = nv[i] if feat[i] else 0
            f.write("%s %s %s %d %d %s %s %s %s %s\n" % (fmt(x), fmt(y), fmt(z), inf, feat[i],
                    fmt(val), fmt(av[i]), fmt(cv[i]), fmt(uv[i]), fmt(nv[i])))

# Mesh: vertices in path order; triangulate the strip between path j and j+1 (both in
# increasing x after undoing the zig-zag), ccw from +z.
verts, index = [], {}
for j, pts in enumerate(rows):
    for i, p in enumerate(pts):
        index[(j, i)] = len(verts)
        verts.append((p, features.get((j, i), 0)))
def by_x(j):
    ids = list(range(npts))
    return ids if j % 2 == 0 else ids[::-1]
faces, edges = [], []
for j in range(npaths - 1):
    a, b = by_x(j), by_x(j + 1)
    for k in range(npts - 1):
        p0, p1 = index[(j, a[k])], index[(j, a[k + 1])]
        q0, q1 = index[(j + 1, b[k])], index[(j + 1, b[k + 1])]
        faces.append((p0, p1, q1))
        faces.append((p0, q1, q0))
for j in range(npaths):
    for i in range(npts - 1):
        u, v = index[(j, i)], index[(j, i + 1)]
        inf = verts[u][0][3] or verts[v][0][3]
        edges.append((u, v, 2 if inf else 1))
# Feature edges: connect feature points of the same kind on neighbouring paths (nearest x).
for j in range(npaths - 1):
    for (jj, i), k in sorted(features.items()):
        if jj != j:
            continue
        x = rows[j][i][0]
        best = None
        for (j2, i2), k2 in sorted(features.items()):
            if j2 == j + 1 and k2 == k and abs(rows[j2][i2][0] - x) < 2:
                best = (j2, i2)
        if best:
            edges.append((index[(j, i)], index[best], 3))
with open(os.path.join(out, "mesh.ply"), "w") as f:
    f.write("ply\nformat ascii 1.0\ncomment scanpath-mesh v1\ncomment stats: units=mm\n")
    f.write("element vertex %d\nproperty double x\nproperty double y\nproperty double z\n"
            "property uchar inf\nproperty char feature\nproperty double value\n"
            "property uchar steiner\n" % len(verts))
    f.write("element face %d\nproperty list uchar int vertex_indices\n" % len(faces))
    f.write("element edge %d\nproperty int vertex1\nproperty int vertex2\nproperty uchar kind\n"
            % len(edges))
    f.write("end_header\n")
    for (x, y, z, inf), k in verts:
        f.write("%s %s %s %d %d 0 0\n" % (fmt(x), fmt(y), fmt(z), inf, k))
    for a, b, c in faces:
        f.write("3 %d %d %d\n" % (a, b, c))
    for a, b, k in edges:
        f.write("%d %d %d\n" % (a, b, k))
