#!/usr/bin/env bash
# run-pipeline-golden.sh CASE_DIR — run CASE_DIR/run.sh (a shell pipeline of our tools, with
# SCANPATH_BIN on PATH and the case dir as working directory) twice, and diff its stdout with
# CASE_DIR/expected.out byte for byte. UPDATE_GOLDEN=1 re-blesses.
set -u
dir=$(cd "$1" && pwd)
root=$(cd "$(dirname "$0")/.." && pwd)
bin=${SCANPATH_BIN:-$root/build/release}
export PATH="$bin:$root/scripts:$PATH"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$dir"
bash run.sh > "$tmp/a" 2> "$tmp/a.err"; rc=$?
if [ "${UPDATE_GOLDEN:-0}" = 1 ]; then
    cp "$tmp/a" expected.out; echo "blessed pipelines/$(basename "$dir") (rc $rc)"; exit 0
fi
fail=0
[ "$rc" = 0 ] || { echo "run.sh exited $rc"; cat "$tmp/a.err"; fail=1; }
cmp -s "$tmp/a" expected.out || { echo "output differs:"; diff expected.out "$tmp/a" | head -20; fail=1; }
bash run.sh > "$tmp/b" 2>/dev/null
cmp -s "$tmp/a" "$tmp/b" || { echo "second run differs"; fail=1; }
exit $fail
