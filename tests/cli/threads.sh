#!/usr/bin/env bash
# The threaded stages give the same bytes with 1, 2 and 8 threads: bend-detect --threads and
# feature-graph --threads (the crease fit and graph workers), on a scan big enough that the
# split's and the PLY writer's two-thread paths are taken too (> 100000 rows); and the
# chained scanpath-paths / scanpath-mesh against the pipe of separate tools.
set -u
bin=${SCANPATH_BIN:?}
export PATH="$bin:$PATH"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }
# the same bytes but for the history lines (they hold the options, --threads=N among them)
same() { cmp -s <(grep -v '^# history:\|^comment history:' "$1") \
                <(grep -v '^# history:\|^comment history:' "$2"); }

scan-generate --object piston --strategy oblique --points 250000 --noise-xy 0.01 \
    --noise-z 0.02 --seed 8 -o "$tmp/scan.xyz" || exit 1
scanpath-split "$tmp/scan.xyz" --plate auto | tds-reduce | path-filter > "$tmp/filtered.txt" ||
    exit 1
for n in 1 2 8; do
    bend-detect "$tmp/filtered.txt" --threads $n -o "$tmp/bend.$n.txt" || fail=1
done
check "bend-detect: 1 and 2 threads, same bytes" 'same "$tmp/bend.1.txt" "$tmp/bend.2.txt"'
check "bend-detect: 1 and 8 threads, same bytes" 'same "$tmp/bend.1.txt" "$tmp/bend.8.txt"'
path-triangulate "$tmp/bend.1.txt" -o "$tmp/tri.ply" || exit 1
check "the mesh is big enough for the two-thread PLY writer" \
    '[ "$(grep -m1 "^element face" "$tmp/tri.ply" | cut -d" " -f3)" -gt 100000 ]'
for n in 1 2 8; do
    feature-graph "$tmp/tri.ply" --threads $n -o "$tmp/feat.$n.ply" || fail=1
done
check "feature-graph: 1 and 2 threads, same bytes" 'same "$tmp/feat.1.ply" "$tmp/feat.2.ply"'
check "feature-graph: 1 and 8 threads, same bytes" 'same "$tmp/feat.1.ply" "$tmp/feat.8.ply"'
# the stages side by side in one process give the pipe's bytes
scanpath-paths scanpath-split "$tmp/scan.xyz" --plate auto ::: tds-reduce ::: path-filter \
    ::: bend-detect --threads 8 -o "$tmp/chain.txt" || fail=1
check "scanpath-paths = the pipe" 'same "$tmp/chain.txt" "$tmp/bend.1.txt"'
scanpath-mesh path-triangulate "$tmp/bend.1.txt" ::: feature-graph --threads 2 \
    -o "$tmp/chain.ply" || fail=1
check "scanpath-mesh = the pipe" 'same "$tmp/chain.ply" "$tmp/feat.1.ply"'
exit $fail
