# Google Benchmark kernels: build/bench/kernels_bench (not part of the test suite; no timing in tests).
add_executable(kernels_bench kernels_bench.cpp pair_once_bench.cpp)
target_link_libraries(kernels_bench PRIVATE fragsph_lib benchmark::benchmark)
# What a second core gives on this machine (register arithmetic, L2, memory): build/bench/core_scaling.
add_executable(core_scaling core_scaling.cpp)
target_link_libraries(core_scaling PRIVATE OpenMP::OpenMP_CXX)
