#!/bin/bash
# The images a refactoring must leave byte-identical: every shipped scene, a generated terrain,
# 300 generated spheres and tests/scenes/every-kind.json (transformed spheres, boxes, a mesh,
# CSG, glass), each in 21 modes (the primary modes, the grid and its fills, the views,
# anti-aliasing, the SIMD targets, the optimisation switches, the ID pass's proxies, Embree),
# at 160x120, with their md5 sums in OUTDIR/sums.txt. Compare two builds:
#   scripts/image-sums.sh old/paprsek /tmp/a; scripts/image-sums.sh build/paprsek /tmp/b
#   diff /tmp/a/sums.txt /tmp/b/sums.txt
set -eu
bin=$(realpath "$1")
out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
"$bin" generate terrain --triangles 20000 -o "$out/terrain.ply" >/dev/null
"$bin" generate spheres --count 300 -o "$out/spheres.json" >/dev/null
modes=("--primary trace" "--primary id-raw" "--primary id-fallback" "--primary id-exact"
    "--subsample 80x60" "--subsample 20x15 --fill cpu" "--subsample 8 --fill exact"
    "--view id" "--view normal" "--view depth" "--view cost" "--view grid --subsample 40x30"
    "--spp 4" "--spp 4 --adaptive-spp" "--no-shadow-packets --no-occluder-lists"
    "--simd scalar" "--simd avx2" "--no-precompute --no-camera-space" "--no-bvh --no-any-hit"
    "--tess auto --proxy circumscribed" "--embree")
failed=0
for scene in "$root"/assets/scenes/*.json "$out/terrain.ply" "$out/spheres.json" \
    "$root/tests/scenes/every-kind.json"; do
    name=$(basename "${scene%.*}")
    i=0
    for m in "${modes[@]}"; do
        i=$((i + 1))
        # shellcheck disable=SC2086
        if ! "$bin" render "$scene" -q --size 160x120 $m -o "$out/$name-$i.png" 2>>"$out/errors.txt"; then
            echo "image-sums: $name $m failed (see $out/errors.txt)" >&2
            failed=1
        fi
    done
done
(cd "$out" && md5sum ./*.png >sums.txt)
echo "image-sums: $(wc -l <"$out/sums.txt") images -> $out/sums.txt"
exit $failed
