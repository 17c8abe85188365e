#!/usr/bin/env bash
# GMT must read our path streams: gmtconvert and gmtinfo see the same number of segments and
# records; and our tools read GMT's own multisegment output back (no header of ours).
set -eu
bin=${SCANPATH_BIN:?}
src=${SCANPATH_SOURCE:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cd "$tmp"
export HOME="$tmp"   # gmt writes a session dir under $HOME/.gmt
cat > pts.xyz <<'PTS'
0 0 1
1 0 1.5
2 0 2
3 0 2.5
0 1 1
1 1 1.25
2 1 1.5
3 1 1.75
0 2 3
1 2 3
2 2 3
3 2 3
PTS
"$bin/scanpath-split" pts.xyz --plate 1.1 -o paths.txt
ours=$(grep -c '^>' paths.txt)
recs=$(grep -vc -e '^>' -e '^#' paths.txt)
[ "$ours" = 3 ] || { echo "expected 3 paths, got $ours"; cat paths.txt; exit 1; }
# gmtinfo: -A with segments; count segments by asking gmtconvert to write one line per segment
gsegs=$(gmt gmtconvert paths.txt -El | grep -c '^>')
[ "$gsegs" = "$ours" ] || { echo "gmtconvert -El sees $gsegs segments, we wrote $ours"; exit 1; }
info=$(gmt gmtinfo paths.txt -C)
ncols=$(echo "$info" | wc -w)
[ "$ncols" -ge 6 ] || { echo "gmtinfo -C: '$info'"; exit 1; }
ginfo=$(gmt gmtinfo paths.txt)
echo "$ginfo" | grep -q "N = $recs" || { echo "gmtinfo: $ginfo (expected N = $recs)"; exit 1; }
isegs=$(gmt gmtinfo -As -C paths.txt | wc -l)
[ "$isegs" = "$ours" ] || { echo "gmtinfo -As sees $isegs segments, we wrote $ours"; exit 1; }
# GMT's own rewrite (no scanpath header) must be readable by a path-reading tool.
gmt gmtconvert paths.txt -o0,1,2 > gmt.txt
if [ -x "$bin/tds-reduce" ]; then
    "$bin/tds-reduce" gmt.txt --epsilon 0 -o back.txt
    [ "$(grep -c '^>' back.txt)" = "$ours" ] || { echo "tds-reduce read wrong segments"; exit 1; }
fi
echo "gmt interop ok: $ours segments, $recs records"
