#pragma once
// the visco-elastic law with a coulomb limit (DESIGN 1) as an evaluator (law.h): k_n and
// gamma_n a pair, the pure function of contact_law.h for the force.
#include "engine/contact_law.h"
#include "engine/law.h"

namespace talus {

struct ViscoElasticLaw {
  struct Pair {
    double normal_stiffness;  // unit: N/m, k_n
    double normal_damping;    // unit: kg/s, gamma_n
  };

  // sqrts and divisions: once a pair at each build, not each step. the damping ratio is the
  // table's at the pair's own h = dt sqrt(k_n / m_eff): a bigger grain has a smaller h.
  static Pair pair(double k_a, double k_b, double effective_mass, const LawConstants& law) {
    const double h = law.dt * std::sqrt(series_stiffness(k_a, k_b) / effective_mass);
    const ContactParams c =
        contact_params(k_a, k_b, effective_mass, law.damping.at(h), law.tangential_ratio, 0);
    return {c.normal_stiffness, c.normal_damping};
  }

  static void force(const double n[3], double overlap, const double u[3], const Pair& pair,
                    const LawConstants& law, double friction, double dt, double spring[3],
                    double force[3]) {
    const double kn = pair.normal_stiffness;
    const ContactParams params{kn, law.tangential_ratio * kn, pair.normal_damping, friction,
                               law.weighted_entry};
    contact_force_in_place(n, overlap, u, params, dt, spring, force);
  }
};

static_assert(ContactLawType<ViscoElasticLaw>);

}  // namespace talus
