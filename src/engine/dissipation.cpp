#include "engine/dissipation.h"

namespace talus {

double summed_dissipation(const State& state, const std::vector<double>& losses) {
  const SpherePairs& p = state.pairs;
  const WallPairs& w = state.wall_pairs;
  const size_t m = p.size();
  double sum = 0;
  for (size_t k = 0; k < m; ++k) sum += p.touching[k] ? losses[k] : 0.0;
  for (size_t r = 0; r < w.size(); ++r) sum += w.touching[r] ? losses[m + r] : 0.0;
  return sum;
}

}  // namespace talus
