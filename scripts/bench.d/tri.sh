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
if ! declare -F measure > /dev/null; then
    measure() {
        local name=$1; shift
        local t="$dir/.time.$$"
        /usr/bin/time -f '%e %U %S %M' -o "$t" "$@" > /dev/null
        read -r wall user sys rss < "$t"
        rm -f "$t"
        local cpu
        cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN{printf "%.2f", u+s}')
        printf '%-34s wall %7.2f s   cpu %7.2f s   peak %8.1f MB\n' "$name" "$wall" "$cpu" \
            "$(awk -v r="$rss" 'BEGIN{print r/1024}')"
        echo "$name $wall $cpu $rss" >> "$times"
    }
    ratio() {
        awk -v a="$1" -v b="$2" -v label="$3" -v target="$4" '
            $1==a {aw=$2; ac=$3; am=$4} $1==b {bw=$2; bc=$3; bm=$4}
            END { if (bw>0 && bc>0 && bm>0)
                  printf "  ratio %-40s wall %.2fx  cpu %.2fx  memory %.2fx   (target %s)\n", label, aw/bw, ac/bc, am/bm, target }' \
            "$times"
    }
fi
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
