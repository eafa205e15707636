#pragma once
// the constant part of a simulation (mujoco's mjModel): shapes, materials, contact law
// settings. the engine never reads files: the scenario layer fills this in.
#include <vector>

#include "engine/clump_template.h"
#include "engine/vec.h"
#include "engine/wire_law.h"

namespace talus {

enum class DampingMass {
  body,    // m_eff from the two BODY masses (m_B against a wall): rebounds at epsilon
  member,  // m_eff from the touching member SPHERES as full balls, walls infinitely massive
           // (yade's ViscElMat): the damping is too weak for a clump's real mass
};

struct GrainMaterial {
  double density = 2701.33;    // unit: kg/m^3 (gamma_s / g = 26.5 kN/m^3 / 9.81)
  double young_modulus = 1e8;  // unit: Pa; sphere stiffness k_i = E d_i
  double friction_deg = 30;    // unit: degree; grain-grain coulomb angle (paper silent)
};

// how the dashpot is set for the step (restitution.h): the rebound the scheme gives, or the
// continuous law's, whose stepped rebound falls short of epsilon by o(omega0 dt).
enum class DashpotStep {
  stepped,     // zeta solved for the stepped collision at the pair's h, the entry step weighted:
               // the head-on rebound is epsilon on average over where a touch falls in a step;
               // the default
  continuous,  // zeta of the clamped collision, no weight (yade's ViscElMat, lammps' dashpot)
};

// the contact law the kernels run (law.h); the world dispatches on it once a step.
enum class ContactLawKind {
  visco_elastic,  // viscoelastic_law.h: linear spring, dashpot from the restitution, coulomb
};

struct ContactSettings {
  double restitution = 0.3;             // normal, of the clamped head-on collision
  double tangential_ratio = 2.0 / 7.0;  // k_t / k_n
  DampingMass damping_mass = DampingMass::body;
  // stepped: the rebound is epsilon at any C_dt up to 0.3 (docs/convergence.md). the
  // scenario's contact.dashpot defaults to this one (a test holds them together).
  DashpotStep dashpot = DashpotStep::stepped;
  ContactLawKind law = ContactLawKind::visco_elastic;
};

struct Model {
  Vec3 gravity{0, 0, -9.81};  // unit: m/s^2, flume frame
  GrainMaterial grain;
  ContactSettings contact;
  std::vector<ClumpTemplate> shapes;  // per unit grain diameter; bodies index into this
  std::vector<WireSpec> wires;        // the wires links may be made of; links index into this
  double skin = 0.001;                // unit: m; verlet skin (neighbours_need_refresh)
  // least steps between spatial sorts of the bodies, each at a neighbour rebuild (0: never).
  // speed only: results do not depend on the storage order. off by default, so that a library
  // user's storage index stays the body's id.
  long long sort_interval = 0;
  // unit: m; the region where contacts are sought. a sphere outside it (a grain thrown out of
  // the flume) flies on without contacts and neither stretches the cell grid nor triggers
  // rebuilds by its fall; it is picked up again if it comes back in.
  Vec3 domain_lower{-1e300, -1e300, -1e300};
  Vec3 domain_upper{1e300, 1e300, 1e300};
};

inline bool in_domain(const Model& m, const Vec3& x) {
  return (x.array() >= m.domain_lower.array()).all() && (x.array() <= m.domain_upper.array()).all();
}

}  // namespace talus
