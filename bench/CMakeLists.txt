# Google Benchmark microbenchmarks of the kernels (run: build/bench/paprsek_kernels).
add_executable(paprsek_kernels kernels.cpp)
target_link_libraries(paprsek_kernels PRIVATE paprsek_core paprsek_warnings benchmark::benchmark)
