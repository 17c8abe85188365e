#!/usr/bin/env bash
# make-pictures.sh [OUTDIR] — the pictures of docs/scan2mesh.md: scan2mesh on the real scans in
# ../shared/testdata-real and on a generated roof, drawn with scan-plot (shaded mesh) and
# screenshot in headless Chromium (PNG next to each SVG). OUTDIR defaults to docs/img.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
bin=${SCANPATH_BIN:-$root/build/release}
export SCANPATH_BIN=$bin
out=${1:-$root/docs/img}
real=${REAL_DATA:-$root/../shared/testdata-real}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
shot() { # svg png
    if ! command -v chromium > /dev/null; then
        command -v rsvg-convert > /dev/null || return 0
        rsvg-convert -w 900 "$1" -o "$2" || echo "make-pictures: conversion of $1 failed"
        return 0
    fi
    chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
        --disable-background-networking --disable-component-update --disable-sync \
        --user-data-dir="$tmp/chrome" --hide-scrollbars --window-size=900,760 \
        --screenshot="$2" "file://$1" > /dev/null 2>&1 || echo "make-pictures: screenshot of $1 failed"
}
run() { # name input units [scan2mesh options]
    local name=$1 in=$2 units=$3; shift 3
    "$root/scripts/scan2mesh" "$in" --units "$units" -o "$tmp/$name.ply" --keep "$tmp/$name" "$@" \
        2> "$tmp/$name.log" || { cat "$tmp/$name.log"; return 1; }
    "$bin/scan-plot" "$tmp/$name.ply" --view shaded -o "$tmp/features-$name.svg"
    shot "$tmp/features-$name.svg" "$out/features-$name.png"
    echo "make-pictures: $name"
}
"$bin/scan-generate" --object roof --strategy oblique --points 50000 --noise-xy 0.01 \
    --noise-z 0.01 --seed 1 -o "$tmp/roof.xyz"
run roof "$tmp/roof.xyz" mm
run roof-delaunay-like "$tmp/roof.xyz" mm --skip features --trim-opt --no-fill
[ -d "$real" ] || { echo "make-pictures: no $real: real scans skipped"; exit 0; }
run lego "$real/lego_knight10b/lego_knight10b.xyz" mm
# Defaults, units only (docs/frames.md): where --plate auto finds no plate, the outline and the
# occlusions are marked from the scan lines.
run bunny "$real/stanford_bun045/stanford_bun045.xyz" m
run lidar "$real/pdal_4_6_crop/pdal_4_6_crop.xyz" ft
run cmm "$real/cmm_ceh_flatness/cmm_ceh_flatness.xyz" mm
# Generated TLS scenes in the scanner's frame (scan-generate --scene), drawn in that frame.
for scene in tls-sphere tls-plane-box; do
    "$bin/scan-generate" --scene "$scene" -o "$tmp/$scene.xyz"
    run "$scene" "$tmp/$scene.xyz" mm --frame auto --trim-opt --keep-frame
done
