#!/usr/bin/env bash
# bench fragment (scripts/bench runs it): path-filter and bend-detect on the same scan as
# scanpath-split, time and memory as ratios to scanpath-split's (target <= 2x time each;
# memory per path, so far below split's whole-input memory).
# Env: SCANPATH_BIN, BENCH_DIR (scan-<tag>.xyz, split-<tag>.paths from the main script),
#      BENCH_SIZES; measure/ratio from scripts/bench (a local fallback is defined here).
set -euo pipefail
bin=${SCANPATH_BIN:?}
dir=${BENCH_DIR:?}
if ! declare -F measure > /dev/null; then
    measure() {
        local name=$1; shift
        local t="$dir/.time.$$"
        /usr/bin/time -f '%e %U %S %M' -o "$t" "$@" > /dev/null
        read -r wall user sys rss < "$t"; rm -f "$t"
        local cpu; cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN{printf "%.2f", u+s}')
        printf '%-34s wall %7.2f s   cpu %7.2f s   peak %8.1f MB\n' "$name" "$wall" "$cpu" "$(awk -v r="$rss" 'BEGIN{print r/1024}')"
        echo "$name $wall $cpu $rss" >> "$dir/times.txt"
    }
    ratio() {
        awk -v a="$1" -v b="$2" -v label="$3" -v target="$4" '
            $1==a {aw=$2; ac=$3; am=$4} $1==b {bw=$2; bc=$3; bm=$4}
            END { if (bw>0 && bc>0 && bm>0)
                  printf "  ratio %-40s wall %.2fx  cpu %.2fx  memory %.2fx   (target %s)\n", label, aw/bw, ac/bc, am/bm, target }' \
            "$dir/times.txt"
    }
fi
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
