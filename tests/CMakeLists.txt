find_package(GTest REQUIRED)
include(GoogleTest)

function(talus_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${TALUS_TEST_LIBS} GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

set(TALUS_TEST_LIBS talus_engine)
talus_test(engine_tests
  engine/restitution_test.cpp
  engine/clump_template_test.cpp
  engine/contacts_test.cpp
  engine/integrate_test.cpp
  engine/neighbours_test.cpp
  engine/sensors_test.cpp)
