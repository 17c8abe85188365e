#!/usr/bin/env bash
# Faults mid-run, for every tool and the chains: output to a full device (/dev/full), to a
# full file system (a 256 KiB tmpfs, when this user may mount one), to a missing or
# read-only directory; a reader closing the pipe early; SIGINT/SIGTERM in the middle of a
# run; a stream cut off upstream. Always: a clear message, a non-zero status (0 only for
# the closed pipe), no partial or temporary file left behind.
set -u
bin=${SCANPATH_BIN:?}
src=$(cd "$(dirname "$0")/../.." && pwd)
export PATH="$bin:$src/scripts:$PATH"
export SCANPATH_BIN="$bin"
tmp=$(mktemp -d)
small=$tmp/small
cleanup() { mountpoint -q "$small" 2>/dev/null && umount "$small"; rm -rf "$tmp"; }
trap cleanup EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }
leftovers() { find "$1" -name '*.tmp.*' -o -name '.*.scan2mesh.*' | head -3; }

scan-generate --object piston --strategy oblique --points 20000 --seed 3 -o "$tmp/scan.xyz" ||
    exit 1
scanpath-split "$tmp/scan.xyz" --plate auto -o "$tmp/split.txt" || exit 1
tds-reduce "$tmp/split.txt" -o "$tmp/red.txt" || exit 1
path-filter "$tmp/red.txt" | bend-detect -o "$tmp/bend.txt" || exit 1
path-triangulate "$tmp/bend.txt" -o "$tmp/tri.ply" || exit 1
feature-graph "$tmp/tri.ply" -o "$tmp/feat.ply" || exit 1
loop=$src/testdata/mesh-segment/loop-small

# every tool with an input that succeeds; OUT = its output file
runs=(
    "scanpath-split $tmp/scan.xyz --plate auto -o OUT"
    "tds-reduce $tmp/split.txt -o OUT"
    "path-filter $tmp/red.txt -o OUT"
    "bend-detect $tmp/red.txt -o OUT"
    "path-triangulate $tmp/bend.txt -o OUT"
    "feature-graph $tmp/tri.ply -o OUT"
    "trim-boundary $tmp/feat.ply -o OUT"
    "mesh-info $tmp/feat.ply -o OUT"
    "mesh-compare $tmp/feat.ply $tmp/feat.ply -o OUT"
    "mesh-segment $loop/input.txt --points $loop/points.xyz -o OUT"
    "scan-plot $tmp/bend.txt -o OUT"
    "scan-generate --object roof --points 5000 -o OUT"
    "scanpath-paths scanpath-split $tmp/scan.xyz ::: tds-reduce ::: path-filter ::: bend-detect -o OUT"
    "scanpath-mesh path-triangulate $tmp/bend.txt ::: feature-graph ::: trim-boundary -o OUT"
    "scan2mesh $tmp/scan.xyz -o OUT"
)
name_of() { set -- $1; echo "$1"; }
q() { [ "$1" = scan2mesh ] || echo -q; } # scan2mesh is quiet unless -v

# /dev/full as -o, and as stdout
for r in "${runs[@]}"; do
    t=$(name_of "$r")
    ${r//OUT//dev/full} $(q "$t") > /dev/null 2> "$tmp/err"; rc=$?
    check "$t -o /dev/full: status $rc, expected 1" '[ $rc = 1 ]'
    check "$t -o /dev/full: message ($(head -c 200 "$tmp/err"))" \
        'grep -q "/dev/full: No space left on device" "$tmp/err"'
    check "/dev/full is still a device after $t" '[ -c /dev/full ]'
    ${r//-o OUT/} $(q "$t") > /dev/full 2> "$tmp/err"; rc=$?
    check "$t > /dev/full: status $rc, expected 1" '[ $rc = 1 ]'
    check "$t > /dev/full: message" 'grep -q "No space left on device" "$tmp/err"'
done

# missing directory
for r in "${runs[@]}"; do
    t=$(name_of "$r")
    ${r//OUT/$tmp/no/such/dir/out} $(q "$t") > /dev/null 2> "$tmp/err"; rc=$?
    check "$t -o missing dir: status $rc" '[ $rc = 1 ]'
    check "$t -o missing dir: message ($(head -c 200 "$tmp/err"))" \
        'grep -qi "no such file or directory\|cannot" "$tmp/err"'
done

# a full file system and a read-only one: a small tmpfs, when mounting is allowed
mkdir -p "$small"
if mount -t tmpfs -o size=256k tmpfs "$small" 2>/dev/null; then
    for r in "${runs[@]}"; do
        t=$(name_of "$r")
        case $t in mesh-info|mesh-compare|mesh-segment) continue ;; esac # small outputs
        rm -rf "${small:?}"/*
        head -c 200000 /dev/zero > "$small/filler"
        ${r//OUT/$small/out} $(q "$t") > /dev/null 2> "$tmp/err"; rc=$?
        check "$t on a full tmpfs: status $rc" '[ $rc = 1 ]'
        check "$t on a full tmpfs: message ($(head -c 200 "$tmp/err"))" \
            'grep -q "No space left on device" "$tmp/err"'
        check "$t on a full tmpfs: nothing left" '[ ! -e "$small/out" ] && [ -z "$(leftovers "$small")" ]'
    done
    rm -rf "${small:?}"/*
    mount -o remount,ro "$small"
    for r in "${runs[@]}"; do
        t=$(name_of "$r")
        ${r//OUT/$small/out} $(q "$t") > /dev/null 2> "$tmp/err"; rc=$?
        check "$t -o read-only dir: status $rc" '[ $rc = 1 ]'
        check "$t -o read-only dir: message ($(head -c 200 "$tmp/err"))" \
            'grep -qi "read-only file system\|permission denied" "$tmp/err"'
    done
    umount "$small"
else
    echo "faults: cannot mount a tmpfs here: full and read-only file systems not tested"
fi

# a reader that closes the pipe early: quiet, status 0
for r in "${runs[@]}"; do
    t=$(name_of "$r")
    case $t in mesh-compare|mesh-info) continue ;; esac # a few lines only
    ${r//-o OUT/} $(q "$t") 2> "$tmp/err" | head -c 10 > /dev/null
    rc=${PIPESTATUS[0]}
    check "$t | head: status $rc, expected 0" '[ $rc = 0 ]'
    check "$t | head: quiet ($(head -c 200 "$tmp/err"))" '[ ! -s "$tmp/err" ]'
done

# SIGTERM and SIGINT mid-run: the input is a pipe that stays open, so the tool is still
# reading (or waiting) when the signal comes. Status 128 + signal, no output, no temporary.
mkdir -p "$tmp/sig"
set -m # background jobs in their own process groups: SIGINT is not ignored there
for sig in TERM INT; do
    for r in "${runs[@]}"; do
        t=$(name_of "$r")
        case $t in scan-generate|mesh-info|mesh-compare|mesh-segment|trim-boundary|feature-graph) continue ;; esac
        in=$(set -- $r; echo "$2")
        [ "$t" = scanpath-paths ] || [ "$t" = scanpath-mesh ] && in=$(set -- $r; echo "$3")
        line=${r//OUT/$tmp/sig/out}
        line=${line/ $in / - }
        rm -f "$tmp/sig"/*
        ( cat "$in"; sleep 20 ) | $line $(q "$t") 2> "$tmp/err" &
        job=$!
        sleep 1
        kill -s "$sig" -- -"$job" 2>/dev/null # the whole pipeline, as a terminal's ^C does
        wait "$job"; rc=$?
        case $sig in TERM) want=143 ;; INT) want=130 ;; esac
        check "$t SIG$sig: status $rc, expected $want" '[ $rc = $want ]'
        check "$t SIG$sig: nothing left ($(ls "$tmp/sig"))" '[ -z "$(ls -A "$tmp/sig")" ]'
    done
done
set +m

# a stream cut off upstream: the reader says so (paths: the end line; PLY: the counts)
head -n 2000 "$tmp/split.txt" > "$tmp/cut.txt"
for t in tds-reduce path-filter bend-detect path-triangulate scan-plot; do
    $t "$tmp/cut.txt" -o "$tmp/o" -q 2> "$tmp/err"; rc=$?
    check "$t on a cut stream: status $rc" '[ $rc = 1 ]'
    check "$t on a cut stream: message ($(cat "$tmp/err"))" 'grep -q "cut.txt:2000: truncated" "$tmp/err"'
done
head -n 3000 "$tmp/feat.ply" > "$tmp/cut.ply"
for t in feature-graph trim-boundary mesh-info; do
    $t "$tmp/cut.ply" -o "$tmp/o" -q 2> "$tmp/err"; rc=$?
    check "$t on a cut PLY: status $rc" '[ $rc = 1 ] && grep -q "truncated PLY" "$tmp/err"'
done
# an upstream stage that died before writing anything: an empty input is said (a warning;
# an error with --strict)
for t in tds-reduce path-filter bend-detect path-triangulate; do
    : > "$tmp/empty"
    $t -o "$tmp/o" < "$tmp/empty" 2> "$tmp/err"; rc=$?
    check "$t on empty input: status $rc, warned" '[ $rc = 0 ] && grep -q "empty input" "$tmp/err"'
    $t -o "$tmp/o2" --strict < "$tmp/empty" 2> /dev/null; rc=$?
    check "$t --strict on empty input: status $rc" '[ $rc = 1 ] && [ ! -e "$tmp/o2" ]'
done

exit $fail
