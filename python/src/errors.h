#pragma once
// the module's exceptions: the libraries' errors as python ones, with the command line's
// messages (its "talus: " prefix left off).
#include <pybind11/pybind11.h>

#include <string>

namespace talus::python {

// raises talus.InputError (a ValueError) with `message`; `key` becomes its .key ("" when none).
[[noreturn]] void raise_input_error(const std::string& message, const std::string& key);

}  // namespace talus::python
