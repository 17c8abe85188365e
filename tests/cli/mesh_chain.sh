#!/usr/bin/env bash
# scanpath-mesh (the whole-mesh stages in one process) against the same tools in a pipe: the
# same bytes (final mesh, intermediate streams, boundary file, history lines), and its own
# rules: every stage parsed before any work, stage order, only the first stage reads INPUT,
# a failing stage stops the chain under its own name with nothing written. Also scan2mesh
# with and without --separate.
set -u
bin=${SCANPATH_BIN:?}
src=${SCANPATH_SOURCE:?}
export PATH="$bin:$PATH"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }

scan-generate --object cylinders --strategy oblique --points 20000 --noise-xy 0.01 \
    --noise-z 0.02 --seed 3 -o "$tmp/scan.xyz" || exit 1
scanpath-split "$tmp/scan.xyz" --plate auto | tds-reduce | path-filter | bend-detect \
    > "$tmp/paths.txt" || exit 1

# 1. the pipe and the chain, same options
path-triangulate "$tmp/paths.txt" --steiner-z first | tee "$tmp/p5.ply" |
    feature-graph --max-turn 40 | tee "$tmp/p6.ply" |
    trim-boundary --boundary "$tmp/pb.txt" -o "$tmp/p7.ply" || exit 1
scanpath-mesh path-triangulate "$tmp/paths.txt" --steiner-z first -o "$tmp/c5.ply" \
    ::: feature-graph --max-turn 40 -o "$tmp/c6.ply" --report "$tmp/c6.json" \
    ::: trim-boundary --boundary "$tmp/cb.txt" -o "$tmp/c7.ply"; rc=$?
check "chain exits 0" '[ $rc = 0 ]'
check "chain: triangulation stream as the pipe's" 'cmp -s "$tmp/p5.ply" "$tmp/c5.ply"'
check "chain: feature-graph stream as the pipe's" 'cmp -s "$tmp/p6.ply" "$tmp/c6.ply"'
check "chain: final mesh as the pipe's" 'cmp -s "$tmp/p7.ply" "$tmp/c7.ply"'
check "chain: boundary file as the pipe's" 'cmp -s "$tmp/pb.txt" "$tmp/cb.txt"'
check "chain: feature-graph report" 'python3 -c "import json,sys; d=json.load(open(\"$tmp/c6.json\")); sys.exit(0 if d[\"tool\"]==\"feature-graph\" and d[\"status\"]==\"ok\" and d[\"feature_graph\"][\"vertices\"]>0 else 1)"'
# stdin to stdout, a chain that starts at feature-graph, and one stage alone
scanpath-mesh path-triangulate --steiner-z first ::: feature-graph --max-turn 40 \
    ::: trim-boundary --boundary "$tmp/sb.txt" < "$tmp/paths.txt" > "$tmp/s7.ply"
check "chain: stdin to stdout" 'cmp -s "$tmp/p7.ply" "$tmp/s7.ply"'
scanpath-mesh feature-graph "$tmp/p5.ply" --max-turn 40 ::: trim-boundary -o "$tmp/f7.ply" \
    --boundary "$tmp/fb.txt"
check "chain from feature-graph" 'cmp -s "$tmp/p7.ply" "$tmp/f7.ply"'
scanpath-mesh feature-graph "$tmp/p5.ply" --max-turn 40 -o "$tmp/f6.ply"
check "one stage alone = the tool" 'cmp -s "$tmp/p6.ply" "$tmp/f6.ply"'
# trim-boundary's other formats through the chain
trim-boundary "$tmp/p6.ply" --format obj -o "$tmp/p7.obj"
scanpath-mesh feature-graph "$tmp/p5.ply" --max-turn 40 ::: trim-boundary --format obj \
    -o "$tmp/c7.obj"
check "chain: obj as the tool's" 'cmp -s "$tmp/p7.obj" "$tmp/c7.obj"'

# 2. usage errors: exit 2 before any work, named after the stage, no output
scanpath-mesh path-triangulate "$tmp/paths.txt" ::: feature-graph --no-such -o "$tmp/u6.ply" \
    ::: trim-boundary -o "$tmp/u7.ply" 2> "$tmp/err"; rc=$?
check "bad option in a later stage exits 2" '[ $rc = 2 ]'
check "bad option names its stage" 'grep -q "^feature-graph: " "$tmp/err"'
check "bad option: nothing written" '[ ! -e "$tmp/u6.ply" ] && [ ! -e "$tmp/u7.ply" ]'
scanpath-mesh trim-boundary ::: feature-graph < "$tmp/p5.ply" > /dev/null 2> "$tmp/err"; rc=$?
check "stages out of order exit 2" '[ $rc = 2 ] && grep -q "out of order" "$tmp/err"'
scanpath-mesh path-triangulate ::: feature-graph "$tmp/p5.ply" < "$tmp/paths.txt" \
    > /dev/null 2> "$tmp/err"; rc=$?
check "INPUT on a later stage exits 2" '[ $rc = 2 ] && grep -q "only the first stage" "$tmp/err"'
scanpath-mesh nonsense 2> "$tmp/err"; rc=$?
check "unknown stage exits 2" '[ $rc = 2 ] && grep -q "unknown stage" "$tmp/err"'
scanpath-mesh path-triangulate ::: 2> "$tmp/err" < /dev/null; rc=$?
check "trailing ::: exits 2" '[ $rc = 2 ]'
scanpath-mesh > /dev/null 2>&1; rc=$?
check "no stage exits 2" '[ $rc = 2 ]'

# 3. a data error stops the chain: exit 1, file:line, nothing written (old output kept)
{ head -n 30 "$tmp/paths.txt"; echo "1.0 2.0 x"; } > "$tmp/bad.txt"
echo keep > "$tmp/k7.ply"
scanpath-mesh path-triangulate "$tmp/bad.txt" ::: feature-graph ::: trim-boundary \
    -o "$tmp/k7.ply" 2> "$tmp/err"; rc=$?
check "data error exits 1" '[ $rc = 1 ]'
check "data error: stage, file and line" 'grep -q "^path-triangulate: .*bad.txt:31: " "$tmp/err"'
check "data error: old output kept" '[ "$(cat "$tmp/k7.ply")" = keep ]'
check "data error: no temporary left" '[ -z "$(ls "$tmp" | grep "\.tmp")" ]'
# an empty path stream: a clear error from the triangulator, not a crash
scanpath-mesh path-triangulate ::: trim-boundary < /dev/null > /dev/null 2> "$tmp/err"; rc=$?
check "empty input: exit 0 or 1, no crash" '[ $rc = 0 ] || [ $rc = 1 ]'

# 4. scan2mesh: one process (default) and the separate tools give the same bytes
s2m="$src/scripts/scan2mesh"
SCANPATH_BIN=$bin "$s2m" "$tmp/scan.xyz" -o "$tmp/m1.ply" --boundary "$tmp/b1.txt" \
    --keep "$tmp/k1" --feature-opt '--max-turn 40'; rc1=$?
SCANPATH_BIN=$bin "$s2m" "$tmp/scan.xyz" -o "$tmp/m2.ply" --boundary "$tmp/b2.txt" \
    --keep "$tmp/k2" --feature-opt '--max-turn 40' --separate; rc2=$?
check "scan2mesh both ways exit 0" '[ $rc1 = 0 ] && [ $rc2 = 0 ]'
check "scan2mesh: same mesh" 'cmp -s "$tmp/m1.ply" "$tmp/m2.ply"'
check "scan2mesh: same boundary" 'cmp -s "$tmp/b1.txt" "$tmp/b2.txt"'
check "scan2mesh --keep: same intermediate meshes" 'cmp -s "$tmp/k1/5-triangulate.ply" "$tmp/k2/5-triangulate.ply" && cmp -s "$tmp/k1/6-features.ply" "$tmp/k2/6-features.ply"'
v=$(SCANPATH_BIN=$bin "$s2m" --version); rc=$?
check "scan2mesh --version: the tools' version" '[ $rc = 0 ] && [ "$v" = "scan2mesh $(scanpath-split --version | cut -d" " -f2)" ]'
# compute-phase progress (--progress: drawn on stderr even off a terminal) leaves the data alone
path-triangulate "$tmp/paths.txt" --steiner-z first --progress 2> /dev/null |
    feature-graph --max-turn 40 --progress 2> /dev/null |
    trim-boundary --boundary "$tmp/gb.txt" -o "$tmp/g7.ply" --progress 2> /dev/null
check "--progress: same mesh and boundary" 'cmp -s "$tmp/p7.ply" "$tmp/g7.ply" && cmp -s "$tmp/pb.txt" "$tmp/gb.txt"'
mesh-compare "$tmp/p7.ply" "$tmp/p5.ply" > "$tmp/mc1.txt" &&
    mesh-compare "$tmp/p7.ply" "$tmp/p5.ply" --progress > "$tmp/mc2.txt" 2> /dev/null
check "mesh-compare --progress: same figures" 'cmp -s "$tmp/mc1.txt" "$tmp/mc2.txt"'
SCANPATH_BIN=$bin "$s2m" "$tmp/scan.xyz" -o "$tmp/m3.ply" --feature-opt '--crease-angle 500' \
    2> "$tmp/err"; rc=$?
check "scan2mesh names the failing stage inside scanpath-mesh" '[ $rc = 1 ] && grep -q "stage feature-graph failed (exit 2)" "$tmp/err" && [ ! -e "$tmp/m3.ply" ]'

# 5. bend-detect: the same paths with one thread, one worker beside the reader, three
# (the history line names the option), also with its per-path batch (--recompute-stats)
scanpath-split "$tmp/scan.xyz" --plate auto | tds-reduce | path-filter > "$tmp/filtered.txt" || exit 1
for t in 1 2 4; do
    bend-detect --threads "$t" --all-valuations "$tmp/filtered.txt" | grep -v '^# history' > "$tmp/b$t.txt"
    bend-detect --threads "$t" --recompute-stats "$tmp/filtered.txt" | grep -v '^# history' > "$tmp/r$t.txt"
done
check "bend-detect: 2 threads as 1" 'cmp -s "$tmp/b1.txt" "$tmp/b2.txt" && cmp -s "$tmp/r1.txt" "$tmp/r2.txt"'
check "bend-detect: 4 threads as 1" 'cmp -s "$tmp/b1.txt" "$tmp/b4.txt" && cmp -s "$tmp/r1.txt" "$tmp/r4.txt"'
check "bend-detect: feature points found" '[ "$(awk "!/^[#>]/ && \$5 != 0" "$tmp/b1.txt" | wc -l)" -gt 10 ]'
exit $fail
