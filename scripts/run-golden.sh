#!/usr/bin/env bash
# run-golden.sh TOOL CASE_DIR — run one golden case and diff it byte for byte.
#
# CASE_DIR/cmd          one line: the tool's arguments (relative file names resolve in CASE_DIR)
# CASE_DIR/input.txt    optional: fed on stdin; if cmd names no input, a second run passes it
#                       as a file argument and must give the same bytes
# CASE_DIR/expected.out expected stdout
# CASE_DIR/expected.rc  optional expected exit status (default 0)
# CASE_DIR/expected.err optional: each line must appear in stderr
# UPDATE_GOLDEN=1 rewrites expected.out (and expected.rc when not 0).
# SCANPATH_BIN: directory holding the tools (default build/release).
set -u
tool=$1
dir=$(cd "$2" && pwd)
bin=${SCANPATH_BIN:-$(cd "$(dirname "$0")/.." && pwd)/build/release}
bin=$(cd "$bin" && pwd)
exe="$bin/$tool"
[ -x "$exe" ] || { echo "run-golden: no executable $exe"; exit 1; }
cd "$dir"
args=$(head -n 1 cmd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
want_rc=0
[ -f expected.rc ] && want_rc=$(cat expected.rc)

run() { # $1 = output file, rest = extra args
    local out=$1; shift
    if [ -f input.txt ]; then
        eval "\"$exe\" $args \"\$@\"" < input.txt > "$out" 2> "$out.err"
    else
        eval "\"$exe\" $args \"\$@\"" < /dev/null > "$out" 2> "$out.err"
    fi
    echo $? > "$out.rc"
}

run "$tmp/a"
rc=$(cat "$tmp/a.rc")
if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then
    cp "$tmp/a" expected.out
    if [ "$rc" != 0 ]; then echo "$rc" > expected.rc; else rm -f expected.rc; fi
    echo "run-golden: blessed $tool/$(basename "$dir") (rc $rc)"
    exit 0
fi
fail=0
if [ "$rc" != "$want_rc" ]; then
    echo "run-golden: exit status $rc, expected $want_rc"; cat "$tmp/a.err"; fail=1
fi
if ! cmp -s "$tmp/a" expected.out; then
    echo "run-golden: output differs from expected.out:"; diff expected.out "$tmp/a" | head -20; fail=1
fi
if [ -f expected.err ]; then
    while IFS= read -r line; do
        grep -qF -- "$line" "$tmp/a.err" || { echo "run-golden: stderr lacks: $line"; fail=1; }
    done < expected.err
fi
# Second run: same bytes again (determinism), and as a file argument when input is stdin.
if [ -f input.txt ] && ! grep -q 'input.txt' cmd; then
    eval "\"$exe\" $args input.txt" > "$tmp/b" 2> "$tmp/b.err"
    [ "$(cat "$tmp/a.rc")" = "$?" ] || true
else
    run "$tmp/b"
fi
if ! cmp -s "$tmp/a" "$tmp/b"; then
    echo "run-golden: second run (file argument / repeat) differs"; diff "$tmp/a" "$tmp/b" | head; fail=1
fi
exit $fail
