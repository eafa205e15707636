#pragma once
// the parts of talus._core, one file each; module.cpp calls them in this order.
#include <pybind11/pybind11.h>

namespace talus::python {

namespace py = pybind11;

void bind_errors(py::module_& m);    // InputError, DivergenceError, WriteError
void bind_scenario(py::module_& m);  // Spec, load, parse, keys, resolved json
void bind_view(py::module_& m);      // IntervalView: the state's arrays during a callback
void bind_run(py::module_& m);       // run, resume
void bind_report(py::module_& m);    // write_report
void bind_walls(py::module_& m);     // Wall, Sensor: rectangles, boxes, stl meshes, sensors
void bind_world(py::module_& m);     // World: a world built by hand

}  // namespace talus::python
