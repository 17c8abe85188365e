#!/usr/bin/env bash
# The hostile corpus (testdata/bad/, plus big cases made here) against every tool that reads
# input. For every (file, tool):
#   - the exit status is 0 or 1 (never a crash, a signal, a hang: 120 s per run), and the
#     status listed in testdata/bad/EXPECT when the pair is listed there;
#   - status 1: stderr (-q) is exactly one line "tool: FILE[:LINE]: what is wrong", naming the
#     file, and neither the -o file nor a temporary is left;
#   - status 0: the -o file exists.
# HOSTILE_TABLE=FILE also writes the observed table (markdown) for docs/robustness.md.
# HOSTILE_BIG=0 leaves out the big generated cases (10^6 points, 1 GiB line, ...).
set -u
bin=${SCANPATH_BIN:?}
src=$(cd "$(dirname "$0")/../.." && pwd)
bad=$src/testdata/bad
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
loop=$src/testdata/mesh-segment/loop-small

# the big cases, made at run time (not stored)
big=$tmp/big
mkdir -p "$big"
if [ "${HOSTILE_BIG:-1}" = 1 ]; then
    python3 - "$big" <<'PY'
import sys, math
d = sys.argv[1]
with open(d + "/points-1e6-identical.xyz", "w") as f:
    f.write("12.5 3.25 0.125\n" * 1000000)
# one path crossing itself 10^4 times: out along y = 0, back in a zigzag across it
with open(d + "/paths-self-crossing-1e4.txt", "w") as f:
    f.write("# scanpath-paths v1 end-line\n# columns: x y z\n> path=0\n")
    n = 20000
    for i in range(10000):
        f.write("%r 0 0\n" % (i * 0.01))
    for i in range(10000):
        f.write("%r %r 0.5\n" % ((9999 - i) * 0.01 + 0.005, 0.01 if i % 2 else -0.01))
    f.write("# end: paths=1 points=%d\n" % n)
# a UTM-like offset: 5e6 m with mm detail (raster of a bump)
with open(d + "/points-utm-offset.xyz", "w") as f:
    for j in range(60):
        for i in range(200):
            x, y = i * 0.05, j * 0.2
            z = 0.3 * math.exp(-((x - 5) ** 2 + (y - 6) ** 2) / 4)
            f.write("%.3f %.3f %.4f\n" % (500000 + x, 5000000 + y, 120 + z))
PY
    truncate -s 1G "$big/line-1GiB.xyz" # one line of NUL bytes, no disk blocks
fi

# tool -> command line; IN = the hostile file, OUT = the output file
cmdline() {
    case $1 in
        scanpath-split|tds-reduce|path-filter|bend-detect|path-triangulate|feature-graph|trim-boundary|mesh-info)
            echo "$1 IN -o OUT" ;;
        scan-plot) echo "scan-plot IN -o OUT" ;;
        mesh-compare) echo "mesh-compare IN $loop/input.txt -o OUT" ;;
        mesh-segment) echo "mesh-segment IN --points $loop/points.xyz -o OUT" ;;
        mesh-segment-points) echo "mesh-segment $loop/input.txt --points IN -o OUT" ;;
        scanpath-paths) echo "scanpath-paths tds-reduce IN -q ::: path-filter -q ::: bend-detect -o OUT" ;;
        scanpath-mesh) echo "scanpath-mesh path-triangulate IN -q ::: feature-graph -q ::: trim-boundary -o OUT" ;;
        scanpath-mesh-ply) echo "scanpath-mesh feature-graph IN -q ::: trim-boundary -o OUT" ;;
    esac
}
tools="scanpath-split tds-reduce path-filter bend-detect path-triangulate feature-graph
       trim-boundary mesh-info mesh-compare mesh-segment mesh-segment-points scan-plot
       scanpath-paths scanpath-mesh scanpath-mesh-ply"
group_of() {
    case $1 in
        scanpath-split|mesh-segment-points) echo points ;;
        tds-reduce|path-filter|bend-detect|path-triangulate|scan-plot|scanpath-paths|scanpath-mesh) echo paths ;;
        *) echo mesh ;;
    esac
}

expect_rc() { # file tool -> expected status from EXPECT (group, "*" or a list a,b,c), or empty
    awk -v f="$1" -v g="$(group_of "$2")" -v t="$2" '
        $1 == f && ($2 == g || $2 == "*" || index("," $2 ",", "," t ",")) { print $3; exit }' \
        "$bad/EXPECT"
}

table=${HOSTILE_TABLE:-}
[ -n "$table" ] && { printf '| input |'; for t in $tools; do printf ' %s |' "$t"; done; echo;
                     printf '|---|'; for t in $tools; do printf -- '---|'; done; echo; } > "$table"
runs=0
for f in "$bad"/* "$big"/*; do
    [ -e "$f" ] || continue
    name=$(basename "$f")
    case $name in *.py|EXPECT|README.md) continue ;; esac
    row="| $name |"
    for t in $tools; do
        exe=${t%-points}; exe=${exe%-ply}
        [ -x "$bin/$exe" ] || continue
        out=$tmp/out/$t.out
        rm -rf "$tmp/out"; mkdir -p "$tmp/out"
        want=$(expect_rc "$name" "$t")
        if [ "$want" = open ]; then # a known open finding (docs/robustness.md): not run
            echo "hostile: $t on $name skipped: open finding, see docs/robustness.md"
            row="$row open |"
            continue
        fi
        line=$(cmdline "$t"); line=${line//IN/$f}; line=${line//OUT/$out}
        # shellcheck disable=SC2086
        timeout 120 "$bin"/$line -q > /dev/null 2> "$tmp/err" < /dev/null
        rc=$?
        runs=$((runs + 1))
        what="$t on $name"
        # a chain: the later stages say that the stage before failed (a consequence, as a
        # pipe's reader says its stream was cut); the first line is the cause
        nl=$(grep -vc "the stage before failed" "$tmp/err")
        if [ $rc != 0 ] && [ $rc != 1 ]; then
            echo "FAIL: $what: exit status $rc"; head -3 "$tmp/err"; fail=1
        fi
        if [ -n "$want" ] && [ "$want" != "$rc" ]; then
            echo "FAIL: $what: exit status $rc, expected $want"; head -3 "$tmp/err"; fail=1
        fi
        if [ $rc = 1 ]; then
            if [ "$nl" != 1 ]; then
                echo "FAIL: $what: $nl lines on stderr, expected one"; head -5 "$tmp/err"; fail=1
            elif ! grep -q "^[a-z-]*: .*$name" "$tmp/err"; then
                echo "FAIL: $what: the message does not name the file: $(cat "$tmp/err")"; fail=1
            fi
            if [ -n "$(ls -A "$tmp/out")" ]; then
                echo "FAIL: $what: left $(ls "$tmp/out") behind"; fail=1
            fi
            msg=$(sed "s|$bad/||; s|$big/||; s/|/\\\\|/g" "$tmp/err" | cut -c1-90)
            row="$row 1: ${msg#*: } |"
        elif [ $rc = 0 ]; then
            [ -e "$out" ] || { echo "FAIL: $what: status 0 but no output file"; fail=1; }
            row="$row 0 |"
        else
            row="$row **$rc** |"
        fi
    done
    [ -n "$table" ] && echo "$row" >> "$table"
done
echo "hostile: $runs runs"
exit $fail
