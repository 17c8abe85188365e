# A TLS sphere target in the scanner's own frame (vertical sweeps restarting at the bottom):
# scan2mesh --frame auto picks the spherical frame, the mesh comes out in world coordinates,
# one cap near the true sphere (centre 7000,0,0, radius 50).
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scan-generate --scene tls-sphere --points 1500 --seed 3 -o "$tmp/scan.xyz"
scanpath-split "$tmp/scan.xyz" --frame auto --plate auto --report "$tmp/split.json" > "$tmp/split.txt"
grep -o '"chosen": "[a-z]*"' "$tmp/split.json"
grep '^# stats: .*frame=' "$tmp/split.txt" | grep -o 'frame=[a-z]*'
scan2mesh "$tmp/scan.xyz" --frame auto -o "$tmp/mesh.ply" --boundary "$tmp/outline.txt"
mesh-info "$tmp/mesh.ply" | grep -E '^(components|boundary):' | sed 's/length [0-9.e+-]*/length L/'
# every vertex within 3 mm of the sphere (range noise 0.5 mm), in world coordinates
awk 'f && NF >= 3 && n < nv { d = sqrt(($1-7000)^2 + $2^2 + $3^2) - 50; if (d < 0) d = -d;
     if (d > m) m = d; n++ } /^element vertex/ { nv = $3 } /^end_header/ { f = 1 }
     END { print (m < 3 ? "vertices on the sphere" : "vertex off the sphere by " m) }' "$tmp/mesh.ply"
grep -c 'scanner_frame=spherical' "$tmp/mesh.ply"
# the separate tools (the frame travels through the PLY mesh header between processes)
scan2mesh "$tmp/scan.xyz" --frame auto --separate -o "$tmp/mesh2.ply" --boundary "$tmp/outline2.txt"
cmp -s "$tmp/mesh.ply" "$tmp/mesh2.ply" && echo "separate tools: same bytes"
