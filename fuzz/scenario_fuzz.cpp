// libfuzzer entry: the scenario reader and the key resolution (inputs.h).
#include <cstddef>
#include <cstdint>

#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  talus::fuzz::scenario_input({reinterpret_cast<const char*>(data), size});
  return 0;
}
