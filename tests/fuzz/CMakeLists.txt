# Fuzz targets (docs/testing.md). Each target is one LLVMFuzzerTestOneInput over the
# loader paprsek exposes to users' files: scene text, model files by format family (OBJ, PLY,
# STL as mesh objects; glTF as the scene), texture files.
#   - Every build: <target>_replay runs the target over its seed corpus and kept regressions as
#     an ordinary test (GCC has no libFuzzer; this keeps every found input fixed).
#   - PAPRSEK_FUZZ=ON (clang): <target> links libFuzzer and a test fuzzes it for
#     PAPRSEK_FUZZ_RUNS executions from the seeds (scripts/sanitize.sh fuzz).
set(PAPRSEK_FUZZ_RUNS 20000 CACHE STRING "Executions per fuzz target in the fuzz tests")
set(fuzz_targets scene obj ply stl off gltf texture)
# The targets whose files go through assimp (see the runs below).
set(model_targets obj ply stl off gltf)

# The seed corpus: the shipped scenes, meshes and textures, and the small seeds kept here.
set(corpus_root ${PROJECT_BINARY_DIR}/fuzz-corpus)
file(GLOB scene_assets ${PROJECT_SOURCE_DIR}/assets/scenes/*.json)
file(GLOB obj_assets ${PROJECT_SOURCE_DIR}/assets/meshes/*.obj)
file(GLOB texture_assets ${PROJECT_SOURCE_DIR}/assets/textures/*.png)
foreach(t ${fuzz_targets})
    file(MAKE_DIRECTORY ${corpus_root}/${t})
    if(${t}_assets)
        file(COPY ${${t}_assets} DESTINATION ${corpus_root}/${t})
    endif()
endforeach()

foreach(t ${fuzz_targets})
    set(seeds ${corpus_root}/${t} ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t})
    # Each kept regression has its expectations (outcome, time, memory) in expect/<target>/.
    set(expected)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
        list(APPEND seeds ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
        set(expected --expectations ${CMAKE_CURRENT_SOURCE_DIR}/expect/${t}
                     ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
    endif()
    add_executable(fuzz_${t}_replay fuzz_${t}.cpp fuzz_util.cpp replay_main.cpp)
    target_link_libraries(fuzz_${t}_replay PRIVATE paprsek_core paprsek_warnings)
    target_include_directories(fuzz_${t}_replay PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(fuzz_${t}_replay PRIVATE PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME fuzz_${t}_replay COMMAND fuzz_${t}_replay ${corpus_root}/${t}
                                           ${CMAKE_CURRENT_SOURCE_DIR}/seeds/${t} ${expected})
    set_tests_properties(fuzz_${t}_replay PROPERTIES TIMEOUT 600)

    if(PAPRSEK_FUZZ)
        add_executable(fuzz_${t} fuzz_${t}.cpp fuzz_util.cpp)
        target_link_libraries(fuzz_${t} PRIVATE paprsek_core paprsek_warnings)
        target_include_directories(fuzz_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
        target_compile_definitions(fuzz_${t} PRIVATE PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
        target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
        # New inputs go to a scratch folder; the seed folders are only read.
        set(work ${PROJECT_BINARY_DIR}/fuzz-work/${t})
        set(dict ${CMAKE_CURRENT_SOURCE_DIR}/${t}.dict)
        set(dict_arg)
        if(EXISTS ${dict})
            set(dict_arg -dict=${dict})
        endif()
        file(MAKE_DIRECTORY ${work})
        # Model files go through assimp (uninstrumented), whose OBJ reader zeroes a large
        # buffer per file and which leaks a little on each file it refuses
        # (tests/sanitize/lsan.supp): ~40 OBJ executions a second against thousands for the
        # others. A quarter of the runs for OBJ, a sixteenth for each later format, and no leak
        # scan after every input (LeakSanitizer still checks the whole run at its end).
        set(runs ${PAPRSEK_FUZZ_RUNS})
        set(extra)
        if(t STREQUAL "obj")
            math(EXPR runs "${PAPRSEK_FUZZ_RUNS} / 4")
        elseif(t IN_LIST model_targets)
            math(EXPR runs "${PAPRSEK_FUZZ_RUNS} / 16")
        endif()
        if(t IN_LIST model_targets)
            set(extra -detect_leaks=0)
        endif()
        # Inputs up to 8 KiB, but whole shipped PNGs (up to 128 KiB) for the texture target, so
        # that it mutates real files rather than their first 8 KiB.
        set(max_len 8192)
        if(t STREQUAL "texture")
            set(max_len 262144)
        endif()
        # One seed: the same executions on every run (what passed here passes in CI); longer
        # campaigns with fresh seeds are the fuzzer run by hand (docs/testing.md).
        add_test(NAME fuzz_${t}
                 COMMAND fuzz_${t} -runs=${runs} -seed=1 ${extra} -max_len=${max_len} -timeout=20
                         -rss_limit_mb=4096 -print_final_stats=1 ${dict_arg}
                         -artifact_prefix=${PROJECT_BINARY_DIR}/fuzz-crash-${t}- ${work} ${seeds})
        set_tests_properties(fuzz_${t} PROPERTIES TIMEOUT 1800)
    endif()
endforeach()
