find_package(benchmark REQUIRED)
add_executable(stages_bench stages_bench.cpp)
target_link_libraries(stages_bench PRIVATE talus_flume benchmark::benchmark)

# the whole-workload comparison with yade and lammps: bench/workloads.py.
add_executable(box_workload box_workload.cpp)
target_link_libraries(box_workload PRIVATE talus_engine CLI11::CLI11)

# the neighbour build over a small mesh and a large one under the same bed of spheres.
add_executable(wall_pairs_bench wall_pairs_bench.cpp)
target_link_libraries(wall_pairs_bench PRIVATE talus_engine benchmark::benchmark)
