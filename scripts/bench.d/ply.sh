#!/usr/bin/env bash
# bench fragment (scripts/bench runs it): our PLY reader (io::read_ply) next to OpenMesh's on
# the 1M bench scan's scan2mesh mesh: as written (with our edge element, which OpenMesh's
# reader does not know) and with the edge element stripped (geometry only, what OpenMesh can
# read). Wall time, peak memory (bench/ply_read). Nothing asserted.
# Env: SCANPATH_BIN, BENCH_DIR (scan-<tag>.xyz from the main script), BENCH_SIZES.
set -euo pipefail
: "${SCANPATH_BIN:?}"
dir=${BENCH_DIR:?}
declare -F bench_mesh > /dev/null || . "$(dirname "$0")/../bench-lib.sh"
bench_exe ply_read; exe=$REPLY
[ -n "$exe" ] || { echo "  (bench/ply_read not built: skipped)"; exit 0; }
for n in ${BENCH_SIZES:-1000000}; do
    bench_tag "$n"; tag=$REPLY
    bench_mesh "$tag"; mesh=$REPLY
    [ -n "$mesh" ] || { echo "  no $dir/scan-$tag.xyz: skipped"; continue; }
    plain="$dir/ply-noedges-$tag.ply"
    # the edge element out: its header lines and its rows (the last rows of the file)
    edges=$(awk '/^element edge/ {print $3; exit}' "$mesh")
    awk -v ne="${edges:-0}" 'NR == FNR { n = NR; next }
        /^element edge/ { skip = 1; next }
        skip && /^property/ { next }
        { skip = 0 }
        FNR <= n - ne { print }' "$mesh" "$mesh" > "$plain"
    "$exe" "$mesh" ours | sed 's/^/  with edges: /'
    "$exe" "$mesh" openmesh | sed 's/^/  with edges: /' || true
    for which in ours openmesh; do
        "$exe" "$plain" "$which" | sed 's/^/  geometry only: /'
        measure "ply-$which-$tag" "$exe" "$plain" "$which"
    done
    ratio "ply-ours-$tag" "ply-openmesh-$tag" "our PLY reader / OpenMesh's (geometry only)" "<= 1x (else use OpenMesh's)"
done
