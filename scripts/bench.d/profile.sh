#!/usr/bin/env bash
# bench fragment (scripts/bench runs it): path-filter and bend-detect on the same scan as
# scanpath-split, time and memory as ratios to scanpath-split's (target <= 2x time each;
# memory per path, so far below split's whole-input memory).
# Env: SCANPATH_BIN, BENCH_DIR (scan-<tag>.xyz, split-<tag>.paths from the main script),
#      BENCH_SIZES; measure/ratio from scripts/bench (a local fallback is defined here).
set -euo pipefail
bin=${SCANPATH_BIN:?}
dir=${BENCH_DIR:?}
# measure/ratio come from scripts/bench; when run alone, from bench-lib.sh.
declare -F measure > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
touch "$dir/times.txt"
for n in ${BENCH_SIZES:-1000000}; do
    tag=$((n / 1000000))m
    [ "$n" -lt 1000000 ] && tag=$((n / 1000))k
    paths="$dir/split-$tag.paths"
    if [ ! -s "$paths" ]; then
        scan="$dir/scan-$tag.xyz"
        if [ ! -s "$scan" ]; then echo "  no $scan: skipped"; continue; fi
        measure "split-$tag" "$bin/scanpath-split" "$scan" -o "$paths"
    fi
    measure "path-filter-$tag" "$bin/path-filter" "$paths" -o "$dir/filter-$tag.paths"
    measure "bend-detect-$tag" "$bin/bend-detect" "$dir/filter-$tag.paths" -o "$dir/bends-$tag.paths"
    measure "bend-detect-all-$tag" "$bin/bend-detect" --all-valuations "$dir/filter-$tag.paths" -o "$dir/bends-all-$tag.paths"
    ratio "path-filter-$tag" "split-$tag" "path-filter / scanpath-split" "<= 2x time"
    ratio "bend-detect-$tag" "split-$tag" "bend-detect / scanpath-split" "<= 2x time"
    ratio "bend-detect-all-$tag" "split-$tag" "bend-detect --all-valuations / split" "<= 2x time"
    awk '/^# stats:.*paths=/{for(i=1;i<=NF;i++) if ($i ~ /^paths=/) print "  paths: " substr($i,7)}' "$paths" | head -1
    grep -v '^[#>]' "$dir/bends-$tag.paths" | awk '$4==1{u++} $4==-1{l++} END{printf "  feature points: %d upper, %d lower\n", u, l}'
done
