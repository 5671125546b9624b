#!/usr/bin/env bash
# Renders every shipped scene at 640x480 with the reference tracer (`paprsek render --primary
# trace`), RUNS times each (default 5), and
# prints a Markdown table of the median render time and Mrays/s with the rays by kind of the
# median run; writes each image to docs/images/. Usage: scripts/scene-table.sh [RUNS]
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-5}
bin=build/paprsek
mkdir -p docs/images
echo "| scene | objects | lights | ms (median of $runs) | Mrays/s | primary | shadow | reflection | refraction |"
echo "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
for scene in assets/scenes/{scene1,scene2,scene3,csg,glass,default}.json build/scenes/spheres{1000,10000,100000}.json; do
    name=$(basename "$scene" .json)
    lines=()
    for ((i = 0; i < runs; i++)); do
        lines+=("$("$bin" render "$scene" --primary trace -v -o "docs/images/$name.png" | head -1)")
    done
    median=$(printf '%s\n' "${lines[@]}" | sed -E 's/.*threads, ([0-9.]+) ms.*/\1 &/' | sort -n |
             sed -n "$(((runs + 1) / 2))p" | cut -d' ' -f2-)
    ms=$(sed -E 's/.*threads, ([0-9.]+) ms.*/\1/' <<<"$median")
    mrays=$(sed -E 's/.* ([0-9.]+) Mrays.*/\1/' <<<"$median")
    read -r primary shadow reflection refraction < <(sed -E \
        's/.*rays: ([0-9]+) primary, ([0-9]+) shadow, ([0-9]+) reflection, ([0-9]+) refraction.*/\1 \2 \3 \4/' <<<"$median")
    objects=$(grep -o '"type": *"\(sphere\|plane\|box\|mesh\|csg\)"' "$scene" | wc -l)
    lights=$(grep -o '"position"' "$scene" | wc -l)
    echo "| $name | $((objects)) | $((lights - 1)) | $ms | $mrays | $primary | $shadow | $reflection | $refraction |"
done
