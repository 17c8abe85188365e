#!/usr/bin/env bash
# bench fragment (scripts/bench runs it): our triangle tree (lib/scanpath/mesh/aabb_tree,
# triangle_distance: mesh-compare's nearest-point queries) next to CGAL's AABB_tree
# (Triangle_3 primitives, Simple_cartesian<double>, accelerate_distance_queries) on the 1M
# bench scan's scan2mesh mesh (~715k faces): build time, 200k nearest-point queries, peak
# memory (bench/aabb_cgal). The two must agree on the sum of the distances. Nothing asserted.
# Env: SCANPATH_BIN, BENCH_DIR (scan-<tag>.xyz from the main script), BENCH_SIZES.
set -euo pipefail
: "${SCANPATH_BIN:?}"
dir=${BENCH_DIR:?}
declare -F bench_mesh > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
bench_exe aabb_cgal; exe=$REPLY
[ -n "$exe" ] || { echo "  (bench/aabb_cgal not built: skipped)"; exit 0; }
for n in ${BENCH_SIZES:-1000000}; do
    bench_tag "$n"; tag=$REPLY
    bench_mesh "$tag"; mesh=$REPLY
    [ -n "$mesh" ] || { echo "  no $dir/scan-$tag.xyz: skipped"; continue; }
    for which in ours cgal; do
        "$exe" "$mesh" "$which" | sed 's/^/  /'
        measure "aabb-$which-$tag" "$exe" "$mesh" "$which"
    done
    ratio "aabb-ours-$tag" "aabb-cgal-$tag" "our triangle tree / CGAL AABB_tree" "<= 1x (else use CGAL's)"
done
