# scripts/eval-tls on the truth meshes of small scanner-scene scans (docs/scan-scenes.md):
# the figures of a mesh that follows the scene exactly — all area on the
# surface, no bridging triangle on the sphere — independent of the meshing pipeline.
set -euo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for scene in tls-sphere tls-plane-box range-blob; do
    scan-generate --scene "$scene" --points 1500 --seed 4 -o "$tmp/s.xyz" --truth "$tmp/s" -q
    eval-tls "$tmp/s" --points "$tmp/s.xyz" --write-truth-mesh "$tmp/t.ply"
    eval-tls "$tmp/s" "$tmp/t.ply"
done
