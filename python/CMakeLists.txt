# the python module `talus`: the compiled part talus._core (bindings of the engine, scenario,
# runner, campaign and analysis libraries) and the pure-python parts, laid out as a package in
# <build>/python/talus, so that PYTHONPATH=<build>/python imports it.
# debian's interpreter, whose headers and numpy the module is built and tested against (the
# default python3 on PATH may be another one).
set(TALUS_MODULE_PYTHON "/usr/bin/python3" CACHE FILEPATH "python the module is built for")
set(PYBIND11_FINDPYTHON ON)
set(Python_EXECUTABLE "${TALUS_MODULE_PYTHON}")
find_package(Python COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

set(TALUS_PACKAGE_DIR ${CMAKE_CURRENT_BINARY_DIR}/talus)
# no extras: no link-time optimisation, which could inline the engine differently from the
# command line; the same objects as the command line link.
pybind11_add_module(_core NO_EXTRAS
  src/module.cpp
  src/scenario_bindings.cpp
  src/run_bindings.cpp
  src/interval_view.cpp
  src/report_bindings.cpp
  src/wall_bindings.cpp
  src/world_bindings.cpp
  src/errors.cpp)
target_link_libraries(_core PRIVATE talus_campaign talus_kinds talus_analysis)
target_include_directories(_core PRIVATE src)
set_target_properties(_core PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TALUS_PACKAGE_DIR})

# the pure-python files, copied beside the .so (configure_file re-copies them when they change).
foreach(file __init__.py scenario.py running.py results.py world.py)
  configure_file(talus/${file} ${TALUS_PACKAGE_DIR}/${file} COPYONLY)
endforeach()

if(BUILD_TESTING)
  # the module's tests with debian's pytest; their runs use all the cores, as every test's.
  cmake_host_system_information(RESULT cores QUERY NUMBER_OF_LOGICAL_CORES)
  add_test(NAME python_tests
           COMMAND ${TALUS_MODULE_PYTHON} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};TALUS_BIN=$<TARGET_FILE:talus>;TALUS_SOURCE=${PROJECT_SOURCE_DIR};TALUS_PYTHON=${TALUS_MODULE_PYTHON}"
    PROCESSORS ${cores}
    TIMEOUT 600)
endif()
