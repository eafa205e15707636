#pragma once
// a simulation: the model, the state, and the step as a fixed list of named, timed stages:
//   integrate (first half; with the last step's owed second half first) -> refresh
//   neighbours (if a left-out pair could touch; first a spatial sort when
//   Model::sort_interval steps have passed) -> contacts (and the energy they dissipate, with
//   set_energy_tracking) -> gather -> links (a net's wires; skipped without any) -> sensors
// a step leaves its second half (the kick with the new forces) owed: the next step does it in
// the pass of its first half (one load and store of each body instead of two), and anything
// that looks at the state (state(), a setter) has it done first, so that it always sees the
// whole step. the sensors read only the wall pairs' forces, which the owed half leaves as
// they are. output triggers belong to the caller (the runner), which steps the world.
#include <array>
#include <string_view>
#include <variant>

#include "engine/contacts.h"
#include "engine/laws.h"
#include "engine/links.h"
#include "engine/model.h"
#include "engine/sensors.h"
#include "engine/state.h"

namespace talus {

enum class Stage { sort, integrate, neighbours, contacts, gather, links, sensors, count };
constexpr std::array<std::string_view, 7> stage_names{
    "sort", "integrate", "neighbours", "contacts", "gather", "links", "sensors"};

struct BodyPose {
  Vec3 position{0, 0, 0};               // unit: m
  Quat orientation = Quat::Identity();  // body frame -> flume frame
  Vec3 velocity{0, 0, 0};               // unit: m/s
  Vec3 angular_velocity{0, 0, 0};       // unit: rad/s
};

class World {
 public:
  // std::invalid_argument for a wire the law cannot run (wire_spec_error names it).
  explicit World(Model model);

  // a body of model shape `shape` scaled to grain diameter `diameter` (m); returns its id.
  Index add_body(Index shape, double diameter, const BodyPose& pose);
  // a net's node: a body of `shape` (node_template) of the given mass (kg: the net's wire
  // lumped at its nodes) and contact stiffness from its own young's modulus (Pa), k = E d.
  Index add_node(Index shape, double diameter, double mass, double young_modulus,
                 const BodyPose& pose);
  // a fixed point a link may hold a body to (m); returns its index.
  Index add_anchor(const Vec3& position);
  // moves anchor `anchor` to `position` (m): a clamp driven from outside, e.g. a net's edge
  // pulled at a constant speed. the next step's link pass sees it; the last step's forces (and
  // anchor_forces()) stay those of the positions they were made at, so no owed half step is
  // done and a step with a moved anchor costs nothing more. std::invalid_argument for an anchor
  // that does not exist or a position that is not finite.
  void set_anchor_position(Index anchor, const Vec3& position);
  // a link of Model::wires[wire] between the bodies of ids a and b, or body a and anchor b,
  // of rest length `rest_length` (m, > 0); returns its index. std::invalid_argument for a
  // body, anchor or wire that does not exist, a link of a body to itself, a length <= 0.
  Index add_link(Index body_a, Index body_b, Index wire, double rest_length);
  Index add_anchor_link(Index body, Index anchor, Index wire, double rest_length);
  // walls of any type (wall.h: rectangles, boxes, mesh facets) and the sensors on them; keeps
  // the order of walls that stay, so springs carry over. throws std::invalid_argument for a
  // flat box.
  void set_walls(std::vector<Wall> walls, std::vector<Sensor> sensors = {});
  // the pairs' damping follows dt (restitution.h): their constants are set again at the next step.
  void set_time_step(double dt) {
    complete_step();
    dt_ = dt;
    std::visit([dt](LawShared& law) { law.dt = dt; }, law_);
    pair_constants_stale_ = true;
  }
  void set_numerical_damping(double damping) {
    complete_step();
    numerical_damping_ = damping;
  }
  // opt-in: count the energy the contacts dissipate (the dashpot and coulomb slip, of
  // sphere-sphere and sphere-wall pairs), from the next force pass on; off (the default) the
  // contact stage runs the kernels built without it, so a run that never switches it on is
  // the same bytes and speed as before it existed. switching off keeps the count.
  void set_energy_tracking(bool on) { track_energy_ = on; }
  bool energy_tracking() const { return track_energy_; }
  // unit: J; the energy dissipated in contacts since tracking was first switched on in this
  // world (dissipation.h): a running sum of each step's, summed in a fixed order. it is not
  // part of State, so checkpoints do not hold it and a restored world goes on counting from
  // what it had (0 in a fresh one): it reaches no output file.
  double contact_dissipation() const { return contact_dissipation_; }

  void step();

  // continues from a saved state (a checkpoint's): poses, momenta, the last forces and the
  // springs; the walls stay those set for the phase, and the neighbour lists are rebuilt
  // (results do not depend on when lists are built).
  void restore_state(State saved);

  const Model& model() const { return model_; }
  const State& state() const {
    complete_step();
    return state_;
  }
  State& state() {
    complete_step();
    return state_;
  }
  SensorSums& sensors() { return sensors_; }
  const SensorSums& sensors() const { return sensors_; }
  // unit: N; per anchor, the links' pull on it at the last step (state().links too).
  const std::vector<Vec3>& anchor_forces() const { return state_.links.anchor_force; }
  // the wires' energies (links.h), at the last step.
  LinkEnergies link_energies() const { return talus::link_energies(state_, wire_table_); }
  const WireTable& wire_table() const { return wire_table_; }
  double time_step() const { return dt_; }
  // the constants of the model's law (laws.h): std::bad_variant_access for another law.
  template <class Law>
  const typename Law::Constants& law() const {
    return std::get<typename Law::Constants>(law_);
  }
  // wall-clock seconds spent in each stage since construction.
  const std::array<double, stage_names.size()>& stage_seconds() const { return stage_seconds_; }

 private:
  Model model_;
  AnyLawConstants law_;
  WireTable wire_table_;  // the model's wires as the link stage reads them
  // mutable: a const look at the state completes the owed half step first (complete_step).
  mutable State state_;
  SensorSums sensors_;
  double dt_ = 1e-6;
  double numerical_damping_ = 0;
  bool forces_current_ = false;
  bool pair_constants_stale_ = true;
  bool track_energy_ = false;
  double contact_dissipation_ = 0;    // unit: J
  std::vector<double> contact_loss_;  // unit: J, per pair, the step's (dissipation.h)
  mutable bool second_half_owed_ = false;
  mutable std::array<double, stage_names.size()> stage_seconds_{};
  // the owed second half of the last step, if any.
  void complete_step() const;
  Index add_body_of(Index shape, double diameter, const BodyPose& pose, double mass, double density,
                    double young_modulus);
  Index add_link_to(Index body_a, Index end_b, bool to_anchor, Index wire, double rest_length);
  void compute_forces();
  template <class Law>
  void compute_forces_with();
};

}  // namespace talus
