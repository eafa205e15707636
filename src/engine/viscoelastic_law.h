#pragma once
// the visco-elastic law with a coulomb limit (DESIGN 1) as an evaluator (law.h): k_n and
// gamma_n a pair, the pure function of contact_law.h for the force.
#include <cmath>
#include <numbers>

#include "engine/contact_law.h"
#include "engine/law.h"
#include "engine/restitution.h"

namespace talus {

struct ViscoElasticLaw {
  // its keys: contact.restitution, contact.kt_over_kn, contact.dashpot (model.h's ContactSettings).
  struct Constants : LawShared {
    double tangential_ratio = 0;  // k_t / k_n
    // a pair's zeta by h = omega0 dt (restitution.h): the stepped collision's, or the clamped
    // one's at every h; and whether the dashpot is weighted on a touch's first step. both
    // "stepped" under contact.dashpot = "stepped" (model.h).
    DampingTable damping;
    bool weighted_entry = false;
  };

  // the damping table is solved here (some ms for contact.dashpot = "stepped"): once a world.
  static Constants constants(const Model& model) {
    const double eps = model.contact.restitution;
    const bool stepped = model.contact.dashpot == DashpotStep::stepped;
    Constants c;
    c.grain_friction = std::tan(model.grain.friction_deg * std::numbers::pi / 180);
    c.tangential_ratio = model.contact.tangential_ratio;
    c.damping = damping_table(eps, stepped);
    c.weighted_entry = stepped;
    return c;
  }

  struct Pair {
    double normal_stiffness;  // unit: N/m, k_n
    double normal_damping;    // unit: kg/s, gamma_n
  };

  // sqrts and divisions: once a pair at each build, not each step. the damping ratio is the
  // table's at the pair's own h = dt sqrt(k_n / m_eff): a bigger grain has a smaller h.
  static Pair pair(double k_a, double k_b, double effective_mass, const Constants& law) {
    const double h = law.dt * std::sqrt(series_stiffness(k_a, k_b) / effective_mass);
    const ContactParams c =
        contact_params(k_a, k_b, effective_mass, law.damping.at(h), law.tangential_ratio, 0);
    return {c.normal_stiffness, c.normal_damping};
  }

  static void force(const double n[3], double overlap, const double u[3], const Pair& pair,
                    const Constants& law, double friction, double dt, double spring[3],
                    double force[3]) {
    const double kn = pair.normal_stiffness;
    const ContactParams params{kn, law.tangential_ratio * kn, pair.normal_damping, friction,
                               law.weighted_entry};
    contact_force_in_place(n, overlap, u, params, dt, spring, force);
  }
  // the same, and the energy the step dissipates (J, step_dissipation): for energy tracking.
  static void force_dissipating(const double n[3], double overlap, const double u[3],
                                const Pair& pair, const Constants& law, double friction, double dt,
                                double spring[3], double force[3], double& dissipated) {
    const double kn = pair.normal_stiffness;
    const ContactParams params{kn, law.tangential_ratio * kn, pair.normal_damping, friction,
                               law.weighted_entry};
    contact_force_in_place<true>(n, overlap, u, params, dt, spring, force, &dissipated);
  }
};

static_assert(ContactLawType<ViscoElasticLaw>);

}  // namespace talus
