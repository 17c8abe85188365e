#!/usr/bin/env bash
# make-docs-pictures.sh — the pictures of the scanner scenes (docs/scan-scenes.md), made by
# scan-plot from generated scans (never drawn by hand).
#
# Usage: testdata/scan-generate/make-docs-pictures.sh [OUTDIR]     (default docs/img)
# Env: SCANPATH_BIN (default build/release). PNG copies when rsvg-convert is installed.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SCANPATH_BIN:-$root/build/release}
out=${1:-$root/docs/img}
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The scan in the scanner's view: azimuth and elevation as arc length at the scene's distance
# (right of the scanner to the right), one path per true segment, so sweeps, occlusion gaps,
# dropouts and mixed pixels (one-point segments) show.
scanner_view() { # PREFIX POINTS OUT
    python3 - "$1" "$2" "$3" <<'EOF'
import math, sys
prefix, points, out = sys.argv[1:4]
hdr = dict(t.split("=", 1) for t in open(prefix + ".truth").readline().split() if "=" in t)
dist = float(hdr["distance"])
v = [float(x) for x in next(l for l in open(prefix + ".scene") if l.startswith("scanner")).split()[2:]]
o, f, l, u = v[0:3], v[3:6], v[6:9], v[9:12]
seg = [l.split()[0] for l in open(prefix + ".returns") if not l.startswith("#")]
with open(out, "w") as w:
    w.write("# scanpath-paths v1 units=mm\n# columns: x y z\n")
    prev = None
    for line, s in zip(open(points), seg):
        p = [float(x) for x in line.split()]
        r = [p[i] - o[i] for i in range(3)]
        x, y, z = (sum(r[i] * e[i] for i in range(3)) for e in (f, l, u))
        if s != prev:
            w.write(f"> segment={s}\n")
            prev = s
        w.write(f"{-math.atan2(y, x) * dist!r} {math.atan2(z, math.hypot(x, y)) * dist!r} "
                f"{-math.sqrt(x * x + y * y + z * z)!r}\n")
EOF
}

"$bin/scan-generate" --scene tls-plane-box --points 3000 --dropout 0.01 --seed 1 \
    -o "$tmp/pb.xyz" --truth "$tmp/pb" -q
scanner_view "$tmp/pb" "$tmp/pb.xyz" "$tmp/pb-view.txt"
"$bin/scan-plot" "$tmp/pb-view.txt" -o "$out/tls-plane-box-view.svg" \
    --title "tls-plane-box, 3000 points at 7 m: scanner's view, one colour per true segment"

"$bin/scan-generate" --scene tls-sphere --points 3000 --seed 1 -o "$tmp/sp.xyz" -q
"$bin/scanpath-split" "$tmp/sp.xyz" -o "$tmp/sp.paths" -q
"$bin/scan-plot" "$tmp/sp.paths" -o "$out/tls-sphere-split-xy.svg" \
    --title "tls-sphere at 7 m in world x-y: scanpath-split defaults"

if command -v rsvg-convert > /dev/null; then
    for s in tls-plane-box-view tls-sphere-split-xy; do
        rsvg-convert -w 1000 "$out/$s.svg" -o "$out/$s.png"
    done
fi
