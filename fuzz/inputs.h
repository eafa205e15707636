#pragma once
// what the fuzz targets feed their input to, shared with the regression test that replays the
// inputs they found (tests/fuzz/). each aborts on a broken property; a refusal is no finding.
#include <string_view>

namespace talus::fuzz {

// a scenario file's text; its lines "#set KEY=VALUE" (toml comments) are also given as --set
// overrides. a scenario that is accepted must read back from its resolved json as itself and
// pass the rules again.
void scenario_input(std::string_view bytes);

// a checkpoint file's bytes; with a first byte that is odd, the rest is a payload put behind a
// valid header and checksum, so that the reader itself is reached.
void checkpoint_input(std::string_view bytes);

}  // namespace talus::fuzz
