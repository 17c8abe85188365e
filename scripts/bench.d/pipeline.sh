#!/usr/bin/env bash
# bench fragment (scripts/bench runs it): scan2mesh — the whole pipeline on the generated raw
# scan — against CGAL's plain Delaunay triangulation of the same points (bench/cgal_cdt --dt,
# reading the split path stream), issue 6 acceptance 4: target <= 2x wall time. Also each
# stage alone, one after the other, to see where the time goes.
# Note: /usr/bin/time's peak memory of scan2mesh is the largest single process of the pipe
# (the stages run side by side, so the machine holds up to their sum).
# The headline pair (CGAL, scan2mesh) is the fastest of PIPELINE_REPEAT (5) interleaved runs.
# Env: SCANPATH_BIN, BENCH_DIR (scan-<tag>.xyz, split-<tag>.paths from the main script),
#      BENCH_SIZES, PIPELINE_REPEAT; measure/ratio from scripts/bench (a local fallback is defined here).
set -euo pipefail
bin=${SCANPATH_BIN:?}
dir=${BENCH_DIR:?}
root=$(cd "$(dirname "$0")/../.." && pwd)
s2m=$root/scripts/scan2mesh
# measure/ratio come from scripts/bench; when run alone, from bench-lib.sh.
declare -F measure > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
touch "$dir/times.txt"
cgal=""
for c in "$bin/bench/cgal_cdt" "$bin/cgal_cdt"; do [ -x "$c" ] && { cgal=$c; break; }; done
for n in ${BENCH_SIZES:-1000000}; do
    tag=$((n / 1000000))m
    [ "$n" -lt 1000000 ] && tag=$((n / 1000))k
    scan="$dir/scan-$tag.xyz"
    if [ ! -s "$scan" ]; then echo "  no $scan: skipped"; continue; fi
    paths="$dir/split-$tag.paths"
    [ -s "$paths" ] || measure "split-$tag" "$bin/scanpath-split" "$scan" -o "$paths"
    work="$dir/pipeline-$tag"
    mkdir -p "$work"
    # The headline pair, interleaved (CGAL, scan2mesh, CGAL, …) PIPELINE_REPEAT times, each
    # tool's fastest run kept: a shared VM's noise comes in spells and only slows runs down.
    # scan2mesh is the user's command as it is: no --report-dir (feature-graph's report
    # computes the not-Delaunay fraction, a Delaunay triangulation of the whole mesh).
    for ((r = 1; r <= ${PIPELINE_REPEAT:-5}; ++r)); do
        [ -z "$cgal" ] || measure "cgal-delaunay-$tag-run$r" "$cgal" --dt "$paths"
        measure "scan2mesh-$tag-run$r" env SCANPATH_BIN="$bin" "$s2m" "$scan" -o "$work/mesh.ply"
    done
    best() { # NAME: the fastest of NAME-run1.. (this bench run's lines) as NAME
        tail -n $((2 * ${PIPELINE_REPEAT:-5})) "$dir/times.txt" |
            awk -v n="$1" 'index($1, n "-run") == 1 && (best == "" || $2 < bw) {best = $0; bw = $2}
                           END {sub(/-run[0-9]+/, "", best); print best}' > "$dir/.best.$$"
        cat "$dir/.best.$$" >> "$dir/times.txt"
        read -r _ w c m < "$dir/.best.$$"; rm -f "$dir/.best.$$"
        printf '%-34s wall %7.2f s   cpu %7.2f s   peak %8.1f MB   (best of %d)\n' "$1" "$w" "$c" \
            "$(awk -v r="$m" 'BEGIN{print r/1024}')" "${PIPELINE_REPEAT:-5}"
    }
    [ -z "$cgal" ] || best "cgal-delaunay-$tag"
    [ -n "$cgal" ] || echo "  (bench/cgal_cdt not built: no CGAL reference)"
    best "scan2mesh-$tag"
    [ -z "$cgal" ] || ratio "scan2mesh-$tag" "cgal-delaunay-$tag" "scan2mesh / CGAL Delaunay" "<= 2x time"
    # Without feature-graph's crease refinement (step 0), to show its share.
    measure "scan2mesh-norefine-$tag" env SCANPATH_BIN="$bin" "$s2m" "$scan" -o "$work/mesh-norefine.ply" \
        --feature-opt --no-refine
    [ -z "$cgal" ] || ratio "scan2mesh-norefine-$tag" "cgal-delaunay-$tag" "scan2mesh --no-refine / CGAL Delaunay" "<= 2x time"
    # Stage by stage (sequential, files in between), with the malloc settings scan2mesh uses.
    tun="glibc.malloc.hugetlb=1:glibc.malloc.mmap_max=0:glibc.malloc.trim_threshold=68719476736:glibc.malloc.arena_max=1"
    measure "stage-split-plate-$tag" env GLIBC_TUNABLES="$tun" "$bin/scanpath-split" "$scan" --plate auto -o "$work/1.paths"
    measure "stage-tds-reduce-$tag" env GLIBC_TUNABLES="$tun" "$bin/tds-reduce" "$work/1.paths" -o "$work/2.paths"
    measure "stage-path-filter-$tag" env GLIBC_TUNABLES="$tun" "$bin/path-filter" "$work/2.paths" -o "$work/3.paths"
    measure "stage-bend-detect-$tag" env GLIBC_TUNABLES="$tun" "$bin/bend-detect" "$work/3.paths" -o "$work/4.paths"
    measure "stage-path-triangulate-$tag" env GLIBC_TUNABLES="$tun" "$bin/path-triangulate" "$work/4.paths" -o "$work/5.ply"
    measure "stage-feature-graph-$tag" env GLIBC_TUNABLES="$tun" "$bin/feature-graph" "$work/5.ply" -o "$work/6.ply"
    measure "stage-trim-boundary-$tag" env GLIBC_TUNABLES="$tun" "$bin/trim-boundary" "$work/6.ply" -o "$work/7.ply"
    measure "stage-feature-graph-norefine-$tag" env GLIBC_TUNABLES="$tun" "$bin/feature-graph" "$work/5.ply" --no-refine -o "$work/6n.ply"
    [ -z "$cgal" ] || ratio "stage-feature-graph-$tag" "cgal-delaunay-$tag" "feature-graph / CGAL Delaunay" "(share of the budget)"
    [ -z "$cgal" ] || ratio "stage-trim-boundary-$tag" "cgal-delaunay-$tag" "trim-boundary / CGAL Delaunay" "(share of the budget)"
    awk '/^element vertex/{v=$3} /^element face/{f=$3} END{printf "  final mesh: %d vertices, %d faces\n", v, f}' "$work/mesh.ply"
    rm -f "$work"/[1-7].paths "$work"/[1-7].ply "$work/6n.ply" "$work/mesh-norefine.ply"
done
