#!/usr/bin/env python3
"""Write the small hand-made mesh streams used by the feature-graph and trim-boundary golden
cases: a raster of paths along x (rows y = 0..ny-1, x = 0..nx-1, spacing 1) triangulated cell by
cell along the diagonal (i, j)-(i+1, j+1), as path-triangulate would for a square raster.
Run from the repository root: python3 testdata/feature-graph/make-inputs.py"""
import os


def num(v):
    r = repr(float(v))
    return r[:-2] if r.endswith(".0") else r


def grid_ply(nx, ny, height, feature=lambda x, y: 0, inf=lambda x, y: False, stats="phi=1"):
    vid = lambda i, j: j * nx + i
    verts, faces, edges = [], [], []
    for j in range(ny):
        for i in range(nx):
            verts.append((i, j, height(i, j), 1 if inf(i, j) else 0, feature(i, j)))
    for j in range(ny - 1):
        for i in range(nx - 1):
            a, b, c, d = vid(i, j), vid(i + 1, j), vid(i + 1, j + 1), vid(i, j + 1)
            for f in ((a, b, c), (a, c, d)):
                k = f.index(min(f))
                faces.append(f[k:] + f[:k])
    for j in range(ny):
        for i in range(nx - 1):
            a, b = vid(i, j), vid(i + 1, j)
            kind = 2 if verts[a][3] or verts[b][3] else 1
            edges.append((a, b, kind))
    faces.sort()
    out = ["ply", "format ascii 1.0", "comment scanpath-mesh v1", "comment stats: units=mm " + stats,
           "comment history: make-inputs.py",
           "element vertex %d" % len(verts), "property double x", "property double y",
           "property double z", "property uchar inf", "property char feature",
           "property double value", "property uchar steiner",
           "element face %d" % len(faces), "property list uchar int vertex_indices",
           "element edge %d" % len(edges), "property int vertex1", "property int vertex2",
           "property uchar kind", "end_header"]
    for (x, y, z, f_inf, feat) in verts:
        out.append("%s %s %s %d %d %s 0" % (num(x), num(y), num(z), f_inf, feat,
                                            "0.9" if feat else "0"))
    for f in faces:
        out.append("3 %d %d %d" % f)
    for e in edges:
        out.append("%d %d %d" % e)
    return "\n".join(out) + "\n"


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as fh:
        fh.write(text)


# A ridge along the anti-diagonal x + y = 6: its feature edges cross the grid's diagonals.
ridge = lambda x, y: 2 - 0.5 * abs(x + y - 6)
ridge_feat = lambda x, y: 1 if x + y == 6 else 0
write("testdata/feature-graph/oblique-ridge/input.txt", grid_ply(9, 7, ridge, ridge_feat))

# The same ridge rising from flat ground, plus a stray upper feature point on the flat at (2, 2)
# two spacings from the ridge: the crease test keeps it out of the graph.
tent = lambda x, y: max(0.0, 2 - 1.0 * abs(x + y - 6))
stray = lambda x, y: 1 if (x + y == 6 or (x, y) == (2, 2)) else 0
text = grid_ply(9, 7, tent, stray)
write("testdata/feature-graph/stray-point/input.txt", text)
write("testdata/feature-graph/stray-point-no-crease-test/input.txt", text)

# A hole to the plate: points with 3 <= x <= 5 on rows 2..4 are ∞-points.
hole = lambda x, y: 3 <= x <= 5 and 2 <= y <= 4
text = grid_ply(9, 7, lambda x, y: 0.0 if hole(x, y) else 1.0, inf=hole)
for case in ("inf-hole", "inf-hole-no-fill", "inf-hole-off", "usage-no-inf"):
    write("testdata/trim-boundary/%s/input.txt" % case, text)
