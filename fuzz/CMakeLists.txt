# the fuzz targets, a project of their own built with clang (libfuzzer, address and undefined
# behaviour sanitizers) by tools/fuzz.sh: only the readers' sources, not the engine's loops.
cmake_minimum_required(VERSION 3.25)
project(talus_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

set(src ${CMAKE_CURRENT_SOURCE_DIR}/../src)
set(sanitizers -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined)
add_library(talus_readers STATIC
  inputs.cpp
  ${src}/scenario/keys.cpp
  ${src}/scenario/shared_keys.cpp
  ${src}/scenario/key_rules.cpp
  ${src}/scenario/kind_table.cpp
  ${src}/scenario/scenario_file.cpp
  ${src}/flume/spec.cpp
  ${src}/flume/keys.cpp
  ${src}/flume/key_rules.cpp
  ${src}/engine/hexagonal_net.cpp
  ${src}/engine/net_mesh.cpp
  ${src}/engine/square_net.cpp
  ${src}/engine/wire_law.cpp
  ${src}/flume/net.cpp
  ${src}/flume/net_rules.cpp
  ${src}/flume/obstacle_rules.cpp
  ${src}/flume/obstacles.cpp
  ${src}/scenario/stl.cpp
  ${src}/flume/sample.cpp
  ${src}/flume/test_name.cpp
  ${src}/runner/checkpoint.cpp
  ${src}/runner/output_files.cpp
  ${src}/io/atomic_write.cpp)
target_include_directories(talus_readers PUBLIC ${src})
target_compile_definitions(talus_readers PUBLIC TALUS_VERSION="fuzz")
target_compile_options(talus_readers PUBLIC -g -O1 ${sanitizers})
target_link_options(talus_readers PUBLIC -fsanitize=address,undefined)
target_link_libraries(talus_readers PUBLIC PkgConfig::TOMLPP fmt::fmt nlohmann_json::nlohmann_json
                      Eigen3::Eigen)

foreach(target scenario_fuzz checkpoint_fuzz)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE talus_readers)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
