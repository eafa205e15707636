#include "flume/sample.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario/keys.h"

namespace talus::flume {

using scenario::default_d50;
using scenario::PsdSpec;
using scenario::ScenarioError;
using scenario::ScenarioSpec;

namespace {

// cumulative mass fraction at each table diameter for a number-based table (number density
// uniform in D within each bin, so the mass in a bin goes as the integral of D^3).
std::vector<double> mass_passing_from_number(const PsdSpec& psd) {
  std::vector<double> mass(psd.diameters.size(), 0.0);
  for (size_t k = 1; k < psd.diameters.size(); ++k) {
    const double a = psd.diameters[k - 1], b = psd.diameters[k];
    const double number = psd.passing_percent[k] - psd.passing_percent[k - 1];
    mass[k] = mass[k - 1] + number * (std::pow(b, 4) - std::pow(a, 4)) / (4 * (b - a));
  }
  for (double& m : mass) m /= mass.back();
  return mass;
}

}  // namespace

Quat Rng::orientation() {
  const double u1 = uniform(), u2 = uniform(), u3 = uniform();
  const double two_pi = 2 * std::numbers::pi;
  return Quat(std::sqrt(u1) * std::cos(two_pi * u3), std::sqrt(1 - u1) * std::sin(two_pi * u2),
              std::sqrt(1 - u1) * std::cos(two_pi * u2), std::sqrt(u1) * std::sin(two_pi * u3))
      .normalized();
}

double resolved_d50(const ScenarioSpec& spec) {
  if (spec.grain.d50) return *spec.grain.d50;
  const PsdSpec& psd = spec.grain.psd;
  if (psd.diameters.empty()) return default_d50;
  std::vector<double> mass;
  if (psd.basis == "mass") {
    for (double p : psd.passing_percent) mass.push_back(p / 100);
  } else {
    mass = mass_passing_from_number(psd);
  }
  for (size_t k = 1; k < mass.size(); ++k) {
    if (mass[k] >= 0.5) {
      const double a = psd.diameters[k - 1], b = psd.diameters[k];
      if (psd.basis == "mass") return a + (b - a) * (0.5 - mass[k - 1]) / (mass[k] - mass[k - 1]);
      // number basis: the mass inside the bin grows as D^4; bisect for the 50 % point.
      double lo = a, hi = b;
      const double a4 = std::pow(a, 4), span = std::pow(b, 4) - a4;
      for (int i = 0; i < 100; ++i) {
        const double mid = 0.5 * (lo + hi);
        const double at = mass[k - 1] + (mass[k] - mass[k - 1]) * (std::pow(mid, 4) - a4) / span;
        (at < 0.5 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  return psd.diameters.back();
}

double eq6_grains(const ScenarioSpec& s) {
  const double d50 = resolved_d50(s);
  const double sample_volume =
      sections(s).sample.length * sections(s).sample.height * sections(s).flume.width;
  const double grain_volume = std::numbers::pi * d50 * d50 * d50 / 6;
  return sample_volume * sections(s).sample.unit_weight / (grain_volume * s.grain.unit_weight);
}

long eq6_grain_count(const ScenarioSpec& s) {
  return std::lround(eq6_grains(s));
}

std::pair<double, double> diameter_range(const ScenarioSpec& s) {
  if (s.grain.psd.diameters.empty()) return {s.grain.d_min, s.grain.d_max};
  return {s.grain.psd.diameters.front(), s.grain.psd.diameters.back()};
}

std::vector<double> draw_diameters(const ScenarioSpec& s, Rng& rng, long count) {
  std::vector<double> out;
  out.reserve(count);
  const PsdSpec& psd = s.grain.psd;
  if (psd.diameters.empty()) {
    for (long i = 0; i < count; ++i)
      out.push_back(s.grain.d_min + (s.grain.d_max - s.grain.d_min) * rng.uniform());
    return out;
  }
  // number weight of each bin: as given, or from the mass in it (number density ~ D^-3 when
  // the mass is spread evenly over the bin's diameters).
  const size_t bins = psd.diameters.size() - 1;
  std::vector<double> cumulative(bins + 1, 0.0);
  for (size_t k = 0; k < bins; ++k) {
    const double a = psd.diameters[k], b = psd.diameters[k + 1];
    const double share = psd.passing_percent[k + 1] - psd.passing_percent[k];
    const double weight =
        psd.basis == "number" ? share : share * (1 / (a * a) - 1 / (b * b)) / (2 * (b - a));
    cumulative[k + 1] = cumulative[k] + weight;
  }
  for (long i = 0; i < count; ++i) {
    const double pick = rng.uniform() * cumulative.back();
    size_t k = 0;
    while (k + 1 < bins && cumulative[k + 1] <= pick) ++k;
    const double a = psd.diameters[k], b = psd.diameters[k + 1];
    const double u = rng.uniform();
    if (psd.basis == "number") {
      out.push_back(a + (b - a) * u);
    } else {
      const double ia = 1 / (a * a), ib = 1 / (b * b);
      out.push_back(1 / std::sqrt(ia - u * (ia - ib)));
    }
  }
  return out;
}

void scale_to_eq6_mass(std::vector<double>& diameters, double d50) {
  double cubes = 0;  // in drawing order
  for (double d : diameters) cubes += d * d * d;
  const double factor = std::cbrt(static_cast<double>(diameters.size()) * d50 * d50 * d50 / cubes);
  for (double& d : diameters) d *= factor;
}

Sample build_sample(const ScenarioSpec& s, double bounding_per_d) {
  Rng rng(static_cast<std::uint64_t>(s.run.seed));
  const long count = eq6_grain_count(s);
  std::vector<double> diameters = draw_diameters(s, rng, count);
  if (sections(s).sample.mass_basis == "eq6") scale_to_eq6_mass(diameters, resolved_d50(s));
  // largest first: random sequential addition jams later with small grains filling gaps.
  std::sort(diameters.begin(), diameters.end(), std::greater<>());
  const double gate = sections(s).sample.gate_position.value_or(sections(s).sample.length);
  const double width = sections(s).flume.width;
  double bounding_volume = 0;
  for (double d : diameters)
    bounding_volume += 4.0 / 3.0 * std::numbers::pi * std::pow(bounding_per_d * d, 3);
  // start at a bounding-sphere fraction of 0.25 (random addition jams near 0.38) and raise the
  // roof whenever a grain finds no room.
  double top = bounding_volume / (0.25 * gate * width);
  const double biggest = bounding_per_d * diameters.front();
  const double cell = 2 * biggest;
  // the grains placed so far by cell, each cell's centres and bounding radii in its own array:
  // an attempt reads 27 short runs in sequence, not grain records scattered over the sample
  // (at 365,000 grains a miss each). cells are dense over x and y (from -1 to one past the
  // sample, for the attempts' neighbours) and grow upwards with the roof, z outermost.
  struct Placed {
    Vec3 position;    // unit: m
    double bounding;  // unit: m, bounding radius
  };
  const long long nx = static_cast<long long>(std::floor(gate / cell)) + 3;
  const long long ny = static_cast<long long>(std::floor(width / cell)) + 3;
  std::vector<std::vector<Placed>> grid;
  auto at = [&](long long ix, long long iy, long long iz) -> std::vector<Placed>* {
    const long long index = ((iz + 1) * ny + (iy + 1)) * nx + (ix + 1);
    return index < static_cast<long long>(grid.size()) ? &grid[index] : nullptr;
  };
  Sample sample;
  sample.cloud_top = 0;
  for (double d : diameters) {
    const double b = bounding_per_d * d;
    if (gate - 2 * b <= 0 || width - 2 * b <= 0)
      throw ScenarioError(
          fmt::format("sample.gate_position: grains of {:g} m (bounding diameter {:g} m) cannot be "
                      "placed between the back wall and the gate at x = {:g} m",
                      d, 2 * b, gate),
          "sample.gate_position");
    Vec3 x;
    for (int attempt = 0;; ++attempt) {
      if (attempt > 0 && attempt % 400 == 0) top *= 1.05;
      if (attempt > 200000)
        throw ScenarioError("sample.length: the sample cannot be placed (no room found)",
                            "sample.length");
      x = Vec3(b + (gate - 2 * b) * rng.uniform(), b + (width - 2 * b) * rng.uniform(),
               b + std::max(0.0, top - 2 * b) * rng.uniform());
      const long long ix = std::floor(x.x() / cell), iy = std::floor(x.y() / cell),
                      iz = std::floor(x.z() / cell);
      bool free = true;
      for (long long z = iz - 1; z <= iz + 1 && free; ++z)
        for (long long y = iy - 1; y <= iy + 1 && free; ++y)
          for (long long xx = ix - 1; xx <= ix + 1 && free; ++xx) {
            const std::vector<Placed>* placed = at(xx, y, z);
            if (placed == nullptr) continue;
            for (const Placed& g : *placed) {
              const double reach = b + g.bounding;
              if ((g.position - x).squaredNorm() < reach * reach) {
                free = false;
                break;
              }
            }
          }
      if (free) {
        // room for the cell and the layer above it, which the next attempts look into.
        grid.resize(std::max<size_t>(grid.size(), static_cast<size_t>((iz + 3) * ny * nx)));
        at(ix, iy, iz)->push_back({x, bounding_per_d * d});
        break;
      }
    }
    sample.grains.push_back({d, x, rng.orientation()});
    sample.cloud_top = std::max(sample.cloud_top, x.z() + b);
  }
  return sample;
}

}  // namespace talus::flume
