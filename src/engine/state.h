#pragma once
// the mutable arrays of a simulation (mujoco's mjData), structure of arrays. bodies have a
// stable id (the order they were added in) apart from their storage index, which a spatial
// sort changes; members of a body are contiguous. every sum over bodies or contacts runs in
// id order, so results depend neither on threads nor on the storage order.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/link_arrays.h"
#include "engine/thread_split.h"
#include "engine/vec.h"
#include "engine/wall.h"
#include "engine/wall_frames.h"

namespace talus {

using Index = std::uint32_t;

struct BodyArrays {                    // shape: (n_bodies)
  std::vector<Index> id;               // stable id: the body's index when it was added
  std::vector<Vec3> position;          // unit: m, centre of mass
  std::vector<Vec3> velocity;          // unit: m/s
  std::vector<Quat> orientation;       // body (principal) frame -> flume frame
  std::vector<Vec3> angular_momentum;  // unit: kg m^2/s, flume frame
  std::vector<Vec3> angular_velocity;  // unit: rad/s, flume frame, from the momentum
  std::vector<Vec3> force;             // unit: N, total incl. gravity
  std::vector<Vec3> torque;            // unit: N m, about the centre of mass
  std::vector<double> mass;            // unit: kg
  std::vector<Vec3> inertia;           // unit: kg m^2, principal moments
  std::vector<double> diameter;        // unit: m, the grain diameter the shape was scaled to
  std::vector<Index> shape;            // index into Model::shapes
  std::vector<Index> first_sphere;     // members are [first_sphere, first_sphere + count)
  std::vector<Index> sphere_count;
  size_t size() const { return mass.size(); }
};

// every per-body array, for code that treats them all alike (the sort, the checkpoint).
template <class Bodies, class F>
void for_each_body_array(Bodies& b, F&& f) {
  f(b.id), f(b.position), f(b.velocity), f(b.orientation), f(b.angular_momentum);
  f(b.angular_velocity), f(b.force), f(b.torque), f(b.mass), f(b.inertia), f(b.diameter);
  f(b.shape), f(b.first_sphere), f(b.sphere_count);
}

struct SphereArrays {     // shape: (n_spheres)
  std::vector<Index> id;  // stable id: the sphere's index when it was added
  std::vector<Index> body;
  std::vector<Vec3> offset;             // unit: m, from the body centre, body frame
  std::vector<double> radius;           // unit: m
  std::vector<double> stiffness;        // unit: N/m, k_i = E d_i
  std::vector<double> damping_mass;     // unit: kg, body or ball mass by the damping convention
  std::vector<Vec3> position;           // unit: m
  std::vector<Vec3> velocity;           // unit: m/s, of the sphere centre
  std::vector<Vec3> position_at_build;  // unit: m, where it was at the last neighbour build
  size_t size() const { return radius.size(); }
};

// every per-sphere array, as for_each_body_array.
template <class Spheres, class F>
void for_each_sphere_array(Spheres& s, F&& f) {
  f(s.id), f(s.body), f(s.offset), f(s.radius), f(s.stiffness), f(s.damping_mass);
  f(s.position), f(s.velocity), f(s.position_at_build);
}

// candidate sphere pairs within r_a + r_b + skin at the last build, sorted by storage (a, b);
// a is the sphere with the smaller stable id, so a pair keeps its sense across sorts.
struct SpherePairs {
  std::vector<Index> a, b;
  std::vector<Vec3> spring;  // unit: N, tangential spring force on b, carried across builds
  // 1 when the pair went through the law at the last step (its force on b is then
  // loads.slot[slot_b].force, a gets minus it), or carries a spring from the build and has not been
  // seen since. a byte, not the force: a pair apart is told from it.
  std::vector<std::uint8_t> touching;
  std::vector<Index> slot_a, slot_b;  // where a's and b's shares go in ContactLoads
  // the law's per-pair constants (its Pair, law.h), set after each build (for the
  // visco-elastic law k_n and gamma_n: a sqrt and divisions a pair); pair k's doubles are
  // [k n, k n + n), n = pair_doubles<Law>.
  std::vector<double> constants;
  // per sphere s: pairs with a == s are [outgoing_begin[s], outgoing_begin[s+1]);
  // pairs with b == s are incoming[incoming_begin[s] .. incoming_begin[s+1]), by storage a.
  std::vector<Index> outgoing_begin, incoming_begin, incoming;
  size_t size() const { return a.size(); }
};

// candidate sphere-wall pairs within r + skin at the last build, sorted by storage (sphere,
// wall).
struct WallPairs {
  std::vector<Index> sphere, wall;
  std::vector<Vec3> spring;         // unit: N, on the sphere
  std::vector<Index> slot;          // where the sphere's share goes in ContactLoads
  std::vector<double> constants;    // the law's per-pair constants, as SpherePairs'
  std::vector<Index> sphere_begin;  // per sphere s: [sphere_begin[s], sphere_begin[s+1])
  // per wall, by type: made at the first build after the walls change (frames_of, the
  // State's walls_changes they were made for; -1 none), carried from build to build else.
  WallFrames frames;
  long long frames_of = -1;
  // per wall type: its pairs, ascending, set at each build; each type's kernel runs over its own
  // list, so that no loop switches over types. the storage order above stays (sphere, wall).
  std::array<std::vector<Index>, wall_type_count> by_type;
  // spheres with >= 2 candidate pairs with triangles of one mesh, set at each build: the only
  // ones the seam rule (contacts.cpp) may have to look at.
  std::vector<Index> seam_spheres;
  // what the sensors sum, kept in their order, (sphere id, wall), not in storage order: the
  // kernel stores pair k's at rank[k] (scattered stores) and the sensors read in sequence.
  std::vector<Index> rank;             // pair k's place in (sphere id, wall) order
  std::vector<Index> ranked_wall;      // by rank: the pair's wall
  std::vector<std::uint8_t> touching;  // by rank: 1 when in contact at the last step
  std::vector<Vec3> force;             // by rank, unit: N, on the sphere (the wall gets minus it)
  std::vector<Vec3> contact_point;     // by rank, unit: m
  size_t size() const { return sphere.size(); }
};

// what each sphere receives from its contacts, one slot a contact, in the order the gather
// sums them: pairs where it is b (by a's id), pairs where it is a (by b's id), then its walls. the
// kernels store into the slots and the gather reads each sphere's slots in sequence: scattered
// stores in the kernels cost less than the scattered loads of a gather over pair indices.
// a slot's force and torque side by side: a kernel's store of a share touches 1.5 cache lines
// on average, against 2.75 for two separate arrays.
struct Load {
  Vec3 force;   // unit: N, on the sphere
  Vec3 torque;  // unit: N m, on the sphere about its centre
};

struct ContactLoads {
  std::vector<Index> begin;  // per sphere s: slots [begin[s], begin[s+1])
  std::vector<Load> slot;
};

struct State {
  BodyArrays bodies;
  SphereArrays spheres;
  SpherePairs pairs;
  WallPairs wall_pairs;
  ContactLoads loads;
  LinkArrays links;         // a net's wires; empty in a world without any
  std::vector<Wall> walls;  // change only between phases (gate removal), forcing a rebuild
  double time = 0;          // unit: s
  long long step = 0;
  long long neighbour_builds = 0;
  long long sorted_at_step = -1;  // the last spatial sort's step (-1: none since the start)
  // counts the changes of `walls` (World::set_walls): a build makes the walls' frames again
  // only when it has moved, not at every build (a mesh has one a facet).
  long long walls_changes = 0;
  bool neighbours_stale = true;
  // unit: m; the middle of the members' displacements at the last rebuild check, about which
  // the next check measures them (neighbours_need_refresh). speed only, zero at each build.
  Vec3 drift_centre = Vec3::Zero();
  // speed only: where the threads' ranges meet in each parallel pass, moved after each pass
  // towards equal times (thread_split.h). a body's or pair's arithmetic is its own, so no
  // result depends on them.
  struct Splits {
    ThreadSplit pairs, first_half, second_half, gather;
    std::array<ThreadSplit, wall_type_count> walls;  // by wall type
  } splits;
};

}  // namespace talus
