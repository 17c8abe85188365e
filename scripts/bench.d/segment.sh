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
mkdir -p "$dir"
faces=${SEGMENT_FACES:-1000000}
tag=$((faces / 1000))k
[ "$faces" -ge 1000000 ] && tag=$((faces / 1000000))m
if ! declare -F measure > /dev/null; then
    measure() {
        local name=$1; shift
        local t="$dir/.time.$$"
        /usr/bin/time -f '%e %U %S %M' -o "$t" "$@" > /dev/null
        read -r wall user sys rss < "$t"; rm -f "$t"
        local cpu; cpu=$(awk -v u="$user" -v s="$sys" 'BEGIN{printf "%.2f", u+s}')
        printf '%-34s wall %7.2f s   cpu %7.2f s   peak %8.1f MB\n' "$name" "$wall" "$cpu" \
            "$(awk -v r="$rss" 'BEGIN{print r/1024}')"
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
