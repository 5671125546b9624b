#!/usr/bin/env bash
# Sets paprsek up on Debian 12: installs the packages it builds with (only those missing), then
# configures and builds a Release (-O3) tree in build/. Idempotent: a second run only rebuilds
# what changed. Warnings are errors when CI is set.
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(
    build-essential cmake ninja-build pkg-config git
    libglm-dev libglfw3-dev libegl-dev libgl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libosmesa6-dev
    libstb-dev nlohmann-json3-dev libcli11-dev libassimp-dev
    libgtest-dev libbenchmark-dev python3-glad clang-format xvfb xauth gnuplot-nox help2man libembree-dev
    libopenexr-dev libhwy-dev libsimdjson-dev libpng-dev
    # The test suite's model corpus (tests/models/corpus.sh): assimp's own test models, and GNU
    # time for each render's peak memory.
    assimp-testmodels time
)
source scripts/packages.sh
ensure_packages "${packages[@]}"

werror=OFF
[ -n "${CI:-}" ] && werror=ON
if [ ! -f build/build.ninja ]; then
    cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DPAPRSEK_WERROR="$werror" >/dev/null
else
    cmake -S . -B build -DPAPRSEK_WERROR="$werror" >/dev/null
fi
cmake --build build --parallel "$(nproc)"
