#!/usr/bin/env bash
# tri.sh: path-triangulate next to CGAL (issue 5, acceptance 3 and 4).
#
# For each size in TRI_SIZES (default 100k 1M 4M points) and each scan kind (a raster, and two
# rasters crossing at 90° with about N/14 crossings), the same path stream text is given to
#   path-triangulate          (ours: CDT with Steiner points, writes the PLY mesh)
#   cgal_cdt                  (bench/cgal_cdt.cpp: CGAL Constrained_Delaunay_triangulation_2,
#                              Epick + Exact_predicates_tag, insert_constraints; counts only)
#   cgal_cdt --dt             (CGAL Delaunay_triangulation_2 of the same points, reference)
# and wall time, CPU time and peak memory are printed with the ratios to CGAL's CDT, plus our
# time per forced path edge (from path-triangulate -v). Nothing is asserted.
# Env: SCANPATH_BIN (tools; bench helpers in $SCANPATH_BIN/bench), BENCH_DIR (scratch),
#      TRI_SIZES, TRI_KINDS ("raster cross"). Uses `measure` / `ratio` from scripts/bench when
#      exported, else defines its own.
set -euo pipefail
bin=${SCANPATH_BIN:?SCANPATH_BIN not set}
dir=${BENCH_DIR:?BENCH_DIR not set}
gen="$bin/bench/bench-gen-paths"
cdt="$bin/bench/cgal_cdt"
[ -x "$gen" ] && [ -x "$cdt" ] || { echo "  tri: $gen or $cdt missing (build the bench targets)"; exit 1; }
mkdir -p "$dir"
times="$dir/times.txt"
touch "$times"
# measure/ratio come from scripts/bench; when run alone, from bench-lib.sh.
declare -F measure > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
sizes=${TRI_SIZES:-"100000 1000000 4000000"}
kinds=${TRI_KINDS:-"raster cross"}
echo "path-triangulate vs CGAL 5.5 on $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for n in $sizes; do
    tag=$((n / 1000000))m
    [ "$n" -lt 1000000 ] && tag=$((n / 1000))k
    for kind in $kinds; do
        name="tri-$kind-$tag"
        in="$dir/$name.paths"
        if [ ! -s "$in" ]; then
            if [ "$kind" = cross ]; then "$gen" "$n" --cross > "$in"; else "$gen" "$n" > "$in"; fi
        fi
        pts=$(grep -vc '^[#>]' "$in")
        echo
        echo "-- $kind scan, $pts points ($in)"
        measure "ours-$name" "$bin/path-triangulate" "$in" -o "$dir/$name.ply" -v 2> "$dir/$name.log"
        measure "cgal-cdt-$name" "$cdt" "$in"
        measure "cgal-dt-$name" "$cdt" "$in" --dt
        ratio "ours-$name" "cgal-cdt-$name" "path-triangulate / CGAL CDT" "<= 1.0x, goal 0.5x"
        ratio "ours-$name" "cgal-dt-$name" "path-triangulate / CGAL DT (no constraints)" "reference"
        sed -n 's/^path-triangulate: info: //p' "$dir/$name.log" | sed 's/^/  ours: /'
        rm -f "$dir/$name.ply"
    done
done

# [A] Table 1 style: Delaunay / ABN / TAC times on generated cylinders (SPEC §9), plus the EA.
if [ -x "$bin/scan-generate" ] && [ -x "$bin/scanpath-split" ]; then
    echo
    echo "-- criteria on generated cylinders (raster, noise 0.01): time / peak memory  ([A] Table 1: 13k pts 0.5 s / 1.6 s / 25.2 s)"
    table_sizes=${TRI_TABLE_SIZES:-"13000 50000 220000"}
    for n in $table_sizes; do
        p="$dir/tri-cyl-$n.paths"
        if [ ! -s "$p" ]; then
            "$bin/scan-generate" --object cylinders --strategy raster --points "$n" --noise-xy 0.01 \
                --noise-z 0.01 --seed 1 -o "$dir/tri-cyl-$n.xyz"
            "$bin/scanpath-split" "$dir/tri-cyl-$n.xyz" -o "$p"
        fi
        for c in delaunay abn tac; do
            measure "ours-$c-cyl-$n" "$bin/path-triangulate" "$p" --criterion "$c" -o /dev/null
        done
        if [ "$n" -le 50000 ]; then
            measure "ours-ea-cyl-$n" "$bin/path-triangulate" "$p" --optimize ea --seed 1 -o /dev/null
        fi
    done
fi
