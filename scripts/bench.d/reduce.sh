#!/usr/bin/env bash
# bench.d/reduce.sh: tds-reduce, every method, on the split output of the bench scans.
# Run by scripts/bench (which exports SCANPATH_BIN, BENCH_DIR, BENCH_SIZES, measure, ratio);
# standalone: BENCH_SIZES="1000000 4000000" scripts/bench.d/reduce.sh
# Prints wall time, CPU time and peak memory per method and size, the ratios to scanpath-split
# on the same scan (targets: tds/atdso/atdsz/ulreg <= 1.0x split's time, mlreg <= 5x), and for
# the streaming methods the memory at the largest size over the smallest (target ~1.0: memory
# independent of the file's length). The whole-set methods 2dtds and dtpss (Delaunay graph of
# all points, ~340 bytes per point) run only at sizes <= BENCH_WHOLESET_MAX (default 1000000).
set -uo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
SCANPATH_BIN=${SCANPATH_BIN:-$root/build/release}
BENCH_DIR=${BENCH_DIR:-$root/bench-out}
export PATH="$SCANPATH_BIN:$PATH"
mkdir -p "$BENCH_DIR"
sizes=${BENCH_SIZES:-1000000}
# measure/ratio come from scripts/bench; when run alone, from bench-lib.sh.
declare -F measure > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
methods="tds atdso atdsz ulreg mlreg 2dtds dtpss"
declare -A eps=([tds]="--epsilon 0.01" [atdso]="--epsilon 0.01" [atdsz]="--epsilon 0.01"
                [ulreg]="--gamma 0.001" [mlreg]="--gamma 0.03" [2dtds]="--epsilon 0.01"
                [dtpss]="--epsilon 0.01")
wholeset_max=${BENCH_WHOLESET_MAX:-1000000}
tags=()
for n in $sizes; do
    tag=$((n / 1000000))m
    [ "$n" -lt 1000000 ] && tag=$((n / 1000))k
    tags+=("$tag")
    scan="$BENCH_DIR/scan-$tag.xyz"
    paths="$BENCH_DIR/split-$tag.paths"
    if [ ! -s "$scan" ]; then
        if command -v scan-generate > /dev/null; then
            scan-generate --object cylinders --strategy raster --points "$n" --noise-xy 0.01 \
                --noise-z 0.01 --seed 1 -o "$scan"
        else
            echo "  no $scan and no scan-generate: skipping $tag"; continue
        fi
    fi
    if [ ! -s "$paths" ] || ! grep -q "^split-$tag " "$BENCH_DIR/times.txt"; then
        measure "split-$tag" scanpath-split "$scan" -o "$paths"
    fi
    echo "  input: $paths ($(grep -vc '^[#>]' "$paths") points, $(grep -c '^>' "$paths") paths)"
    for m in $methods; do
        case $m in
        2dtds|dtpss)
            if [ "$n" -gt "$wholeset_max" ]; then
                echo "  tds-reduce $m: skipped at $tag (whole-set method, ~340 bytes/point; BENCH_WHOLESET_MAX=$wholeset_max)"
                continue
            fi ;;
        esac
        # shellcheck disable=SC2086
        measure "reduce-$m-$tag" tds-reduce --method "$m" ${eps[$m]} "$paths" -o "$BENCH_DIR/reduce-$m-$tag.paths"
        kept=$(grep -vc '^[#>]' "$BENCH_DIR/reduce-$m-$tag.paths")
        target="<= 1.0x time"
        [ "$m" = mlreg ] && target="<= 5x time"
        [ "$m" = 2dtds ] || [ "$m" = dtpss ] && target="whole set, no target"
        ratio "reduce-$m-$tag" "split-$tag" "tds-reduce $m / scanpath-split ($kept kept)" "$target"
    done
    if [ "$tag" = "${tags[0]}" ]; then
        # kinetic bounds versus the literal O(k^2) ATDSO/ATDSZ at a tolerance with long runs
        for m in atdso atdsz; do
            measure "reduce-$m-e0.1-$tag" tds-reduce --method "$m" --epsilon 0.1 "$paths"
            measure "reduce-$m-e0.1-literal-$tag" tds-reduce --method "$m" --epsilon 0.1 --literal-atds "$paths"
            ratio "reduce-$m-e0.1-$tag" "reduce-$m-e0.1-literal-$tag" "$m eps 0.1: kinetic / literal O(k^2)" "< 1x, same output"
        done
    fi
done
if [ "${#tags[@]}" -ge 2 ]; then
    first=${tags[0]}
    last=${tags[${#tags[@]}-1]}
    echo "  memory of the streaming methods, $last over $first (target ~1.0x: independent of length)"
    for m in tds atdso atdsz ulreg; do
        ratio "reduce-$m-$last" "reduce-$m-$first" "tds-reduce $m $last / $first" "memory ~1.0x"
    done
    ratio "reduce-mlreg-$last" "reduce-mlreg-$first" "tds-reduce mlreg $last / $first (whole input)" "grows"
fi
