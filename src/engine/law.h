#pragma once
// what a contact law is to the kernels (contact_kernels.h): an evaluator type, as hoomd-blue's
// pair evaluators, that the kernels are templates on. a law is one unit: its header holds the
// type, and laws.h lists it (one line) with its ContactLawKind (model.h); the kernels keep their
// geometry and only call the law's three static functions:
//   struct Constants;  // per-run: the law's own parameters, made once a world from the model;
//                      // with the two every kernel reads (LawShared): tan(phi_grain) and dt
//   static Constants constants(const Model&);
//   struct Pair;  // per-pair constants, set at each neighbour build: an aggregate of doubles
//                 // (lane_pair builds it from its fields in order)
//   static Pair pair(double k_a, double k_b, double effective_mass, const Constants&);
//   static void force(const double n[3], double overlap, const double u[3], const Pair&,
//                     const Constants&, double friction, double dt, double spring[3],
//                     double force[3]);
// force runs inside the vectorised loop over a block of pairs: no branches, only selects.
// a law that World::set_energy_tracking may run with also has
//   static void force_dissipating(..., as force ..., double& dissipated);
// which writes the energy the step dissipates (J); the kernels built with Track call it.
#include <concepts>
#include <cstring>
#include <type_traits>
#include <utility>

#include "engine/model.h"

namespace talus {

// what every law's constants hold besides its own: the kernels read them.
struct LawShared {
  double grain_friction = 0;  // tan(phi_grain), of sphere-sphere contacts
  double dt = 0;              // unit: s, the run's step (the world's); 0 before it is set
};

template <class L>
concept ContactLawType = std::is_base_of_v<LawShared, typename L::Constants> &&
                                 std::is_trivially_copyable_v<typename L::Pair> &&
                                 std::is_aggregate_v<typename L::Pair> && sizeof(typename L::Pair) %
                                 sizeof(double) ==
                             0 &&
                         requires(const Model& model, const double* v, double* out,
                                  const typename L::Pair& c, const typename L::Constants& law) {
  { L::constants(model) } -> std::same_as<typename L::Constants>;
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
