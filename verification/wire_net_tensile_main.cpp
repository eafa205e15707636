// yade's wire-net tensile check run by talus, for docs/verification.md ("A wire net pulled
// apart"; tools/wire_net_tables.py makes the table and the figure):
//   wire_net_tensile [--data data/yade-wire-net] [--out results/verification-wire-net]
//                    [--max-displacement 0.10] [--stop-at-first-break] [--damping D]
//                    [--threads 1]
// writes into --out: talus_force_displacement.csv and talus_breaks.csv (the columns of yade's
// force_displacement.csv and breaks.csv), wire_net.json (the link-curve check, the run, the
// comparison with yade's record). exit 1 when a link's curve is off yade's by more than 1e-7
// (the record keeps 9 digits), 2 on bad input.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "wire_net_tensile.h"

namespace {

using namespace talus::verification;

constexpr double curve_tolerance = 1e-7;  // the record's 9 digits
constexpr double rise_fraction = 0.9;     // of yade's peak displacement: the rise compared

void write_rows(const std::filesystem::path& file, const std::vector<PullRow>& rows) {
  std::ofstream out(file);
  out << "time_s,step,displacement_m,force_pulled_n,force_fixed_n,broken_links\n";
  char line[256];
  for (const PullRow& r : rows) {
    std::snprintf(line, sizeof line, "%.9g,%ld,%.9g,%.9g,%.9g,%d\n", r.time, r.step, r.displacement,
                  r.force_pulled, r.force_fixed, r.broken);
    out << line;
  }
}

void write_breaks(const std::filesystem::path& file, const NetRecord& record,
                  const std::vector<PullBreak>& breaks) {
  std::ofstream out(file);
  out << "link,a,b,time_s,step,displacement_m\n";
  char line[256];
  for (const PullBreak& b : breaks) {
    const NetLink& l = record.links[b.link];
    std::snprintf(line, sizeof line, "%d,%d,%d,%.9g,%ld,%.9g\n", b.link, l.a, l.b, b.time, b.step,
                  b.displacement);
    out << line;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"yade's wire-net tensile check run by talus (docs/verification.md)"};
  std::string data = "data/yade-wire-net", out = "results/verification-wire-net";
  PullOptions options;
  app.add_option("--data", data, "the yade record's folder")->check(CLI::ExistingDirectory);
  app.add_option("--out", out, "the folder to write");
  app.add_option("--max-displacement", options.max_displacement,
                 "unit: m, how far the edge is pulled")
      ->check(
          [](const std::string& text) -> std::string {
            try {
              const double x = std::stod(text);
              if (x > 0 && std::isfinite(x)) return "";
            } catch (const std::exception&) {
            }
            return text + " m is not a finite number > 0";
          },
          "a length > 0");
  app.add_flag("--stop-at-first-break", options.stop_at_first_break,
               "stop at the first record with a broken link");
  app.add_option("--damping", options.damping,
                 "cundall's damping instead of the record's (0.5), e.g. 0 to set the two codes' "
                 "damping forms apart")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--threads", options.threads, "openmp threads")->check(CLI::Range(1, 1024));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  NetRecord record;
  try {
    record = read_net_record(data);
  } catch (const std::exception& e) {
    std::cerr << "wire_net_tensile: " << e.what() << "\n";
    return 2;
  }
  std::filesystem::create_directories(out);
  const CurveCheck curves = check_link_curves(record);
  const PullRun run = run_pull(record, options);
  const PullComparison c = compare_pulls(record, run, rise_fraction);
  write_rows(std::filesystem::path(out) / "talus_force_displacement.csv", run.rows);
  write_breaks(std::filesystem::path(out) / "talus_breaks.csv", record, run.breaks);
  const nlohmann::json summary = {
      {"data", data},
      {"curve_check",
       {{"links", curves.links},
        {"points", curves.points},
        {"worst_relative", curves.worst_relative},
        {"worst_link", curves.worst_link},
        {"unbroken_past_the_end", curves.unbroken_past_the_end},
        {"tolerance", curve_tolerance}}},
      {"run",
       {{"bodies", run.bodies},
        {"anchors", run.anchors},
        {"links", run.links},
        {"links_left_out", run.left_out},
        {"steps", run.steps},
        {"dt_s", record.dt},
        {"damping", options.damping < 0 ? record.damping : options.damping},
        {"max_displacement_m", options.max_displacement},
        {"threads", options.threads},
        {"wall_s", run.wall_seconds},
        {"ns_per_step", 1e9 * run.wall_seconds / static_cast<double>(run.steps)}}},
      {"comparison",
       {{"rise_fraction", rise_fraction},
        {"peak_force_n", {{"talus", c.peak_talus}, {"yade", c.peak_yade}}},
        {"peak_displacement_m",
         {{"talus", c.peak_displacement_talus}, {"yade", c.peak_displacement_yade}}},
        {"first_break_displacement_m",
         {{"talus", c.break_displacement_talus}, {"yade", c.break_displacement_yade}}},
        {"first_broken_link", {{"talus", c.first_link_talus}, {"yade", c.first_link_yade}}},
        {"worst_relative_on_rise", c.worst_relative},
        {"worst_at_m", c.worst_at},
        {"mean_relative_on_rise", c.mean_relative},
        {"records_compared", c.compared}}}};
  std::ofstream(std::filesystem::path(out) / "wire_net.json") << summary.dump(1) << "\n";
  std::printf(
      "wire_net_tensile: %d links (%d left out), link curves within %.1e of yade's; %ld steps "
      "in %.1f s; peak %.0f N at %.2f mm (yade %.0f N at %.2f mm), first break at %.2f mm, link "
      "%d (yade %.2f mm, link %d); rise to %.0f %% of the peak: worst %.2f %% at %.2f mm, mean "
      "%+.2f %%\n",
      run.links, run.left_out, curves.worst_relative, run.steps, run.wall_seconds, c.peak_talus,
      1e3 * c.peak_displacement_talus, c.peak_yade, 1e3 * c.peak_displacement_yade,
      1e3 * c.break_displacement_talus, c.first_link_talus, 1e3 * c.break_displacement_yade,
      c.first_link_yade, 100 * rise_fraction, 100 * c.worst_relative, 1e3 * c.worst_at,
      100 * c.mean_relative);
  const bool curves_ok =
      curves.worst_relative <= curve_tolerance && curves.unbroken_past_the_end == 0;
  if (!curves_ok) std::fprintf(stderr, "wire_net_tensile: the link curves are off yade's\n");
  return curves_ok ? 0 : 1;
}
