#pragma once
// what a contact law is to the kernels (contact_kernels.h): an evaluator type, as hoomd-blue's
// pair evaluators, that the kernels are templates on. a new law is a new header with such a
// type, a value of ContactLawKind (model.h) and a line in with_law (contacts.h); the kernels
// keep their geometry and only call the law's two static functions:
//   struct Pair;  // per-pair constants, set at each neighbour build: an aggregate of doubles
//                 // (lane_pair builds it from its fields in order)
//   static Pair pair(double k_a, double k_b, double effective_mass, const LawConstants&);
//   static void force(const double n[3], double overlap, const double u[3], const Pair&,
//                     const LawConstants&, double friction, double dt, double spring[3],
//                     double force[3]);
// force runs inside the vectorised loop over a block of pairs: no branches, only selects.
#include <concepts>
#include <cstring>
#include <type_traits>
#include <utility>

#include "engine/restitution.h"

namespace talus {

// per-run constants of the law, derived once from the model (law_constants, contacts.h).
struct LawConstants {
  double damping_ratio;     // zeta solved from the restitution (clamped law)
  double tangential_ratio;  // k_t / k_n
  double grain_friction;    // tan(phi_grain)
  double grain_modulus;     // unit: Pa
  // a pair's zeta by h = omega0 dt (restitution.h): the stepped collision's, or the clamped
  // one's at every h; and whether the dashpot is weighted on a touch's first step. both
  // "stepped" under contact.dashpot = "stepped" (model.h).
  DampingTable damping;
  bool weighted_entry = false;
  double dt = 0;  // unit: s, the run's step (the world's), for h; 0 before it is set
};

template <class L>
concept ContactLawType = std::is_trivially_copyable_v<typename L::Pair> &&
                                 std::is_aggregate_v<typename L::Pair> && sizeof(typename L::Pair) %
                                 sizeof(double) ==
                             0 &&
                         requires(const double* v, double* out, const typename L::Pair& c,
                                  const LawConstants& law) {
  { L::pair(1.0, 1.0, 1.0, law) } -> std::same_as<typename L::Pair>;
  L::force(v, 1.0, v, c, law, 1.0, 1.0, out, out);
};

// the per-pair constants are stored as doubles, pair k's at [k n, k n + n): one vector for
// any law, one cache line a pair where two vectors touched two.
template <class L>
constexpr int pair_doubles = sizeof(typename L::Pair) / sizeof(double);

template <class L>
typename L::Pair load_pair(const double* at) {
  typename L::Pair c;
  std::memcpy(&c, at, sizeof c);  // plain loads: Pair is trivially copyable
  return c;
}

// pair j of a block's lanes, (field, lane) as the kernels copy them: the Pair built from its
// fields in order (an aggregate of doubles), not copied through memory as load_pair does, so
// that the loop over lanes stays a vectorised one (through memory, gcc gave up on it).
template <class L, size_t B, size_t... I>
typename L::Pair lane_pair(const double (&lanes)[pair_doubles<L>][B], size_t j,
                           std::index_sequence<I...>) {
  return typename L::Pair{lanes[I][j]...};
}
template <class L, size_t B>
typename L::Pair lane_pair(const double (&lanes)[pair_doubles<L>][B], size_t j) {
  return lane_pair<L>(lanes, j, std::make_index_sequence<pair_doubles<L>>{});
}

template <class L>
void store_pair(const typename L::Pair& c, double* at) {
  std::memcpy(at, &c, sizeof c);
}

}  // namespace talus
