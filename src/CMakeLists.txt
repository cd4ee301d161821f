add_library(fragsph_lib STATIC
  core/cell_grid.cpp core/cell_grid_avx2.cpp core/cell_grid_avx512.cpp core/neighbor_list.cpp core/body.cpp core/isa.cpp
  physics/strength.cpp physics/symmetry_planes.cpp physics/sph_passes.cpp physics/last_pairs_gradient.cpp physics/gradient_pairs.cpp physics/force_pairs.cpp
  physics/constitutive.cpp
  solver/checkpoint.cpp solver/health.cpp solver/list_guard.cpp solver/propagator.cpp solver/leapfrog.cpp solver/central.cpp solver/initial_state.cpp solver/run_loop.cpp
  analysis/fragments.cpp analysis/ensemble_stats.cpp analysis/scaling_fit.cpp
  io/units.cpp io/deck_schema.cpp io/deck_presets.cpp io/deck.cpp io/config_builder.cpp io/atomic_file.cpp
  io/results_writer.cpp io/vtu_writer.cpp
  study/plan.cpp study/result_store.cpp study/executor_local.cpp study/executor_mpi.cpp study/study_report.cpp
  study/study_runner.cpp io/study_deck.cpp
  app/run_command.cpp app/study_commands.cpp)
# The build id (core/build_id.hpp), regenerated at every build and rewritten only when it changes.
set(FRAGSPH_BUILD_ID_CPP ${PROJECT_BINARY_DIR}/generated/build_id.cpp)
add_custom_target(fragsph_build_id
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${FRAGSPH_BUILD_ID_CPP} -DVERSION=${PROJECT_VERSION}
          -P ${PROJECT_SOURCE_DIR}/cmake/build_id.cmake
  BYPRODUCTS ${FRAGSPH_BUILD_ID_CPP})
target_sources(fragsph_lib PRIVATE ${FRAGSPH_BUILD_ID_CPP})
add_dependencies(fragsph_lib fragsph_build_id)
target_include_directories(fragsph_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fragsph_lib PUBLIC Eigen3::Eigen fmt::fmt nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX
  tomlplusplus::tomlplusplus)
target_compile_definitions(fragsph_lib PUBLIC FRAGSPH_VERSION="${PROJECT_VERSION}")
if(MPI_CXX_FOUND)
  target_link_libraries(fragsph_lib PUBLIC MPI::MPI_CXX)
  target_compile_definitions(fragsph_lib PRIVATE FRAGSPH_HAVE_MPI=1)
endif()

add_executable(fragsph app/main.cpp)
target_link_libraries(fragsph PRIVATE fragsph_lib CLI11::CLI11)
set_target_properties(fragsph PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

# The pair loops compute both spline pieces and select one; without -fno-trapping-math GCC will not
# evaluate the outer piece's division for lanes that do not use it, and leaves the loop scalar below AVX-512.
# No code here enables floating-point traps, so the values are the same.
set_source_files_properties(physics/gradient_pairs.cpp physics/force_pairs.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
