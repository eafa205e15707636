#include "engine/world.h"

#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "engine/contacts.h"
#include "engine/dissipation.h"
#include "engine/gather.h"
#include "engine/integrate.h"
#include "engine/neighbours.h"
#include "engine/spatial_sort.h"

namespace talus {
namespace {

class StageTimer {
 public:
  StageTimer(std::array<double, stage_names.size()>& seconds, Stage stage)
      : seconds_(seconds), stage_(stage), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    seconds_[static_cast<int>(stage_)] +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::array<double, stage_names.size()>& seconds_;
  Stage stage_;
  std::chrono::steady_clock::time_point start_;
};

template <class T>
void append(std::vector<T>& v, const T& x) {
  v.push_back(x);
}

}  // namespace

World::World(Model model) : model_(std::move(model)), law_(law_constants(model_)) {
  for (size_t w = 0; w < model_.wires.size(); ++w) {
    const std::string error = wire_spec_error(model_.wires[w], "wire " + std::to_string(w));
    if (!error.empty()) throw std::invalid_argument(error);
  }
  wire_table_ = talus::wire_table(model_.wires);
  std::visit([this](LawShared& law) { law.dt = dt_; }, law_);
  sensors_.configure(0, {});
}

Index World::add_body(Index shape_index, double diameter, const BodyPose& pose) {
  complete_step();
  if (shape_index >= model_.shapes.size()) throw std::out_of_range("no such shape");
  if (!(diameter > 0)) throw std::invalid_argument("grain diameter must be > 0");
  const double rho = model_.grain.density;
  const double d3 = diameter * diameter * diameter;
  const double mass = rho * model_.shapes[shape_index].volume * d3;
  return add_body_of(shape_index, diameter, pose, mass, rho, model_.grain.young_modulus);
}

Index World::add_node(Index shape_index, double diameter, double mass, double young_modulus,
                      const BodyPose& pose) {
  complete_step();
  if (shape_index >= model_.shapes.size()) throw std::out_of_range("no such shape");
  if (!(diameter > 0)) throw std::invalid_argument("node diameter must be > 0");
  if (!(mass > 0)) throw std::invalid_argument("node mass must be > 0");
  if (!(young_modulus > 0)) throw std::invalid_argument("node young's modulus must be > 0");
  // the density that gives the shape this mass: the inertia and a member's ball mass by it.
  const double d3 = diameter * diameter * diameter;
  const double rho = mass / (model_.shapes[shape_index].volume * d3);
  return add_body_of(shape_index, diameter, pose, mass, rho, young_modulus);
}

Index World::add_body_of(Index shape_index, double diameter, const BodyPose& pose, double mass,
                         double rho, double young_modulus) {
  const ClumpTemplate& shape = model_.shapes[shape_index];
  const double d3 = diameter * diameter * diameter, d5 = d3 * diameter * diameter;
  BodyArrays& b = state_.bodies;
  SphereArrays& s = state_.spheres;
  const Index id = static_cast<Index>(b.size());
  const Vec3 inertia = rho * shape.inertia_per_density * d5;
  const Quat q = pose.orientation.normalized();
  append(b.id, id);
  append(b.position, pose.position);
  append(b.velocity, pose.velocity);
  append(b.orientation, q);
  // L = R I R^T omega
  const Vec3 body_omega = q.conjugate() * pose.angular_velocity;
  append(b.angular_momentum, Vec3(q * inertia.cwiseProduct(body_omega)));
  append(b.angular_velocity, pose.angular_velocity);
  append(b.force, Vec3(mass * model_.gravity));
  append(b.torque, Vec3(Vec3::Zero()));
  append(b.mass, mass);
  append(b.inertia, inertia);
  append(b.diameter, diameter);
  append(b.shape, shape_index);
  append(b.first_sphere, static_cast<Index>(s.size()));
  append(b.sphere_count, static_cast<Index>(shape.member_radius.size()));
  for (size_t k = 0; k < shape.member_radius.size(); ++k) {
    const double r = shape.member_radius[k] * diameter;
    const Vec3 offset = shape.member_offset[k] * diameter;
    append(s.id, static_cast<Index>(s.size()));
    append(s.body, id);
    append(s.offset, offset);
    append(s.radius, r);
    append(s.stiffness, young_modulus * 2 * r);
    const double ball = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
    append(s.damping_mass, model_.contact.damping_mass == DampingMass::body ? mass : ball);
    const Vec3 arm = q * offset;
    append(s.position, Vec3(pose.position + arm));
    append(s.velocity, Vec3(pose.velocity + pose.angular_velocity.cross(arm)));
    append(s.position_at_build, Vec3(pose.position + arm));
  }
  state_.neighbours_stale = true;
  state_.links.incidence_stale = true;
  forces_current_ = false;
  return id;
}

Index World::add_anchor(const Vec3& position) {
  complete_step();
  LinkArrays& l = state_.links;
  l.anchor_position.push_back(position);
  l.anchor_force.push_back(Vec3::Zero());
  l.incidence_stale = true;
  return static_cast<Index>(l.anchor_position.size() - 1);
}

void World::set_anchor_position(Index anchor, const Vec3& position) {
  LinkArrays& l = state_.links;
  if (anchor >= l.anchor_position.size())
    throw std::invalid_argument("set_anchor_position: no anchor " + std::to_string(anchor));
  if (!position.allFinite())
    throw std::invalid_argument("set_anchor_position: anchor " + std::to_string(anchor) +
                                " to a position that is not finite");
  // the bodies are not touched: the owed second half kicks with forces already made.
  l.anchor_position[anchor] = position;
}

Index World::add_link(Index body_a, Index body_b, Index wire, double rest_length) {
  return add_link_to(body_a, body_b, false, wire, rest_length);
}

Index World::add_anchor_link(Index body, Index anchor, Index wire, double rest_length) {
  return add_link_to(body, anchor, true, wire, rest_length);
}

Index World::add_link_to(Index body_a, Index end_b, bool to_anchor, Index wire,
                         double rest_length) {
  complete_step();
  const size_t bodies = state_.bodies.size();
  LinkArrays& l = state_.links;
  if (body_a >= bodies) throw std::invalid_argument("link: no body " + std::to_string(body_a));
  if (to_anchor && end_b >= l.anchor_position.size())
    throw std::invalid_argument("link: no anchor " + std::to_string(end_b));
  if (!to_anchor && end_b >= bodies)
    throw std::invalid_argument("link: no body " + std::to_string(end_b));
  if (!to_anchor && end_b == body_a)
    throw std::invalid_argument("link: body " + std::to_string(body_a) + " to itself");
  if (wire >= model_.wires.size())
    throw std::invalid_argument("link: no wire " + std::to_string(wire));
  if (!(rest_length > 0) || !std::isfinite(rest_length))
    throw std::invalid_argument("link: rest length " + std::to_string(rest_length) +
                                " m, must be > 0");
  // ids to storage indices: a spatial sort may have moved the bodies. before any sort an id
  // is its index, and a net's thousands of links cost no pass over the bodies each.
  const std::vector<Index>& ids = state_.bodies.id;
  auto storage = [&](Index id) { return ids[id] == id ? id : index_by_id(ids)[id]; };
  l.a.push_back(storage(body_a));
  l.b.push_back(to_anchor ? end_b : storage(end_b));
  l.to_anchor.push_back(to_anchor);
  l.wire.push_back(wire);
  l.rest_length.push_back(rest_length);
  l.force_area.push_back(wire_force_area(model_.wires[wire], rest_length));
  l.plastic_strain.push_back(0);
  l.largest_strain.push_back(0);
  l.broken.push_back(0);
  l.tension.push_back(0);
  l.incidence_stale = true;
  forces_current_ = false;
  return static_cast<Index>(l.size() - 1);
}

void World::set_walls(std::vector<Wall> walls, std::vector<Sensor> sensors) {
  complete_step();
  for (const Wall& w : walls) {
    if (w.type == WallType::box && !(w.half_extent.minCoeff() > 0))
      throw std::invalid_argument("wall '" + w.name + "': a box needs half extents > 0");
  }
  state_.walls = std::move(walls);
  ++state_.walls_changes;  // the next build makes their frames
  // wall pairs are keyed by wall index: a wall that vanished takes its springs with it at the
  // rebuild, and walls that stay keep their index.
  state_.neighbours_stale = true;
  forces_current_ = false;
  sensors_.configure(state_.walls.size(), std::move(sensors));
}

void World::restore_state(State saved) {
  for (Index w : saved.links.wire)
    if (w >= model_.wires.size())
      throw std::invalid_argument("saved state: a link of wire " + std::to_string(w) +
                                  ", which the model lacks");
  second_half_owed_ = false;  // the saved state is a whole step
  saved.walls = state_.walls;
  // the saved pairs' frames (none, from a file) are not this world's walls': made again.
  saved.walls_changes = state_.walls_changes;
  saved.wall_pairs.frames_of = -1;
  state_ = std::move(saved);
  state_.neighbours_stale = true;
  state_.links.incidence_stale = true;
  forces_current_ = true;  // the saved body forces are those of the saved poses
  sensors_.reset();
}

void World::compute_forces() {
  // the one switch over laws a step: the kernels below are built for the law picked.
  with_law(model_.contact.law, [&]<class Law>(Law) { compute_forces_with<Law>(); });
}

template <class Law>
void World::compute_forces_with() {
  bool refresh;
  {
    StageTimer timer(stage_seconds_, Stage::neighbours);
    refresh = neighbours_need_refresh(state_, model_);
  }
  if (refresh && sort_due(state_, model_)) {
    // a sort rides on a rebuild that is due anyway, so it adds no build of its own.
    StageTimer timer(stage_seconds_, Stage::sort);
    reorder_bodies(state_, spatial_order(state_, model_));
    state_.sorted_at_step = state_.step;
  }
  if (refresh || pair_constants_stale_) {
    StageTimer timer(stage_seconds_, Stage::neighbours);
    if (refresh) refresh_neighbours(state_, model_);
    set_pair_constants<Law>(state_, law<Law>());
    pair_constants_stale_ = false;
  }
  {
    StageTimer timer(stage_seconds_, Stage::contacts);
    if (track_energy_) {
      // the kernels built with the count, picked here once a step, not tested in the pair loop.
      const size_t pairs = state_.pairs.size();
      contact_loss_.resize(pairs + state_.wall_pairs.size());
      sphere_sphere_forces<Law, true>(state_, law<Law>(), dt_, contact_loss_.data());
      sphere_wall_forces<Law, true>(state_, law<Law>(), dt_, contact_loss_.data() + pairs);
      contact_dissipation_ += summed_dissipation(state_, contact_loss_);
    } else {
      sphere_sphere_forces<Law>(state_, law<Law>(), dt_);
      sphere_wall_forces<Law>(state_, law<Law>(), dt_);
    }
  }
  {
    StageTimer timer(stage_seconds_, Stage::gather);
    gather_forces(state_, model_.gravity);
  }
  if (state_.links.size() > 0) {
    StageTimer timer(stage_seconds_, Stage::links);
    link_forces(state_, wire_table_);
  }
}

void World::complete_step() const {
  if (!second_half_owed_) return;
  StageTimer timer(stage_seconds_, Stage::integrate);
  integrate_second_half(state_, dt_, numerical_damping_);
  second_half_owed_ = false;
}

void World::step() {
  if (!(dt_ > 0)) throw std::logic_error("time step not set");
  if (!forces_current_) {
    // forces of the initial state, without advancing springs: a zero-dt contact pass.
    const double dt = dt_;
    dt_ = 0;
    compute_forces();
    dt_ = dt;
    forces_current_ = true;
  }
  {
    StageTimer timer(stage_seconds_, Stage::integrate);
    if (second_half_owed_)
      integrate_second_and_first_half(state_, dt_, numerical_damping_);
    else
      integrate_first_half(state_, dt_, numerical_damping_);
  }
  compute_forces();
  second_half_owed_ = true;
  {
    StageTimer timer(stage_seconds_, Stage::sensors);
    accumulate_sensors(state_, sensors_);
  }
  ++state_.step;
  state_.time += dt_;
}

}  // namespace talus
