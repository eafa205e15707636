#pragma once
// what a scenario kind supplies to the run driver (run_driver.h): its model and bodies, its
// phases (each a run of whole sampling intervals), the files it records each interval, and
// what it adds to run.json. the driver owns everything every run has: the interval loop, the
// divergence guard, checkpoint and resume, signals, .part files, paraview frames, timing.json.
// a new kind is a class of this shape and one line in make_kind (src/kinds/kinds.cpp).
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "engine/world.h"
#include "runner/run_result.h"
#include "runner/vtk_output.h"
#include "scenario/spec.h"

namespace talus::runner {

class PartFile;

// a phase: `intervals` sampling intervals at most; the kind may end it sooner.
struct Phase {
  std::string name;         // "settling", "flow", ...
  long long intervals = 0;  // most sampling intervals
  bool recorded = false;    // paraview frames are taken in recorded phases
};

class ScenarioKind {
 public:
  virtual ~ScenarioKind() = default;

  virtual Model model() const = 0;
  virtual std::string test_name() const = 0;
  virtual std::vector<Phase> phases() const = 0;

  // a new run: adds the bodies to the world and chooses the time step; returns the set-up
  // block of run.json, which must hold "dt_s" and "steps_per_interval". nothing is written
  // before it returns, so bad input leaves no folder behind.
  virtual nlohmann::json build(World& world, std::ostream* log) = 0;

  // the files it records, in order: names and header lines (a resume appends to them).
  virtual std::vector<std::pair<std::string, std::string>> part_files() const = 0;

  // walls, damping and sensors of a phase; called when it starts and on resume.
  virtual void configure(World& world, const Phase& phase) = 0;
  // after interval k (1-based) of a phase: records into `parts`; true ends the phase early.
  virtual bool record(World& world, const Phase& phase, long long k,
                      std::vector<std::unique_ptr<PartFile>>& parts) = 0;
  // whole files the driver writes into the run's folder (name, text).
  using Files = std::vector<std::pair<std::string, std::string>>;
  // once a phase is over, before the next one is configured; returns the files it leaves
  // (e.g. the settled sample).
  virtual Files end_phase(World& world, const Phase& phase) = 0;

  // the loads drawn in a paraview frame: those of the last recorded interval.
  virtual WallPatchLoads frame_loads(const World& world) const = 0;

  // the kind's own counters, for the checkpoint.
  virtual nlohmann::json progress_json() const = 0;
  virtual void restore_progress(const nlohmann::json& progress) = 0;

  // adds the kind's blocks to run.json and fills its part of the result.
  virtual void finish(const World& world, nlohmann::json& run, RunResult& result) = 0;
};

}  // namespace talus::runner
