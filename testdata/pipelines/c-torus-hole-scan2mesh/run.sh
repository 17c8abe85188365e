# scan2mesh on a small generated C-shaped torus (the ring cut open: the central hole and the
# 60° cut are one region of plate), oblique noisy scan lines, then the acceptance figures and
# the check that no mesh area lies farther than half a path spacing off the footprint — a
# triangle spanning the hole or the cut (an ∞-run reaching the triangulation as one ∞-edge,
# a notch filled over the plate) would put area there.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scan-generate --object c-torus --strategy oblique --angle 50 --points 12000 --noise-xy 0.025 \
    --noise-z 0.025 --seed 3 -o "$tmp/scan.xyz" --truth "$tmp/scan"
scan2mesh "$tmp/scan.xyz" -o "$tmp/mesh.ply" --boundary "$tmp/outline.txt"
eval-mesh "$tmp/mesh.ply" --truth "$tmp/scan.truth" > "$tmp/eval.txt"
cat "$tmp/eval.txt"
echo "boundary loops $(grep -c '^>' "$tmp/outline.txt")"
awk '/path spacing/ { s = $(NF - 1) } $1 == "outside_max_distance" { d = $2 }
     $1 == "outside_area_beyond_spacing" { b = $2 }
     END { print "mesh within half a path spacing of the footprint:", (d < s / 2 && b == 0) ? "yes" : "NO" }' \
    "$tmp/eval.txt"
