#include "engine/divergence.h"

#include <cmath>
#include <sstream>

namespace talus {
namespace {

bool finite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

}  // namespace

Divergence check_divergence(const State& state, double overlap_limit) {
  Divergence d;
  const BodyArrays& b = state.bodies;
  for (size_t i = 0; i < b.size(); ++i) {
    if (!finite(b.position[i]) || !finite(b.velocity[i]) || !finite(b.angular_momentum[i])) {
      d.found = true;
      d.body = b.id[i];
      d.what = "body " + std::to_string(b.id[i]) + " has a non-finite position or velocity";
      return d;
    }
  }
  const SphereArrays& s = state.spheres;
  const SpherePairs& p = state.pairs;
  for (size_t k = 0; k < p.size(); ++k) {
    const Index a = p.a[k], c = p.b[k];
    const double overlap = s.radius[a] + s.radius[c] - (s.position[c] - s.position[a]).norm();
    const double ratio = overlap / std::min(s.radius[a], s.radius[c]);
    if (ratio > overlap_limit && ratio > d.overlap_ratio) {
      d.found = true;
      d.body = b.id[s.body[a]];
      d.overlap_ratio = ratio;
      std::ostringstream what;
      what << "body " << b.id[s.body[a]] << " overlaps body " << b.id[s.body[c]] << " by "
           << std::lround(100 * ratio) << " % of the smaller radius (limit "
           << std::lround(100 * overlap_limit) << " %)";
      d.what = what.str();
    }
  }
  return d;
}

}  // namespace talus
