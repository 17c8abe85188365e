#!/usr/bin/env bash
# scanpath-paths (the streaming path stages on threads of one process) against the same
# tools in a pipe: the same bytes (stream, history lines, the stages' reports) for the
# default chain, other reduction methods, whole-input modes (--recompute-stats, 2dtds),
# valuation columns, units, a chain without some stages; and its rules: stage names and
# order, the failing stage's exit status and message, nothing written on failure.
set -u
bin=${SCANPATH_BIN:?}
src=${SCANPATH_SOURCE:?}
export PATH="$bin:$PATH"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }

scan-generate --object piston --strategy oblique --points 30000 --noise-xy 0.01 \
    --noise-z 0.02 --seed 4 -o "$tmp/scan.xyz" || exit 1
scan-generate --object roof --strategy raster --points 8000 --seed 2 -o "$tmp/roof.xyz" || exit 1

# same: the chain "A ::: B ::: ..." and the pipe "A | B | ...", options per stage ('|' splits)
same() { # label input stage-specs (each "tool opts...", separated by '|')
    local label=$1 input=$2 spec=$3 pipe="" chain="" IFS='|'
    read -ra parts <<< "$spec"
    IFS=' '
    local k=0
    for p in "${parts[@]}"; do
        if [ $k = 0 ]; then pipe="$p $input"; chain="$p $input"
        else pipe="$pipe | $p"; chain="$chain ::: $p"; fi
        k=$((k + 1))
    done
    eval "$pipe" > "$tmp/pipe.txt" 2> "$tmp/pipe.err"; local rp=$?
    eval "scanpath-paths $chain" > "$tmp/chain.txt" 2> "$tmp/chain.err"; local rc=$?
    check "$label: both exit 0 ($rp, $rc)" '[ $rp = 0 ] && [ $rc = 0 ]'
    check "$label: same bytes" 'cmp -s "$tmp/pipe.txt" "$tmp/chain.txt"'
    check "$label: a real stream" '[ "$(grep -c "^>" "$tmp/chain.txt")" -gt 3 ]'
}
same "default" "$tmp/scan.xyz" "scanpath-split --plate auto|tds-reduce|path-filter|bend-detect"
same "valuations" "$tmp/scan.xyz" \
    "scanpath-split --plate auto|tds-reduce --method atdso --epsilon 0.02|path-filter --z --iterations 2|bend-detect --all-valuations --threads 3"
same "whole input" "$tmp/scan.xyz" \
    "scanpath-split --plate auto|tds-reduce --method 2dtds|path-filter --recompute-stats|bend-detect --recompute-stats"
same "two stages, units" "$tmp/roof.xyz" "scanpath-split --units m|bend-detect --filter-z"
same "split and reduce" "$tmp/roof.xyz" "scanpath-split --plate auto|tds-reduce --method mlreg"

# reports: the same JSON from each stage (no timings in them)
scanpath-split "$tmp/scan.xyz" --plate auto --report "$tmp/p1.json" | tds-reduce --report "$tmp/p2.json" \
    | bend-detect --report "$tmp/p4.json" > /dev/null
scanpath-paths scanpath-split "$tmp/scan.xyz" --plate auto --report "$tmp/c1.json" ::: \
    tds-reduce --report "$tmp/c2.json" ::: bend-detect --report "$tmp/c4.json" > /dev/null
for r in 1 2 4; do
    check "report $r as the pipe's" 'cmp -s <(grep -v seconds "$tmp/p$r.json") <(grep -v seconds "$tmp/c$r.json")'
done

# usage: unknown or repeated stages, order, empty segments: exit 2, nothing run
scanpath-paths nonsense > "$tmp/o" 2> "$tmp/e"; rc=$?
check "unknown stage: exit 2" '[ $rc = 2 ] && grep -q "unknown stage" "$tmp/e" && [ ! -s "$tmp/o" ]'
scanpath-paths tds-reduce ::: scanpath-split "$tmp/scan.xyz" > "$tmp/o" 2> "$tmp/e"; rc=$?
check "out of order: exit 2" '[ $rc = 2 ] && grep -q "out of order" "$tmp/e"'
scanpath-paths scanpath-split "$tmp/scan.xyz" ::: > "$tmp/o" 2> "$tmp/e"; rc=$?
check "empty last stage: exit 2" '[ $rc = 2 ]'
check "--help names the stages" 'scanpath-paths --help | grep -q "tds-reduce, path-filter, bend-detect"'
check "--version" 'scanpath-paths --version | grep -q "^scanpath-paths "'

# a stage's usage error: its exit status and message, under its name
scanpath-paths scanpath-split "$tmp/scan.xyz" ::: tds-reduce --epsilon -3 ::: bend-detect \
    > "$tmp/o" 2> "$tmp/e"; rc=$?
check "bad option in a middle stage: exit 2" '[ $rc = 2 ] && grep -q "^tds-reduce: " "$tmp/e"'
# a data error in the first stage: exit 1, file:line, the last stage's -o FILE not written
printf '1 2 3\n4 5 6\n7 8 oops\n' > "$tmp/bad.xyz"
scanpath-paths scanpath-split "$tmp/bad.xyz" ::: bend-detect -o "$tmp/out.txt" 2> "$tmp/e"; rc=$?
check "data error: exit 1" '[ $rc = 1 ]'
check "data error: file:line" 'grep -q "^scanpath-split: .*bad.xyz:3: " "$tmp/e"'
check "data error: the last stage still ends" '[ ! -e "$tmp/out.txt" ] || [ "$(grep -c "^>" "$tmp/out.txt")" = 0 ]'
# the reader stops early (head): exit 0, no error
scanpath-paths scanpath-split "$tmp/scan.xyz" ::: tds-reduce | head -n 3 > "$tmp/o"; rc=${PIPESTATUS[0]}
check "reader stops early: exit 0" '[ $rc = 0 ] && [ "$(wc -l < "$tmp/o")" = 3 ]'

# scan2mesh: the default (scanpath-paths and scanpath-mesh) and --separate, same mesh
"$src/scripts/scan2mesh" "$tmp/scan.xyz" -o "$tmp/m1.ply" 2> /dev/null && "$src/scripts/scan2mesh" "$tmp/scan.xyz" --separate -o "$tmp/m2.ply" 2> /dev/null
check "scan2mesh default = --separate" 'cmp -s "$tmp/m1.ply" "$tmp/m2.ply"'
"$src/scripts/scan2mesh" "$tmp/bad.xyz" -o "$tmp/m3.ply" 2> "$tmp/e"; rc=$?
check "scan2mesh names the stage failing inside scanpath-paths" '[ $rc = 1 ] && grep -q "stage scanpath-split failed (exit 1)" "$tmp/e" && [ ! -e "$tmp/m3.ply" ]'
exit $fail
