#include "campaign/ensemble_compare.h"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "io/csv_table.h"

namespace talus::campaign {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// a metric's values as the cases gave them; null (a metric a run could not give) is NaN and
// describe() leaves it out.
Statistics statistics_of(const json& metric) {
  std::vector<double> values;
  for (const json& v : metric.at("values"))
    values.push_back(v.is_number() ? v.get<double>() : std::numeric_limits<double>::quiet_NaN());
  return describe(values);
}

void compare_points(const json& a, const json& b, const std::string& label,
                    EnsembleComparison& out) {
  const json& ma = a.at("metrics");
  const json& mb = b.at("metrics");
  for (const auto& [metric, sa] : ma.items()) {
    if (!mb.contains(metric)) {
      out.only_in_a.push_back(label + ": " + metric);
      continue;
    }
    MetricDifference row;
    row.point = label;
    row.metric = metric;
    row.unit = sa.value("unit", "");
    row.a = statistics_of(sa);
    row.b = statistics_of(mb.at(metric));
    row.d = welch(row.a, row.b);
    out.rows.push_back(std::move(row));
  }
  for (const auto& [metric, sb] : mb.items())
    if (!ma.contains(metric)) out.only_in_b.push_back(label + ": " + metric);
}

std::string number(double x) {
  return std::isnan(x) ? "–" : fmt::format("{:.4g}", x);
}

}  // namespace

bool cannot_tell(const Difference& d) {
  return std::isnan(d.low) || std::isnan(d.high);
}

bool holds_zero(const Difference& d) {
  return !cannot_tell(d) && d.low <= 0 && d.high >= 0;
}

std::size_t EnsembleComparison::differing() const {
  std::size_t n = 0;
  for (const MetricDifference& r : rows) n += !cannot_tell(r.d) && !holds_zero(r.d);
  return n;
}

EnsembleComparison compare_ensembles(const json& a, const json& b) {
  const json& pa = a.at("points");
  const json& pb = b.at("points");
  EnsembleComparison out;
  if (pa.size() == 1 && pb.size() == 1) {
    compare_points(pa[0], pb[0], pa[0].value("label", ""), out);
    return out;
  }
  for (const json& p : pa) {
    const std::string label = p.value("label", "");
    const json* match = nullptr;
    for (const json& q : pb)
      if (q.value("label", "") == label) match = &q;
    if (match)
      compare_points(p, *match, label, out);
    else
      out.only_in_a.push_back(label);
  }
  for (const json& q : pb) {
    const std::string label = q.value("label", "");
    bool found = false;
    for (const json& p : pa) found = found || p.value("label", "") == label;
    if (!found) out.only_in_b.push_back(label);
  }
  return out;
}

EnsembleComparison compare_ensemble_folders(const fs::path& a, const fs::path& b) {
  const auto read = [](const fs::path& dir) {
    const fs::path file = dir / "ensemble.json";
    std::ifstream in(file);
    if (!in)
      throw io::InputError(fmt::format(
          "{}: not there (is {} an ensemble's or a sweep's folder, and are its tables written?)",
          file.string(), dir.string()));
    json j;
    try {
      j = json::parse(in);
    } catch (const json::exception& e) {
      throw io::InputError(fmt::format("{}: unreadable: {}", file.string(), e.what()));
    }
    if (!j.is_object() || !j.contains("points") || !j["points"].is_array())
      throw io::InputError(
          fmt::format("{}: no \"points\": not an ensemble's tables", file.string()));
    return j;
  };
  const json ja = read(a), jb = read(b);
  try {
    return compare_ensembles(ja, jb);
  } catch (const json::exception& e) {
    throw io::InputError(fmt::format("{} against {}: an ensemble.json of another shape ({})",
                                     a.string(), b.string(), e.what()));
  }
}

std::string comparison_table(const EnsembleComparison& c, const std::string& name_a,
                             const std::string& name_b) {
  std::string t = fmt::format(
      "| point | metric | unit | {} (n) | {} (n) | difference | welch 95 % | |\n"
      "|---|---|---|---:|---:|---:|---|---|\n",
      name_a, name_b);
  for (const MetricDifference& r : c.rows) {
    const std::string verdict = cannot_tell(r.d) ? "n < 2" : holds_zero(r.d) ? "" : "**differs**";
    t += fmt::format("| {} | {} | {} | {} ({}) | {} ({}) | {} | {} to {} | {} |\n", r.point,
                     r.metric, r.unit, number(r.a.mean), r.a.n, number(r.b.mean), r.b.n,
                     number(r.d.difference), number(r.d.low), number(r.d.high), verdict);
  }
  for (const std::string& s : c.only_in_a) t += fmt::format("\nonly in {}: {}", name_a, s);
  for (const std::string& s : c.only_in_b) t += fmt::format("\nonly in {}: {}", name_b, s);
  if (!c.only_in_a.empty() || !c.only_in_b.empty()) t += "\n";
  t += fmt::format("\n{} of {} metrics differ (the interval of the difference excludes 0)\n",
                   c.differing(), c.rows.size());
  return t;
}

}  // namespace talus::campaign
