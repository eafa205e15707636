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
add_compile_options(-Wall -Wextra)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)

# engine: bodies, contacts, neighbours, integration; reads no files.
add_library(talus_engine
  src/engine/clump_template.cpp
  src/engine/restitution.cpp
  src/engine/neighbours.cpp
  src/engine/contacts.cpp
  src/engine/gather.cpp
  src/engine/integrate.cpp
  src/engine/sensors.cpp
  src/engine/time_step.cpp
  src/engine/world.cpp)
target_include_directories(talus_engine PUBLIC src)
target_link_libraries(talus_engine PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
