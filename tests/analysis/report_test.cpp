#include "analysis/report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "io/python.h"
#include "support/gaussian.h"

namespace talus::analysis {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// a synthetic results folder, written the way a talus run writes one.
struct SyntheticRun {
  std::string test = "L44-H15-a40";
  std::string shape = "dyad";
  double scale = 1.0;  // multiplies every force
  bool flow_window = true;
  int segments = 6;
};

using Noise = talus::testing::Gaussian;

// segment i (1 = bottom), noise-free: from 0.2 + 0.01 i s it rises to a bump of peak_i about
// 0.1 s later, then settles on residual_i.
double segment_force(int i, double t) {
  const double peak = 300.0 - 45 * (i - 1);
  const double residual = 150.0 - 22 * (i - 1);
  const double onset = 0.2 + 0.01 * i;
  if (t < onset) return 0;
  const double rise = 1 - std::exp(-(t - onset) / 0.03);
  const double bump = std::exp(-0.5 * std::pow((t - onset - 0.1) / 0.04, 2));
  return residual * rise + (peak - residual) * bump;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

fs::path make_run(const fs::path& dir, const SyntheticRun& run) {
  fs::remove_all(dir);
  fs::create_directories(dir);
  const int rows = 1200;  // 1.2 s at 1 ms
  std::string header = "t";
  for (int i = 1; i <= run.segments; ++i) header += fmt::format(",F{}", i);
  std::string forces = header + ",F_total,M\n";
  std::string energy = "t,E_translational,E_rotational\n";
  std::string window = "t,grain,z,v_x\n";
  Noise noise(7);  // 8 N/m of white noise on each loaded segment
  for (int k = 1; k <= rows; ++k) {
    const double t = 0.001 * k;
    double total = 0, moment = 0;
    forces += fmt::format("{}", t);
    for (int i = 1; i <= run.segments; ++i) {
      const double clean = segment_force(i, t);
      const double f = run.scale * (clean + (clean > 0 ? 8 * noise() : 0));
      total += f;
      moment += f * 0.05 * (i - 0.5);
      forces += fmt::format(",{:.6f}", f);
    }
    forces += fmt::format(",{:.6f},{:.6f}\n", total, moment);
    // at rest in the first row (ratio undefined), then a decaying flow.
    const double e_t = k == 1 ? 0 : 20 * std::exp(-t);
    const double e_r = k == 1 ? 0 : e_t * (0.04 + 0.02 * std::sin(10 * t)) / run.scale;
    energy += fmt::format("{},{:.9g},{:.9g}\n", t, e_t, e_r);
    if (k % 5 == 0 && t > 0.1 && t < 0.8) {
      // 40 grains spread evenly over a bed that thickens to 64 mm (1.6 mm apart at full
      // depth); faster towards the surface.
      const double depth = 0.064 * std::min(1.0, (t - 0.1) / 0.2);
      for (int g = 0; g < 40; ++g) {
        const double z = depth * (g + 0.5) / 40;
        window += fmt::format("{},{},{:.6g},{:.6g}\n", t, g, z, 1.0 + 40 * z);
      }
    }
  }
  write(dir / "wall_forces.csv", forces);
  write(dir / "energy.csv", energy);
  if (run.flow_window) write(dir / "flow_window.csv", window);
  const json run_json = {
      {"test", run.test},
      {"grains", 3210},
      {"sample_mass_kg", 13.4},
      {"d50_m", 0.015},
      {"scenario",
       {{"flume", {{"slope_deg", 40.0}, {"width", 0.3}, {"segment_height", 0.05}}},
        {"grain", {{"shape", run.shape}}},
        {"contact", {{"restitution", 0.3}, {"damping_mass", "body"}}}}}};
  write(dir / "run.json", run_json.dump(2));
  return dir;
}

fs::path temp_root() {
  const fs::path root = fs::temp_directory_path() / "talus_report_test";
  fs::create_directories(root);
  return root;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// the picture's size and how many of its pixels are coloured (drawn data: saturated, neither
// white, black nor grey) or dark (text, axes), read with matplotlib's png reader.
struct PngCounts {
  int width = 0, height = 0;
  long coloured = 0, dark = 0;
};

PngCounts png_counts(const fs::path& png) {
  // one copy per process: ctest -j runs the tests of this file side by side.
  const fs::path script = temp_root() / fmt::format("png_counts_{}.py", ::getpid());
  write(script,
        "import sys\n"
        "import matplotlib.image as mpimg\n"
        "img = mpimg.imread(sys.argv[1])\n"
        "rgb = img[:, :, :3]\n"
        "spread = rgb.max(axis=2) - rgb.min(axis=2)\n"
        "print(img.shape[1], img.shape[0], int((spread > 0.15).sum()), int((rgb.max(axis=2) < "
        "0.3).sum()))\n");
  std::istringstream out(io::run_python(io::find_python(), script, {png.string()}));
  PngCounts c;
  out >> c.width >> c.height >> c.coloured >> c.dark;
  return c;
}

bool starts_as_png(const fs::path& file) {
  const std::string text = read_text(file);
  return text.size() > 8 && text.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}

const char* const figure_names[] = {"segment_forces.png", "total_force_moment.png",
                                    "flow_state.png", "energy_ratio.png"};

// every <span data-key="POINTER">TEXT</span> of the report.
std::vector<std::pair<std::string, std::string>> report_cells(const std::string& html) {
  std::vector<std::pair<std::string, std::string>> cells;
  const std::string open = "<span data-key=\"";
  for (std::size_t at = html.find(open); at != std::string::npos; at = html.find(open, at)) {
    at += open.size();
    const std::size_t key_end = html.find("\">", at);
    const std::size_t text_end = html.find("</span>", key_end);
    if (key_end == std::string::npos || text_end == std::string::npos) {
      ADD_FAILURE() << "unclosed cell at " << at;
      break;
    }
    cells.emplace_back(html.substr(at, key_end - at),
                       html.substr(key_end + 2, text_end - key_end - 2));
  }
  return cells;
}

// each number shown is the one in summary.json, to the last digit; returns the pointers shown.
std::vector<std::string> expect_cells_match_summary(const std::string& html, const json& summary) {
  std::vector<std::string> shown;
  for (const auto& [pointer, text] : report_cells(html)) {
    const json::json_pointer p(pointer);
    EXPECT_TRUE(summary.contains(p)) << pointer;
    if (!summary.contains(p)) continue;
    EXPECT_TRUE(summary.at(p).is_number()) << pointer;
    const double value = summary.at(p).get<double>();
    EXPECT_EQ(std::stod(text), value) << pointer << ": html " << text;
    EXPECT_EQ(text, fmt::format("{}", value)) << pointer;
    shown.push_back(pointer);
  }
  return shown;
}

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

class Report : public ::testing::Test {
 protected:
  void SetUp() override {
    // the tests find python as talus does; TALUS_PYTHON is the user's to set.
    if (const char* p = std::getenv("TALUS_PYTHON")) saved_python_ = p;
  }
  void TearDown() override {
    if (saved_python_)
      setenv("TALUS_PYTHON", saved_python_->c_str(), 1);
    else
      unsetenv("TALUS_PYTHON");
  }
  std::optional<std::string> saved_python_;
};

// an obstacle loaded along (0.6, 0, -0.8) by segment 1's noise-free bump: the smoothed force
// magnitude peaks where the bump does and settles on its 150 N.
TEST_F(Report, GivesEachObstaclesPeakForceItsTimeAndResidual) {
  const fs::path dir = make_run(temp_root() / "obstacle" / "L44-H15-a40", {});
  std::string rows = "t,block_Fx,block_Fy,block_Fz,block_Mx,block_My,block_Mz\n";
  double peak = 0, peak_time = 0;  // N, s: of the record itself
  for (int k = 1; k <= 1200; ++k) {
    const double t = 0.001 * k, f = segment_force(1, t);
    if (f > peak) peak = f, peak_time = t;
    rows += fmt::format("{},{:.9g},0,{:.9g},0,{:.9g},0\n", t, 0.6 * f, -0.8 * f, 0.01 * f);
  }
  write(dir / "obstacles.csv", rows);
  json run = json::parse(read_text(dir / "run.json"));
  run["obstacles"] = {{{"name", "block"}, {"file", "obstacles.csv"}}};
  write(dir / "run.json", run.dump(2));
  write_report(dir);
  const json summary = json::parse(read_text(dir / "summary.json"));
  const json& block = summary.at("/obstacles/0"_json_pointer);
  EXPECT_EQ(block.at("name"), "block");
  EXPECT_EQ(block.at("unit"), "N");
  EXPECT_NEAR(block.at("peak_force_N").get<double>(), peak, 0.01 * peak);
  EXPECT_NEAR(block.at("peak_time_s").get<double>(), peak_time, 0.005);
  EXPECT_NEAR(block.at("residual_force_N").get<double>(), 150, 1.5);
  const std::string html = read_text(dir / "report.html");
  EXPECT_NE(html.find("<h2>Obstacles</h2>"), std::string::npos);
  EXPECT_NE(html.find("data-key=\"/obstacles/0/peak_force_N\""), std::string::npos);
  // a run without obstacles reports none.
  const fs::path plain = make_run(temp_root() / "obstacle" / "plain", {});
  write_report(plain);
  EXPECT_FALSE(json::parse(read_text(plain / "summary.json")).contains("obstacles"));
}

// a net's anchors loaded along (0.6, 0, -0.8) by segment 1's bump (N), its deflection a ramp
// to 4 cm and back to 3, grains past it from 0.5 s: the summary reads the magnitude's peak,
// its downslope share, the deflection's peak and end, the mass past and the wires at the end.
TEST_F(Report, GivesTheNetsAnchorLoadDeflectionAndMassPast) {
  const fs::path dir = make_run(temp_root() / "net" / "L44-H15-a40", {});
  json run = json::parse(read_text(dir / "run.json"));
  // the anchors carry the nodes' 2 kg too: the grains' load is the record less that weight.
  const double a =
      run.at("/scenario/flume/slope_deg"_json_pointer).get<double>() * std::numbers::pi / 180;
  const double wx = 2 * 9.81 * std::sin(a), wz = -2 * 9.81 * std::cos(a);  // unit: N
  std::string rows =
      "t,n_deflection_m,n_Fx,n_Fy,n_Fz,n_F_bottom,n_F_left,n_F_right,n_F_top,n_E_elastic,"
      "n_E_plastic,n_E_broken,n_broken_wires,n_mass_past_kg\n";
  double peak = 0, peak_time = 0;  // N, s: of the record itself
  for (int k = 1; k <= 1200; ++k) {
    const double t = 0.001 * k, f = segment_force(1, t);
    if (f > peak) peak = f, peak_time = t;
    const double deflection = t < 0.4 ? 0.1 * t : std::max(0.03, 0.04 - 0.05 * (t - 0.4));
    rows += fmt::format("{},{:.9g},{:.9g},0,{:.9g},{:.9g},0,0,0,0.5,{:.9g},0,{},{:.9g}\n", t,
                        deflection, 0.6 * f + wx, -0.8 * f + wz, f, 2 * t, k / 400,
                        t > 0.5 ? t - 0.5 : 0);
  }
  write(dir / "net.csv", rows);
  run["net"] = {{"name", "n"}, {"node_mass_kg", 2.0}, {"files", {"anchors.csv", "net.csv"}}};
  write(dir / "run.json", run.dump(2));
  write_report(dir);
  const json summary = json::parse(read_text(dir / "summary.json"));
  const json& n = summary.at("net");
  EXPECT_EQ(n.at("name"), "n");
  EXPECT_NEAR(n.at("/grain_load/peak"_json_pointer).get<double>(), peak, 0.01 * peak);
  EXPECT_NEAR(n.at("/grain_load/peak_time_s"_json_pointer).get<double>(), peak_time, 0.005);
  EXPECT_NEAR(n.at("/grain_load/residual"_json_pointer).get<double>(), 150, 1.5);
  EXPECT_NEAR(n.at("/anchor_force_x/peak"_json_pointer).get<double>(), 0.6 * peak + wx,
              0.01 * peak);
  // the record's magnitude, weight and all: larger than the grains' load alone.
  EXPECT_GT(n.at("/anchor_force/residual"_json_pointer).get<double>(), 151.5);
  EXPECT_NEAR(n.at("deflection_peak_m").get<double>(), 0.04, 1e-4);
  EXPECT_NEAR(n.at("deflection_peak_time_s").get<double>(), 0.4, 0.0015);
  EXPECT_NEAR(n.at("deflection_final_m").get<double>(), 0.03, 1e-9);
  EXPECT_NEAR(n.at("mass_past_kg").get<double>(), 0.7, 1e-9);
  EXPECT_NEAR(n.at("wire_plastic_J").get<double>(), 2.4, 1e-9);
  EXPECT_EQ(n.at("broken_wires").get<double>(), 3);
  const std::string html = read_text(dir / "report.html");
  EXPECT_NE(html.find("<h2>Net</h2>"), std::string::npos);
  EXPECT_NE(html.find("data-key=\"/net/anchor_force/peak\""), std::string::npos);
  // a run without a net reports none.
  const fs::path plain = make_run(temp_root() / "net" / "plain", {});
  write_report(plain);
  EXPECT_FALSE(json::parse(read_text(plain / "summary.json")).contains("net"));
}

TEST_F(Report, WritesEveryFileWithNumbersMatchingTheSummary) {
  const fs::path dir = make_run(temp_root() / "full" / "L44-H15-a40", {});
  write_report(dir);

  for (const char* name : {"summary.json", "smoothed.csv", "report.html", "figures/plot_data.json"})
    EXPECT_TRUE(fs::exists(dir / name)) << name;
  for (const auto& entry : fs::recursive_directory_iterator(dir))
    EXPECT_NE(entry.path().extension(), ".part") << entry.path();

  // the figures: real pngs with data drawn in colour, not blank axes.
  for (const char* name : figure_names) {
    const fs::path png = dir / "figures" / name;
    ASSERT_TRUE(fs::exists(png)) << name;
    EXPECT_TRUE(starts_as_png(png)) << name;
    const PngCounts c = png_counts(png);
    EXPECT_GT(c.width, 600) << name;
    EXPECT_GT(c.height, 400) << name;
    EXPECT_GT(c.coloured, 3000) << name;  // curves and markers
    EXPECT_GT(c.dark, 1000) << name;      // labels, ticks, frame
  }

  const json summary = json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("test"), "L44-H15-a40");
  EXPECT_EQ(summary.at("grains"), 3210);
  EXPECT_DOUBLE_EQ(summary.at("sample_mass_kg").get<double>(), 13.4);
  EXPECT_EQ(summary.at("/smoothing/method"_json_pointer), "gcv per curve");
  // the synthetic bumps: segment 1 peaks near 300 N/m about 0.31 s; settles near 150 N/m.
  const json& f1 = summary.at("/curves/F1"_json_pointer);
  EXPECT_EQ(f1.at("unit"), "N/m");
  EXPECT_NEAR(f1.at("peak").get<double>(), 300, 10);
  EXPECT_NEAR(f1.at("peak_time_s").get<double>(), 0.31, 0.01);
  EXPECT_NEAR(f1.at("residual").get<double>(), 150, 3);
  EXPECT_GT(f1.at("first_load_time_s").get<double>(), 0.20);
  EXPECT_LT(f1.at("first_load_time_s").get<double>(), 0.22);
  EXPECT_GT(f1.at("degrees_of_freedom").get<double>(), 2);
  EXPECT_EQ(summary.at("/curves/M/unit"_json_pointer), "N*m/m");
  // curves keep the file's order, the moment last.
  std::vector<std::string> order;
  for (const auto& [name, value] : summary.at("curves").items()) order.push_back(name);
  EXPECT_EQ(order, (std::vector<std::string>{"F1", "F2", "F3", "F4", "F5", "F6", "F_total", "M"}));
  // impulse of the raw total, rectangle rule.
  const io::CsvTable raw = io::read_csv(dir / "wall_forces.csv");
  const double impulse = interval_impulse(raw.column("t"), raw.column("F_total"));
  EXPECT_NEAR(summary.at("impulse_N_s_per_m").get<double>(), impulse, 1e-5 * impulse);
  // the flow state at the total's peak: 40 grains at 1.6 mm (g + 1/2), 90 % at the 36th.
  const json& flow = summary.at("flow_state");
  ASSERT_TRUE(flow.is_object());
  EXPECT_EQ(flow.at("grains"), 40);
  EXPECT_NEAR(flow.at("record_time_s").get<double>(),
              summary.at("/curves/F_total/peak_time_s"_json_pointer).get<double>(), 0.0025);
  EXPECT_NEAR(flow.at("height_at_quantile_m").get<double>(), 0.0568, 1e-9);
  EXPECT_NEAR(flow.at("thickness_m").get<double>(), 0.0568 + 0.0075, 1e-9);
  // within 7.5 mm of it: the 32nd to the 40th grain (4 either side), centred on it, so their
  // v = 1 + 40 z averages 1 + 40 * 0.0568.
  EXPECT_EQ(flow.at("velocity_grains"), 9);
  EXPECT_NEAR(flow.at("velocity_mps").get<double>(), 1 + 40 * 0.0568, 1e-5);
  EXPECT_NEAR(flow.at("froude").get<double>(),
              (1 + 40 * 0.0568) / std::sqrt(9.81 * 0.0643 * std::cos(40 * std::numbers::pi / 180)),
              1e-4);
  // the ratio skips the first row (at rest) and averages 0.04 + 0.02 sin(10 t) over the rest.
  EXPECT_EQ(summary.at("/energy/rows_used"_json_pointer), 1199);
  EXPECT_NEAR(summary.at("/energy/rotational_fraction_mean"_json_pointer).get<double>(), 0.04,
              0.005);

  // smoothed.csv: wall_forces.csv's header and rows.
  const io::CsvTable smoothed = io::read_csv(dir / "smoothed.csv");
  EXPECT_EQ(smoothed.names(), raw.names());
  EXPECT_EQ(smoothed.rows(), raw.rows());
  EXPECT_NEAR(*std::max_element(smoothed.column("F1").begin(), smoothed.column("F1").end()),
              f1.at("peak").get<double>(), 1e-3);

  // report.html: every number is summary.json's, and the headline numbers are all shown.
  const std::string html = read_text(dir / "report.html");
  const auto shown = expect_cells_match_summary(html, summary);
  EXPECT_GT(shown.size(), 100u);
  for (const auto& [name, c] : summary.at("curves").items())
    for (const char* field : {"peak", "peak_time_s", "first_load_time_s", "residual", "lambda_s3",
                              "degrees_of_freedom"})
      EXPECT_TRUE(contains(shown, "/curves/" + name + "/" + field)) << name << " " << field;
  for (const char* p : {"/impulse_N_s_per_m", "/flow_state/thickness_m", "/flow_state/velocity_mps",
                        "/flow_state/froude", "/energy/rotational_fraction_mean"})
    EXPECT_TRUE(contains(shown, p)) << p;
  // the paper's table: each paper value and each relative difference is shown.
  const json& rows = summary.at("/paper_comparison/rows"_json_pointer);
  EXPECT_TRUE(summary.at("/paper_comparison/in_paper"_json_pointer).get<bool>());
  EXPECT_EQ(summary.at("/paper_comparison/lag_reference"_json_pointer), "F_total");
  int paper_values = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string p = fmt::format("/paper_comparison/rows/{}", i);
    if (rows[i].at("model").is_number()) {
      ++paper_values;
      EXPECT_TRUE(contains(shown, p + "/model")) << p;
      EXPECT_TRUE(contains(shown, p + "/runs/0/vs_model/relative_pct") ||
                  rows[i].at("/runs/0/vs_model/relative_pct"_json_pointer).is_null())
          << p;
    }
    if (rows[i].at("runs").at(0).at("talus").is_number()) {
      EXPECT_TRUE(contains(shown, p + "/runs/0/talus")) << p;
    }
  }
  // the model gives 8 peaks (F1..F6, total, moment), 5 residuals (F3..F6, total), 5 lags from the
  // total (F3..F6, moment) and the flow thickness and velocity.
  EXPECT_EQ(paper_values, 20);
  // a relative difference, recomputed from the numbers shown: F1 peak against the model's 341.
  const json& f1_row = rows.at(0);
  EXPECT_EQ(f1_row.at("key"), "peak.F1");
  EXPECT_DOUBLE_EQ(f1_row.at("model").get<double>(), 341);
  EXPECT_NEAR(f1_row.at("/runs/0/vs_model/relative_pct"_json_pointer).get<double>(),
              (f1.at("peak").get<double>() - 341) / 341 * 100, 0.05);
  EXPECT_NE(html.find("paper model"), std::string::npos);
  EXPECT_NE(html.find("figures/segment_forces.png"), std::string::npos);
}

TEST_F(Report, TimeFlagsPastTheFlowAreRefusedNamingTheFlagAndTheFlow) {
  const fs::path dir = make_run(temp_root() / "flags" / "L44-H15-a40", SyntheticRun{});
  const double end = 1.2;  // the synthetic record's last time
  ReportOptions late;
  late.degrees_of_freedom = 40;
  late.flow_state_time_s = end + 0.5;
  try {
    write_report(dir, late);
    ADD_FAILURE() << "accepted";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--flow-time 1.7 s: past the end of the flow"),
              std::string::npos)
        << e.what();
  }
  ReportOptions long_window;
  long_window.degrees_of_freedom = 40;
  long_window.residual_window_s = end + 1;
  EXPECT_THROW(write_report(dir, long_window), io::InputError);
  long_window.residual_window_s = end / 2;  // within the flow: fine
  EXPECT_NO_THROW(write_report(dir, long_window));
}

TEST_F(Report, TestNotInThePaperAndNoFlowWindow) {
  SyntheticRun spec;
  spec.test = "L14-H5-a30";
  spec.flow_window = false;
  spec.segments = 4;
  const fs::path dir = make_run(temp_root() / "unknown" / "L14-H5-a30", spec);
  ReportOptions options;
  options.degrees_of_freedom = 40;
  options.residual_window_s = 0.3;
  write_report(dir, options);

  const json summary = json::parse(read_text(dir / "summary.json"));
  EXPECT_TRUE(summary.at("flow_state").is_null());
  EXPECT_EQ(summary.at("flow_state_note"), "no flow window record");
  EXPECT_FALSE(summary.at("/paper_comparison/in_paper"_json_pointer).get<bool>());
  EXPECT_EQ(summary.at("/smoothing/method"_json_pointer), "given degrees of freedom");
  for (const auto& [name, c] : summary.at("curves").items())
    EXPECT_NEAR(c.at("degrees_of_freedom").get<double>(), 40, 0.05) << name;
  EXPECT_EQ(summary.at("/curves/F1/residual_rows"_json_pointer), 300);
  EXPECT_FALSE(summary.at("curves").contains("F5"));

  const std::string html = read_text(dir / "report.html");
  EXPECT_NE(html.find("not reported in the paper"), std::string::npos);
  EXPECT_NE(html.find("no flow window record"), std::string::npos);
  EXPECT_EQ(html.find("paper model"), std::string::npos);  // talus columns alone
  const auto shown = expect_cells_match_summary(html, summary);
  EXPECT_TRUE(contains(shown, "/curves/F4/peak"));

  // the flow figure says there is no record: a png with text and no data.
  const PngCounts flow = png_counts(dir / "figures" / "flow_state.png");
  EXPECT_GT(flow.dark, 500);
  EXPECT_LT(flow.coloured, 100);
  EXPECT_GT(png_counts(dir / "figures" / "segment_forces.png").coloured, 3000);
}

TEST_F(Report, ScenarioReportKeysApplyUnlessAFlagIsGiven) {
  SyntheticRun spec;
  spec.flow_window = false;
  const fs::path dir = make_run(temp_root() / "scenario_keys" / "L44-H15-a40", spec);
  json run = json::parse(read_text(dir / "run.json"));
  run["scenario"]["report"] = {
      {"smoothing_lambda", nullptr}, {"smoothing_df", 40.0}, {"residual_window", 0.3}};
  write(dir / "run.json", run.dump(2));
  write_report(dir);
  json summary = json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("/smoothing/method"_json_pointer), "given degrees of freedom");
  EXPECT_NEAR(summary.at("/curves/F_total/degrees_of_freedom"_json_pointer).get<double>(), 40,
              0.05);
  EXPECT_EQ(summary.at("/curves/F1/residual_rows"_json_pointer), 300);

  ReportOptions flags;  // a flag wins over the scenario's keys
  flags.lambda_s3 = 1e-3;
  flags.residual_window_s = 0.2;
  write_report(dir, flags);
  summary = json::parse(read_text(dir / "summary.json"));
  EXPECT_EQ(summary.at("/smoothing/method"_json_pointer), "given lambda");
  EXPECT_DOUBLE_EQ(summary.at("/curves/F_total/lambda_s3"_json_pointer).get<double>(), 1e-3);
  EXPECT_EQ(summary.at("/curves/F1/residual_rows"_json_pointer), 200);
}

TEST_F(Report, CompareModeAddsTheSecondRun) {
  const fs::path clumps = make_run(temp_root() / "compare" / "clumps", {});
  SyntheticRun sphere_spec;
  sphere_spec.shape = "sphere";
  sphere_spec.scale = 1.2;
  const fs::path spheres = make_run(temp_root() / "compare" / "spheres", sphere_spec);
  write_report(spheres);  // B's own report, to compare with the block A gets
  ReportOptions options;
  options.compare_dir = spheres;
  write_report(clumps, options);

  const json summary = json::parse(read_text(clumps / "summary.json"));
  const json spheres_summary = json::parse(read_text(spheres / "summary.json"));
  ASSERT_TRUE(summary.contains("compare"));
  const json& b = summary.at("compare");
  EXPECT_EQ(b.at("label"), "spheres (sphere)");
  EXPECT_EQ(b.at("grain_shape"), "sphere");
  EXPECT_EQ(b.at("test"), "L44-H15-a40");
  // B's headline is what B's own report says.
  for (const char* curve : {"F1", "F6", "F_total", "M"})
    for (const char* field : {"peak", "peak_time_s", "residual"})
      EXPECT_EQ(b.at("curves").at(curve).at(field),
                spheres_summary.at("curves").at(curve).at(field))
          << curve << " " << field;
  EXPECT_EQ(b.at("/flow_state/thickness_m"_json_pointer),
            spheres_summary.at("/flow_state/thickness_m"_json_pointer));
  // forces 1.2 times larger, rotational share 1.2 times smaller.
  EXPECT_NEAR(b.at("/curves/F_total/peak"_json_pointer).get<double>() /
                  summary.at("/curves/F_total/peak"_json_pointer).get<double>(),
              1.2, 0.02);
  EXPECT_NEAR(b.at("energy_rotational_fraction_mean").get<double>() /
                  summary.at("/energy/rotational_fraction_mean"_json_pointer).get<double>(),
              1 / 1.2, 0.01);
  EXPECT_NEAR(b.at("impulse_N_s_per_m").get<double>(),
              1.2 * summary.at("impulse_N_s_per_m").get<double>(),
              1e-4 * b.at("impulse_N_s_per_m").get<double>());
  // the table gains B's columns.
  const json& rows = summary.at("/paper_comparison/rows"_json_pointer);
  EXPECT_EQ(summary.at("/paper_comparison/runs"_json_pointer).size(), 2u);
  for (const auto& row : rows) EXPECT_EQ(row.at("runs").size(), 2u) << row.at("key");
  EXPECT_EQ(rows.at(0).at("/runs/1/talus"_json_pointer), b.at("/curves/F1/peak"_json_pointer));

  const std::string html = read_text(clumps / "report.html");
  const auto shown = expect_cells_match_summary(html, summary);
  EXPECT_TRUE(contains(shown, "/compare/curves/F1/peak"));
  EXPECT_TRUE(contains(shown, "/paper_comparison/rows/0/runs/1/talus"));
  EXPECT_TRUE(contains(shown, "/paper_comparison/rows/0/runs/1/vs_model/relative_pct"));
  EXPECT_NE(html.find("talus: spheres (sphere)"), std::string::npos);
  EXPECT_NE(html.find("talus: clumps (dyad)"), std::string::npos);

  // the overlay: both runs' curves are in the plot data and drawn.
  const json plot = json::parse(read_text(clumps / "figures" / "plot_data.json"));
  ASSERT_EQ(plot.at("runs").size(), 2u);
  EXPECT_EQ(plot.at("/runs/1/label"_json_pointer), "spheres (sphere)");
  for (const char* name : figure_names)
    EXPECT_GT(png_counts(clumps / "figures" / name).coloured, 3000) << name;
}

TEST_F(Report, MissingPythonIsAClearErrorAfterTheSummary) {
  const fs::path dir = make_run(temp_root() / "no_python" / "L44-H15-a40", {});
  setenv("TALUS_PYTHON", "/nonexistent/bin/python3", 1);
  try {
    write_report(dir);
    FAIL() << "no error";
  } catch (const io::PythonError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("/nonexistent/bin/python3"), std::string::npos) << what;
    EXPECT_NE(what.find("set TALUS_PYTHON"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
  EXPECT_TRUE(fs::exists(dir / "smoothed.csv"));
  EXPECT_FALSE(fs::exists(dir / "report.html"));
}

TEST(ReportInput, MissingAndMalformedFilesNameThemselves) {
  const fs::path dir = make_run(temp_root() / "bad_input" / "run", {});
  fs::remove(dir / "run.json");
  try {
    write_report(dir);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("run.json"), std::string::npos) << e.what();
  }
  make_run(dir, {});
  write(dir / "wall_forces.csv", "t,F1,F_total,M\n0.001,1,1,1\n0.002,1,1\n");
  try {
    write_report(dir);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("wall_forces.csv:3:"), std::string::npos) << e.what();
  }
  make_run(dir, {});
  write(dir / "run.json", json{{"test", "L44-H15-a40"}, {"grains", 10}}.dump());
  try {
    write_report(dir);
    FAIL() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/sample_mass_kg"), std::string::npos) << e.what();
  }
  ReportOptions same;
  make_run(dir, {});
  same.compare_dir = dir;
  EXPECT_THROW(write_report(dir, same), std::invalid_argument);
  same.compare_dir = dir / "nonexistent";
  EXPECT_THROW(write_report(dir, same), io::InputError);
}

}  // namespace
}  // namespace talus::analysis
