#!/usr/bin/env bash
# Behaviour every tool shares: --help with an example, --version, exit codes, no half-written
# output on error, broken pipe is quiet, a 10 MB line is a clear error, stdin/stdout dashes.
set -u
bin=${SCANPATH_BIN:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; fi; }

for exe in "$bin"/scanpath-split "$bin"/tds-reduce "$bin"/path-filter "$bin"/bend-detect \
           "$bin"/path-triangulate "$bin"/feature-graph "$bin"/trim-boundary "$bin"/scan-plot \
           "$bin"/mesh-info "$bin"/mesh-compare "$bin"/mesh-segment "$bin"/segment-eval \
           "$bin"/scan-generate \
           "$bin"/scanpath-mesh "$bin"/scanpath-paths "$bin"/surface-fit; do
    [ -x "$exe" ] || continue
    t=$(basename "$exe")
    out=$("$exe" --help); rc=$?
    check "$t --help exits 0" '[ $rc = 0 ]'
    check "$t --help shows an example" 'echo "$out" | grep -q "Example:"'
    check "$t --help shows exit codes" 'echo "$out" | grep -q "Exit status: 0 ok, 1"'
    v=$("$exe" --version); rc=$?
    check "$t --version" '[ $rc = 0 ] && echo "$v" | grep -q "^$t [0-9]"'
    "$exe" --no-such-option > /dev/null 2> "$tmp/err" < /dev/null; rc=$?
    check "$t unknown option exits 2" '[ $rc = 2 ]'
    check "$t usage error names the tool" 'grep -q "^$t: " "$tmp/err"'
done

S="$bin/scanpath-split"
# 10 MB line
{ echo "1 2 3"; head -c 10000000 /dev/zero | tr '\0' '7'; echo; } > "$tmp/long.xyz"
"$S" "$tmp/long.xyz" -o "$tmp/out.txt" 2> "$tmp/err"; rc=$?
check "10 MB line exits 1" '[ $rc = 1 ]'
check "10 MB line message" 'grep -q "long.xyz:2: line longer than" "$tmp/err"'
check "no output file after an error" '[ ! -e "$tmp/out.txt" ]'
check "no temporary left behind" '[ -z "$(ls "$tmp" | grep tmp)" ]'
# an existing output file is untouched by a failed run
echo keep > "$tmp/keep.txt"
printf '1 2 3\n4 x 6\n' | "$S" -o "$tmp/keep.txt" 2>/dev/null
check "failed run keeps the old output" '[ "$(cat "$tmp/keep.txt")" = keep ]'
# stdin/stdout with '-'
printf '0 0 0\n1 0 0\n2 0 0\n' | "$S" - -o - > "$tmp/dash.txt"; rc=$?
check "dash for stdin and stdout" '[ $rc = 0 ] && grep -q "^> path=0" "$tmp/dash.txt"'
# broken pipe: quiet, exit 0
python3 -c "
for j in range(2000):
    for i in range(100): print(i*0.2, j*0.5, 1)" > "$tmp/big.xyz"
"$S" "$tmp/big.xyz" 2> "$tmp/pipe.err" | head -n 1 > /dev/null
rc=${PIPESTATUS[0]}
check "broken pipe exits 0" '[ $rc = 0 ]'
check "broken pipe is quiet" '[ ! -s "$tmp/pipe.err" ]'
# missing input file
"$S" "$tmp/nope.xyz" 2> "$tmp/err"; rc=$?
check "missing file exits 1" '[ $rc = 1 ] && grep -q "nope.xyz: cannot open" "$tmp/err"'
# --report is valid JSON
"$S" "$tmp/big.xyz" -o "$tmp/p.txt" --report "$tmp/r.json"
check "report is JSON" 'python3 -c "import json,sys; d=json.load(open(\"$tmp/r.json\")); sys.exit(0 if d[\"status\"]==\"ok\" and d[\"split\"][\"paths\"]==2000 else 1)"'
# stdout carries data only: -v logs go to stderr
printf '0 0 0\n1 0 0\n' | "$S" -v 2>/dev/null | grep -q "info" && { echo "FAIL: log on stdout"; fail=1; }
exit $fail
