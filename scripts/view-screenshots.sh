#!/usr/bin/env bash
# Screenshots of the viewer with its on-screen display, one per thesis scene, for docs/viewer.md.
# Runs under Xvfb; 40 frames each so that the fps on screen has settled.
#   scripts/view-screenshots.sh [OUT_DIR]      (default docs/images)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-docs/images}
mkdir -p "$out"
for n in 1 2 3; do
    xvfb-run -a -s '-screen 0 1024x768x24' build/paprsek view "assets/scenes/scene$n.json" \
        --size 640x480 --frames 40 --screenshot "$out/view-scene$n.png"
done
xvfb-run -a -s '-screen 0 1024x768x24' build/paprsek view assets/scenes/scene1.json \
    --size 640x480 --frames 40 --script "g" --screenshot "$out/view-scene1-grid.png"
