# The seven stages by hand, as docs/scan2mesh.md describes them; counts of the final mesh's
# elements and edge kinds (1 path, 2 ∞, 3 feature, 4 boundary), and its first OFF lines.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scan-generate --object cylinders --strategy raster --points 5000 --seed 1 \
    | scanpath-split --plate auto | tds-reduce | path-filter | bend-detect \
    | path-triangulate | feature-graph --report "$tmp/fg.json" | trim-boundary > "$tmp/mesh.ply"
awk '/^element/ {print $2, $3} /^end_header/ {exit}' "$tmp/mesh.ply"
awk 'BEGIN{h=1} h && /^element vertex/ {nv=$3} h && /^element face/ {nf=$3}
     /^end_header/ {h=0; next} !h {n++; if (n > nv + nf) k[$3]++}
     END {for (i = 1; i <= 4; i++) print "edges of kind", i, k[i] + 0}' "$tmp/mesh.ply"
trim-boundary --format off < "$tmp/mesh.ply" | head -2
tr -d '\n ' < "$tmp/fg.json" | grep -o '"edges":{[^}]*}'
