# bench.d/viz.sh — mesh-info, mesh-compare and scan-plot on a 1M-triangle mesh.
# Sourced/run by scripts/bench with SCANPATH_BIN (tools) and BENCH_DIR (scratch).
# Makes $BENCH_DIR/grid-1m.ply and grid-1m-shift.ply (708 x 708 vertices, 999 698 triangles,
# the second shifted by 0.01 in z) when absent. Prints seconds and max RSS per step; the
# ratio column is seconds per million faces (or queries). No peer tool is installed for
# these (Metro/MeshLab are not Debian-packaged here), so the figures are absolute.
set -u
: "${SCANPATH_BIN:?}" "${BENCH_DIR:?}"
g1=$BENCH_DIR/grid-1m.ply; g2=$BENCH_DIR/grid-1m-shift.ply
mkgrid() {
    python3 - "$1" "$2" <<'PY'
import math, sys
n, dz = 708, float(sys.argv[2])
with open(sys.argv[1], 'w') as f:
    f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
            "property double z\nelement face %d\nproperty list uchar int vertex_indices\n"
            "end_header\n" % (n * n, 2 * (n - 1) ** 2))
    h = 80.0 / (n - 1)
    f.write("".join("%r %r %r\n" % (i * h, j * h, 5 * math.sin(i * h / 7) * math.cos(j * h / 9)
                    + (3 if i * h > 40 else 0) + dz) for j in range(n) for i in range(n)))
    f.write("".join("3 %d %d %d\n3 %d %d %d\n" % (a, a + 1, a + n + 1, a, a + n + 1, a + n)
                    for a in (j * n + i for j in range(n - 1) for i in range(n - 1))))
PY
}
[ -f "$g1" ] || mkgrid "$g1" 0
[ -f "$g2" ] || mkgrid "$g2" 0.01
printf '%-36s %8s %10s %12s\n' "viz step (1M triangles)" "seconds" "max_RSS_MB" "s/M"
run() {
    local label=$1 per=$2 tf s m; shift 2
    tf=$(mktemp)
    /usr/bin/time -o "$tf" -f '%e %M' "$@" > /dev/null 2>&1
    read -r s m < "$tf"
    rm -f "$tf"
    awk -v l="$label" -v s="$s" -v m="$m" -v p="$per" \
        'BEGIN { printf "%-36s %8.2f %10.1f %12.2f\n", l, s, m / 1024, s / p }'
}
run "mesh-info" 1 "$SCANPATH_BIN/mesh-info" "$g1"
run "mesh-compare (2 x 0.5M + 0.5M vert.)" 1.5 "$SCANPATH_BIN/mesh-compare" "$g2" "$g1"
run "scan-plot --view shaded" 1 "$SCANPATH_BIN/scan-plot" "$g1" -o /dev/null
