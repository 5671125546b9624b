# Google Benchmark microbenchmarks of the kernels (run: build/bench/paprsek_kernels).
add_executable(paprsek_kernels kernels.cpp)
target_link_libraries(paprsek_kernels PRIVATE paprsek_core paprsek_gl paprsek_warnings
                      benchmark::benchmark)
target_compile_definitions(paprsek_kernels PRIVATE PAPRSEK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
