// the report of a results folder with talus report's options (analysis::write_report), under
// the folder's lock as the command line takes it.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "analysis/report.h"
#include "bindings.h"
#include "runner/folder_lock.h"

namespace talus::python {

void bind_report(py::module_& m) {
  m.def(
      "write_report",
      [](const std::filesystem::path& dir, std::optional<double> lambda_s3,
         std::optional<double> df, std::optional<double> residual_window,
         std::optional<double> flow_time, double flow_pool,
         std::optional<std::filesystem::path> compare,
         std::optional<std::filesystem::path> paper_values) {
        analysis::ReportOptions o;
        o.lambda_s3 = lambda_s3;
        o.degrees_of_freedom = df;
        o.residual_window_s = residual_window;
        o.flow_state_time_s = flow_time;
        o.flow_pool_half_window_s = flow_pool;
        o.compare_dir = compare;
        o.paper_values = paper_values;
        py::gil_scoped_release nogil;
        std::error_code ec;
        std::optional<runner::FolderLock> lock;
        if (std::filesystem::is_directory(dir, ec)) lock.emplace(dir);
        analysis::write_report(dir, o);
      },
      py::arg("dir"), py::arg("lambda_s3") = py::none(), py::arg("df") = py::none(),
      py::arg("residual_window") = py::none(), py::arg("flow_time") = py::none(),
      py::arg("flow_pool") = 0.05, py::arg("compare") = py::none(),
      py::arg("paper_values") = py::none(),
      "talus report DIR with its options (--lambda, --df, --residual-window, --flow-time, "
      "--flow-pool, --compare); io::PythonError when the figures cannot be drawn");
}

}  // namespace talus::python
