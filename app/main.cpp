// talus: the command line. it only wires the libraries: scenario -> runner.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "analysis/report.h"
#include "campaign/calibration.h"
#include "campaign/case_plan.h"
#include "campaign/mpi_pool.h"
#include "campaign/sweep.h"
#include "flag_checks.h"
#include "io/csv_table.h"
#include "io/python.h"
#include "kinds/kinds.h"
#include "runner/checkpoint.h"
#include "runner/output_files.h"
#include "runner/run_driver.h"
#include "scenario/key_rules.h"
#include "scenario/keys.h"
#include "scenario/scenario_file.h"

namespace {

// exit codes: 0 done, 1 failure inside the run, 2 bad input (scenario, flags, output folder,
// checkpoint), 3 stopped by the divergence guard, 4 a file of the run could not be written (a
// full disk, the folder removed), 128 + signal after SIGINT / SIGTERM.
constexpr int bad_input = 2;
constexpr int diverged = 3;
constexpr int write_failed = 4;

// runs `work` and turns the run's failures into messages (on `err`: a rank of mpirun other
// than 0 passes a silent one) and exit codes.
template <class Work>
int guarded(const std::string& source, Work work, std::ostream& err = std::cerr) {
  try {
    work();
  } catch (const talus::runner::Interrupted& e) {
    if (e.checkpointed)
      err << "talus: stopped by signal " << e.signal << "; a checkpoint was written: "
          << "`talus resume` continues\n";
    else
      err << "talus: stopped by signal " << e.signal << " before anything was written\n";
    return 128 + e.signal;
  } catch (const talus::runner::CheckpointError& e) {
    err << "talus: " << e.what() << "\n";
    return bad_input;
  } catch (const talus::runner::DivergenceError& e) {
    err << "talus: " << e.what() << "\n";
    return diverged;
  } catch (const talus::runner::WriteError& e) {
    err << "talus: " << e.what() << "\n";
    return write_failed;
  } catch (const talus::runner::OutputError& e) {
    err << "talus: " << e.what() << "\n";
    return bad_input;
  } catch (const talus::scenario::ScenarioError& e) {
    const std::string message = e.what();  // a plan's errors name their file already
    err << "talus: " << (message.rfind(source, 0) == 0 ? "" : source + ": ") << message << "\n";
    return bad_input;
  } catch (const std::bad_alloc&) {
    err << "talus: out of memory: " << source
        << " needs more than this machine has (a smaller sample, or a larger machine)\n";
    return 1;
  }
  return 0;
}

// the analysis of a finished run: a missing plotting interpreter leaves the numbers and says
// how to draw the figures later.
void report_after_run(const std::filesystem::path& dir) {
  try {
    talus::analysis::write_report(dir);
    std::cout << "  report: " << (dir / "report.html").string() << "\n";
  } catch (const talus::io::PythonError& e) {
    std::cerr << "talus: figures not drawn: " << e.what() << "; then run `talus report "
              << dir.string() << "`\n";
  }
}

int report_command(const std::string& dir, const talus::analysis::ReportOptions& options) {
  try {
    talus::analysis::write_report(dir, options);
    std::cout << "report: " << (std::filesystem::path(dir) / "report.html").string() << "\n";
  } catch (const talus::io::InputError& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return bad_input;
  } catch (const std::invalid_argument& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return bad_input;
  }
  return 0;
}

int run_command(const std::string& scenario_file, const std::vector<std::string>& overrides,
                const talus::runner::RunOptions& options) {
  talus::scenario::ScenarioSpec spec;
  try {
    spec = talus::scenario::load_scenario(scenario_file, overrides);
  } catch (const talus::scenario::ScenarioError& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return bad_input;
  }
  return guarded(scenario_file, [&] {
    talus::kinds::run_scenario(spec, options);
    report_after_run(options.out);
  });
}

// an ensemble or a sweep: the plan read (every case checked) and run; under mpirun every rank
// takes part and only rank 0 prints.
// what ensembles, sweeps and calibrations share: mpi when launched by mpirun (only rank 0
// logs), and the cases at once on this machine, cores / threads unless --jobs was given.
struct CasesSetup {
  std::unique_ptr<talus::campaign::MpiWorld> world;
  bool root = true;
};
CasesSetup cases_setup(int& jobs, int threads, bool jobs_given, std::ostream*& log) {
  CasesSetup setup;
  if (talus::campaign::mpi_launched())
    setup.world = std::make_unique<talus::campaign::MpiWorld>(nullptr, nullptr);
  setup.root = !setup.world || setup.world->rank() == 0;
  if (!setup.root) log = nullptr;
  if (setup.world && jobs_given && setup.root)
    std::cerr << "talus: under mpirun each rank runs one case at a time: --jobs is ignored\n";
  if (!setup.world && !jobs_given)
    jobs = std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(threads));
  return setup;
}

template <class MakePlan>
int sweep_command(const std::string& source, MakePlan make_plan,
                  talus::campaign::SweepOptions options, bool jobs_given, bool dry_run) {
  const CasesSetup setup =
      cases_setup(options.pool.jobs, options.pool.threads, jobs_given, options.pool.log);
  const bool root = setup.root;
  talus::campaign::Plan plan;
  try {
    plan = make_plan();
  } catch (const talus::scenario::ScenarioError& e) {
    const std::string message = e.what();  // a plan's errors may name their file already
    if (root)
      std::cerr << "talus: " << (message.rfind(source, 0) == 0 ? "" : source + ": ") << message
                << "\n";
    return bad_input;
  } catch (const talus::runner::OutputError& e) {
    if (root) std::cerr << "talus: " << e.what() << "\n";
    return bad_input;
  }
  if (dry_run) {
    if (root) {
      for (const talus::campaign::Case& c : plan.cases) std::cout << c.name() << "\n";
      std::cout << fmt::format("{} points x {} seeds = {} cases, every one checked; nothing run\n",
                               plan.points.size(), plan.seeds, plan.cases.size());
    }
    return 0;
  }
  return talus::campaign::run_sweep(plan, options, setup.world.get()).exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  talus::kinds::add_known_kinds();
  CLI::App app{"talus: discrete element simulation of granular flows against structures"};
  app.require_subcommand(1);
  const CLI::Validator threads_check = talus::app::whole_number(1, 1024, "threads");
  const CLI::Validator jobs_check = talus::app::whole_number(1, 1024, "cases at once");
  const CLI::Validator simulated_seconds = talus::app::seconds_above_zero("simulated time");

  std::string scenario_file;
  std::vector<std::string> overrides;
  talus::runner::RunOptions options;
  std::string out;
  auto* run =
      app.add_subcommand("run", "run a scenario (a flume test, ...) and write its results folder");
  run->add_option("scenario", scenario_file, "scenario file (toml)")->required();
  run->add_option("--out", out, "results folder")->required();
  run->add_option("--threads", options.threads, "threads (default: all cores)")
      ->check(threads_check);
  run->add_option("--set", overrides, "override a scenario key: --set flume.slope_deg=45")
      ->take_all();
  run->add_flag("--force", options.force, "replace a previous talus run in --out");
  run->add_option("--checkpoint-every", options.checkpoint_every,
                  "write DIR/checkpoint.bin every T simulated seconds")
      ->check(simulated_seconds);
  run->add_option(
         "--vtk-every", options.vtk_every,
         "write paraview frames (DIR/vtk, DIR/*.pvd) every T simulated seconds of the flow")
      ->check(simulated_seconds);

  std::string resume_dir;
  auto* resume = app.add_subcommand("resume", "continue an interrupted run from its checkpoint");
  resume->add_option("dir", resume_dir, "results folder of the interrupted run")->required();
  resume->add_option("--threads", options.threads, "threads (default: all cores)")
      ->check(threads_check);
  resume
      ->add_option("--checkpoint-every", options.checkpoint_every,
                   "write DIR/checkpoint.bin every T simulated seconds")
      ->check(simulated_seconds);
  resume->add_option("--vtk-every", options.vtk_every, "paraview frames every T simulated seconds")
      ->check(simulated_seconds);

  std::string report_dir, compare_dir;
  talus::analysis::ReportOptions report;
  auto* report_app =
      app.add_subcommand("report", "analyse a results folder: summary.json, figures, report.html");
  report_app->add_option("dir", report_dir, "results folder")->required();
  report_app->add_option("--compare", compare_dir, "a second results folder to overlay");
  report_app->add_option("--lambda", report.lambda_s3, "smoothing parameter (s^3) for every curve")
      ->check(talus::app::number_above(0, true, "s^3"));
  report_app->add_option("--df", report.degrees_of_freedom, "effective degrees of freedom instead")
      ->check(talus::app::number_above(2, false, "degrees of freedom"));
  report_app
      ->add_option("--residual-window", report.residual_window_s,
                   "s at the end over which the residual is averaged")
      ->check(talus::app::seconds_above_zero("flow"));
  report_app
      ->add_option("--flow-time", report.flow_state_time_s,
                   "s: flow state at this time instead of the total-force peak")
      ->check(talus::app::number_above(0, true, "s of flow"));
  report_app
      ->add_option("--flow-pool", report.flow_pool_half_window_s,
                   "s: the pooled flow state averages the records within +-S of that time "
                   "(default 0.05)")
      ->check(talus::app::number_above(0, true, "s of flow"));

  talus::campaign::CalibrationOptions calibration;
  std::string calibration_values, calibration_target;
  auto* calibrate = app.add_subcommand(
      "calibrate",
      "run a scenario for several values of one key and find the value that meets a target");
  calibrate->add_option("scenario", calibration.scenario, "scenario file (toml)")->required();
  calibrate->add_option("--param", calibration.key, "the key to sweep, e.g. contact.restitution")
      ->required();
  calibrate->add_option("--values", calibration_values, "comma-separated values: 0.1,0.3,0.5")
      ->required();
  calibrate
      ->add_option("--target", calibration_target,
                   "METRIC=VALUE, METRIC a dotted path in summary.json: "
                   "flow_state.thickness_m=0.039")
      ->required();
  calibrate->add_option("--out", calibration.out, "folder of the sweep")->required();
  calibrate->add_option("--seeds", calibration.seeds, "seeds per value")
      ->check(talus::app::whole_number(1, 1000, "seeds"));
  calibrate
      ->add_option("--jobs", calibration.jobs,
                   "cases at once on this machine (default: "
                   "cores / threads; one per rank under mpirun)")
      ->check(jobs_check);
  calibrate->add_option("--threads", calibration.threads, "threads of each case (default 1)")
      ->check(threads_check);
  calibrate->add_option("--set", calibration.overrides, "override a scenario key")->take_all();
  calibrate->add_flag("--force", calibration.force, "replace a sweep of another plan in --out");

  talus::campaign::SweepOptions sweep;
  std::string sweep_source;
  int ensemble_seeds = 0;
  bool dry_run = false;
  auto add_pool_options = [&](CLI::App* command) {
    command->add_option("--out", sweep.out, "folder of the cases and their tables")->required();
    command
        ->add_option("--jobs", sweep.pool.jobs,
                     "cases at once on this machine (default: "
                     "cores / threads; one per rank under mpirun)")
        ->check(jobs_check);
    command->add_option("--threads", sweep.pool.threads, "threads of each case (default 1)")
        ->check(threads_check);
    command->add_option("--set", overrides, "override a key of every case")->take_all();
    command
        ->add_option("--checkpoint-every", sweep.pool.checkpoint_every,
                     "simulated s between a case's checkpoints (default 0.5)")
        ->check(simulated_seconds);
    command->add_flag("--force", sweep.force, "replace a sweep of another plan in --out");
    command->add_flag("--dry-run", dry_run, "list the cases (each one checked) and run nothing");
  };
  auto* ensemble = app.add_subcommand(
      "ensemble", "run a scenario for N seeds and write the statistics of every metric");
  ensemble->add_option("scenario", sweep_source, "scenario file (toml)")->required();
  ensemble->add_option("--seeds", ensemble_seeds, "seeds: run.seed and the next N - 1")
      ->required()
      ->check(talus::app::whole_number(1, 100000, "seeds"));
  add_pool_options(ensemble);
  auto* sweep_app = app.add_subcommand(
      "sweep", "run the grid of a sweep file (keys x values, seeds per point) and its statistics");
  sweep_app->add_option("sweep", sweep_source, "sweep file (toml)")->required();
  add_pool_options(sweep_app);

  app.add_subcommand("keys", "print every scenario key with its default, unit and range");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : bad_input;
  }
  if (app.got_subcommand("keys")) {
    std::cout << talus::scenario::defaults_toml() << talus::scenario::key_rules_text();
    return 0;
  }
  options.log = &std::cout;
  talus::runner::install_signal_handlers();
  try {
    if (app.got_subcommand("resume")) {
      options.out = resume_dir;
      return guarded(resume_dir, [&] {
        talus::kinds::resume_run(options);
        report_after_run(options.out);
      });
    }
    if (app.got_subcommand("calibrate")) {
      const size_t eq = calibration_target.find('=');
      if (eq == std::string::npos) {
        std::cerr << "talus: --target " << calibration_target << ": expected METRIC=VALUE\n";
        return bad_input;
      }
      calibration.metric = calibration_target.substr(0, eq);
      try {
        calibration.target = std::stod(calibration_target.substr(eq + 1));
      } catch (const std::exception&) {
        std::cerr << "talus: --target " << calibration_target << ": VALUE is not a number\n";
        return bad_input;
      }
      for (size_t start = 0; start <= calibration_values.size();) {
        const size_t comma =
            std::min(calibration_values.find(',', start), calibration_values.size());
        calibration.values.push_back(calibration_values.substr(start, comma - start));
        start = comma + 1;
      }
      calibration.log = &std::cout;
      const CasesSetup setup = cases_setup(calibration.jobs, calibration.threads,
                                           calibrate->count("--jobs") > 0, calibration.log);
      int code = 0;
      std::ostream silent(nullptr);  // every rank reads the plan; only rank 0 says what is wrong
      const int guard = guarded(
          calibration.scenario.string(),
          [&] { code = talus::campaign::calibrate(calibration, setup.world.get()).exit_code; },
          setup.root ? std::cerr : silent);
      return guard != 0 ? guard : code;
    }
    if (app.got_subcommand("ensemble") || app.got_subcommand("sweep")) {
      sweep.pool.log = &std::cout;
      const bool jobs_given =
          (app.got_subcommand("ensemble") ? ensemble : sweep_app)->count("--jobs") > 0;
      if (app.got_subcommand("ensemble"))
        return sweep_command(
            sweep_source,
            [&] { return talus::campaign::ensemble_plan(sweep_source, overrides, ensemble_seeds); },
            sweep, jobs_given, dry_run);
      return sweep_command(
          sweep_source, [&] { return talus::campaign::read_sweep(sweep_source, overrides); }, sweep,
          jobs_given, dry_run);
    }
    if (app.got_subcommand("report")) {
      if (!compare_dir.empty()) report.compare_dir = compare_dir;
      return report_command(report_dir, report);
    }
    options.out = out;
    return run_command(scenario_file, overrides, options);
  } catch (const std::exception& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return 1;
  }
}
