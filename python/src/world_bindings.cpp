// a world built by hand: the engine's World with its model, bodies of the sphere and dyad
// templates, the walls of wall_bindings.cpp and their force sums, stepped without the
// gil. the state's arrays come out as copies (the engine's vectors move as bodies are added);
// a pose or velocity set by hand places the members and has the forces and neighbour lists
// made again before the next step. talus.World (python/talus/world.py) wraps this.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <memory>
#include <stdexcept>

#include "bindings.h"
#include "engine/integrate.h"
#include "engine/time_step.h"
#include "engine/world.h"
#include "errors.h"
#include "runner/checkpoint.h"

namespace talus::python {
namespace {

constexpr Index sphere_shape = 0, dyad_shape = 1;

using Rows = py::array_t<double, py::array::c_style | py::array::forcecast>;

Vec3 vec3(const std::array<double, 3>& a) {
  return {a[0], a[1], a[2]};
}

// a read-only (n, 3) copy.
py::array rows_of_3(const std::vector<Vec3>& v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto o = out.mutable_unchecked<2>();
  for (size_t i = 0; i < v.size(); ++i)
    for (int c = 0; c < 3; ++c) o(i, c) = v[i][c];
  out.attr("flags").attr("writeable") = false;
  return out;
}

template <class T>
py::array column(const std::vector<T>& v) {
  py::array_t<T> out(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), out.mutable_data());
  out.attr("flags").attr("writeable") = false;
  return out;
}

// an (n, 3) array of n rows, or ValueError.
Rows checked_rows(const Rows& a, size_t n, int width, const char* what) {
  if (a.ndim() != 2 || a.shape(0) != static_cast<py::ssize_t>(n) || a.shape(1) != width)
    throw py::value_error(std::string(what) + ": expected shape (" + std::to_string(n) + ", " +
                          std::to_string(width) + ")");
  return a;
}

Model model_of(
    const std::array<double, 3>& gravity, double restitution, double kt_over_kn,
    double friction_deg, double young_modulus, double density, const std::string& damping_mass,
    const std::string& dashpot,
    const std::optional<std::pair<std::array<double, 3>, std::array<double, 3>>>& domain) {
  Model m;
  m.gravity = vec3(gravity);
  m.grain = {density, young_modulus, friction_deg};
  m.contact.restitution = restitution;
  m.contact.tangential_ratio = kt_over_kn;
  if (damping_mass != "body" && damping_mass != "member")
    throw py::value_error("damping_mass: \"body\" or \"member\", not \"" + damping_mass + "\"");
  m.contact.damping_mass = damping_mass == "body" ? DampingMass::body : DampingMass::member;
  if (dashpot != "stepped" && dashpot != "continuous")
    throw py::value_error("dashpot: \"stepped\" or \"continuous\", not \"" + dashpot + "\"");
  m.contact.dashpot = dashpot == "stepped" ? DashpotStep::stepped : DashpotStep::continuous;
  m.shapes = {sphere_template(), dyad_template()};
  if (domain) {
    m.domain_lower = vec3(domain->first);
    m.domain_upper = vec3(domain->second);
  }
  return m;
}

class PyWorld {
 public:
  explicit PyWorld(Model model, int threads) : world_(std::move(model)), threads_(threads) {}

  Index add_body(const std::string& shape, double diameter, const std::array<double, 3>& position,
                 const std::array<double, 4>& wxyz, const std::array<double, 3>& velocity,
                 const std::array<double, 3>& angular_velocity) {
    if (shape != "sphere" && shape != "dyad")
      throw py::value_error("shape: \"sphere\" or \"dyad\", not \"" + shape + "\"");
    if (!(diameter > 0)) throw py::value_error("diameter must be > 0");
    const Quat q(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    if (!(q.norm() > 0)) throw py::value_error("orientation: a quaternion of norm > 0");
    return world_.add_body(shape == "sphere" ? sphere_shape : dyad_shape, diameter,
                           {vec3(position), q, vec3(velocity), vec3(angular_velocity)});
  }

  // kept[i]: the index the new wall i had in the last list (-1: a new wall), in increasing
  // order. the engine carries a wall pair's spring by (sphere, wall index) over a rebuild, so
  // the pairs of walls that stay are renumbered and those of removed walls dropped first (the
  // rebuild reads only those three arrays of the old pairs).
  void set_walls(std::vector<Wall> walls, std::vector<Sensor> sensors,
                 const std::vector<long>& kept) {
    State& s = world_.state();
    std::vector<long> to_new(s.walls.size(), -1);
    bool same = kept.size() >= s.walls.size();
    for (size_t i = 0; i < kept.size(); ++i) {
      if (kept[i] < 0) continue;
      if (static_cast<size_t>(kept[i]) >= to_new.size())
        throw py::value_error("kept: no such wall");
      to_new[kept[i]] = static_cast<long>(i);
      same = same && kept[i] == static_cast<long>(i);
    }
    if (!same) {
      WallPairs& p = s.wall_pairs;
      size_t out = 0;
      for (size_t k = 0; k < p.sphere.size(); ++k) {
        if (to_new[p.wall[k]] < 0) continue;
        p.sphere[out] = p.sphere[k];
        p.wall[out] = static_cast<Index>(to_new[p.wall[k]]);
        p.spring[out] = p.spring[k];
        ++out;
      }
      p.sphere.resize(out), p.wall.resize(out), p.spring.resize(out);
    }
    world_.set_walls(std::move(walls), std::move(sensors));
  }

  // the smallest contact time sqrt(m_eff / k_n) over the bodies' shapes and sizes against each
  // other and the walls (time_step.h); 0 with no bodies.
  double contact_time() const {
    const State& s = world_.state();
    std::vector<WallMaterial> materials;
    for (const Wall& w : s.walls) materials.push_back(w.material);
    double t = 0;
    for (size_t i = 0; i < s.bodies.size(); ++i) {
      const double c = contact_time_scale(world_.model(), world_.model().shapes[s.bodies.shape[i]],
                                          s.bodies.diameter[i], materials);
      t = i == 0 ? c : std::min(t, c);
    }
    return t;
  }

  void step(long long n) {
    py::gil_scoped_release nogil;
    if (threads_ > 0) omp_set_num_threads(threads_);
    for (long long k = 0; k < n; ++k) world_.step();
  }

  // poses and momenta by hand, in body storage order (= id order: the world never sorts). the
  // members are placed from the new poses, and set_walls with the same walls and sensors has
  // the neighbours rebuilt and the forces computed anew before the next step (it zeroes the
  // sensors' sums, as any change of walls does).
  void set_body_state(const std::optional<Rows>& position, const std::optional<Rows>& velocity,
                      const std::optional<Rows>& wxyz, const std::optional<Rows>& omega) {
    State& s = world_.state();
    BodyArrays& b = s.bodies;
    const size_t n = b.size();
    auto each_row = [&](const std::optional<Rows>& a, int width, const char* what, auto f) {
      if (!a) return;
      const Rows rows = checked_rows(*a, n, width, what);
      auto r = rows.unchecked<2>();
      for (size_t i = 0; i < n; ++i) f(i, r, i);
    };
    each_row(position, 3, "positions",
             [&](size_t i, auto& r, size_t k) { b.position[i] = Vec3(r(k, 0), r(k, 1), r(k, 2)); });
    each_row(velocity, 3, "velocities",
             [&](size_t i, auto& r, size_t k) { b.velocity[i] = Vec3(r(k, 0), r(k, 1), r(k, 2)); });
    each_row(wxyz, 4, "orientations", [&](size_t i, auto& r, size_t k) {
      const Quat q(r(k, 0), r(k, 1), r(k, 2), r(k, 3));
      if (!(q.norm() > 0)) throw py::value_error("orientations: quaternions of norm > 0");
      b.orientation[i] = q.normalized();
    });
    each_row(omega, 3, "angular_velocities", [&](size_t i, auto& r, size_t k) {
      b.angular_velocity[i] = Vec3(r(k, 0), r(k, 1), r(k, 2));
    });
    if (wxyz || omega) {
      // L = R I R^T omega, as World::add_body sets it.
      for (size_t i = 0; i < n; ++i) {
        const Quat& q = b.orientation[i];
        const Vec3 body_omega = q.conjugate() * b.angular_velocity[i];
        b.angular_momentum[i] = q * b.inertia[i].cwiseProduct(body_omega);
      }
    }
    place_members(s);
    std::vector<Wall> walls = s.walls;
    world_.set_walls(std::move(walls), world_.sensors().sensors);
  }

  // the mean force on each wall since the sums were last zeroed (N, (n_walls, 3)).
  py::array wall_forces() const {
    const SensorSums& sums = world_.sensors();
    std::vector<Vec3> mean = sums.wall_force;
    const double steps = static_cast<double>(std::max(1LL, sums.steps));
    for (Vec3& f : mean) f /= steps;
    return rows_of_3(mean);
  }

  // each sensor's mean readings since the sums were last zeroed: bins (N), force (N), moment
  // (N m), by sensor name.
  py::dict sensor_readings() const {
    const SensorSums& sums = world_.sensors();
    const double steps = static_cast<double>(std::max(1LL, sums.steps));
    py::dict out;
    for (size_t i = 0; i < sums.sensors.size(); ++i) {
      std::vector<double> bins = sums.reading[i].bin_load;
      for (double& x : bins) x /= steps;
      py::dict reading;
      reading["bin_loads"] = column(bins);
      const Vec3 force = sums.reading[i].force / steps;
      reading["force"] = column(std::vector<double>(force.data(), force.data() + 3));
      reading["moment"] = sums.reading[i].moment / steps;
      out[py::str(sums.sensors[i].name)] = reading;
    }
    return out;
  }

  void save(const std::filesystem::path& file, std::string config_json) const {
    runner::Checkpoint c;
    c.scenario_json = std::move(config_json);
    c.progress_json = "{}";
    c.state = world_.state();
    const SensorSums& sums = world_.sensors();
    c.sensor_reading = sums.reading;
    c.wall_force = sums.wall_force;
    c.sensor_steps = sums.steps;
    runner::write_checkpoint(file, c);
  }

  // the state and sums of a saved world into this one, made with the same model and walls.
  void restore(const std::filesystem::path& file) {
    runner::Checkpoint c = runner::read_checkpoint(file);
    SensorSums& sums = world_.sensors();
    if (c.wall_force.size() != sums.wall_force.size() ||
        c.sensor_reading.size() != sums.reading.size())
      raise_input_error(file.string() + ": its walls are not this world's", "");
    world_.restore_state(std::move(c.state));
    sums.reading = std::move(c.sensor_reading);
    sums.wall_force = std::move(c.wall_force);
    sums.steps = c.sensor_steps;
  }

  World& world() { return world_; }
  const World& world() const { return world_; }
  const State& state() const { return world_.state(); }

 private:
  World world_;
  int threads_ = 0;
};

}  // namespace

void bind_world(py::module_& m) {
  m.def(
      "read_world_config",
      [](const std::filesystem::path& file) { return runner::read_checkpoint(file).scenario_json; },
      py::arg("file"), "the json a saved world keeps in its checkpoint's scenario field");

  py::class_<PyWorld>(m, "World", "the engine's World (talus.World wraps it)")
      .def(py::init([](const std::array<double, 3>& gravity, double restitution, double kt_over_kn,
                       double friction_deg, double young_modulus, double density,
                       const std::string& damping_mass, const std::string& dashpot,
                       const std::optional<std::pair<std::array<double, 3>, std::array<double, 3>>>&
                           domain,
                       int threads) {
             return std::make_unique<PyWorld>(
                 model_of(gravity, restitution, kt_over_kn, friction_deg, young_modulus, density,
                          damping_mass, dashpot, domain),
                 threads);
           }),
           py::arg("gravity"), py::arg("restitution"), py::arg("kt_over_kn"),
           py::arg("friction_deg"), py::arg("young_modulus"), py::arg("density"),
           py::arg("damping_mass"), py::arg("dashpot"), py::arg("domain"), py::arg("threads"))
      .def("add_body", &PyWorld::add_body, py::arg("shape"), py::arg("diameter"),
           py::arg("position"), py::arg("orientation"), py::arg("velocity"),
           py::arg("angular_velocity"))
      .def("set_walls", &PyWorld::set_walls, py::arg("walls"), py::arg("sensors"), py::arg("kept"))
      .def("contact_time", &PyWorld::contact_time)
      .def("set_time_step",
           [](PyWorld& w, double dt) {
             if (!(dt > 0)) throw py::value_error("time step must be > 0");
             w.world().set_time_step(dt);
           })
      .def("set_numerical_damping",
           [](PyWorld& w, double d) { w.world().set_numerical_damping(d); })
      .def_property_readonly("time_step", [](const PyWorld& w) { return w.world().time_step(); })
      .def("step", &PyWorld::step, py::arg("n"))
      .def("set_body_state", &PyWorld::set_body_state, py::arg("positions"), py::arg("velocities"),
           py::arg("orientations"), py::arg("angular_velocities"))
      .def("reset_sensors", [](PyWorld& w) { w.world().sensors().reset(); })
      .def("wall_forces", &PyWorld::wall_forces)
      .def("sensor_readings", &PyWorld::sensor_readings)
      .def("kinetic_energy",
           [](const PyWorld& w) {
             const KineticEnergy e = kinetic_energy(w.state());
             return std::make_pair(e.translational, e.rotational);
           })
      .def("sensor_steps", [](const PyWorld& w) { return w.world().sensors().steps; })
      .def("save", &PyWorld::save, py::arg("file"), py::arg("config_json"))
      .def("restore", &PyWorld::restore, py::arg("file"))
      .def_property_readonly("time", [](const PyWorld& w) { return w.state().time; })
      .def_property_readonly("step_count", [](const PyWorld& w) { return w.state().step; })
      .def_property_readonly("body_count", [](const PyWorld& w) { return w.state().bodies.size(); })
      .def_property_readonly("sphere_positions",
                             [](const PyWorld& w) { return rows_of_3(w.state().spheres.position); })
      .def_property_readonly("radii",
                             [](const PyWorld& w) { return column(w.state().spheres.radius); })
      .def_property_readonly("sphere_ids",
                             [](const PyWorld& w) { return column(w.state().spheres.id); })
      .def_property_readonly("sphere_body",
                             [](const PyWorld& w) { return column(w.state().spheres.body); })
      .def_property_readonly("body_ids",
                             [](const PyWorld& w) { return column(w.state().bodies.id); })
      .def_property_readonly("body_positions",
                             [](const PyWorld& w) { return rows_of_3(w.state().bodies.position); })
      .def_property_readonly("velocities",
                             [](const PyWorld& w) { return rows_of_3(w.state().bodies.velocity); })
      .def_property_readonly(
          "angular_velocities",
          [](const PyWorld& w) { return rows_of_3(w.state().bodies.angular_velocity); })
      .def_property_readonly("masses",
                             [](const PyWorld& w) { return column(w.state().bodies.mass); })
      .def_property_readonly("diameters",
                             [](const PyWorld& w) { return column(w.state().bodies.diameter); })
      .def_property_readonly("orientations", [](const PyWorld& w) {
        const auto& q = w.state().bodies.orientation;
        py::array_t<double> out({static_cast<py::ssize_t>(q.size()), py::ssize_t{4}});
        auto o = out.mutable_unchecked<2>();
        for (size_t i = 0; i < q.size(); ++i) {
          o(i, 0) = q[i].w(), o(i, 1) = q[i].x(), o(i, 2) = q[i].y(), o(i, 3) = q[i].z();
        }
        out.attr("flags").attr("writeable") = false;
        return out;
      });
}

}  // namespace talus::python
