# paprsek — a real-time hybrid ray tracer.
cmake_minimum_required(VERSION 3.22)
project(paprsek VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

option(PAPRSEK_WERROR "Treat compiler warnings as errors" OFF)
option(PAPRSEK_BUILD_TESTS "Build the test suite" ON)
option(PAPRSEK_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(PAPRSEK_FUZZ "Build the libFuzzer targets (clang only; tests/fuzz)" OFF)
set(PAPRSEK_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")

# All warnings in one INTERFACE target. -ffp-contract=off keeps every optimised code path
# bit-identical to the reference (no FMA contraction that one path gets and another does not).
add_library(paprsek_warnings INTERFACE)
# -Werror=switch in every build: a switch over ShapeKind (or any enum) that misses a case does
# not compile, so a new shape kind is handled everywhere before it builds.
target_compile_options(paprsek_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror=switch
                       -ffp-contract=off $<$<BOOL:${PAPRSEK_WERROR}>:-Werror>)
if(PAPRSEK_SANITIZE)
    target_compile_options(paprsek_warnings INTERFACE -fsanitize=${PAPRSEK_SANITIZE}
                           -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(paprsek_warnings INTERFACE -fsanitize=${PAPRSEK_SANITIZE})
    target_compile_definitions(paprsek_warnings INTERFACE PAPRSEK_SANITIZED=1)
endif()
if(PAPRSEK_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        message(FATAL_ERROR "PAPRSEK_FUZZ needs clang (libFuzzer): CC=clang CXX=clang++")
    endif()
    # Coverage for the fuzzer in everything; only the fuzz targets link libFuzzer's main.
    target_compile_options(paprsek_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(glm CONFIG REQUIRED)
# Float images (.exr): OpenEXR rather than a hand-written writer (docs/architecture.md).
find_package(OpenEXR CONFIG REQUIRED)
# SIMD lanes dispatched at run time: Highway rather than hand-written per-ISA kernels
# (docs/architecture.md, "Lanes").
find_package(hwy CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(simdjson CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
# Model files (OBJ+MTL, glTF, PLY, STL and more): assimp rather than a parser per format
# (docs/architecture.md, "Model files").
find_package(assimp CONFIG REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# PNG output: libpng (with zlib), whose adaptive filters and compression level are ours to set;
# stb_image still reads images (docs/architecture.md, "Outputs").
find_package(PNG REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Python3 REQUIRED COMPONENTS Interpreter)

include(cmake/embed.cmake)
include(cmake/glad.cmake)

# ---- paprsek_core: everything that renders without GL ----------------------------------------
add_library(paprsek_core STATIC
    src/core/image.cpp
    src/core/image_file.cpp
    src/core/thread_pool.cpp
    src/core/rng.cpp
    src/core/image_compare.cpp
    src/core/memory.cpp
    src/geometry/transform.cpp
    src/geometry/bvh.cpp
    src/geometry/shapes.cpp
    src/geometry/sphere.cpp
    src/geometry/plane.cpp
    src/geometry/box.cpp
    src/geometry/csg.cpp
    src/geometry/mesh.cpp
    src/scene/json_value.cpp
    src/scene/scene_loader.cpp
    src/scene/model_import.cpp
    src/scene/model_files.cpp
    src/scene/model_reader.cpp
    src/scene/glb_check.cpp
    src/scene/off_check.cpp
    src/scene/ply_check.cpp
    src/scene/texture.cpp
    src/scene/scene.cpp
    src/scene/animation.cpp
    src/scene/scene_watch.cpp
    src/trace/tracer.cpp
    src/trace/shadow.cpp
    src/trace/shade.cpp
    src/trace/shade_lanes.cpp
    src/trace/primary_packet.cpp
    src/trace/occluder_lists.cpp
    src/lanes/simd.cpp
    src/lanes/shadow_packet.cpp
    src/lanes/mesh_lanes.cpp
    src/lanes/primary_lanes.cpp
    src/lanes/phong_lanes.cpp
    src/lanes/texture_lanes.cpp
    src/lanes/surface_lanes.cpp
    src/lanes/fill_lanes.cpp
    src/lanes/image_lanes.cpp
    src/geometry/tessellate.cpp
    src/frame/frame_renderer.cpp
    src/frame/frame_grid.cpp
    src/frame/primary_resolver.cpp
    src/frame/adaptive_grid.cpp
    src/frame/proxy_plan.cpp
    src/frame/neighbours.cpp
    src/frame/cpu_id_source.cpp
    src/frame/views.cpp
)
target_include_directories(paprsek_core PUBLIC src)
target_link_libraries(paprsek_core
    PUBLIC glm::glm Threads::Threads
    PRIVATE paprsek_warnings hwy::hwy nlohmann_json::nlohmann_json simdjson::simdjson assimp::assimp PkgConfig::STB
            OpenEXR::OpenEXR PNG::PNG)

paprsek_embed(paprsek_embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
    id_vert shaders/id.vert id_frag shaders/id.frag
    impostor_vert shaders/impostor.vert impostor_frag shaders/impostor.frag
    blit_vert shaders/blit.vert blit_frag shaders/blit.frag
    grid_vert shaders/grid.vert grid_frag shaders/grid.frag
    overlay_vert shaders/overlay.vert overlay_frag shaders/overlay.frag)

# ---- paprsek_gl: the GL side (glad generated at build time) ----------------------------------
add_library(paprsek_gl STATIC
    ${PAPRSEK_GLAD_SOURCES}
    src/platform/gl_context.cpp
    src/platform/egl_context.cpp
    src/platform/osmesa_context.cpp
    src/platform/glfw_context.cpp
    src/gl/shader.cpp
    src/gl/gl_id_source.cpp
    src/gl/presenter.cpp
    src/gl/overlay.cpp
    src/gl/gl_objects.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp
)
target_include_directories(paprsek_gl PUBLIC src ${PAPRSEK_GLAD_INCLUDE})
target_link_libraries(paprsek_gl PUBLIC paprsek_core OpenGL::EGL PkgConfig::OSMESA glfw ${CMAKE_DL_LIBS}
                      PRIVATE paprsek_warnings PkgConfig::STB)
# glad's generated C is not ours to lint.
set_source_files_properties(${PAPRSEK_GLAD_SOURCES} PROPERTIES COMPILE_OPTIONS "-w")

# ---- the Embree peer (optional): `paprsek bench` compares against it when it is there ----------
find_package(embree 3.13 QUIET)
if(embree_FOUND)
    add_library(paprsek_embree STATIC src/peer/embree_queries.cpp)
    target_link_libraries(paprsek_embree PUBLIC paprsek_core PRIVATE embree paprsek_warnings)
    target_compile_definitions(paprsek_embree PUBLIC PAPRSEK_HAVE_EMBREE=1)
    message(STATUS "paprsek: Embree ${embree_VERSION} found, bench has its peer")
else()
    message(STATUS "paprsek: Embree not found, bench runs without its peer")
endif()

# ---- paprsek_pipeline: one frame's sequence and the settings every rendering command shares ---
add_library(paprsek_pipeline STATIC
    src/pipeline/frame_settings.cpp
    src/pipeline/frame_pipeline.cpp
    src/pipeline/mode_choice.cpp
)
target_link_libraries(paprsek_pipeline PUBLIC paprsek_core paprsek_gl CLI11::CLI11
                      PRIVATE paprsek_warnings)
if(TARGET paprsek_embree)
    target_link_libraries(paprsek_pipeline PUBLIC paprsek_embree)
endif()

# ---- paprsek_report: the sweep's and the bench's rows as data, plots and an HTML page --------
add_library(paprsek_report STATIC
    src/report/text_out.cpp
    src/report/plot.cpp
    src/report/raster_text.cpp
    src/report/sweep_data.cpp
    src/report/sweep_plot.cpp
    src/report/bench_data.cpp
    src/report/bench_plot.cpp
    src/report/html_report.cpp
)
target_link_libraries(paprsek_report PUBLIC paprsek_core
                      PRIVATE paprsek_warnings nlohmann_json::nlohmann_json PkgConfig::STB)

# ---- the paprsek executable --------------------------------------------------------------------
paprsek_embed(paprsek_embedded_assets ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp
    default_scene assets/scenes/default.json)
add_executable(paprsek
    src/apps/main.cpp
    src/apps/render_cmd.cpp
    src/apps/info_cmd.cpp
    src/apps/generate_cmd.cpp
    src/apps/view_cmd.cpp
    src/apps/viewer/input.cpp
    src/apps/viewer/display.cpp
    src/apps/viewer/refine.cpp
    src/apps/viewer/state.cpp
    src/apps/app_util.cpp
    src/apps/help_formatter.cpp
    src/apps/sweep_cmd.cpp
    src/apps/bench_cmd.cpp
    src/apps/report_cmd.cpp
    src/apps/completion_cmd.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/embedded_assets.cpp
)
target_link_libraries(paprsek PRIVATE paprsek_pipeline paprsek_report paprsek_warnings CLI11::CLI11
                      nlohmann_json::nlohmann_json glfw)
if(TARGET paprsek_embree)
    target_link_libraries(paprsek PRIVATE paprsek_embree embree)
endif()
# The viewer finds the thesis's scenes (keys 1, 2, 3) here unless PAPRSEK_ASSETS says otherwise.
target_compile_definitions(paprsek PRIVATE PAPRSEK_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")

# ---- install: cmake --install build --prefix P ----------------------------------------------
# The executable, the assets under share/paprsek (found from bin/../share/paprsek, apps/app_util.h),
# the bash completion and the man page, both written by the executable from its own command line.
include(GNUInstallDirs)
set(PAPRSEK_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/paprsek.bash-completion)
add_custom_command(OUTPUT ${PAPRSEK_COMPLETION}
    COMMAND paprsek completion bash -o ${PAPRSEK_COMPLETION}
    DEPENDS paprsek COMMENT "Writing the bash completion")
set(PAPRSEK_DOCS ${PAPRSEK_COMPLETION})
find_program(PAPRSEK_HELP2MAN help2man)
if(PAPRSEK_HELP2MAN)
    set(PAPRSEK_MANPAGE ${CMAKE_CURRENT_BINARY_DIR}/paprsek.1)
    add_custom_command(OUTPUT ${PAPRSEK_MANPAGE}
        COMMAND ${CMAKE_COMMAND} -DPAPRSEK=$<TARGET_FILE:paprsek> -DHELP2MAN=${PAPRSEK_HELP2MAN}
                -DOUT=${PAPRSEK_MANPAGE} -P ${PROJECT_SOURCE_DIR}/cmake/manpage.cmake
        DEPENDS paprsek ${PROJECT_SOURCE_DIR}/cmake/manpage.cmake COMMENT "Writing the man page")
    list(APPEND PAPRSEK_DOCS ${PAPRSEK_MANPAGE})
    install(FILES ${PAPRSEK_MANPAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
else()
    message(STATUS "paprsek: help2man not found, no man page (scripts/setup.sh installs it)")
endif()
add_custom_target(paprsek_docs ALL DEPENDS ${PAPRSEK_DOCS})
install(TARGETS paprsek RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/paprsek)
install(FILES ${PAPRSEK_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME paprsek)

# The scaling family (1,000 / 10,000 / 100,000 spheres) is generated, not committed.
set(PAPRSEK_GENERATED_SCENES "")
foreach(count 1000 10000 100000)
    set(out ${CMAKE_CURRENT_BINARY_DIR}/scenes/spheres${count}.json)
    add_custom_command(OUTPUT ${out}
        COMMAND paprsek generate spheres --count ${count} -o ${out}
        DEPENDS paprsek COMMENT "Generating spheres${count}.json")
    list(APPEND PAPRSEK_GENERATED_SCENES ${out})
endforeach()
add_custom_target(paprsek_scenes ALL DEPENDS ${PAPRSEK_GENERATED_SCENES})

if(PAPRSEK_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(PAPRSEK_BUILD_BENCH)
    find_package(benchmark REQUIRED)
    add_subdirectory(bench)
endif()
