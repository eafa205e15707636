#pragma once
// the sample of DESIGN 2: eq. 6 grain count, diameters from the grading, random
// non-overlapping placement (by bounding sphere) behind the gate, random orientations.
#include <cstdint>
#include <random>
#include <vector>

#include "engine/vec.h"
#include "flume/spec.h"

namespace talus::flume {

// the scenario's random numbers, stable across platforms and standard libraries.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  Quat orientation();  // uniform over rotations (shoemake)

 private:
  std::mt19937_64 engine_;
};

// D50 (m): grain.d50, else the table's 50 % passing by mass, else 0.015 m.
double resolved_d50(const scenario::ScenarioSpec& spec);

// eq. 6 before rounding: V_t gamma_t / (V_s gamma_s), V_s the D50 sphere (the rules check it
// lies in [1, 1e8] before anything rounds it).
double eq6_grains(const scenario::ScenarioSpec& spec);
// eq. 6: round(eq6_grains).
long eq6_grain_count(const scenario::ScenarioSpec& spec);

// smallest and largest diameter the grading can give, m.
std::pair<double, double> diameter_range(const scenario::ScenarioSpec& spec);

std::vector<double> draw_diameters(const scenario::ScenarioSpec& spec, Rng& rng, long count);

// sample.mass_basis = "eq6": every diameter times one factor, so that the grains weigh as many
// D50 spheres as there are grains (the paper: the sample's weight is num x one D50 sphere's).
// grains of every shape have the volume of their diameter's sphere (clump_template.h).
void scale_to_eq6_mass(std::vector<double>& diameters, double d50);

struct Grain {
  double diameter;  // m
  Vec3 position;    // m
  Quat orientation;
};

struct Sample {
  std::vector<Grain> grains;
  double cloud_top;  // m, highest bounding-sphere top
};

// places the grains behind the gate, as tall as it needs (a placement cloud of bounding
// spheres, solid fraction ~0.15); throws scenario::ScenarioError when they cannot be placed.
Sample build_sample(const scenario::ScenarioSpec& spec, double bounding_radius_per_diameter);

}  // namespace talus::flume
