#include "analysis/report.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/curve_files.h"
#include "analysis/report_html.h"
#include "analysis/summary.h"
#include "io/atomic_write.h"
#include "io/python.h"
#include "io/share_dir.h"
#include "scenario/spec.h"

namespace talus::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string folder_name(const fs::path& dir) {
  fs::path p = dir.lexically_normal();
  if (p.filename().empty()) p = p.parent_path();  // "runs/a/" names "a"
  return p.filename().string();
}

ImpactOptions impact_options(const ReportOptions& options) {
  ImpactOptions o;
  o.smoothing.lambda = options.lambda_s3;
  o.smoothing.degrees_of_freedom = options.degrees_of_freedom;
  o.residual_window_s = options.residual_window_s.value_or(ImpactOptions{}.residual_window_s);
  return o;
}

// |(fx, fy, fz) - (ox, 0, oz)| row by row: a force's magnitude, less a steady part in the
// x-z plane (a net's weight).
std::vector<double> magnitudes(const std::vector<double>& fx, const std::vector<double>& fy,
                               const std::vector<double>& fz, double ox = 0, double oz = 0) {
  std::vector<double> out(fx.size());
  for (std::size_t i = 0; i < fx.size(); ++i) {
    const double x = fx[i] - ox, z = fz[i] - oz;
    out[i] = std::sqrt(x * x + fy[i] * fy[i] + z * z);
  }
  return out;
}

// a net of run.json's "net" from net.csv: the anchors' load as a wall's curve, its weight
// taken off for the grains' share, the rest read off its rows.
NetAnalysis analyse_net(const fs::path& dir, const BarrierEntry& entry, double slope_deg,
                        const ImpactOptions& options) {
  const io::CsvTable table = io::read_csv(dir / "net.csv");
  const std::string& n = entry.name;
  const std::vector<double> t = table.column("t"), fx = table.column(n + "_Fx"),
                            fy = table.column(n + "_Fy"), fz = table.column(n + "_Fz");
  NetAnalysis na;
  na.name = n;
  na.geometry = entry.geometry;
  na.t_s = t;
  na.raw_force = magnitudes(fx, fy, fz);
  na.anchor_force = curve_metrics(n + "_F", t, na.raw_force, options);
  na.anchor_force_x = curve_metrics(n + "_Fx", t, fx, options);
  // the nodes' weight in the flume's frame: g (sin a, 0, -cos a) (run.json's net).
  const double a = slope_deg * std::numbers::pi / 180;
  const double weight = entry.geometry.value("node_mass_kg", 0.0) * scenario::standard_gravity;
  na.grain_load =
      curve_metrics(n + "_F_grains", t,
                    magnitudes(fx, fy, fz, weight * std::sin(a), -weight * std::cos(a)), options);
  na.deflection_m = table.column(n + "_deflection_m");
  const auto peak = std::max_element(na.deflection_m.begin(), na.deflection_m.end());
  na.deflection_peak_m = *peak;
  na.deflection_peak_time_s = t[peak - na.deflection_m.begin()];
  na.deflection_final_m = na.deflection_m.back();
  na.mass_past_series_kg = table.column(n + "_mass_past_kg");
  na.mass_past_kg = na.mass_past_series_kg.back();
  na.elastic_j = table.column(n + "_E_elastic").back();
  na.plastic_j = table.column(n + "_E_plastic").back();
  na.broken_j = table.column(n + "_E_broken").back();
  na.broken_wires = table.column(n + "_broken_wires").back();
  return na;
}

RunAnalysis analyse_run(const fs::path& dir, RunRecord run, const ReportOptions& options) {
  io::CsvTable wall_forces = io::read_csv(dir / "wall_forces.csv");
  ImpactMetrics impact = impact_metrics(wall_forces, impact_options(options));

  std::optional<flume::FlowState> flow;
  std::optional<flume::PooledFlowState> pooled_flow, incoming_flow;
  if (fs::exists(dir / "flow_window.csv")) {
    const auto records = flume::window_records(io::read_csv(dir / "flow_window.csv"));
    if (!records.empty()) {
      flume::FlowStateOptions o;
      o.d50_m = run.d50_m.get();
      o.slope_deg = run.slope_deg.get();
      const double window_m = run.flow_window_m.get();
      o.window_area_m2 = window_m * run.width_m.get();
      o.grain_mass_kg = run.sample_mass_kg / static_cast<double>(run.grains);
      const double wanted = options.flow_state_time_s.value_or(impact.curve("F_total").peak_time_s);
      try {
        flow = flume::flow_state(flume::nearest_record(records, wanted), wanted, o);
        pooled_flow = flume::pooled_flow_state(records, wanted, options.flow_pool_half_window_s, o);
        incoming_flow = flume::pooled_flow_state(records, flume::fullest_record(records).t_s,
                                                 options.flow_pool_half_window_s, o);
      } catch (const std::invalid_argument& e) {
        throw io::InputError(fmt::format("{}: {}", (dir / "flow_window.csv").string(), e.what()));
      }
    }
  }
  EnergyRatio energy = energy_ratio(io::read_csv(dir / "energy.csv"));

  // barriers upstream of the end wall: run.json lists every barrier, the end wall last.
  std::vector<BarrierAnalysis> barriers;
  std::optional<Overflow> overflow;
  if (!run.barriers.empty()) {
    for (std::size_t i = 0; i + 1 < run.barriers.size(); ++i) {
      const BarrierEntry& entry = run.barriers[i];
      io::CsvTable forces = io::read_csv(dir / ("wall_forces_" + entry.name + ".csv"));
      ImpactMetrics impact = impact_metrics(forces, impact_options(options));
      barriers.push_back({entry.name, entry.geometry, std::move(forces), std::move(impact)});
    }
    const io::CsvTable table = io::read_csv(dir / "overflow.csv");
    Overflow o;
    o.t_s = table.column("t");
    for (const BarrierEntry& entry : run.barriers) {
      o.names.push_back(entry.name);
      o.mass_kg.push_back(table.column(o.names.back()));
    }
    overflow = std::move(o);
  }

  // obstacles: the magnitude of each one's force, row by row, smoothed as a wall's curve.
  std::vector<ObstacleAnalysis> obstacles;
  if (!run.obstacles.empty()) {
    const io::CsvTable table = io::read_csv(dir / "obstacles.csv");
    const std::vector<double> t = table.column("t");
    for (const BarrierEntry& entry : run.obstacles) {
      const std::vector<double> magnitude =
          magnitudes(table.column(entry.name + "_Fx"), table.column(entry.name + "_Fy"),
                     table.column(entry.name + "_Fz"));
      obstacles.push_back(
          {entry.name, entry.geometry,
           curve_metrics(entry.name + "_F", t, magnitude, impact_options(options))});
    }
  }

  std::optional<NetAnalysis> net;
  if (run.net) net = analyse_net(dir, *run.net, run.slope_deg.get(), impact_options(options));

  RunAnalysis a{dir,
                folder_name(dir),
                std::move(run),
                std::move(wall_forces),
                std::move(impact),
                std::move(flow),
                std::move(pooled_flow),
                std::move(incoming_flow),
                std::move(energy),
                std::move(barriers),
                std::move(overflow),
                std::move(obstacles),
                std::move(net)};
  if (!a.run.grain_shape.empty()) a.label += " (" + a.run.grain_shape + ")";
  return a;
}

// the flags given, else the scenario's report keys as the run resolved them, else the
// defaults (gcv, the impact metrics' residual window).
ReportOptions resolved_options(ReportOptions options, const ReportKeys& keys) {
  if (!options.lambda_s3 && !options.degrees_of_freedom) {
    options.lambda_s3 = keys.smoothing_lambda;
    if (!options.lambda_s3) options.degrees_of_freedom = keys.smoothing_df;
  }
  if (!options.residual_window_s)
    options.residual_window_s = keys.residual_window.value_or(ImpactOptions{}.residual_window_s);
  return options;
}

// the time flags against the flow they read: a time past its end, or a window longer than it,
// is a typed mistake, not a choice (a scenario's own window is not refused: its default 0.5 s
// outlasts a short trial run, whose residual is then the whole flow's).
void check_time_flags(const ReportOptions& given, const RunAnalysis& a) {
  if (a.impact.t_s.empty()) return;
  const double flow_s = a.impact.t_s.back();
  if (given.flow_state_time_s && *given.flow_state_time_s > flow_s)
    throw io::InputError(fmt::format("--flow-time {:g} s: past the end of the flow in {} ({:g} s)",
                                     *given.flow_state_time_s, (a.dir / "wall_forces.csv").string(),
                                     flow_s));
  if (given.residual_window_s && *given.residual_window_s > flow_s)
    throw io::InputError(
        fmt::format("--residual-window {:g} s: longer than the flow in {} ({:g} s)",
                    *given.residual_window_s, (a.dir / "wall_forces.csv").string(), flow_s));
}

}  // namespace

flume::TalusHeadline RunAnalysis::headline() const {
  flume::TalusHeadline h;
  for (const auto& c : impact.curves)
    h.curves.push_back({c.name, c.peak, c.peak_time_s, c.residual});
  if (flow) {
    h.flow_thickness_m = flow->thickness_m;
    h.flow_velocity_mps = flow->velocity_mps;
  }
  return h;
}

RunAnalysis analyse_run(const fs::path& dir, const ReportOptions& options) {
  return analyse_run(dir, read_run_record(dir), options);
}

void write_report(const fs::path& dir, const ReportOptions& given) {
  RunRecord run = read_run_record(dir);
  const ReportOptions options = resolved_options(given, run.report);
  RunAnalysis a = analyse_run(dir, std::move(run), options);
  check_time_flags(given, a);
  std::optional<RunAnalysis> b;
  if (options.compare_dir) {
    const fs::path& other = *options.compare_dir;
    if (!fs::is_directory(other))
      throw io::InputError(fmt::format("--compare {}: no such folder", other.string()));
    if (fs::equivalent(other, dir))
      throw std::invalid_argument(
          fmt::format("--compare {}: the same folder as the report's", other.string()));
    b = analyse_run(other, options);  // its flow state at its own peak, unless a time is given
    if (b->label == a.label) {  // e.g. a/L44-H15-a40 and b/L44-H15-a40: legends need the paths
      a.label = a.dir.lexically_normal().string() + " (" + a.run.grain_shape + ")";
      b->label = b->dir.lexically_normal().string() + " (" + b->run.grain_shape + ")";
    }
  }

  const fs::path paper_file =
      options.paper_values ? *options.paper_values : io::share_dir().data / "paper-values.json";
  std::vector<flume::TalusHeadline> headlines{a.headline()};
  if (b) headlines.push_back(b->headline());
  const flume::PaperComparison paper =
      flume::compare_with_paper(flume::load_paper_values(paper_file), a.run.test, headlines);
  const RunAnalysis* compared = b ? &*b : nullptr;
  const ordered_json summary = summary_json(a, compared, paper, options);

  io::write_atomically(dir / "smoothed.csv", smoothed_csv(a));
  io::write_atomically(dir / "summary.json", summary.dump(2) + "\n");

  const fs::path figures = dir / "figures";
  fs::create_directories(figures);
  io::write_atomically(figures / "plot_data.json", plot_data_json(a, compared).dump() + "\n");

  const fs::path script = io::share_dir().scripts / "plot_report.py";
  const std::string python = io::find_python();
  io::run_python(python, script, {(figures / "plot_data.json").string(), figures.string()});

  io::write_atomically(dir / "report.html", report_html(summary));
}

}  // namespace talus::analysis
