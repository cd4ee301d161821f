cmake_minimum_required(VERSION 3.25)
project(fragsph VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRAGSPH_NATIVE "Build with -march=native (binaries not portable)" OFF)
option(FRAGSPH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRAGSPH_BUILD_BENCH "Build the Google Benchmark kernels" ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(MPI COMPONENTS CXX)  # optional: mpirun distribution of studies

add_compile_options(-Wall -Wextra -Wpedantic)
# sqrt need not set errno (we never read it): GCC then inlines it as one instruction, so the pair loops
# marked omp simd vectorise. IEEE results are unchanged.
add_compile_options(-fno-math-errno)
# No fused multiply-adds: the pair kernels are compiled for several instruction-set levels (src/core/isa.hpp)
# and must perform the same IEEE operations at each, so results do not depend on the CPU.
add_compile_options(-ffp-contract=off)
if(FRAGSPH_NATIVE)
  add_compile_options(-march=native)
  # GCC 12's AVX-512 headers make their "undefined" vectors by self-initialisation (__Y = __Y), which
  # -Wmaybe-uninitialized reports wherever Eigen inlines them: ~180 false positives in a native build on
  # an AVX-512 machine (GCC bug 105593, fixed in GCC 13). The portable default build keeps the warning.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_compile_definitions(FRAGSPH_NATIVE_BUILD)
endif()

add_subdirectory(src)
if(FRAGSPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRAGSPH_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  endif()
endif()
