#include "runner/progress.h"

#include <fmt/format.h>

namespace talus::runner {

Progress::Progress(std::ostream* out, std::string label, double start_time, double span)
    : out_(out),
      label_(std::move(label)),
      start_(start_time),
      span_(span),
      began_(std::chrono::steady_clock::now()),
      last_(began_) {}

void Progress::update(double time, long long steps) {
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::seconds(5)) return;
  last_ = now;
  print(time, steps, false);
}

void Progress::finish(double time, long long steps) {
  print(time, steps, true);
}

void Progress::print(double time, long long steps, bool last) {
  if (!out_) return;
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began_).count();
  const double done = time - start_;
  const double rate = wall > 0 ? steps / wall : 0;
  const double eta = done > 0 ? wall * (span_ - done) / done : 0;
  *out_ << fmt::format("  {:<8} t = {:+.3f} s  {:>8.0f} steps/s  {}", label_, time, rate,
                       last ? fmt::format("done in {:.1f} s", wall)
                            : fmt::format("eta {:.0f} s", std::max(0.0, eta)))
        << std::endl;
}

}  // namespace talus::runner
