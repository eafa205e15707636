#pragma once
// DIR/checkpoint.bin: everything a run needs to continue as if never stopped — the resolved
// scenario, the run's progress, the lengths of its growing .part files, the engine state
// (poses, momenta, forces, tangential springs) and the sensors' sums of the interval under way
// (a signal stops a run between two steps of an interval). versioned and checksummed; written to a
// temporary file and renamed into place, so a kill leaves the previous checkpoint whole.
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/sensors.h"
#include "engine/state.h"

namespace talus::runner {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct Checkpoint {
  std::string scenario_json;  // the resolved scenario
  std::string progress_json;  // the runner's own counters (phase, intervals, accounts)
  std::vector<std::uint64_t> part_lengths;  // bytes of each .part file at the checkpoint
  State state;  // walls excluded: they follow from the scenario and the phase
  // the sums since the interval began (sensor definitions follow from the phase, as walls do).
  std::vector<SensorReading> sensor_reading;
  std::vector<Vec3> wall_force;  // unit: N, summed over steps
  long long sensor_steps = 0;
};

// WriteError (output_files.h) when it cannot be written; a previous checkpoint stays whole.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& checkpoint);

// throws CheckpointError for a missing, truncated, corrupted or foreign file.
Checkpoint read_checkpoint(const std::filesystem::path& file);

// the same from a file's bytes; `name` stands for the file in messages.
Checkpoint parse_checkpoint(const std::string& bytes, const std::string& name);

// a payload behind this version's header and its checksum: what write_checkpoint writes, and
// the fuzz target's way past the checksum to the reader.
std::string frame_checkpoint_payload(const std::string& payload);

}  // namespace talus::runner
