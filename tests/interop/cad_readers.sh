#!/usr/bin/env bash
# Real CAD readers load surface-fit's IGES and STEP files: FreeCAD's command line (Part.read)
# and OpenCASCADE's DRAW (igesread / stepread, svalue). Each must see one B-spline face whose
# S(u, v) at the report's 25 parameter pairs (fit.samples_uvxyz) matches our evaluation within
# 1e-9 of the model size, in millimetres: a file written with --units in must read 25.4 times
# larger (the IGES units flag and the STEP length unit are honoured), a mm file unscaled.
# A reader that is not installed is skipped with a note (scripts/install-deps installs both).
set -u
bin=${SCANPATH_BIN:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0

# a generated piston top, thinned, fitted: once least squares (polynomial), once with a short
# ES run (rational: the weights differ), once rational with parameter correction (the poles'
# x, y off the Greville grid)
"$bin/scan-generate" --object piston --points 6000 --seed 3 -o "$tmp/scan.xyz" || exit 1
"$bin/scanpath-split" "$tmp/scan.xyz" --plate auto -q -o "$tmp/split.txt" || exit 1
"$bin/tds-reduce" --method atdso --epsilon 0.05 -q "$tmp/split.txt" -o "$tmp/red.txt" || exit 1
fit_cases=()
for variant in ls es pc; do
    extra=""
    [ "$variant" = es ] && extra="--optimize es --generations 2 --mu 4 --lambda 8 --seed 2"
    [ "$variant" = pc ] && extra="--optimize es --generations 1 --mu 2 --lambda 4 --parameter-correction 2"
    for units in mm in; do
        for fmt in igs step; do
            f="$tmp/$variant-$units.$fmt"
            "$bin/surface-fit" "$tmp/red.txt" -q --units "$units" --net 8,8 $extra \
                -o "$f" --report "$f.json" || { echo "FAIL: surface-fit $variant $units $fmt"; fail=1; }
            fit_cases+=("$f")
        done
    done
done

# compare FILE SCALE < "u v x y z" lines read by the CAD system; the report has ours
compare() {
    python3 - "$1" "$2" "$3" <<'PY'
import json, sys
f, scale, got = sys.argv[1], float(sys.argv[2]), sys.argv[3]
ours = json.load(open(f + ".json"))["fit"]["samples_uvxyz"]
theirs = [list(map(float, l.split())) for l in open(got) if l.strip()]
if len(theirs) != len(ours):
    print(f"{f}: {len(theirs)} values read back, expected {len(ours)}"); sys.exit(1)
size = max(max(abs(c) for c in s[2:]) for s in ours)
worst = 0.0
for a, b in zip(ours, theirs):
    worst = max(worst, max(abs(scale * a[k] - b[k]) for k in (2, 3, 4)))
ok = worst <= 1e-9 * scale * size
print(f"{f.split('/')[-1]}: scale {scale:g}, worst difference {worst:.3g} ({'ok' if ok else 'TOO LARGE'})")
sys.exit(0 if ok else 1)
PY
}

scale_of() { case "$1" in *-in.*) echo 25.4 ;; *) echo 1 ;; esac; }

if command -v freecadcmd > /dev/null; then
    for f in "${fit_cases[@]}"; do
        cat > "$tmp/fc.py" <<PY
import json, Part
sh = Part.read("$f")
faces = sh.Faces
out = open("$f.freecad", "w")
if len(faces) == 1 and type(faces[0].Surface).__name__ == "BSplineSurface":
    s = faces[0].Surface
    for u, v, x, y, z in json.load(open("$f.json"))["fit"]["samples_uvxyz"]:
        p = s.value(u, v)
        out.write("%r %r %r %r %r\n" % (u, v, p.x, p.y, p.z))
PY
        HOME="$tmp" freecadcmd "$tmp/fc.py" > "$tmp/fc.log" 2>&1 # its settings stay in tmp
        compare "$f" "$(scale_of "$f")" "$f.freecad" || { echo "FAIL: FreeCAD reading $f"; fail=1; }
    done
else
    echo "skipped: freecadcmd not installed"
fi

if command -v occt-draw > /dev/null; then
    for f in "${fit_cases[@]}"; do
        {
            echo "pload MODELING DATAEXCHANGE"
            case "$f" in
            *.igs) echo "igesread $f a *"; echo "mksurface s a" ;;
            *) echo "stepread $f b *"; echo "explode b_1 f"; echo "mksurface s b_1_1" ;;
            esac
            python3 -c "
import json
for u, v, *_ in json.load(open('$f.json'))['fit']['samples_uvxyz']:
    print(f'svalue s {u!r} {v!r} x y z'); print(f'puts \"UV {u!r} {v!r} [dval x] [dval y] [dval z]\"')"
            echo "exit"
        } > "$tmp/t.tcl"
        timeout 300 occt-draw -b -f "$tmp/t.tcl" 2>&1 | sed -n 's/^UV //p' > "$f.occt"
        compare "$f" "$(scale_of "$f")" "$f.occt" || { echo "FAIL: OCCT reading $f"; fail=1; }
    done
else
    echo "skipped: occt-draw not installed"
fi
exit $fail
