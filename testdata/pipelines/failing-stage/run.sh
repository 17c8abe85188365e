# A stage that fails stops scan2mesh, which names it and exits 1; no output file appears.
set -uo pipefail
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scan-generate --object steps --strategy raster --points 2000 --seed 1 -o "$tmp/scan.xyz"
scan2mesh "$tmp/scan.xyz" -o "$tmp/mesh.ply" --triangulate-opt '--criterion nonsense' 2> "$tmp/err"
echo "exit $?"
grep -c . "$tmp/err" > /dev/null && tail -n 1 "$tmp/err"
[ -e "$tmp/mesh.ply" ] && echo "mesh written" || echo "no mesh"
