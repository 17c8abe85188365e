#!/usr/bin/env bash
# bench.d/surface-fit.sh: surface-fit on [W]'s piston top (scan-generate --preset piston-wfig2,
# 79.9 mm, ~11,400 points), three tables ([W] §Optimized NURBS; docs/surface-fit.md):
#  1. every tds-reduce method cut to 3,000 points (--target-points; ulreg and mlreg with
#     --noise-floor 0, else they cannot keep that many), the 8x8 bicubic least-squares fit and
#     the (50+200)-ES (--time-limit SF_ES_SECONDS, default 30), and least squares with adaptive
#     knots and 10 rounds of parameter correction (PC): mean and max 3D distance of the 3,000
#     points and of all the scan's points (held out), and the time;
#  2. FreeCAD's ReverseEngineering.approxSurface next to ours (adaptive knots, 10 rounds of
#     parameter correction) on the same 3,000 random object points (seeded), nets
#     SF_FREECAD_NETS (default 8 16 24): held-out mean and max, time, and the ratios;
#  3. the net sweep 8x8 ... 64x64, least squares with uniform and adaptive knots, and adaptive
#     with 10 rounds of parameter correction: the smallest net whose held-out mean distance is
#     <= 0.12 mm ([W]'s figure).
# Nothing here asserts: the targets are printed (ours lower than FreeCAD's at every net, our
# time not higher; least squares < 1 s, ES < 30 s at 8x8).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SCANPATH_BIN=${SCANPATH_BIN:-$root/build/release}
BENCH_DIR=${BENCH_DIR:-$root/bench-out}
export PATH="$SCANPATH_BIN:$PATH"
d="$BENCH_DIR/surface-fit"
mkdir -p "$d"
es_seconds=${SF_ES_SECONDS:-30}
nets=${SF_NETS:-"8 16 24 32 48 64"}
# FreeCAD needs 0.8 s at 8x8, 22 s at 16x16, 113 s at 24x24, 517 s at 32x32 (measured
# 2026-12-20 on a loaded 2-core machine): larger nets only on request
fc_nets=${SF_FREECAD_NETS:-"8 16 24"}
ours="--knots adaptive --parameter-correction 10" # our side-by-side settings

scan-generate --preset piston-wfig2 -o "$d/piston.xyz" || exit 1
scanpath-split "$d/piston.xyz" --plate auto -q -o "$d/split.txt" || exit 1
npts=$(grep -vc '^[#>]' "$d/split.txt")
echo "piston top: $npts points"

# json FIELD... of a report
jq_py() { python3 -c "import json,sys; r=json.load(open(sys.argv[1])); print(eval(sys.argv[2]))" "$@"; }
now() { date +%s.%N; }

printf '\n%-6s %6s %8s | %-22s %-22s %7s | %-22s %-22s %7s | %-22s %-22s %7s\n' method \
    points reduce "LSQ fit mean/max" "LSQ held mean/max" "LSQ s" "ES fit mean/max" \
    "ES held mean/max" "ES s" "PC fit mean/max" "PC held mean/max" "PC s"
for m in tds atdso atdsz ulreg mlreg 2dtds dtpss; do
    nf=""
    case $m in ulreg | mlreg) nf="--noise-floor 0" ;; esac
    t0=$(now)
    tds-reduce --method "$m" $nf --target-points 3000 -q "$d/split.txt" -o "$d/red-$m.txt" \
        --report "$d/red-$m.json" || { echo "$m: tds-reduce failed"; continue; }
    tr=$(awk -v a="$t0" -v b="$(now)" 'BEGIN{printf "%.2f", b-a}')
    kept=$(jq_py "$d/red-$m.json" "r['reduction']['total']['points_out']")
    line=$(printf '%-6s %6s %7ss' "$m" "$kept" "$tr")
    for mode in ls es pc; do
        extra=""
        [ $mode = es ] && extra="--optimize es --generations 100000 --time-limit $es_seconds"
        [ $mode = pc ] && extra="$ours"
        surface-fit "$d/red-$m.txt" --net 8,8 $extra --check "$d/split.txt" -q \
            -o "$d/fit-$m-$mode.igs" --report "$d/fit-$m-$mode.json" || { line+=" | failed"; continue; }
        line+=$(jq_py "$d/fit-$m-$mode.json" "' | %-22s %-22s %7.2f' % ('%.3f / %.2f' % (r['fit']['distance']['mean'], r['fit']['distance']['max']), '%.3f / %.2f' % (r['check']['mean'], r['check']['max']), r['fit']['seconds_least_squares'] + r['fit'].get('evolution', {}).get('seconds', 0))")
    done
    echo "$line"
done

# 3,000 random object points (seeded), the same for both tools
python3 - "$d/split.txt" "$d/random3000.xyz" "$d/all.xyz" <<'PY'
import random, sys
pts = [l.split()[:3] for l in open(sys.argv[1]) if l.strip() and l[0] not in "#>"]
open(sys.argv[3], "w").write("".join(" ".join(p) + "\n" for p in pts))
random.seed(1)
open(sys.argv[2], "w").write("".join(" ".join(p) + "\n" for p in random.sample(pts, 3000)))
PY

echo
if command -v freecadcmd > /dev/null; then
    printf '%-6s | %-26s %7s | %-26s %7s | %s\n' net "ours held mean/max" "s" "FreeCAD held mean/max" "s" "mean ratio, time ratio (targets < 1, <= 1)"
    for n in $fc_nets; do
        surface-fit "$d/random3000.xyz" --net "$n,$n" $ours --check "$d/all.xyz" -q -o "$d/r-$n.igs" \
            --report "$d/r-$n.json" || continue
        cat > "$d/fc.py" <<PY
import time, FreeCAD, Points, ReverseEngineering
def load(f):
    return [FreeCAD.Vector(*map(float, l.split()[:3])) for l in open(f) if l.strip()]
fit = load("$d/random3000.xyz"); held = load("$d/all.xyz")
pts = Points.Points(); pts.addPoints(fit)
t0 = time.time()
s = ReverseEngineering.approxSurface(Points=pts, UDegree=3, VDegree=3, NbUPoles=$n, NbVPoles=$n)
t = time.time() - t0
dist = []
for p in held:
    u, v = s.parameter(p)
    dist.append((s.value(u, v) - p).Length)
open("$d/fc-$n.txt", "w").write("%r %r %r\n" % (sum(dist) / len(dist), max(dist), t))
PY
        freecadcmd "$d/fc.py" > "$d/fc-$n.log" 2>&1
        if [ ! -s "$d/fc-$n.txt" ]; then echo "$n: FreeCAD failed (see $d/fc-$n.log)"; continue; fi
        read -r fm fx ft < "$d/fc-$n.txt"
        jq_py "$d/r-$n.json" "'%-6s | %-26s %7.3f | %-26s %7.3f | %.2f, %.2f' % ('${n}x$n', '%.3f / %.2f' % (r['check']['mean'], r['check']['max']), r['fit']['seconds_least_squares'], '%.3f / %.2f' % ($fm, $fx), $ft, r['check']['mean'] / $fm, r['fit']['seconds_least_squares'] / $ft)"
    done
else
    echo "FreeCAD (freecadcmd) not installed: no side by side"
fi

echo
printf '%-6s %-13s %-22s %7s\n' net knots "held mean/max" "s"
best=""
for n in $nets; do
    for k in uniform adaptive adaptive+pc10; do
        args="--knots ${k%%+*}"
        [ "$k" = adaptive+pc10 ] && args="--knots adaptive --parameter-correction 10"
        surface-fit "$d/random3000.xyz" --net "$n,$n" $args --check "$d/all.xyz" -q \
            -o "$d/s-$n-$k.igs" --report "$d/s-$n-$k.json" || continue
        jq_py "$d/s-$n-$k.json" "'%-6s %-13s %-22s %7.3f' % ('${n}x$n', '$k', '%.3f / %.2f' % (r['check']['mean'], r['check']['max']), r['fit']['seconds_least_squares'])"
        if [ -z "$best" ] && [ "$(jq_py "$d/s-$n-$k.json" "int(r['check']['mean'] <= 0.12)")" = 1 ]; then
            best="${n}x$n $k"
        fi
    done
done
echo "smallest net with held-out mean <= 0.12 mm ([W]): ${best:-none up to ${nets##* }}"
