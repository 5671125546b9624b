#!/usr/bin/env bash
# For every shipped scene at 640x480 and each primary mode: the ID pass, CPU and total time
# (median of RUNS, default 5), the pixels whose buffered ID is wrong and the pixels that differ
# from the reference trace, from `paprsek render --check`. Extra arguments go to every render
# (e.g. --tess 0 or --gl osmesa). Prints a Markdown table.
#   scripts/hybrid-table.sh [RUNS] [render flags...]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
shift || true
echo "| scene | mode | ID pass ms | CPU ms | total ms | triangles | wrong-ID pixels | differing pixels | trusted / fallen back / re-traced |"
echo "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |"
for scene in assets/scenes/{scene1,scene2,scene3,csg,glass,default}.json build/scenes/spheres{1000,10000,100000}.json; do
    name=$(basename "$scene" .json)
    for mode in trace id-raw id-fallback id-exact; do
        lines=()
        for ((i = 0; i < runs; i++)); do
            lines+=("$(build/paprsek render "$scene" --primary "$mode" -v "$@" -o /tmp/paprsek-hybrid.png | head -1)")
        done
        median=$(printf '%s\n' "${lines[@]}" | sed -E 's/.*threads, (median of [0-9]+ frames )?([0-9.]+) ms.*/\2 &/' | sort -n |
                 sed -n "$(((runs + 1) / 2))p" | cut -d' ' -f2-)
        total=$(sed -E 's/.*threads, (median of [0-9]+ frames )?([0-9.]+) ms.*/\2/' <<<"$median")
        cpu=$(sed -E 's/.*\(trace ([0-9.]+) ms\).*/\1/' <<<"$median")
        idms="-" tris="-" split="-"
        if [ "$mode" != trace ]; then
            idms=$(sed -E 's/.*id pass ([0-9.]+) ms, readback ([0-9.]+) ms.*/\1 + \2/' <<<"$median")
            tris=$(sed -E 's/.* ([0-9]+) triangles.*/\1/' <<<"$median")
            split=$(sed -E 's/.* ([0-9]+) trusted, ([0-9]+) fallen back, ([0-9]+) re-traced.*/\1 \/ \2 \/ \3/' <<<"$median")
        fi
        check=$(build/paprsek render "$scene" --primary "$mode" -v "$@" --check -o /tmp/paprsek-hybrid.png | grep '^check:')
        wrong=$(sed -E 's/check: ([0-9]+) pixels with.*/\1/' <<<"$check")
        differ=$(sed -E 's/.*[;,] ([0-9]+) pixels differ.*/\1/' <<<"$check")
        [ "$mode" = trace ] && wrong="-"
        echo "| $name | $mode | $idms | $cpu | $total | $tris | $wrong | $differ | $split |"
    done
done
rm -f /tmp/paprsek-hybrid.png
