// the contact-level cases of docs/verification.md, run by talus; yade runs the same cases from
// the file this writes (verification/yade/contact_cases.py), so that both codes start from the
// same bodies, walls, materials and dt.
//   contact_cases --out build/verification/contact_cases.json
// each case runs in both damping-mass modes ("member": yade's convention; "body"); the file
// holds every case's set-up (with each body's member spheres, mass and inertia written out) and
// what talus recorded: the bodies' states at the sample times and the mean force on each wall
// over the case's window. tools/verification_tables.py turns them into the quantities and their
// analytic answers.
#include "contact_cases.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "engine/restitution.h"
#include "engine/time_step.h"
#include "engine/world.h"

namespace talus::verification {

using nlohmann::json;

namespace {

CaseSpec make_case(std::string name, std::string group, std::string what) {
  CaseSpec c;
  c.name = std::move(name);
  c.group = std::move(group);
  c.what = std::move(what);
  return c;
}

json vec(const Vec3& v) {
  return json::array({v.x(), v.y(), v.z()});
}

Model case_model(const CaseSpec& c, DampingMass mode) {
  Model m;
  m.gravity = c.gravity;
  m.grain = {grain_density, grain_modulus, c.grain_friction_deg};
  m.contact.restitution = c.restitution;
  m.contact.damping_mass = mode;
  m.contact.dashpot = c.dashpot;
  m.shapes = {sphere_template(), dyad_template()};
  return m;
}

std::vector<Wall> case_walls(const CaseSpec& c) {
  std::vector<Wall> walls;
  for (const WallSpec& w : c.walls)
    walls.push_back(box_wall(w.name, w.lower, w.upper, {wall_modulus, w.friction_deg}));
  return walls;
}

Index shape_index(const std::string& shape) {
  return shape == "sphere" ? 0 : 1;
}

json body_state(const State& s, Index i) {
  return {{"x", vec(s.bodies.position[i])},
          {"v", vec(s.bodies.velocity[i])},
          {"w", vec(s.bodies.angular_velocity[i])}};
}

constexpr double floor_half = 0.5;  // unit: m, the floor box spans [-half, half] in x and y
WallSpec floor_box(double friction_deg) {
  return {"floor", {-floor_half, -floor_half, -0.05}, {floor_half, floor_half, 0}, friction_deg};
}

std::string fmt_tag(double eps, double dt_factor) {
  return fmt::format("eps {:g}, C_dt {:g}", eps, dt_factor);
}
std::string fmt_angle(double degrees) {
  return fmt::format("{:g} deg", degrees);
}

// body z onto flume x: a quarter turn about y, (w, y) = (s / 2, 1 / s) with s = sqrt 2, the
// bits the half-way quaternion of z and x has. written out: eigen's FromTwoVectors brings in
// an svd for opposite vectors, which gcc 12 warns about inside eigen (maybe-uninitialized).
Quat axis_along_x() {
  const double s = std::sqrt(2.0);
  return Quat(s * 0.5, 0, 1 / s, 0);
}

double radians(double degrees) {
  return degrees * std::numbers::pi / 180;
}

// the half-height of a body above a floor it rests on or falls onto, along z.
double reach_along_z(const std::string& shape, const Quat& q, double d) {
  if (shape == "sphere") return 0.5 * d;
  const double r = d * std::cbrt(2.0 / 27.0);  // the dyad's member radius (DESIGN 1)
  const Vec3 axis = q * Vec3::UnitZ();
  return 0.5 * r * std::abs(axis.z()) + r;
}

}  // namespace

double case_dt(const CaseSpec& c) {
  const Model m = case_model(c, DampingMass::body);
  std::vector<WallMaterial> materials;
  for (const WallSpec& w : c.walls) materials.push_back({wall_modulus, w.friction_deg});
  double scale = 1e300;
  for (const BodySpec& b : c.bodies)
    scale = std::min(scale,
                     contact_time_scale(m, m.shapes[shape_index(b.shape)], b.diameter, materials));
  return c.dt_factor * scale;
}

json run_case(const CaseSpec& c, DampingMass mode, double dt, json* bodies_out) {
  World world(case_model(c, mode));
  for (const BodySpec& b : c.bodies)
    world.add_body(shape_index(b.shape), b.diameter,
                   {b.position, b.orientation.normalized(), b.velocity, b.angular_velocity});
  world.set_walls(case_walls(c));
  world.set_time_step(dt);
  if (bodies_out) {  // the set-up another code needs: members, mass and inertia as talus has them
    const State& s = world.state();
    *bodies_out = json::array();
    for (Index i = 0; i < s.bodies.size(); ++i) {
      json members = json::array();
      for (Index k = s.bodies.first_sphere[i];
           k < s.bodies.first_sphere[i] + s.bodies.sphere_count[i]; ++k)
        members.push_back({{"x", vec(s.spheres.position[k])}, {"radius", s.spheres.radius[k]}});
      const Mat3 r = s.bodies.orientation[i].toRotationMatrix();
      const Mat3 inertia = r * s.bodies.inertia[i].asDiagonal() * r.transpose();
      json rows = json::array();
      for (int a = 0; a < 3; ++a) rows.push_back(vec(inertia.row(a).transpose()));
      *bodies_out += {{"shape", c.bodies[i].shape},
                      {"diameter_m", c.bodies[i].diameter},
                      {"mass_kg", s.bodies.mass[i]},
                      {"inertia_flume_kg_m2", rows},
                      {"x", vec(s.bodies.position[i])},
                      {"v", vec(s.bodies.velocity[i])},
                      {"w", vec(s.bodies.angular_velocity[i])},
                      {"members", members}};
    }
  }
  json samples = json::array();
  size_t next = 0;
  bool window_open = false;
  const long long steps = std::llround(c.duration / dt);
  for (long long n = 1; n <= steps; ++n) {
    world.step();
    const double t = world.state().time;
    if (!window_open && t >= c.window_begin) {
      world.sensors().reset();
      window_open = true;
    }
    while (next < c.sample_times.size() && t >= c.sample_times[next] - 0.5 * dt) {
      json states = json::array();
      for (Index i = 0; i < world.state().bodies.size(); ++i)
        states.push_back(body_state(world.state(), i));
      samples.push_back({{"t", t}, {"bodies", states}});
      ++next;
    }
  }
  json forces = json::array();
  const SensorSums& sums = world.sensors();
  for (const Vec3& f : sums.wall_force)
    forces.push_back(vec(f / static_cast<double>(std::max(1LL, sums.steps))));
  return {{"samples", samples}, {"wall_force_n", forces}, {"steps", steps}};
}

std::vector<CaseSpec> all_cases() {
  std::vector<CaseSpec> cases;
  const double gap = 2e-4;   // unit: m, between the surfaces at the start: a few steps of flight
  const double speed = 1.0;  // unit: m/s, of approach
  for (double eps : {0.1, 0.3, 0.6, 0.9}) {
    for (double factor : {0.1, 0.01}) {
      const std::string tag = fmt_tag(eps, factor);
      CaseSpec pair =
          make_case("sphere-sphere head-on " + tag, "head-on", "two equal spheres, 1 m/s each");
      pair.restitution = eps;
      pair.dt_factor = factor;
      pair.bodies = {{"sphere",
                      diameter,
                      {-(0.5 * diameter + gap / 2), 0, 0},
                      Quat::Identity(),
                      {speed, 0, 0},
                      {0, 0, 0}},
                     {"sphere",
                      diameter,
                      {0.5 * diameter + gap / 2, 0, 0},
                      Quat::Identity(),
                      {-speed, 0, 0},
                      {0, 0, 0}}};
      pair.damped_over_stopped_member = pair.damped_over_stopped_body = 1;
      pair.duration = 3e-3;
      pair.sample_times = {pair.duration};
      cases.push_back(pair);
      struct Fall {
        std::string name, shape;
        Quat q;
        double member, body;  // damped over stopped mass: a member ball is 16/27 of a dyad
      };
      for (const Fall& f : {Fall{"sphere-wall head-on", "sphere", Quat::Identity(), 1, 1},
                            Fall{"dyad-wall axis-first", "dyad", Quat::Identity(), 16.0 / 27, 1},
                            Fall{"dyad-wall side-first", "dyad", axis_along_x(), 32.0 / 27, 2}}) {
        CaseSpec c = make_case(f.name + " " + tag, "head-on", "onto a box wall at 1 m/s");
        c.restitution = eps;
        c.dt_factor = factor;
        c.walls = {floor_box(25)};
        c.bodies = {{f.shape,
                     diameter,
                     {0, 0, reach_along_z(f.shape, f.q, diameter) + gap},
                     f.q,
                     {0, 0, -speed},
                     {0, 0, 0}}};
        c.damped_over_stopped_member = f.member;
        c.damped_over_stopped_body = f.body;
        c.duration = 3e-3;
        c.sample_times = {c.duration};
        cases.push_back(c);
      }
    }
  }
  // chung & ooi (2011) test 3 as a linear law: a sphere hits a wall with the normal speed held
  // and the tangential one growing; eps = 0.5, wall friction mu = 0.1.
  for (double angle : {10.0, 20.0, 30.0, 45.0, 60.0, 80.0}) {
    CaseSpec c = make_case("sphere-wall oblique " + fmt_angle(angle), "oblique",
                           "v_n = 1 m/s, tan(incidence) = v_t / v_n, mu_wall = 0.1, eps = 0.5");
    c.restitution = 0.5;
    c.walls = {floor_box(std::atan(0.1) * 180 / std::numbers::pi)};
    c.bodies = {{"sphere",
                 diameter,
                 {0, 0, 0.5 * diameter + gap},
                 Quat::Identity(),
                 {speed * std::tan(radians(angle)), 0, -speed},
                 {0, 0, 0}}};
    c.duration = 3e-3;
    c.sample_times = {c.duration};
    cases.push_back(c);
  }
  // a dyad lying on an inclined base (gravity tilted as in the flume), axis downslope: it
  // slides at g (sin a - mu cos a) above the base's 25 degrees, and stays below.
  for (double slope : {40.0, 20.0}) {
    CaseSpec c = make_case("dyad sliding, slope " + fmt_angle(slope), "sliding",
                           "on the base, mu = tan 25 deg, from rest");
    c.gravity = 9.81 * Vec3(std::sin(radians(slope)), 0, -std::cos(radians(slope)));
    c.walls = {floor_box(25)};
    const Quat q = axis_along_x();
    c.bodies = {
        {"dyad", diameter, {-0.4, 0, reach_along_z("dyad", q, diameter)}, q, {0, 0, 0}, {0, 0, 0}}};
    c.duration = 0.3;
    c.sample_times = {0.1, 0.3};
    cases.push_back(c);
  }
  // a row of dyads resting against the end wall on the 40 degree base: the wall carries their
  // downslope weight less what base friction holds (all of it on a frictionless base).
  for (double base_friction : {0.0, 25.0}) {
    CaseSpec c = make_case("dyad row at the end wall, base friction " + fmt_angle(base_friction),
                           "static", "3 dyads, axis downslope, end-on, 40 degree base");
    const double slope = 40;
    c.gravity = 9.81 * Vec3(std::sin(radians(slope)), 0, -std::cos(radians(slope)));
    c.walls = {floor_box(base_friction), {"end", {0, -floor_half, 0}, {0.05, floor_half, 0.3}, 21}};
    const Quat q = axis_along_x();
    const double r = diameter * std::cbrt(2.0 / 27.0), length = 3 * r;
    for (int k = 0; k < 3; ++k)
      c.bodies.push_back(
          {"dyad", diameter, {-(k + 0.5) * (length + gap), 0, r}, q, {0, 0, 0}, {0, 0, 0}});
    c.duration = 0.5;
    c.sample_times = {c.duration};
    c.window_begin = 0.4;
    cases.push_back(c);
  }
  return cases;
}

json case_record(const CaseSpec& c) {
  const double dt = case_dt(c);
  json walls = json::array();
  for (const WallSpec& w : c.walls)
    walls.push_back({{"name", w.name},
                     {"lower", vec(w.lower)},
                     {"upper", vec(w.upper)},
                     {"young_modulus_pa", wall_modulus},
                     {"friction_deg", w.friction_deg}});
  json expected = nullptr;
  if (c.damped_over_stopped_member > 0) {
    const double zeta = damping_ratio_for_restitution(c.restitution);
    expected = {{"talus-member",
                 clamped_collision(zeta * std::sqrt(c.damped_over_stopped_member)).restitution},
                {"talus-body",
                 clamped_collision(zeta * std::sqrt(c.damped_over_stopped_body)).restitution}};
  }
  json bodies;
  json results = {{"talus-member", run_case(c, DampingMass::member, dt, &bodies)},
                  {"talus-body", run_case(c, DampingMass::body, dt, nullptr)}};
  return {{"name", c.name},
          {"group", c.group},
          {"what", c.what},
          {"restitution", c.restitution},
          {"kt_over_kn", 2.0 / 7.0},
          {"gravity_mps2", vec(c.gravity)},
          {"grain",
           {{"density_kg_m3", grain_density},
            {"young_modulus_pa", grain_modulus},
            {"friction_deg", c.grain_friction_deg}}},
          {"dt_factor", c.dt_factor},
          {"dt_s", dt},
          {"duration_s", c.duration},
          {"sample_times_s", c.sample_times},
          {"window_begin_s", c.window_begin},
          {"expected_restitution", expected},
          {"walls", walls},
          {"bodies", bodies},
          {"results", results}};
}

}  // namespace talus::verification
