# the verification cases of docs/verification.md: tools/verification.sh runs them in talus and
# in yade.
add_executable(contact_cases contact_cases.cpp)
target_link_libraries(contact_cases PRIVATE talus_engine CLI11::CLI11 fmt::fmt
                      nlohmann_json::nlohmann_json)
