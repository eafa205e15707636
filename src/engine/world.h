#pragma once
// a simulation: the model, the state, and the step as a fixed list of named, timed stages:
//   integrate (first half; with the last step's owed second half first) -> refresh
//   neighbours (if a left-out pair could touch; first a spatial sort when
//   Model::sort_interval steps have passed) -> contacts -> gather -> sensors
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
#include "engine/model.h"
#include "engine/sensors.h"
#include "engine/state.h"

namespace talus {

enum class Stage { sort, integrate, neighbours, contacts, gather, sensors, count };
constexpr std::array<std::string_view, 6> stage_names{"sort",     "integrate", "neighbours",
                                                      "contacts", "gather",    "sensors"};

struct BodyPose {
  Vec3 position{0, 0, 0};               // unit: m
  Quat orientation = Quat::Identity();  // body frame -> flume frame
  Vec3 velocity{0, 0, 0};               // unit: m/s
  Vec3 angular_velocity{0, 0, 0};       // unit: rad/s
};

class World {
 public:
  explicit World(Model model);

  // a body of model shape `shape` scaled to grain diameter `diameter` (m); returns its id.
  Index add_body(Index shape, double diameter, const BodyPose& pose);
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
  // mutable: a const look at the state completes the owed half step first (complete_step).
  mutable State state_;
  SensorSums sensors_;
  double dt_ = 1e-6;
  double numerical_damping_ = 0;
  bool forces_current_ = false;
  bool pair_constants_stale_ = true;
  mutable bool second_half_owed_ = false;
  mutable std::array<double, stage_names.size()> stage_seconds_{};
  // the owed second half of the last step, if any.
  void complete_step() const;
  void compute_forces();
  template <class Law>
  void compute_forces_with();
};

}  // namespace talus
