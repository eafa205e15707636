cmake_minimum_required(VERSION 3.25)
project(talus VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# no -ffast-math: it would let the compiler reorder sums and break byte-identical results.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
# -fno-math-errno: sqrt without an errno branch. -ffp-contract=off: no fused multiply-add, so
# every instruction set rounds alike and the bytes of a run do not depend on it.
# -fno-trapping-math: nothing reads the floating-point exception flags, so a vector loop may
# compute both sides of a select, the division included: without it gcc keeps the law's loop
# scalar on every cpu that cannot mask a division (all below avx-512). the values are the same.
add_compile_options(-fno-math-errno -fno-trapping-math -ffp-contract=off)
# the vector loops run 8 doubles an instruction with avx-512 (x86-64-v4), 4 with avx2 (v3) and
# 2 with the baseline: "auto" builds for the highest of v4 and v3 that the building cpu runs.
# one level for every file: eigen's alignment differs between levels, so files built for two
# levels cannot be linked.
set(TALUS_ARCH "auto" CACHE STRING "instruction set: auto, baseline or a -march value")
if(TALUS_ARCH STREQUAL "auto")
  include(CheckCXXSourceRuns)
  foreach(level x86-64-v4 x86-64-v3)
    string(REPLACE "-" "_" flag "TALUS_HOST_HAS_${level}")
    set(CMAKE_REQUIRED_FLAGS "-march=${level}")
    check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"${level}\") ? 0 : 1; }"
                          ${flag})
    unset(CMAKE_REQUIRED_FLAGS)
    if(${flag})
      add_compile_options(-march=${level})
      break()
    endif()
  endforeach()
elseif(NOT TALUS_ARCH STREQUAL "baseline")
  add_compile_options(-march=${TALUS_ARCH})
endif()
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# the c api only: no deprecated c++ bindings.
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(Boost REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# engine: bodies, contacts, neighbours, integration; reads no files.
add_library(talus_engine
  src/engine/clump_template.cpp
  src/engine/restitution.cpp
  src/engine/neighbours.cpp
  src/engine/contacts.cpp
  src/engine/dissipation.cpp
  src/engine/divergence.cpp
  src/engine/gather.cpp
  src/engine/hexagonal_net.cpp
  src/engine/net_mesh.cpp
  src/engine/square_net.cpp
  src/engine/integrate.cpp
  src/engine/links.cpp
  src/engine/sensors.cpp
  src/engine/spatial_sort.cpp
  src/engine/time_step.cpp
  src/engine/wall_grid.cpp
  src/engine/wire_law.cpp
  src/engine/world.cpp)
target_include_directories(talus_engine PUBLIC src)
target_link_libraries(talus_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

# io: plain file work every layer shares: csv tables, atomic writes, the python launcher.
add_library(talus_io
  src/io/atomic_write.cpp
  src/io/csv_table.cpp
  src/io/python.cpp
  src/io/share_dir.cpp)
target_include_directories(talus_io PUBLIC src)
target_link_libraries(talus_io PUBLIC fmt::fmt)
# the source tree, the last place share_dir() looks for share/ and data/ (after
# TALUS_SHARE_DIR and an installed tree beside the binary).
target_compile_definitions(talus_io PUBLIC TALUS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# scenario: toml file -> validated spec through the kind's table of keys and rules; the shared
# keys and rules, and the stl reader.
add_library(talus_scenario
  src/scenario/keys.cpp
  src/scenario/shared_keys.cpp
  src/scenario/key_rules.cpp
  src/scenario/kind_table.cpp
  src/scenario/scenario_file.cpp
  src/scenario/stl.cpp)
target_link_libraries(talus_scenario PUBLIC talus_engine talus_io PkgConfig::TOMLPP fmt::fmt nlohmann_json::nlohmann_json)

# the flume's part of the report: the flow window read as the paper measures the flow, and the
# comparison with the paper's values. a library of its own below analysis, which reads flume
# runs, while the kind (talus_flume) sits above the runner.
add_library(talus_flume_report
  src/flume/flow_state.cpp
  src/flume/paper_comparison.cpp)
target_include_directories(talus_flume_report PUBLIC src)
target_link_libraries(talus_flume_report PUBLIC talus_io fmt::fmt nlohmann_json::nlohmann_json)

# analysis: the paper's data treatment of the recorded curves, summary.json and report.html.
add_library(talus_analysis
  src/analysis/smoothing_spline.cpp
  src/analysis/impact_metrics.cpp
  src/analysis/energy_ratio.cpp
  src/analysis/run_record.cpp
  src/analysis/summary.cpp
  src/analysis/curve_files.cpp
  src/analysis/report_html.cpp
  src/analysis/report.cpp)
target_include_directories(talus_analysis PUBLIC src)
target_link_libraries(talus_analysis PUBLIC talus_flume_report talus_io fmt::fmt nlohmann_json::nlohmann_json)

# runner: the run driver, the interface of the scenario kinds it runs, and the files they write.
add_library(talus_runner
  src/runner/checkpoint.cpp
  src/runner/run_driver.cpp
  src/runner/run_checkpoint.cpp
  src/runner/run_timing.cpp
  src/runner/stop_request.cpp
  src/runner/output_files.cpp
  src/runner/folder_lock.cpp
  src/runner/progress.cpp
  src/runner/thread_governor.cpp
  src/runner/vtk_output.cpp)
target_compile_definitions(talus_runner PUBLIC TALUS_VERSION="${PROJECT_VERSION}")
target_link_libraries(talus_runner PUBLIC talus_scenario nlohmann_json::nlohmann_json fmt::fmt)

# flume: the scenario kind of the paper, whole: its sections, keys and rules, sample, packing,
# geometry, the kind and what it records.
add_library(talus_flume
  src/flume/spec.cpp
  src/flume/keys.cpp
  src/flume/key_rules.cpp
  src/flume/sample.cpp
  src/flume/packing.cpp
  src/flume/test_name.cpp
  src/flume/geometry.cpp
  src/flume/net.cpp
  src/flume/net_records.cpp
  src/flume/net_rules.cpp
  src/flume/net_world.cpp
  src/flume/obstacles.cpp
  src/flume/obstacle_rules.cpp
  src/flume/measurements.cpp
  src/flume/settled_sample.cpp
  src/flume/flume_kind.cpp)
target_link_libraries(talus_flume PUBLIC talus_runner)

# kinds: the kinds talus knows, by scenario.kind, and the runs that start from a spec.
add_library(talus_kinds src/kinds/kinds.cpp)
target_link_libraries(talus_kinds PUBLIC talus_flume)

# campaign: ensembles and sweeps of runs, on this machine or over mpi ranks, and their
# statistics.
add_library(talus_campaign
  src/campaign/statistics.cpp
  src/campaign/case_plan.cpp
  src/campaign/case_pool.cpp
  src/campaign/mpi_pool.cpp
  src/campaign/ensemble_tables.cpp
  src/campaign/ensemble_compare.cpp
  src/campaign/sweep.cpp
  src/campaign/misfit.cpp
  src/campaign/calibration.cpp)
target_link_libraries(talus_campaign PUBLIC talus_kinds talus_analysis Boost::headers MPI::MPI_CXX)

# position-independent code in every library, so the python module (a shared object) can link
# them; it changes no arithmetic, only how addresses are formed. without semantic interposition
# a library's function stays inlinable into the callers of its own file, as in a plain build.
set(TALUS_LIBRARIES talus_engine talus_io talus_scenario talus_flume_report talus_analysis
                    talus_runner talus_flume talus_kinds talus_campaign)
set_target_properties(${TALUS_LIBRARIES} PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(library ${TALUS_LIBRARIES})
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

add_executable(talus app/main.cpp)
target_link_libraries(talus PRIVATE talus_campaign talus_kinds talus_analysis CLI11::CLI11)

# <prefix>/bin/talus and beside it <prefix>/share/talus, where share_dir() looks: the plotting
# scripts and the paper's values the report reads.
install(TARGETS talus RUNTIME DESTINATION bin)
install(FILES share/plot_report.py share/plot_ensemble.py share/plot_calibration.py
              data/paper-values.json
        DESTINATION share/talus)

add_subdirectory(bench)
add_subdirectory(verification)

include(CTest)
# the python module (python/CMakeLists.txt) and its tests.
add_subdirectory(python)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
