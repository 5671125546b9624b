find_package(GTest REQUIRED)
include(GoogleTest)

# unit/: no GL, no files beyond the repo's assets; render/: the CPU pipeline on the shipped
# scenes; cli/: the paprsek executable as a user runs it.
function(paprsek_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE paprsek_core paprsek_warnings GTest::gtest_main)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
        PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
        PAPRSEK_BUILD_DIR="${PROJECT_BINARY_DIR}"
        PAPRSEK_EXE="$<TARGET_FILE:paprsek>")
    # A GTEST_SKIP (a GL test where no context can be made) is a CTest skip, not a pass.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
        PROPERTIES TIMEOUT 600 SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")
endfunction()

paprsek_test(unit_tests
    unit/test_shapes.cpp
    unit/test_csg.cpp
    unit/test_bvh.cpp
    unit/test_optics.cpp
    unit/test_json.cpp
    unit/test_scene_loader.cpp
    unit/test_texture.cpp
    unit/test_image.cpp
    unit/test_tessellate.cpp
    unit/test_adaptive_grid.cpp
    unit/test_scene_watch.cpp
    unit/test_report.cpp
)
target_link_libraries(unit_tests PRIVATE paprsek_report)
paprsek_test(render_tests
    render/test_render.cpp
    render/test_grid.cpp
    render/test_precision.cpp
    render/test_lanes.cpp
    render/test_mesh_lanes.cpp
    render/test_models.cpp
    render/test_model_files.cpp
    render/test_shading.cpp
)
add_dependencies(render_tests paprsek_scenes)
# Its own binary: it replaces the global operator new and wraps the C allocation functions of
# every object linked into it, to count allocations.
paprsek_test(alloc_tests
    render/test_alloc.cpp
)
target_link_options(alloc_tests PRIVATE
    -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign)

paprsek_test(gl_tests
    gl/test_gl.cpp
)
target_link_libraries(gl_tests PRIVATE paprsek_gl)
add_dependencies(gl_tests paprsek_scenes)

paprsek_test(cli_tests
    cli/test_cli.cpp
)
add_dependencies(cli_tests paprsek)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json paprsek_pipeline)

add_subdirectory(fuzz)

# An installed paprsek: cmake --install into a temporary prefix, run from there.
add_test(NAME install COMMAND ${PROJECT_SOURCE_DIR}/tests/install/test_install.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install PROPERTIES TIMEOUT 300)

# Every code identifier that docs/architecture.md quotes exists in the code (tests/docs; Python
# is required by the top-level build, for glad).
add_test(NAME doc_identifiers
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/identifiers.py
                 ${PROJECT_SOURCE_DIR})

# The house rules: at most 12 shape type tests outside src/geometry, no source over 800 lines,
# no function over 150 (80 in src/apps) (tests/house/house_rules.py); and the shape dispatch is
# checked by the compiler: leaving one kind out of a kernel, visitor or switch fails to compile
# (tests/house/shape_dispatch.sh).
add_test(NAME house_rules
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/house/house_rules.py
                 ${PROJECT_SOURCE_DIR})
add_test(NAME shape_dispatch
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/house/shape_dispatch.sh ${CMAKE_CXX_COMPILER}
                 ${PROJECT_SOURCE_DIR})

# Formatting is part of the suite: every source matches .clang-format.
find_program(PAPRSEK_CLANG_FORMAT clang-format)
if(PAPRSEK_CLANG_FORMAT)
    add_test(NAME format COMMAND ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
endif()

# Every model file of Debian's assimp-testmodels (scripts/setup.sh installs it) through
# `paprsek render`: each renders or is refused in one line (tests/models/corpus.sh). Skipped
# where the package is not installed.
add_test(NAME model_corpus
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/models/corpus.sh $<TARGET_FILE:paprsek>
                 /usr/share/assimp/models ${CMAKE_CURRENT_BINARY_DIR}/model_corpus.tsv)
set_tests_properties(model_corpus PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1200)
# The Embree peer's packets against its single rays, where the build found Embree.
if(TARGET paprsek_embree)
    paprsek_test(embree_tests render/test_embree_peer.cpp)
    target_link_libraries(embree_tests PRIVATE paprsek_embree)
endif()
