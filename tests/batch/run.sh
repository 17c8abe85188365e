#!/usr/bin/env bash
# tests/batch/run.sh — acceptance test of scripts/batch (issue 7, acceptance 3):
# 10 generated scans, one of them corrupt; batch must use both cores (two jobs overlap in
# GNU parallel's job log), write the CSV with 10 rows, finish the 9 good ones, and exit
# non-zero naming the corrupt file.
# Env: SCANPATH_BIN (tools; default build/release). Prints "N passed, N failed".
set -u
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SCANPATH_BIN:-$root/build/release}
export SCANPATH_BIN=$bin
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
pass=0; fail=0
check() { if eval "$2"; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAIL: $1"; fi; }

mkdir -p "$tmp/in"
if [ -x "$bin/scan-generate" ] && "$bin/scan-generate" --help > /dev/null 2>&1; then
    gen=scan-generate
    objects=(cylinders roof piston steps plane cylinders torus-cut roof steps plane)
    strategies=(raster zigzag raster oblique meander zigzag raster cross-raster raster zigzag)
    for k in 0 1 2 3 4 5 6 7 8 9; do
        "$bin/scan-generate" --object "${objects[$k]}" --strategy "${strategies[$k]}" \
            --points 20000 --noise-z 0.002 --seed "$((k + 1))" -o "$tmp/in/scan$k.xyz" \
            > /dev/null 2>&1 || gen=python
    done
else
    gen=python
fi
if [ "$gen" = python ]; then
    python3 - "$tmp/in" <<'PY'
import math, sys
for k in range(10):
    with open('%s/scan%d.xyz' % (sys.argv[1], k), 'w') as f:
        for j in range(40):
            for i in range(500):
                x = i * 0.1 if j % 2 == 0 else (499 - i) * 0.1
                z = 3 + math.sin(0.3 * x + k) - (4 if x < 2 or x > 48 else 0)
                f.write("%.4f %.4f %.4f\n" % (x, j * 0.5, z))
PY
fi
# Corrupt scan7: a non-numeric field in the middle.
awk 'NR == 1000 { print "12.5 oops 3.0" } { print }' "$tmp/in/scan7.xyz" > "$tmp/x" && mv "$tmp/x" "$tmp/in/scan7.xyz"

"$root/scripts/batch" -j 2 -o "$tmp/out" "$tmp/in" > "$tmp/stdout" 2> "$tmp/stderr"
rc=$?
csv="$tmp/out/summary.csv"
check "batch exits non-zero (rc $rc)" '[ "$rc" -ne 0 ]'
check "stderr names the corrupt file" 'grep -q "failed: .*scan7.xyz" "$tmp/stderr"'
check "summary.csv has a header and 10 rows" '[ "$(wc -l < "$csv")" -eq 11 ]'
check "9 rows ok" '[ "$(grep -c ",ok,0," "$csv")" -eq 9 ]'
check "scan7 failed with exit 1" 'grep -q "^scan7.xyz,failed,1," "$csv"'
check "9 outputs written" '[ "$(ls "$tmp/out" | grep -c -E "\.(ply|paths\.txt)$")" -eq 9 ]'
check "one log per file" '[ "$(ls "$tmp/out/logs"/*.log | wc -l)" -eq 10 ]'
check "the corrupt file's log locates the error" 'grep -q "scan7.xyz:1000" "$tmp/out/logs/scan7.log"'
check "points counted" 'grep -q "^scan0.xyz,ok,0,[0-9.]*,[0-9]*,[1-9][0-9]*," "$csv"'
# Both cores: some two jobs ran at the same time (joblog: Starttime, JobRuntime).
overlap=$(awk -F'\t' 'NR > 1 { s[NR] = $3; e[NR] = $3 + $4 }
    END { for (i in s) for (j in s) if (i < j && s[i] < e[j] && s[j] < e[i]) { print 1; exit } print 0 }' \
    "$tmp/out/joblog.tsv")
check "two jobs overlapped (both cores used)" '[ "$overlap" = 1 ]'
echo "batch test ($gen scans): $pass passed, $fail failed"
[ "$fail" -eq 0 ]
