# Google Benchmark kernels: build/bench/kernels_bench (not part of the test suite; no timing in tests).
add_executable(kernels_bench kernels_bench.cpp)
target_link_libraries(kernels_bench PRIVATE fragsph_lib benchmark::benchmark)
