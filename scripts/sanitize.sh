#!/usr/bin/env bash
# Sanitizer and fuzzing builds of paprsek, each in its own tree (docs/testing.md):
#   scripts/sanitize.sh address   the whole test suite under AddressSanitizer + UBSan (build-asan)
#   scripts/sanitize.sh thread    the threaded tracer's tests under ThreadSanitizer (build-tsan)
#   scripts/sanitize.sh fuzz      each libFuzzer target for PAPRSEK_FUZZ_RUNS executions, clang
#                                 with ASan + UBSan (build-fuzz)
# Run scripts/setup.sh first (packages). Any sanitizer report fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
jobs=$(nproc)
werror=OFF
[ -n "${CI:-}" ] && werror=ON
root=$(pwd)

source scripts/packages.sh

configure() {  # DIR, then extra cmake arguments
    local dir=$1
    shift
    if [ ! -f "$dir/build.ninja" ]; then
        cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPAPRSEK_WERROR="$werror" \
            -DPAPRSEK_BUILD_BENCH=OFF "$@" >/dev/null
    else
        cmake -S . -B "$dir" -DPAPRSEK_WERROR="$werror" "$@" >/dev/null
    fi
}

case "$mode" in
address)
    configure build-asan -DPAPRSEK_SANITIZE=address,undefined
    cmake --build build-asan --parallel "$jobs"
    cc -shared -fPIC -O2 -o build-asan/keep_loaded.so tests/sanitize/keep_loaded.c
    # Formatting, the docs' identifiers and the house rules are checked by the ordinary build;
    # everything else runs sanitized but id-exact over the 100,000-sphere scene's tessellations (140 s under ASan, the
    # run's last and longest test; the ordinary build runs it, and ASan sees the same code on
    # 10,000 spheres),
    # and the assimp-testmodels corpus (414 renders, each with its own GL context: the ordinary
    # build runs it; ASan sees the import code through the model tests and the fuzz targets).
    asan_skip='^format$|^doc_identifiers$|^house_rules$|^shape_dispatch$|IdExactShipped.*spheres100000|^model_corpus$'
    env ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:verify_asan_link_order=0:detect_stack_use_after_return=0" \
        LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0" \
        UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
        LD_PRELOAD="$root/build-asan/keep_loaded.so" \
        ctest --test-dir build-asan --output-on-failure -j"$jobs" -E "$asan_skip"
    ;;
thread)
    configure build-tsan -DPAPRSEK_SANITIZE=thread
    cmake --build build-tsan --parallel "$jobs" --target unit_tests render_tests
    # The thread pool, the tile queue, the grid's shared corner lattice and per-thread counters:
    # every unit test, and the render tests that run the frame on several threads.
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
    # Without ASLR TSan's shadow memory always fits (some kernels randomise past its layout).
    norand=(setarch "$(uname -m)" -R)
    "${norand[@]}" build-tsan/tests/unit_tests
    "${norand[@]}" build-tsan/tests/render_tests \
        --gtest_filter='*Thread*:AnalyticRender.*:Robustness.*:GridThesis.*:GridInterpolation.*:PixelSize.*:*/ShippedScene.*/scene1:*/ShippedScene.*/csg:*/GridShipped.*/scene1:*/GridShipped.*/glass'
    ;;
fuzz)
    ensure_packages clang libclang-rt-14-dev
    configure build-fuzz -DPAPRSEK_FUZZ=ON -DPAPRSEK_SANITIZE=address,undefined \
        -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
        -DPAPRSEK_FUZZ_RUNS="${PAPRSEK_FUZZ_RUNS:-20000}"
    cmake --build build-fuzz --parallel "$jobs" --target fuzz_scene fuzz_obj fuzz_ply fuzz_stl fuzz_off fuzz_gltf fuzz_texture
    ASAN_OPTIONS="detect_leaks=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
        LSAN_OPTIONS="suppressions=$root/tests/sanitize/lsan.supp:print_suppressions=0" \
        ctest --test-dir build-fuzz --output-on-failure -R '^fuzz_(scene|obj|ply|stl|off|gltf|texture)$'
    ;;
*)
    echo "usage: scripts/sanitize.sh address|thread|fuzz" >&2
    exit 2
    ;;
esac
