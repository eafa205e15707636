// libfuzzer entry: the checkpoint reader (inputs.h).
#include <cstddef>
#include <cstdint>

#include "inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  talus::fuzz::checkpoint_input({reinterpret_cast<const char*>(data), size});
  return 0;
}
