# the verification cases of docs/verification.md: tools/verification.sh runs them in talus and
# in yade (the wire net: yade's committed record, data/yade-wire-net); tests/verification checks talus' runs against their analytic answers.
add_library(talus_verification contact_cases.cpp wire_net_tensile.cpp)
target_include_directories(talus_verification PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(talus_verification PUBLIC talus_engine fmt::fmt nlohmann_json::nlohmann_json)
add_executable(contact_cases contact_cases_main.cpp)
target_link_libraries(contact_cases PRIVATE talus_verification CLI11::CLI11)
# yade's wire-net tensile check (data/yade-wire-net) rebuilt in talus.
add_executable(wire_net_tensile wire_net_tensile_main.cpp)
target_link_libraries(wire_net_tensile PRIVATE talus_verification CLI11::CLI11)
