# scan2mesh on a small generated roof (oblique scan lines, noise), then the acceptance figures.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scan-generate --object roof --strategy oblique --points 8000 --noise-xy 0.01 --noise-z 0.01 \
    --seed 2 -o "$tmp/scan.xyz" --truth "$tmp/scan"
scan2mesh "$tmp/scan.xyz" -o "$tmp/mesh.ply" --boundary "$tmp/outline.txt"
eval-mesh "$tmp/mesh.ply" --truth "$tmp/scan.truth"
echo "boundary loops $(grep -c '^>' "$tmp/outline.txt")"
