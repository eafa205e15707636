#pragma once
// platform-stable normal deviates for tests: mt19937_64 is fully specified,
// std::normal_distribution is not (box-muller on the top 53 bits).
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace talus::testing {

class Gaussian {
 public:
  explicit Gaussian(std::uint64_t seed) : engine_(seed) {}
  double operator()() {
    const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;  // (0, 1]
    const double u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)

 private:
  std::mt19937_64 engine_;
};

}  // namespace talus::testing
