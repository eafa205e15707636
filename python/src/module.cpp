// talus._core: the libraries of talus bound for python; the package talus (python/talus/)
// wraps them. no physics here: every number comes from the libraries the command line uses.
#include "bindings.h"
#include "kinds/kinds.h"

PYBIND11_MODULE(_core, m) {
  m.doc() = "talus's engine, scenarios, runner and analysis (the package talus wraps them)";
  m.attr("version") = TALUS_VERSION;
  talus::kinds::add_known_kinds();  // as talus's main: the kinds' key tables, once
  talus::python::bind_errors(m);
  talus::python::bind_scenario(m);
  talus::python::bind_view(m);
  talus::python::bind_run(m);
  talus::python::bind_report(m);
  talus::python::bind_walls(m);
  talus::python::bind_world(m);
}
