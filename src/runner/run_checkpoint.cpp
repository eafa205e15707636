#include "runner/run_checkpoint.h"

#include <fmt/format.h>

#include "scenario/keys.h"

namespace talus::runner {

namespace fs = std::filesystem;

Checkpoint checkpoint_of(const scenario::ScenarioSpec& spec, std::string progress_json,
                         std::vector<std::uint64_t> part_lengths, const World& world) {
  Checkpoint c;
  c.scenario_json = scenario::resolved_json(spec).dump();
  c.progress_json = std::move(progress_json);
  c.part_lengths = std::move(part_lengths);
  c.state = world.state();
  const SensorSums& sums = world.sensors();
  c.sensor_reading = sums.reading;
  c.wall_force = sums.wall_force;
  c.sensor_steps = sums.steps;
  return c;
}

void restore_sensor_sums(World& world, const Checkpoint& c, const fs::path& file,
                         const std::string& phase) {
  SensorSums& sums = world.sensors();
  bool same = c.sensor_reading.size() == sums.reading.size() &&
              c.wall_force.size() == sums.wall_force.size();
  for (size_t i = 0; same && i < sums.reading.size(); ++i)
    same = c.sensor_reading[i].bin_load.size() == sums.reading[i].bin_load.size();
  if (!same)
    throw CheckpointError(
        fmt::format("{}: its sensors are not those of this scenario's {}", file.string(), phase));
  sums.reading = c.sensor_reading;
  sums.wall_force = c.wall_force;
  sums.steps = c.sensor_steps;
}

std::string write_failure_message(const std::string& what, const fs::path& out) {
  std::error_code ec;
  const fs::path checkpoint = out / "checkpoint.bin";
  if (!fs::exists(out, ec)) return fmt::format("{}; its checkpoint went with it: run again", what);
  return fs::exists(checkpoint, ec)
             ? fmt::format(
                   "{}; the last checkpoint, {}, is whole: make room (or the folder "
                   "writable), then `talus resume {}`",
                   what, checkpoint.string(), out.string())
             : fmt::format(
                   "{}; no checkpoint was written (--checkpoint-every makes them): make "
                   "room (or the folder writable) and run again",
                   what);
}

}  // namespace talus::runner
