#!/usr/bin/env bash
# Interleaved A/B timing of `paprsek render`: runs A and B alternately RUNS times and prints both
# medians, B/A, and the intersection tests of each. On a shared VM only interleaved runs give
# ratios worth quoting.
#   scripts/ab.sh RUNS SCENE "A flags" "B flags"
set -euo pipefail
cd "$(dirname "$0")/.."
runs=$1 scene=$2 a=$3 b=$4
ta=() tb=()
ms() { build/paprsek render "$scene" $1 -o /tmp/paprsek-ab.png | sed -E 's/.*threads, ([0-9.]+) ms.*/\1/'; }
tests() { build/paprsek render "$scene" $1 -o /tmp/paprsek-ab.png | sed -E 's/.* ([0-9]+) tests.*/\1/'; }
for ((i = 0; i < runs; i++)); do ta+=("$(ms "$a")"); tb+=("$(ms "$b")"); done
ma=$(printf '%s\n' "${ta[@]}" | sort -n | sed -n "$(((runs + 1) / 2))p")
mb=$(printf '%s\n' "${tb[@]}" | sort -n | sed -n "$(((runs + 1) / 2))p")
printf '%s | %s | %s ms | %s | %s ms | %s | %.3f\n' "$(basename "$scene" .json)" "${a:-(all on)}" "$ma" \
    "$(tests "$a")" "$mb" "$(tests "$b")" "$(echo "$mb / $ma" | bc -l)"
rm -f /tmp/paprsek-ab.png
