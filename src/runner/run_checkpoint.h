#pragma once
// a run's checkpoint of its world and back (checkpoint.h is the file; this is what goes in it):
// the resolved scenario, the driver's and the kind's progress, the parts' lengths, the engine
// state and the sensors' sums of the interval under way.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/world.h"
#include "runner/checkpoint.h"
#include "scenario/spec.h"

namespace talus::runner {

Checkpoint checkpoint_of(const scenario::ScenarioSpec& spec, std::string progress_json,
                         std::vector<std::uint64_t> part_lengths, const World& world);

// the sums of the interval under way back into `world`; CheckpointError naming `file` and the
// phase when the checkpoint's sensors are not those of the phase's walls.
void restore_sensor_sums(World& world, const Checkpoint& checkpoint,
                         const std::filesystem::path& file, const std::string& phase);

// a failed write's message (what) with what to do next: make room and resume from the last
// checkpoint in `out` when there is one, else run again.
std::string write_failure_message(const std::string& what, const std::filesystem::path& out);

}  // namespace talus::runner
