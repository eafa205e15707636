#include "errors.h"

#include "bindings.h"
#include "io/csv_table.h"
#include "io/python.h"
#include "runner/checkpoint.h"
#include "runner/folder_lock.h"
#include "runner/output_files.h"
#include "runner/run_driver.h"
#include "scenario/keys.h"

namespace talus::python {
namespace {

// created once in bind_errors; the module keeps them alive.
PyObject* input_error = nullptr;
PyObject* divergence_error = nullptr;
PyObject* write_error = nullptr;

void set_input_error(const std::string& message, const std::string& key) {
  py::object error = py::reinterpret_borrow<py::object>(input_error)(message);
  error.attr("key") = key;
  PyErr_SetObject(input_error, error.ptr());
}

}  // namespace

void raise_input_error(const std::string& message, const std::string& key) {
  set_input_error(message, key);
  throw py::error_already_set();
}

void bind_errors(py::module_& m) {
  static py::exception<scenario::ScenarioError> input(m, "InputError", PyExc_ValueError);
  static py::exception<runner::DivergenceError> divergence(m, "DivergenceError",
                                                           PyExc_RuntimeError);
  static py::exception<runner::WriteError> write(m, "WriteError", PyExc_OSError);
  input_error = input.ptr();
  divergence_error = divergence.ptr();
  write_error = write.ptr();
  input.doc() = "bad input: a scenario key or value, a results folder, a checkpoint";
  // the same grouping as the command line's exit codes: 2 bad input, 3 diverged, 4 a write.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      set_input_error(e.what(), e.key);
    } catch (const runner::CheckpointError& e) {
      set_input_error(e.what(), "");
    } catch (const runner::DivergenceError& e) {
      PyErr_SetString(divergence_error, e.what());
    } catch (const runner::WriteError& e) {
      PyErr_SetString(write_error, e.what());
    } catch (const runner::OutputError& e) {
      set_input_error(e.what(), "");
    } catch (const io::InputError& e) {
      set_input_error(e.what(), "");
    } catch (const io::PythonError& e) {  // the report's figures: no plotting interpreter
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
}

}  // namespace talus::python
