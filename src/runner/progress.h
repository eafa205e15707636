#pragma once
// one progress line (simulated time, steps/s, eta) every few seconds of wall time.
#include <chrono>
#include <ostream>
#include <string>

namespace talus::runner {

class Progress {
 public:
  // label: "settling" or "flow"; span: simulated seconds this phase may take at most.
  Progress(std::ostream* out, std::string label, double start_time, double span);
  void update(double time, long long steps);
  void finish(double time, long long steps);

 private:
  std::ostream* out_;
  std::string label_;
  double start_, span_;
  std::chrono::steady_clock::time_point began_, last_;
  void print(double time, long long steps, bool last);
};

}  // namespace talus::runner
