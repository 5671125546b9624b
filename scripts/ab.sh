#!/usr/bin/env bash
# Interleaved A/B timing of `paprsek render`: runs A and B alternately RUNS times and prints both
# medians, B/A, and the intersection tests of each. On a shared VM only interleaved runs give
# ratios worth quoting.
#   scripts/ab.sh RUNS SCENE "A flags" "B flags"
# A_BIN / B_BIN (default build/paprsek) compare two builds, e.g. before and after a change:
#   A_BIN=/tmp/before/paprsek scripts/ab.sh 9 assets/scenes/scene1.json "" ""
set -euo pipefail
cd "$(dirname "$0")/.."
runs=$1 scene=$2 a=$3 b=$4
ta=() tb=()
abin=${A_BIN:-build/paprsek} bbin=${B_BIN:-build/paprsek}
# The full report line (-v; a binary from before -v prints it by default).
full() { case "$("$1" render --help)" in *--verbose*) echo -v ;; esac; }
line() { "$1" render "$scene" $2 $(full "$1") -o /tmp/paprsek-ab.png | grep '^render:'; }
ms() { line "$1" "$2" | sed -E 's/.*threads, (median of [0-9]+ frames )?([0-9.]+) ms.*/\2/'; }
tests() { line "$1" "$2" | sed -E 's/.* ([0-9]+) tests.*/\1/'; }
for ((i = 0; i < runs; i++)); do ta+=("$(ms "$abin" "$a")"); tb+=("$(ms "$bbin" "$b")"); done
ma=$(printf '%s\n' "${ta[@]}" | sort -n | sed -n "$(((runs + 1) / 2))p")
mb=$(printf '%s\n' "${tb[@]}" | sort -n | sed -n "$(((runs + 1) / 2))p")
printf '%s | %s | %s ms | %s | %s ms | %s | %.3f\n' "$(basename "$scene" .json)" "${a:-(all on)}" "$ma" \
    "$(tests "$abin" "$a")" "$mb" "$(tests "$bbin" "$b")" "$(echo "$mb / $ma" | bc -l)"
rm -f /tmp/paprsek-ab.png
