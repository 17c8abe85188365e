#!/usr/bin/env python3
"""Writes the small files of the hostile corpus (testdata/bad/*). The big cases (10^6
identical points, a 1 GiB line, a path crossing itself 10^4 times, a UTM-like offset) are
made by tests/cli/hostile.sh at run time. Run from anywhere; writes next to this script."""
import os
import random

here = os.path.dirname(os.path.abspath(__file__))


def put(name, text, mode="w"):
    with open(os.path.join(here, name), mode) as f:
        f.write(text)


PLY_HEAD = ("ply\nformat ascii 1.0\ncomment scanpath-mesh v1\n"
            "element vertex {nv}\nproperty double x\nproperty double y\nproperty double z\n"
            "element face {nf}\nproperty list uchar int vertex_indices\nend_header\n")
FOREIGN_HEAD = PLY_HEAD.replace("comment scanpath-mesh v1\n", "")


def ply(verts, faces, head=PLY_HEAD, nv=None, nf=None):
    s = head.format(nv=len(verts) if nv is None else nv, nf=len(faces) if nf is None else nf)
    s += "".join("%r %r %r\n" % v for v in verts)
    s += "".join("3 %d %d %d\n" % f for f in faces)
    return s


square = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, 0.0), (0.0, 1.0, 0.0)]
good_faces = [(0, 1, 2), (0, 2, 3)]

# PLY meshes
put("ply-huge-count.ply", ply(square, good_faces, nv=10**12))
put("ply-negative-count.ply", ply(square, good_faces, nv=-4))
put("ply-face-count-huge.ply", ply(square, good_faces, nf=2**63))
bin_head = ("ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n").encode()
put("ply-binary.ply", bin_head + bytes(range(36)), "wb")
put("ply-face-out-of-range.ply", ply(square, [(0, 1, 7)]))
put("ply-face-negative-index.ply", ply(square, [(0, -1, 2)]))
put("ply-face-repeated-index.ply", ply(square, [(0, 1, 1), (0, 2, 3)]))
put("ply-face-quad.ply", FOREIGN_HEAD.format(nv=4, nf=1) +
    "".join("%r %r %r\n" % v for v in square) + "4 0 1 2 3\n")
put("ply-face-list-255.ply", FOREIGN_HEAD.format(nv=4, nf=1) +
    "".join("%r %r %r\n" % v for v in square) + "255 0 1 2\n")
# three triangles on one edge (0-1): non-manifold
put("ply-nonmanifold.ply", ply(square + [(0.5, -1.0, 0.0), (0.5, 0.5, 1.0)],
                               [(0, 1, 2), (0, 4, 1), (0, 1, 5)]))
# two triangles on edge 0-2 with the same direction of it: inconsistent orientation
put("ply-inconsistent-orientation.ply", ply(square, [(0, 1, 2), (0, 2, 3)][:1] + [(0, 3, 2)]))
put("ply-duplicate-face.ply", ply(square, [(0, 1, 2), (0, 1, 2), (0, 2, 3)]))
put("ply-nan-vertex.ply", ply(square, good_faces).replace("1.0 1.0 0.0", "nan 1.0 0.0"))
put("ply-inf-vertex.ply", ply(square, good_faces).replace("1.0 1.0 0.0", "1.0 inf 0.0"))
full = ply(square, good_faces)
put("ply-cut-at-line.ply", full[: full.rindex("3 0 2 3")])
put("ply-cut-mid-number.ply", ply(square, [(0, 1, 2), (0, 2, 31)])[:-2])
put("ply-cut-in-header.ply", full[: full.index("element face")])
put("ply-empty.ply", "")
put("ply-no-faces.ply", ply(square, []))
put("ply-bad-header-line.ply", full.replace("end_header", "what_is_this\nend_header"))
put("ply-version-9.ply", full.replace("scanpath-mesh v1", "scanpath-mesh v9"))

# raw points
pts = "".join("%r %r %r\n" % (i * 0.2, (i // 50) * 0.5, 1.0) for i in range(500))
put("points-1e308.xyz", "1e308 0 0\n-1e308 1 0\n1e308 1e308 1\n")
put("points-subnormal.xyz", "".join("%r %r %r\n" % (i * 5e-324, j * 5e-324, 0.0)
                                    for j in range(20) for i in range(20)))
put("points-negative-zero.xyz", "".join("-0 %r -0\n-0.0 %r 0\n" % (i * 0.5, i * 0.5 + 0.25)
                                        for i in range(40)))
put("points-17-digits.xyz", "".join("%.17g %.17g %.17g\n" % (i * 0.1 + 1e-9, (i // 30) * 0.3,
                                                             0.1 * (i % 7)) for i in range(600)))
lines = pts.splitlines(True)
put("points-nan-middle.xyz", "".join(lines[:250]) + "1 nan 2\n" + "".join(lines[250:]))
put("points-inf-middle.xyz", "".join(lines[:250]) + "1 2 -inf\n" + "".join(lines[250:]))
put("points-too-few-columns.xyz", "".join(lines[:100]) + "1 2\n" + "".join(lines[100:]))
put("points-cut-mid-number.xyz", pts[:-3])
put("points-one.xyz", "1 2 3\n")
put("points-collinear.xyz", "".join("%r %r %r\n" % (i * 0.1, i * 0.2, 1.0) for i in range(2000)))
put("points-vertical-line.xyz", "".join("5 5 %r\n" % (i * 0.01) for i in range(2000)))
put("points-huge-values.xyz", "1e200 0 0\n0 1e200 0\n")
rnd = random.Random(16)
put("garbage.bin", bytes(rnd.randrange(256) for _ in range(4096)), "wb")
put("garbage-text.txt", "".join(chr(rnd.randrange(32, 127)) for _ in range(3000)) + "\n")

# path streams
HEAD = "# scanpath-paths v1 end-line\n# columns: x y z\n"
OLD = "# scanpath-paths v1\n# columns: x y z\n"


def paths(ps, head=HEAD, end=True):
    s = head
    n = 0
    for k, p in enumerate(ps):
        s += "> path=%d\n" % k
        s += "".join("%r %r %r\n" % q for q in p)
        n += len(p)
    if end:
        s += "# end: paths=%d points=%d\n" % (len(ps), n)
    return s


grid = [[(i * 0.5, j * 0.7, 0.1 * ((i + j) % 3)) for i in range(30)] for j in range(20)]
put("paths-ok.txt", paths(grid))
put("paths-old-no-end-line.txt", paths(grid, OLD, end=False))
full = paths(grid)
put("paths-cut-at-line.txt", full[: full.index("> path=10")])
put("paths-cut-mid-number.txt", full[: full.index("> path=10") - 3])
put("paths-end-count-wrong.txt", full.replace("points=600", "points=601"))
put("paths-end-malformed.txt", full.replace("points=600", "points=lots"))
put("paths-data-after-end.txt", full + "> path=99\n1 2 3\n")
put("paths-two-end-lines.txt", full + "# end: paths=20 points=600\n")
put("paths-wrong-version.txt", full.replace("paths v1", "paths v9"))
put("paths-wrong-kind.txt", full.replace("scanpath-paths v1", "scanpath-mesh v1"))
put("paths-malformed-header.txt", full.replace("scanpath-paths v1", "scanpath-paths vX"))
put("paths-no-xyz-columns.txt", full.replace("columns: x y z", "columns: a b c"))
put("paths-undeclared-column.txt", full.replace("0.5 0.7 0.1\n", "0.5 0.7 0.1 4\n", 1))
put("paths-missing-column.txt", full.replace("0.5 0.7 0.1\n", "0.5 0.7\n", 1))
feat = "# scanpath-paths v1 end-line\n# columns: x y z feature\n> path=0\n"
feat += "".join("%r 0 0 %d\n" % (i * 0.5, 2 if i == 7 else 0) for i in range(20))
put("paths-bad-feature.txt", feat + "# end: paths=1 points=20\n")
put("paths-bad-stat.txt", full.replace("# columns: x y z\n", "# columns: x y z\n# stats: phi\n"))
put("paths-nan.txt", full.replace("0.5 0.7 0.1\n", "nan 0.7 0.1\n", 1))
put("paths-one-point-each.txt", paths([[(i * 1.0, j * 1.0, 0.0)] for i in range(10)
                                       for j in range(10)]))
put("paths-empty-segments.txt", HEAD + "> path=0\n> path=1\n> path=2\n# end: paths=3 points=0\n")
put("paths-header-only.txt", HEAD + "# end: paths=0 points=0\n")
put("paths-duplicate-points.txt", paths([[(1.0, 1.0, 1.0)] * 50, [(1.0, 1.0, 1.0)] * 50]))
put("paths-collinear.txt", paths([[(i * 0.1, 2 * i * 0.1 + k, 0.0) for i in range(50)]
                                  for k in range(3)]))
put("paths-crossing-duplicates.txt",
    paths([[(i * 0.1, 0.0, 0.0) for i in range(40)], [(2.0, -2 + i * 0.1, 1.0) for i in range(40)],
           [(i * 0.1, 0.0, 0.5) for i in range(40)]]))
put("paths-tiny-coordinates.txt", paths([[(i * 1e-300, j * 1e-300, 0.0) for i in range(20)]
                                         for j in range(5)]))
put("paths-huge-coordinates.txt", paths([[(i * 1e90, j * 1e90, 1e90) for i in range(20)]
                                         for j in range(5)]))
