#!/usr/bin/env bash
# make-docs-pictures.sh — the pictures of docs/plots.md and docs/mesh-tools.md, made by
# scan-plot from generated inputs (never drawn by hand). Called by scripts/make-docs.
#
# Usage: testdata/scan-plot/make-docs-pictures.sh [OUTDIR] [--screenshots] [--big]
#   OUTDIR         default docs/img
#   --screenshots  also PNG screenshots of every SVG by headless Chromium (Debian chromium)
#   --big          also the 1M-triangle shaded view (generates a 50 MB PLY in a temp dir)
# Env: SCANPATH_BIN (default build/release), SCANPATH_SHARED (default ../shared, for the real
#      scans' pictures when present).
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SCANPATH_BIN:-$root/build/release}
out=$root/docs/img
shots=0; big=0
for a in "$@"; do
    case "$a" in
        --screenshots) shots=1 ;;
        --big) big=1 ;;
        *) out=$a ;;
    esac
done
mkdir -p "$out"
out=$(cd "$out" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3 "$root/testdata/scan-plot/make-sample.py" "$tmp/sample" 12 60
s=$tmp/sample
plot=$bin/scan-plot
"$plot" "$s/paths.txt" --title "Sample scan: paths and detected features" -o "$out/top-paths.svg"
"$plot" "$s/paths.txt" --mesh "$s/mesh.ply" --title "Sample scan: paths, features and mesh" \
    -o "$out/top-mesh.svg"
"$plot" "$s/paths.txt" --view profile --paths 2:3 --raw "$s/raw.txt" \
    --title "Sample scan: profiles of paths 2-3 with valuations" -o "$out/profile.svg"
"$plot" "$s/mesh.ply" --title "Sample mesh: height colour x Lambert shading" -o "$out/shaded.svg"
"$plot" "$s/mesh.ply" --shading lambert --max-triangles 0 --cell 3 \
    --title "Sample mesh: Lambert shading, rasterised" -o "$out/shaded-raster.svg"
shared=${SCANPATH_SHARED:-$root/../shared}
bunny=$shared/testdata-real/stanford_bun045
if [ -f "$bunny/stanford_bun045.ref.off" ]; then
    "$plot" "$bunny/stanford_bun045.ref.off" --units m --shading both \
        --title "stanford_bun045 reference mesh (77215 triangles)" -o "$out/shaded-bunny.svg"
    if [ -x "$bin/scanpath-split" ]; then
        "$bin/scanpath-split" "$bunny/stanford_bun045.xyz" --units m -o "$tmp/bunny.paths" 2> /dev/null
        "$plot" "$tmp/bunny.paths" --title "stanford_bun045: scanpath-split paths" \
            -o "$out/top-bunny-paths.svg"
    fi
fi
if [ "$big" = 1 ]; then
    python3 - "$tmp/g1m.ply" <<'PY'
import math, sys
n = 708
with open(sys.argv[1], 'w') as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
            "property double z\nelement face %d\nproperty list uchar int vertex_indices\n"
            "end_header\n" % (n * n, 2 * (n - 1) ** 2))
    h = 80.0 / (n - 1)
    f.write("".join("%r %r %r\n" % (i * h, j * h, 5 * math.sin(i * h / 7) * math.cos(j * h / 9)
                    + (3 if i * h > 40 else 0)) for j in range(n) for i in range(n)))
    f.write("".join("3 %d %d %d\n3 %d %d %d\n" % (a, a + 1, a + n + 1, a, a + n + 1, a + n)
                    for a in (j * n + i for j in range(n - 1) for i in range(n - 1))))
PY
    /usr/bin/time -f 'scan-plot 1M triangles: %e s, %M KB' "$plot" "$tmp/g1m.ply" \
        --title "1M triangles, rasterised into 2 px cells" -o "$out/shaded-1m.svg"
fi
for f in "$out"/*.svg; do
    xmllint --noout "$f"
done
if [ "$shots" = 1 ]; then
    browser=$(command -v chromium || command -v chromium-browser || true)
    [ -n "$browser" ] || { echo "make-docs-pictures: chromium not installed" >&2; exit 1; }
    for f in "$out"/*.svg; do
        # Window = the SVG's own size (width/height attributes).
        w=$(grep -o -m1 '<svg [^>]*' "$f" | sed -n 's/.* width="\([0-9.]*\)".*/\1/p')
        h=$(grep -o -m1 '<svg [^>]*' "$f" | sed -n 's/.* height="\([0-9.]*\)".*/\1/p')
        w=${w%.*}; h=${h%.*}
        timeout 120 "$browser" --headless --no-sandbox --disable-gpu --hide-scrollbars \
            --screenshot="${f%.svg}.png" --window-size="${w:-900},${h:-700}" "file://$f" \
            > /dev/null 2>&1
    done
fi
ls -la "$out"
