# scan2mesh on small noise-free generated scans with the default TDS-inf reduction (steep
# cylinders, an oblique L-shaped roof), audited against every scanned point
# (scan2mesh --report-dir: trim-boundary --points): the mesh keeps every point — the ones the
# reduction removed included — within the stated bound (2 epsilon + 3 x the noise). A filter
# moving kept points beside reduced-away stretches, or a crease apex raised off a reduced
# chord, puts points beyond it.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for obj in cylinders roof; do
    scan-generate --object "$obj" --strategy oblique --angle 30 --points 20000 --seed 2 \
        -o "$tmp/$obj.xyz"
    scan2mesh "$tmp/$obj.xyz" -o "$tmp/$obj.ply" --report-dir "$tmp/$obj"
    python3 - "$tmp/$obj/trim-boundary.json" "$obj" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))["trim_boundary"]["deviation"]
ok = d["beyond_bound"] == 0 and d["max"] <= d["bound"] and d["measured"] > 1000
print("%s: %d of %d points measured, %d outside, max %.4g within the bound %.4g: %s" % (
    sys.argv[2], d["measured"], d["points"], d["outside"], d["max"], d["bound"],
    "yes" if ok else "NO"))
PY
done
