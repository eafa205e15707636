#pragma once
// the small scene of the run-level tests: 346 dyads (10 x 4 cm) settled for 0.1 s behind a
// gate 2 cm from the end wall, then slumping onto it; a few seconds on one thread.
#include <string>

namespace talus::testing {

inline std::string small_flume_toml(double flow_time_s = 0.1) {
  return "[flume]\nlength = 0.12\n[sample]\nlength = 0.10\nheight = 0.04\n"
         "[settling]\nmax_time = 0.1\n[run]\nflow_time = " +
         std::to_string(flow_time_s) + "\n";
}

}  // namespace talus::testing
