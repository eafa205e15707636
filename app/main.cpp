// talus: the command line. it only wires the libraries: scenario -> runner.
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <iostream>

#include "runner/flume_run.h"
#include "runner/output_files.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace {

// exit codes: 0 done, 1 failure inside the run, 2 bad input (scenario, flags, output folder),
// 3 stopped by the divergence guard.
constexpr int bad_input = 2;
constexpr int diverged = 3;

int run_command(const std::string& scenario_file, const std::vector<std::string>& overrides,
                const talus::runner::RunOptions& options) {
  talus::scenario::ScenarioSpec spec;
  try {
    spec = talus::scenario::load_scenario(scenario_file, overrides);
  } catch (const talus::scenario::ScenarioError& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return bad_input;
  }
  try {
    talus::runner::run_flume(spec, options);
  } catch (const talus::runner::DivergenceError& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return diverged;
  } catch (const talus::runner::OutputError& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return bad_input;
  } catch (const talus::scenario::ScenarioError& e) {
    std::cerr << "talus: " << scenario_file << ": " << e.what() << "\n";
    return bad_input;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"talus: discrete element simulation of granular flows against structures"};
  app.require_subcommand(1);

  std::string scenario_file;
  std::vector<std::string> overrides;
  talus::runner::RunOptions options;
  std::string out;
  auto* run = app.add_subcommand("run", "run a flume test and write its results folder");
  run->add_option("scenario", scenario_file, "scenario file (toml)")->required();
  run->add_option("--out", out, "results folder")->required();
  run->add_option("--threads", options.threads, "threads (default: all cores)")
      ->check(CLI::Range(1, 1024));
  run->add_option("--set", overrides, "override a scenario key: --set flume.slope_deg=45")
      ->take_all();
  run->add_flag("--force", options.force, "replace a previous talus run in --out");

  app.add_subcommand("keys", "print every scenario key with its default, unit and range");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : bad_input;
  }
  if (app.got_subcommand("keys")) {
    std::cout << talus::scenario::defaults_toml();
    return 0;
  }
  options.out = out;
  options.log = &std::cout;
  try {
    return run_command(scenario_file, overrides, options);
  } catch (const std::exception& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return 1;
  }
}
