#pragma once
// the contact-level cases of docs/verification.md (see contact_cases.cpp): each case's bodies,
// walls and materials, and its run by talus' engine in one damping-mass mode.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "engine/model.h"
#include "engine/vec.h"

namespace talus::verification {

constexpr double grain_density = 26500 / 9.81;  // unit: kg/m^3, the paper's gamma_s / g
constexpr double grain_modulus = 1e8;           // unit: Pa
constexpr double wall_modulus = 1e9;            // unit: Pa, 10 E as the flume's walls
constexpr double diameter = 0.015;              // unit: m, the paper's D50

struct BodySpec {
  std::string shape;        // "sphere" or "dyad"
  double diameter = 0.015;  // unit: m
  Vec3 position{0, 0, 0};
  Quat orientation = Quat::Identity();  // body z: the dyad's axis
  Vec3 velocity{0, 0, 0}, angular_velocity{0, 0, 0};
};

struct WallSpec {
  std::string name;
  Vec3 lower, upper;  // unit: m, an axis-aligned box
  double friction_deg = 25;
};

struct CaseSpec {
  std::string name, group, what;
  double restitution = 0.3;
  double grain_friction_deg = 30;
  Vec3 gravity{0, 0, 0};
  std::vector<WallSpec> walls;
  std::vector<BodySpec> bodies;
  double dt_factor = 0.1;
  // continuous: the law yade's ViscElMat runs, so that the two codes' records compare one law.
  DashpotStep dashpot = DashpotStep::continuous;
  double duration = 0;               // unit: s
  std::vector<double> sample_times;  // unit: s, when the bodies' states are recorded
  double window_begin = 0;           // unit: s, the wall forces are means from here to the end
  // head-on cases: the mass the law damps for over the mass each contact stops, per mode
  // (member, body); 0: not a head-on case. the clamped collision of damping ratio
  // zeta(eps) sqrt(ratio) is then the analytic rebound.
  double damped_over_stopped_member = 0, damped_over_stopped_body = 0;
};

// every case, in the order of the tables.
std::vector<CaseSpec> all_cases();

// talus' own dt rule for the case's smallest body: C_dt min sqrt(m_eff / k_n).
double case_dt(const CaseSpec& c);

// one run of a case in one mode: {"samples": [{"t", "bodies": [{"x", "v", "w"}]}],
// "wall_force_n": [mean over the window, per wall], "steps"}; with bodies_out, also the set-up
// another code needs (members, mass and inertia as talus has them).
nlohmann::json run_case(const CaseSpec& c, DampingMass mode, double dt,
                        nlohmann::json* bodies_out = nullptr);

// the case as the file holds it: its set-up, the analytic rebound of a head-on case, and its
// runs in both modes ("talus-member", "talus-body").
nlohmann::json case_record(const CaseSpec& c);

}  // namespace talus::verification
