find_package(GTest REQUIRED)
include(GoogleTest)

# every test may run openmp on all the cores (its default team), whose threads spin while they
# wait: two such tests side by side under `ctest -j` starve each other for minutes. each test
# therefore claims all the cores, and ctest runs the next one when it is done.
cmake_host_system_information(RESULT TALUS_TEST_CORES QUERY NUMBER_OF_LOGICAL_CORES)

function(talus_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${TALUS_TEST_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES PROCESSORS ${TALUS_TEST_CORES})
endfunction()

# suites that share one expensive run (a reduced flume) stay in one process.
function(talus_suite name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${TALUS_TEST_LIBS} GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES PROCESSORS ${TALUS_TEST_CORES})
endfunction()

set(TALUS_TEST_LIBS talus_engine)
talus_test(engine_tests
  engine/restitution_test.cpp
  engine/clump_template_test.cpp
  engine/contacts_test.cpp
  engine/counting_sort_test.cpp
  engine/gather_test.cpp
  engine/integrate_test.cpp
  engine/neighbours_test.cpp
  engine/spatial_sort_test.cpp
  engine/thread_split_test.cpp
  engine/sensors_test.cpp
  engine/dissipation_test.cpp
  engine/divergence_test.cpp
  engine/wall_grid_test.cpp)
# the net barrier's wires: the law, the link stage, the net's geometry.
talus_test(link_tests engine/wire_law_test.cpp engine/links_test.cpp engine/hexagonal_net_test.cpp
           engine/square_net_test.cpp)

set(TALUS_TEST_LIBS talus_scenario)
talus_test(scenario_tests scenario/stl_test.cpp)

# the wall types read their mesh from an stl file: the scenario layer's reader.
talus_test(wall_types_tests engine/wall_types_test.cpp)

set(TALUS_TEST_LIBS talus_runner)
talus_test(thread_governor_tests runner/thread_governor_test.cpp)
talus_test(checkpoint_tests runner/checkpoint_test.cpp)
talus_test(run_driver_tests runner/run_driver_test.cpp runner/run_checkpoint_test.cpp
           runner/output_files_test.cpp)

# the flume's tests, and the runs of flume scenarios: the kinds added first, as talus's main does.
set(TALUS_TEST_LIBS talus_kinds)
set(TALUS_KNOWN_KINDS ${CMAKE_CURRENT_SOURCE_DIR}/support/known_kinds.cpp)
talus_test(flume_tests
  flume/scenario_file_test.cpp
  flume/key_rules_test.cpp
  flume/sample_test.cpp
  flume/geometry_test.cpp
  flume/obstacles_test.cpp
  flume/net_test.cpp
  ${TALUS_KNOWN_KINDS})
target_compile_definitions(flume_tests PRIVATE TALUS_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/scenarios"
                                               TALUS_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
talus_suite(flume_kind_tests flume/flume_kind_test.cpp ${TALUS_KNOWN_KINDS})
talus_suite(determinism_tests runner/determinism_test.cpp ${TALUS_KNOWN_KINDS})
# a second kind, for tests only, beside the flume.
talus_test(kinds_tests kinds/second_kind_test.cpp)

set(TALUS_TEST_LIBS talus_io)
talus_test(io_tests io/atomic_write_test.cpp io/csv_table_test.cpp io/python_test.cpp
  io/share_dir_test.cpp)

set(TALUS_TEST_LIBS talus_flume_report)
talus_test(flume_report_tests flume/flow_state_test.cpp flume/paper_comparison_test.cpp)

set(TALUS_TEST_LIBS talus_analysis)
talus_test(analysis_tests
  analysis/smoothing_spline_test.cpp
  analysis/impact_metrics_test.cpp
  analysis/energy_ratio_test.cpp
  analysis/run_record_test.cpp
  analysis/curve_files_test.cpp
  analysis/report_html_test.cpp
  analysis/report_test.cpp)

# the command line, through the real binary.
set(TALUS_TEST_LIBS "")
talus_test(app_tests app/bad_input_test.cpp)
target_compile_definitions(app_tests PRIVATE TALUS_BINARY="$<TARGET_FILE:talus>")
add_dependencies(app_tests talus)
set(TALUS_TEST_LIBS nlohmann_json::nlohmann_json)
talus_suite(restart_tests app/restart_test.cpp)
target_compile_definitions(restart_tests PRIVATE TALUS_BINARY="$<TARGET_FILE:talus>")
add_dependencies(restart_tests talus)
talus_suite(full_disk_tests app/full_disk_test.cpp)
target_compile_definitions(full_disk_tests PRIVATE TALUS_BINARY="$<TARGET_FILE:talus>")
add_dependencies(full_disk_tests talus)
talus_suite(folder_lock_tests app/folder_lock_test.cpp)
target_compile_definitions(folder_lock_tests PRIVATE TALUS_BINARY="$<TARGET_FILE:talus>")
add_dependencies(folder_lock_tests talus)
talus_suite(sweep_tests app/sweep_test.cpp)
target_compile_definitions(sweep_tests PRIVATE TALUS_BINARY="$<TARGET_FILE:talus>")
add_dependencies(sweep_tests talus)
# `cmake --install` into a temporary prefix, then the installed binary's report.
talus_test(install_tests app/install_test.cpp)
target_compile_definitions(install_tests PRIVATE TALUS_CMAKE="${CMAKE_COMMAND}"
                           TALUS_BUILD_DIR="${PROJECT_BINARY_DIR}"
                           TALUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(install_tests talus)
talus_test(vtk_output_tests app/vtk_output_test.cpp)
target_link_libraries(vtk_output_tests PRIVATE nlohmann_json::nlohmann_json talus_runner)
target_compile_definitions(vtk_output_tests PRIVATE TALUS_BINARY="$<TARGET_FILE:talus>"
                           TALUS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/app")
add_dependencies(vtk_output_tests talus)

set(TALUS_TEST_LIBS talus_campaign)
talus_test(campaign_tests campaign/statistics_test.cpp campaign/case_plan_test.cpp
  campaign/ensemble_tables_test.cpp campaign/ensemble_compare_test.cpp campaign/case_pool_test.cpp
  campaign/misfit_test.cpp
  ${TALUS_KNOWN_KINDS})
talus_suite(calibration_tests campaign/calibration_test.cpp ${TALUS_KNOWN_KINDS})
target_compile_definitions(calibration_tests PRIVATE TALUS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# the fuzz targets' inputs, replayed by the ordinary build (tools/fuzz.sh runs the fuzzers).
talus_suite(fuzz_regression_tests fuzz/regressions_test.cpp ${PROJECT_SOURCE_DIR}/fuzz/inputs.cpp)
target_link_libraries(fuzz_regression_tests PRIVATE talus_flume)
target_compile_definitions(fuzz_regression_tests PRIVATE TALUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# the verification cases' analytic answers (docs/verification.md sets yade's beside them).
set(TALUS_TEST_LIBS talus_verification)
talus_test(verification_tests verification/contact_cases_test.cpp
           verification/wire_net_tensile_test.cpp)
# the wire net's test reads yade's committed record (data/yade-wire-net).
target_compile_definitions(verification_tests PRIVATE TALUS_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
