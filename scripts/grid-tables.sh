#!/usr/bin/env bash
# The thesis's subsampling tables (section 4.4.2), measured on this machine at 640x480, with the
# quality columns the thesis could not measure: PSNR and largest channel error against the
# reference trace, and pixels showing the wrong object. Each row is one `paprsek render
# --frames FRAMES --check` (median frame; fps = 1000 / total ms of ID pass + CPU + present).
#   scripts/grid-tables.sh [FRAMES] [render flags...]     (prints Markdown)
set -euo pipefail
cd "$(dirname "$0")/.."
frames=${1:-5}
shift || true
out=/tmp/paprsek-grid-table.png

# The thesis's scenes; scene 2 also at reflection depth 1, which the thesis held to for real time
# (3.2.1.3). "NAME|FLAGS".
variants=("scene1|" "scene2|" "scene2|--depth 1")
label() { local f=${1#*|}; echo "${1%%|*}${f:+ (${f#--})}"; }

# row LABEL SCENE FLAGS...: prints "| LABEL | fps | id ms | cpu ms | present ms | rays | tests |
# PSNR | max | wrong |"
row() {
    local label=$1 scene=$2
    shift 2
    local text summary check
    text=$(build/paprsek render "$scene" --frames "$frames" --check -v "$@" -o "$out" | grep -v '^time:')
    summary=$(head -1 <<<"$text")
    check=$(tail -1 <<<"$text")
    local total cpu idms present rays tests psnr max wrong
    total=$(sed -E 's/.*threads, (median of [0-9]+ frames )?([0-9.]+) ms.*/\2/' <<<"$summary")
    cpu=$(sed -E 's/.*\(trace ([0-9.]+) ms\).*/\1/' <<<"$summary")
    idms="-"
    grep -q "id pass" <<<"$summary" && idms=$(sed -E 's/.*id pass ([0-9.]+) ms.*/\1/' <<<"$summary")
    present="-"
    grep -q "present " <<<"$summary" && present=$(sed -E 's/.*present ([0-9.]+) ms.*/\1/' <<<"$summary")
    rays=$(sed -E 's/.*rays: ([0-9]+) primary, ([0-9]+) shadow, ([0-9]+) reflection, ([0-9]+) refraction.*/\1 \2 \3 \4/' <<<"$summary" |
           awk '{print $1 + $2 + $3 + $4}')
    tests=$(sed -E 's/.* ([0-9]+) tests ->.*/\1/' <<<"$summary")
    psnr=$(sed -E 's/.*PSNR ([0-9.inf]+) dB.*/\1/' <<<"$check")
    max=$(sed -E 's/.*max ([0-9]+), PSNR.*/\1/' <<<"$check")
    wrong=$(sed -E 's/.*, ([0-9]+) with a wrong object.*/\1/' <<<"$check")
    printf '| %s | %.1f | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$label" \
        "$(echo "1000 / $total" | bc -l)" "$idms" "$cpu" "$present" "$rays" "$tests" "$psnr" "$max" "$wrong"
}
header() {
    echo "| $1 | fps | ID pass ms | CPU ms | present ms | rays | tests | PSNR dB | max error | wrong-object pixels |"
    echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
}

echo "### Table 4.1: adaptive subsampling, OpenGL against software fill"
echo
header "scene, grid, min square, fill"
for v in "${variants[@]}"; do
    scene=${v%%|*} extra=${v#*|}
    for grid in 20x15 80x60; do
        for min in 1 2 4; do
            for fill in gl cpu; do
                row "$(label "$v") $grid min $min $fill" "assets/scenes/$scene.json" $extra --subsample "$grid" --min-square "$min" --fill "$fill" "$@"
            done
        done
    done
done
echo
echo "### Table 4.2: no subsampling, one ray per pixel block"
echo
header "scene, pixel size"
for v in "${variants[@]}"; do
    scene=${v%%|*} extra=${v#*|}
    for px in 1 2 4; do
        row "$(label "$v") ${px}x$px" "assets/scenes/$scene.json" $extra --pixel-size "$px" "$@"
    done
done
echo
echo "### Table 4.3: grid size (min square 1, cpu fill), with the ID-buffer test and with corners only"
echo
header "scene, grid, test"
for v in "${variants[@]}"; do
    scene=${v%%|*} extra=${v#*|}
    for grid in 20x15 40x30 80x60 160x120 320x240; do
        for test in ids corners; do
            row "$(label "$v") $grid $test" "assets/scenes/$scene.json" $extra --subsample "$grid" --min-square 1 --fill cpu --grid-test "$test" "$@"
        done
    done
done
rm -f "$out"
