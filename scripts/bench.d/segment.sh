#!/usr/bin/env bash
# segment.sh: mesh-segment on a generated two-part mesh (default 1M faces; issue 8 acceptance 4)
# against merely reading the same mesh (mesh-segment --read-only). Target: <= 5x time and
# memory for a 5-point cut. Also prints the face-label accuracy against the generator's truth.
# Env: SCANPATH_BIN (tools; tests/scanpath_tests writes the mesh), BENCH_DIR (scratch),
#      SEGMENT_FACES (default 1000000). Runs standalone too: scripts/bench.d/segment.sh
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SCANPATH_BIN:-$root/build/release}
dir=${BENCH_DIR:-$root/bench-out}
export BENCH_DIR=$dir
mkdir -p "$dir"
faces=${SEGMENT_FACES:-1000000}
tag=$((faces / 1000))k
[ "$faces" -ge 1000000 ] && tag=$((faces / 1000000))m
# measure/ratio come from scripts/bench; when run alone, from bench-lib.sh.
declare -F measure > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
accuracy() { # accuracy LABELLED.ply TRUTH → fraction of faces whose part equals the truth
    awk 'FNR==NR {t[NR]=$1; next}
         /^element vertex/ {nv=$3} /^element face/ {nf=$3}
         /^end_header/ {body=1; row=0; next}
         body { row++; if (row>nv && row<=nv+nf) { f=row-nv; ok+=($NF==t[f]) } }
         END { printf "%.4f (%d of %d faces)", ok/nf, ok, nf }' "$2" "$1"
}
for variant in open closed; do
    mesh="$dir/two-part-$tag-$variant.ply"
    if [ ! -s "$mesh" ]; then
        c=0; [ "$variant" = closed ] && c=1
        SCANPATH_TWO_PART_OUT="$mesh" SCANPATH_TWO_PART_FACES=$faces SCANPATH_TWO_PART_CLOSED=$c \
            "$bin/tests/scanpath_tests" "two_part_mesh: writer" > /dev/null
    fi
done
mesh="$dir/two-part-$tag-open.ply"
echo "mesh-segment on $mesh ($(grep -m1 '^element face' "$mesh" | cut -d' ' -f3) faces), 5 control points"
measure "segment-read-$tag" "$bin/mesh-segment" "$mesh" --points "$mesh.points" --read-only
measure "segment-loop5-$tag" "$bin/mesh-segment" "$mesh" --points "$mesh.points" --closed \
    -o "$dir/seg-loop-$tag.ply" --cut-path "$dir/seg-loop-$tag.cut"
measure "segment-open5-$tag" "$bin/mesh-segment" "$mesh" --points "$mesh.points" \
    -o "$dir/seg-open-$tag.ply" --cut-path "$dir/seg-open-$tag.cut"
mesh2="$dir/two-part-$tag-closed.ply"
measure "segment-read-closed-$tag" "$bin/mesh-segment" "$mesh2" --points "$mesh2.points" --read-only
measure "segment-partly-closed5-$tag" "$bin/mesh-segment" "$mesh2" --points "$mesh2.points" \
    -o "$dir/seg-pc-$tag.ply"
ratio "segment-loop5-$tag" "segment-read-$tag" "closed loop (no max-flow) / read" "<= 5x"
ratio "segment-open5-$tag" "segment-read-$tag" "open path + max-flow / read" "<= 5x"
ratio "segment-partly-closed5-$tag" "segment-read-closed-$tag" "partly closed crevice / read" "<= 5x"
echo "  face labels as the truth: loop $(accuracy "$dir/seg-loop-$tag.ply" "$mesh.truth"),"\
" open $(accuracy "$dir/seg-open-$tag.ply" "$mesh.truth"),"\
" partly closed $(accuracy "$dir/seg-pc-$tag.ply" "$mesh2.truth")"
