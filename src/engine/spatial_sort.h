#pragma once
// stage "spatial sort": at the first neighbour rebuild once Model::sort_interval steps have
// passed since the last sort, the bodies and their member spheres are stored anew in the order
// of a morton curve over cells of the largest grain, so that grains close in space are close
// in memory: the pair kernel's scattered loads hit the cache, and two threads rarely write the
// same cache line. reads and permutes every body and sphere
// array and the pair lists (springs kept, sense kept by stable id), before that rebuild.
// results do not change: ids are stable and every sum runs in id order.
// cost: a sort of the bodies and one copy of every array, about one neighbour rebuild.
#include "engine/model.h"
#include "engine/state.h"

namespace talus {

// the storage order of the bodies after a sort: body indices by (morton key of the centre,
// id). bodies outside the model's domain go last, by id.
std::vector<Index> spatial_order(const State& state, const Model& model);

// stores bodies in `order` (a permutation of body indices), members after their body.
void reorder_bodies(State& state, const std::vector<Index>& order);

// true when sort_interval steps have passed since the last sort (or none was made): the world
// then sorts at the next neighbour rebuild. any schedule gives the same results.
inline bool sort_due(const State& state, const Model& model) {
  return model.sort_interval > 0 &&
         (state.sorted_at_step < 0 || state.step - state.sorted_at_step >= model.sort_interval);
}

// the storage index of each id, from the ids by storage index (bodies.id or spheres.id):
// sums and outputs go through it in id order.
std::vector<Index> index_by_id(const std::vector<Index>& id);

}  // namespace talus
