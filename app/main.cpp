// talus: the command line. it only wires the libraries: scenario -> runner.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "analysis/report.h"
#include "campaign/calibration.h"
#include "campaign/case_plan.h"
#include "campaign/ensemble_compare.h"
#include "campaign/mpi_pool.h"
#include "campaign/sweep.h"
#include "flag_checks.h"
#include "flume/paper_comparison.h"
#include "flume/test_name.h"
#include "io/csv_table.h"
#include "io/python.h"
#include "kinds/kinds.h"
#include "runner/checkpoint.h"
#include "runner/folder_lock.h"
#include "runner/output_files.h"
#include "runner/run_driver.h"
#include "runner/stop_request.h"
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

// runs `work` and turns its failures into messages (on `err`: a rank of mpirun other than 0
// passes a silent one) and exit codes: the one mapping of exceptions to exit codes.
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
  } catch (const talus::io::InputError& e) {  // a record or a table that does not read
    err << "talus: " << e.what() << "\n";
    return bad_input;
  } catch (const std::invalid_argument& e) {  // e.g. report flags the record cannot take
    err << "talus: " << e.what() << "\n";
    return bad_input;
  } catch (const std::bad_alloc&) {
    err << "talus: out of memory: " << source
        << " needs more than this machine has (a smaller sample, or a larger machine)\n";
    return 1;
  }
  return 0;
}

// a report writes into a run's folder: under its lock, so never beside a live run (a folder
// that is not there is left for the report to name).
std::unique_ptr<talus::runner::FolderLock> report_lock(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return nullptr;
  return std::make_unique<talus::runner::FolderLock>(dir);
}

// the analysis of a finished run: a missing plotting interpreter leaves the numbers and says
// how to draw the figures later.
void report_after_run(const std::filesystem::path& dir) {
  try {
    const auto lock = report_lock(dir);
    talus::analysis::write_report(dir);
    std::cout << "  report: " << (dir / "report.html").string() << "\n";
  } catch (const talus::io::PythonError& e) {
    std::cerr << "talus: figures not drawn: " << e.what() << "; then run `talus report "
              << dir.string() << "`\n";
  }
}

int report_command(const std::string& dir, const talus::analysis::ReportOptions& options) {
  return guarded(dir, [&] {
    const auto lock = report_lock(dir);
    talus::analysis::write_report(dir, options);
    std::cout << "report: " << (std::filesystem::path(dir) / "report.html").string() << "\n";
  });
}

// --reuse: whether `out` holds a finished run (reported) of this very scenario, as this talus
// reads both; says why not on `log` when it holds another.
bool holds_this_run(const std::filesystem::path& out, const talus::scenario::ScenarioSpec& spec) {
  std::error_code ec;
  if (!std::filesystem::exists(out / "run.json", ec) ||
      !std::filesystem::exists(out / "summary.json", ec))
    return false;
  std::ifstream in(out / "run.json");
  const nlohmann::json run = nlohmann::json::parse(in, nullptr, false);
  if (run.is_discarded() || !run.contains("scenario")) return false;
  const auto difference = talus::scenario::scenario_difference(run["scenario"], spec, "this run");
  if (difference)
    std::cout << "talus: " << out.string() << " holds another scenario's run (" << *difference
              << "): made again\n";
  return !difference;
}

int run_command(const std::string& scenario_file, const std::vector<std::string>& overrides,
                talus::runner::RunOptions options, bool reuse) {
  return guarded(scenario_file, [&] {
    const talus::scenario::ScenarioSpec spec =
        talus::scenario::load_scenario(scenario_file, overrides);
    if (reuse) {
      const auto lock = report_lock(options.out);  // no reading beside a live run
      if (holds_this_run(options.out, spec)) {
        std::cout << "talus: " << options.out.string()
                  << " holds a finished run of this scenario: reused\n";
        return;
      }
      options.force = true;  // a previous talus run of another scenario is replaced
    }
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

// one run is one process, its threads sharing the cores: under mpirun with several ranks every
// rank would run the same case into one folder, so each refuses before anything is written
// (rank 0 says why). mpirun -n 1 is an ordinary run.
bool single_run_refused() {
  if (!talus::campaign::mpi_launched()) return false;
  const talus::campaign::MpiWorld world(nullptr, nullptr);
  if (world.size() < 2) return false;
  if (world.rank() == 0)
    std::cerr << fmt::format(
        "talus: one run is one process ({} ranks would each run it into the same folder): run "
        "it without mpirun, its threads on this machine's cores (--threads); `talus sweep`, "
        "`ensemble` and `calibrate` spread their cases over mpi ranks\n",
        world.size());
  return true;
}

template <class MakePlan>
int sweep_command(const std::string& source, MakePlan make_plan,
                  talus::campaign::SweepOptions options, bool jobs_given, bool dry_run) {
  const CasesSetup setup =
      cases_setup(options.pool.jobs, options.pool.threads, jobs_given, options.pool.log);
  const bool root = setup.root;
  std::ostream silent(nullptr);  // every rank reads the plan; only rank 0 says what is wrong
  talus::campaign::Plan plan;
  if (const int refused = guarded(
          source, [&] { plan = make_plan(); }, root ? std::cerr : silent))
    return refused;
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
  bool reuse_run = false;
  auto* run =
      app.add_subcommand("run", "run a scenario (a flume test, ...) and write its results folder");
  run->add_option("scenario", scenario_file, "scenario file (toml)")->required();
  run->add_option("--out", out, "results folder")->required();
  run->add_option("--threads", options.threads, "threads (default: all cores)")
      ->check(threads_check);
  run->add_option("--set", overrides, "override a scenario key: --set flume.slope_deg=45")
      ->take_all();
  run->add_flag("--force", options.force, "replace a previous talus run in --out");
  run->add_flag("--reuse", reuse_run,
                "keep a finished run of this very scenario in --out and run nothing; else run, "
                "replacing a previous talus run");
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
  std::string calibration_source, calibration_targets_file;
  std::vector<std::string> calibration_params, calibration_values, calibration_target_texts;
  std::vector<std::string> calibration_overrides;
  int calibration_seeds = 0;
  bool calibration_dry_run = false;
  auto* calibrate = app.add_subcommand(
      "calibrate",
      "run a grid of key values, seeds a point, and rank the points against targets for any "
      "metrics");
  calibrate
      ->add_option("source", calibration_source,
                   "scenario file (toml) with --param, or a sweep file whose [grid] is the grid")
      ->required();
  calibrate->add_option("--param", calibration_params,
                        "KEY=V1,V2,...: a key of the grid and its values (toml), once a key; "
                        "with a single KEY, its values by --values");
  calibrate
      ->add_option("--values", calibration_values,
                   "comma-separated values of a single --param KEY: 0.1,0.3,0.5")
      ->delimiter(',');
  calibrate->add_option("--target", calibration_target_texts,
                        "METRIC=VALUE, METRIC a dotted path in summary.json: "
                        "flow_state.pooled.thickness_m=0.039; once a metric");
  calibrate->add_option("--targets", calibration_targets_file,
                        "a paper-values.json: the paper's model values for the runs' test as "
                        "targets (peaks, residuals, flow thickness and velocity)");
  calibrate->add_option("--out", calibration.sweep.out, "folder of the sweep")->required();
  calibrate->add_option("--seeds", calibration_seeds, "seeds per point (a scenario source)")
      ->check(talus::app::whole_number(1, 1000, "seeds"));
  calibrate
      ->add_option("--jobs", calibration.sweep.pool.jobs,
                   "cases at once on this machine (default: "
                   "cores / threads; one per rank under mpirun)")
      ->check(jobs_check);
  calibrate
      ->add_option("--threads", calibration.sweep.pool.threads, "threads of each case (default 1)")
      ->check(threads_check);
  calibrate->add_option("--set", calibration_overrides, "override a scenario key")->take_all();
  calibrate->add_flag("--force", calibration.sweep.force,
                      "replace a sweep of another plan in --out");
  calibrate
      ->add_option("--spread", calibration.spread,
                   "whose seeds give a metric's spread in z: own (the point's, the default) or "
                   "pooled (every point's: steadier at few seeds)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, talus::campaign::SpreadKind>{
              {"own", talus::campaign::SpreadKind::own},
              {"pooled", talus::campaign::SpreadKind::pooled}},
          CLI::ignore_case));
  calibrate->add_flag("--tables-only", calibration.sweep.tables_only,
                      "run nothing: the tables of the cases finished so far");
  calibrate->add_flag("--dry-run", calibration_dry_run,
                      "list the cases and the targets (each one checked) and run nothing");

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
    command->add_flag("--tables-only", sweep.tables_only,
                      "run nothing: the tables of the cases finished so far");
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
  std::vector<std::string> compared;
  auto* compare_app = app.add_subcommand(
      "compare",
      "two ensembles (or sweeps) metric by metric: the difference of the means and its welch 95 % "
      "interval; exit 1 when an interval excludes 0");
  compare_app->add_option("A B", compared, "the two ensemble or sweep folders")
      ->required()
      ->expected(2);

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
  if ((app.got_subcommand("run") || app.got_subcommand("resume")) && single_run_refused())
    return bad_input;
  try {
    if (app.got_subcommand("resume")) {
      options.out = resume_dir;
      return guarded(resume_dir, [&] {
        talus::kinds::resume_run(options);
        report_after_run(options.out);
      });
    }
    if (app.got_subcommand("calibrate")) {
      std::ostream* log = &std::cout;
      const CasesSetup setup =
          cases_setup(calibration.sweep.pool.jobs, calibration.sweep.pool.threads,
                      calibrate->count("--jobs") > 0, log);
      calibration.sweep.pool.log = log;
      std::ostream silent(nullptr);  // every rank reads the plan; only rank 0 says what is wrong
      std::ostream& errors = setup.root ? std::cerr : silent;
      const int refused = guarded(
          calibration_source,
          [&] {
            calibration.plan = talus::campaign::calibration_plan(
                calibration_source, calibration_params, calibration_values, calibration_overrides,
                calibration_seeds);
            for (const std::string& t : calibration_target_texts)
              calibration.targets.push_back(talus::campaign::parse_target(t));
            if (!calibration_targets_file.empty()) {
              const std::string test = talus::flume::test_name(calibration.plan.cases.front().spec);
              const auto paper = talus::campaign::paper_targets(
                  talus::flume::load_paper_values(calibration_targets_file), test);
              if (paper.empty())
                throw talus::scenario::ScenarioError(
                    fmt::format("--targets {}: no values for test {}", calibration_targets_file,
                                test),
                    "--targets");
              calibration.targets.insert(calibration.targets.end(), paper.begin(), paper.end());
            }
            talus::campaign::check_targets(
                calibration.targets,
                talus::campaign::run_metrics(calibration.plan.cases.front().spec));
          },
          errors);
      if (refused != 0) return refused;
      if (calibration_dry_run) {
        if (setup.root) {
          for (const talus::campaign::Case& c : calibration.plan.cases)
            std::cout << c.name() << "\n";
          for (const talus::campaign::Target& t : calibration.targets)
            std::cout << fmt::format("target {} = {:g} ({})\n", t.metric, t.value, t.source);
          std::cout << fmt::format(
              "{} points x {} seeds = {} cases and {} targets, every one checked; nothing run\n",
              calibration.plan.points.size(), calibration.plan.seeds, calibration.plan.cases.size(),
              calibration.targets.size());
        }
        return 0;
      }
      int code = 0;
      const int guard = guarded(
          calibration_source,
          [&] { code = talus::campaign::calibrate(calibration, setup.world.get()).exit_code; },
          errors);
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
    if (app.got_subcommand("compare")) {
      int code = 0;
      const int refused = guarded(compared[0], [&] {
        const auto c = talus::campaign::compare_ensemble_folders(compared[0], compared[1]);
        std::cout << talus::campaign::comparison_table(c, compared[0], compared[1]);
        code = c.differing() > 0 ? 1 : 0;
      });
      return refused != 0 ? refused : code;
    }
    if (app.got_subcommand("report")) {
      if (!compare_dir.empty()) report.compare_dir = compare_dir;
      return report_command(report_dir, report);
    }
    options.out = out;
    return run_command(scenario_file, overrides, options, reuse_run);
  } catch (const std::exception& e) {
    std::cerr << "talus: " << e.what() << "\n";
    return 1;
  }
}
