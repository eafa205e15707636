#include "interval_view.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <stdexcept>

namespace talus::python {
namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "a Vec3 is three packed doubles");
static_assert(sizeof(Quat) == 4 * sizeof(double), "a Quat is four packed doubles");

// a read-only array over memory the engine owns: the capsule stands for the owner, so numpy
// neither copies nor frees it.
template <class T>
py::array read_only(const T* data, std::vector<py::ssize_t> shape,
                    std::vector<py::ssize_t> strides) {
  py::array out(py::dtype::of<T>(), std::move(shape), std::move(strides), data,
                py::capsule(data, [](void*) {}));
  out.attr("flags").attr("writeable") = false;
  return out;
}

py::array rows_of_3(const std::vector<Vec3>& v) {
  return read_only(v.empty() ? nullptr : v.front().data(), {static_cast<py::ssize_t>(v.size()), 3},
                   {static_cast<py::ssize_t>(sizeof(Vec3)), sizeof(double)});
}

template <class T>
py::array column(const std::vector<T>& v) {
  return read_only(v.data(), {static_cast<py::ssize_t>(v.size())}, {sizeof(T)});
}

const State& state_of(const PyIntervalView& v) {
  return v.get().world.state();
}

}  // namespace

const runner::IntervalView& PyIntervalView::get() const {
  if (!view)
    throw std::runtime_error(
        "this view's run has moved on: its arrays are valid during the callback only");
  return *view;
}

void bind_view(py::module_& m) {
  py::class_<PyIntervalView>(m, "IntervalView",
                             "the state after an interval's records, read-only, during the "
                             "callback only (the arrays are the engine's memory: copy to keep)")
      .def_property_readonly("phase", [](const PyIntervalView& v) { return v.get().phase.name; })
      .def_property_readonly("interval", [](const PyIntervalView& v) { return v.get().interval; })
      .def_property_readonly(
          "time", [](const PyIntervalView& v) { return v.get().time; },
          "s into the phase (a recorded phase's: the records' own time)")
      .def_property_readonly(
          "world_time", [](const PyIntervalView& v) { return state_of(v).time; },
          "s of simulated time since the start, all phases")
      .def_property_readonly("step", [](const PyIntervalView& v) { return state_of(v).step; })
      .def_property_readonly(
          "sphere_positions",
          [](const PyIntervalView& v) { return rows_of_3(state_of(v).spheres.position); },
          "m, (n_spheres, 3): sphere centres, in storage order")
      .def_property_readonly(
          "radii", [](const PyIntervalView& v) { return column(state_of(v).spheres.radius); }, "m")
      .def_property_readonly(
          "sphere_ids", [](const PyIntervalView& v) { return column(state_of(v).spheres.id); },
          "each sphere's stable id (its order of addition)")
      .def_property_readonly(
          "sphere_body", [](const PyIntervalView& v) { return column(state_of(v).spheres.body); },
          "each sphere's body, as an index into the body arrays")
      .def_property_readonly(
          "body_ids", [](const PyIntervalView& v) { return column(state_of(v).bodies.id); },
          "each body's stable id (its order of addition)")
      .def_property_readonly(
          "body_positions",
          [](const PyIntervalView& v) { return rows_of_3(state_of(v).bodies.position); },
          "m, (n_bodies, 3): centres of mass")
      .def_property_readonly(
          "orientations_xyzw",
          [](const PyIntervalView& v) {
            const auto& q = state_of(v).bodies.orientation;
            return read_only(q.empty() ? nullptr : q.front().coeffs().data(),
                             {static_cast<py::ssize_t>(q.size()), 4},
                             {static_cast<py::ssize_t>(sizeof(Quat)), sizeof(double)});
          },
          "(n_bodies, 4): body frame -> flume frame, as eigen stores them: x, y, z, w")
      .def_property_readonly(
          "orientations",
          [](const PyIntervalView& v) {
            // the one copy of the view: eigen stores x, y, z, w, and w, x, y, z is no stride.
            const auto& q = state_of(v).bodies.orientation;
            py::array_t<double> out({static_cast<py::ssize_t>(q.size()), py::ssize_t{4}});
            auto o = out.mutable_unchecked<2>();
            for (size_t i = 0; i < q.size(); ++i) {
              o(i, 0) = q[i].w(), o(i, 1) = q[i].x(), o(i, 2) = q[i].y(), o(i, 3) = q[i].z();
            }
            return out;
          },
          "(n_bodies, 4): w, x, y, z (a copy; orientations_xyzw is the engine's own memory)")
      .def_property_readonly(
          "velocities",
          [](const PyIntervalView& v) { return rows_of_3(state_of(v).bodies.velocity); },
          "m/s, (n_bodies, 3)")
      .def_property_readonly(
          "angular_velocities",
          [](const PyIntervalView& v) { return rows_of_3(state_of(v).bodies.angular_velocity); },
          "rad/s, (n_bodies, 3), flume frame")
      .def_property_readonly(
          "masses", [](const PyIntervalView& v) { return column(state_of(v).bodies.mass); }, "kg")
      .def_property_readonly("sensor_names",
                             [](const PyIntervalView& v) {
                               std::vector<std::string> names;
                               for (const Sensor& s : v.get().loads.sensors)
                                 names.push_back(s.name);
                               return names;
                             })
      .def_property_readonly(
          "segment_forces",
          [](const PyIntervalView& v) {
            py::dict out;
            const auto& loads = v.get().loads;
            for (size_t i = 0; i < loads.sensors.size(); ++i)
              out[py::str(loads.sensors[i].name)] = column(loads.segment_force_per_width[i]);
            return out;
          },
          "N/m, per sensor (by name): each segment's mean load over the interval")
      .def_property_readonly(
          "wall_forces",
          [](const PyIntervalView& v) { return column(v.get().loads.wall_force_per_width); },
          "N/m, per wall: |mean force over the interval| / flume width");
}

}  // namespace talus::python
