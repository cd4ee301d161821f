find_package(GTest REQUIRED)
include(GoogleTest)

# One binary per layer; DESIGN 6: the default suite runs with OMP_NUM_THREADS=1 and 2.
function(fragsph_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE fragsph_lib GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE FRAGSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FRAGSPH_BINARY="$<TARGET_FILE:fragsph>")
  gtest_discover_tests(${name} TEST_SUFFIX "/omp1" PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1" LABELS unit
    DISCOVERY_TIMEOUT 30)
  gtest_discover_tests(${name} TEST_SUFFIX "/omp2" PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" LABELS unit
    DISCOVERY_TIMEOUT 30)
endfunction()

fragsph_test(core_tests core/kernel_test.cpp core/body_test.cpp core/neighbor_test.cpp core/balanced_blocks_test.cpp
             core/staggered_allocator_test.cpp)
fragsph_test(physics_tests physics/eos_test.cpp physics/strength_test.cpp physics/return_batch_test.cpp physics/fracture_test.cpp
  physics/isa_levels_test.cpp
  physics/sph_passes_test.cpp physics/variable_h_test.cpp physics/hourglass_penalty_test.cpp physics/symmetry_planes_test.cpp
  physics/stress_rate_test.cpp
  support/deck_run.cpp)
fragsph_test(io_tests io/units_test.cpp io/deck_test.cpp io/config_builder_test.cpp io/output_test.cpp)
fragsph_test(analysis_tests analysis/fragments_test.cpp analysis/ensemble_stats_test.cpp analysis/scaling_fit_test.cpp)
add_dependencies(io_tests fragsph)
fragsph_test(study_tests study/plan_test.cpp study/study_report_test.cpp study/result_store_test.cpp
  study/study_deck_test.cpp)
fragsph_test(solver_unit_tests solver/list_guard_test.cpp solver/settle_tol_test.cpp solver/health_test.cpp
  solver/memory_use_test.cpp support/deck_run.cpp)

# Verification problems (tests/verification/: the solver against exact solutions and measured references),
# heavier, run once with 2 threads (thread independence is its own test).
add_executable(verification_tests verification/planar_impact_test.cpp verification/waves_test.cpp
  verification/taylor_bar_test.cpp verification/rings_test.cpp verification/contact_plane_test.cpp
  verification/conservation_test.cpp verification/behaviour_test.cpp verification/mirror_crossing_test.cpp
  verification/ls_dyna_scheme_test.cpp verification/leapfrog_test.cpp support/deck_run.cpp)
target_link_libraries(verification_tests PRIVATE fragsph_lib GTest::gtest_main)
target_include_directories(verification_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(verification_tests PRIVATE FRAGSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(verification_tests PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" LABELS verification
  DISCOVERY_TIMEOUT 30)

# Long physics runs: ctest -L long (not in the default suite, not in CI).
add_executable(long_tests verification/long_test.cpp support/deck_run.cpp)
target_link_libraries(long_tests PRIVATE fragsph_lib GTest::gtest_main)
target_include_directories(long_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(long_tests PRIVATE FRAGSPH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(long_tests PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=2" LABELS long DISCOVERY_TIMEOUT 30
  TIMEOUT 1800)

# The CLI as a user runs it: determinism across thread counts, exit codes, VTU readable by meshio.
add_test(NAME cli.determinism_1_vs_2_threads
  COMMAND ${CMAKE_COMMAND} -E env bash ${CMAKE_CURRENT_SOURCE_DIR}/app/determinism_test.sh $<TARGET_FILE:fragsph>)
add_test(NAME cli.exit_codes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/exit_codes_test.sh $<TARGET_FILE:fragsph> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.vtu_readable_by_meshio
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/vtu_test.sh $<TARGET_FILE:fragsph> ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME cli.restart_after_kill
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/restart_test.sh $<TARGET_FILE:fragsph>)
set_tests_properties(cli.determinism_1_vs_2_threads cli.exit_codes cli.vtu_readable_by_meshio cli.restart_after_kill
  PROPERTIES LABELS cli)

add_test(NAME cli.study_serial_jobs_mpi_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/study_cli_test.sh $<TARGET_FILE:fragsph>)
set_tests_properties(cli.study_serial_jobs_mpi_resume PROPERTIES LABELS cli TIMEOUT 900)
add_test(NAME cli.fit_table2
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/fit_table2_test.sh $<TARGET_FILE:fragsph> ${PROJECT_SOURCE_DIR}/tests/study/table2.csv)
add_test(NAME cli.fit_csv_input
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/app/fit_csv_test.sh $<TARGET_FILE:fragsph> ${PROJECT_SOURCE_DIR}/tests/study/table2.csv)
set_tests_properties(cli.fit_table2 cli.fit_csv_input PROPERTIES LABELS cli)
add_test(NAME cli.stop_rule_replay_is_exact
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/stop_replay_test.sh $<TARGET_FILE:fragsph>)
add_test(NAME cli.support_link_from_final_h
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/support_link_test.sh $<TARGET_FILE:fragsph>)
add_test(NAME cli.census_time_pairs_two_stores
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/census_time_test.sh $<TARGET_FILE:fragsph>)
add_test(NAME cli.failed_fraction_exponent
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/failed_fraction_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.debris_cut_moves_peak
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/debris_cut_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.member_breakup_by_hand
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/member_breakup_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME cli.compare_mavr_by_hand
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/compare_mavr_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.stop_rule_replay_is_exact cli.support_link_from_final_h cli.census_time_pairs_two_stores
  cli.failed_fraction_exponent cli.debris_cut_moves_peak cli.member_breakup_by_hand
  cli.compare_mavr_by_hand PROPERTIES LABELS cli)
add_test(NAME cli.plot_figures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/plot_test.sh $<TARGET_FILE:fragsph>)
set_tests_properties(cli.plot_figures PROPERTIES LABELS cli TIMEOUT 600)
add_test(NAME cli.build_at_arguments
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/build_at_test.sh ${PROJECT_SOURCE_DIR} args)
set_tests_properties(cli.build_at_arguments PROPERTIES LABELS cli)
add_test(NAME long.build_at_rebuilds_25551a5b
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/study/build_at_test.sh ${PROJECT_SOURCE_DIR} rebuild)
set_tests_properties(long.build_at_rebuilds_25551a5b PROPERTIES LABELS long TIMEOUT 1800)
