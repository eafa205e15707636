#include "analysis/report_html.h"

#include <gtest/gtest.h>

#include <cstddef>
#include <string>

namespace talus::analysis {
namespace {

using nlohmann::ordered_json;

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

// the least of a summary.json the page reads: one curve, no flow record, a test not in the
// paper; names with the characters html must escape.
ordered_json small_summary() {
  return ordered_json::parse(R"({
    "test": "L1<H2>a3",
    "label": "run \"a\" & b",
    "grains": 3210,
    "sample_mass_kg": 13.4,
    "d50_m": null,
    "smoothing": {"method": "gcv per curve"},
    "residual_window_s": 0.5,
    "first_load_fraction": 0.02,
    "curves": {"F1": {"unit": "N/m", "peak": 301.25, "peak_time_s": 0.3125,
                      "first_load_time_s": null, "residual": 150.5, "lambda_s3": 0.0001,
                      "degrees_of_freedom": 12.75}},
    "impulse_N_s_per_m": 42.5,
    "flow_state": null,
    "energy": {"rotational_fraction_mean": 0.0425},
    "paper_comparison": {"in_paper": false, "runs": ["run \"a\" & b"],
                         "notes": ["not reported in the paper"],
                         "rows": [{"key": "peak.F1", "label": "F1 peak", "unit": "N/m",
                                   "kind": "value", "model": null, "experiment": null,
                                   "runs": [{"talus": 301.25, "vs_model": null,
                                             "vs_experiment": null}]}]}
  })");
}

TEST(ReportHtml, EscapesTheFourCharactersOfMarkup) {
  EXPECT_EQ(escaped("<a href=\"x\">&</a>"), "&lt;a href=&quot;x&quot;&gt;&amp;&lt;/a&gt;");
  EXPECT_EQ(escaped("F_total, 0.5 s"), "F_total, 0.5 s");
  const std::string html = report_html(small_summary());
  EXPECT_NE(html.find("<title>talus report: L1&lt;H2&gt;a3</title>"), std::string::npos);
  EXPECT_EQ(html.find("L1<H2>"), std::string::npos);
  EXPECT_NE(html.find("<td>run &quot;a&quot; &amp; b</td>"), std::string::npos);
  EXPECT_NE(html.find("<th>talus: run &quot;a&quot; &amp; b</th>"), std::string::npos);
}

TEST(ReportHtml, EveryNumberCarriesItsPointer) {
  const std::string html = report_html(small_summary());
  EXPECT_EQ(count(html, "<span data-key=\"/grains\">3210</span>"), 1u);
  EXPECT_EQ(count(html, "<span data-key=\"/curves/F1/peak_time_s\">0.3125</span>"), 1u);
  EXPECT_EQ(count(html, "<span data-key=\"/curves/F1/lambda_s3\">0.0001</span>"), 1u);
  // in the metrics table and in the paper's: each time with its own pointer, never bare.
  EXPECT_EQ(count(html, "301.25"), 2u);
  EXPECT_EQ(count(html, "<span data-key=\"/curves/F1/peak\">301.25</span>"), 1u);
  EXPECT_EQ(count(html, "<span data-key=\"/paper_comparison/rows/0/runs/0/talus\">301.25</span>"),
            1u);
  // the residual window: in the run table and in the metrics' note.
  EXPECT_EQ(count(html, "<span data-key=\"/residual_window_s\">0.5</span>"), 2u);
  // a null is a dash, with no pointer: /d50_m and the first load.
  EXPECT_EQ(count(html, "data-key=\"/d50_m\""), 0u);
  EXPECT_EQ(count(html, "data-key=\"/curves/F1/first_load_time_s\""), 0u);
  EXPECT_EQ(count(html, "<span class=\"none\">&mdash;</span>"), 2u);
  // a test not in the paper: talus' columns alone.
  EXPECT_EQ(html.find("paper model"), std::string::npos);
  EXPECT_NE(html.find("<p>no flow window record</p>"), std::string::npos);
  EXPECT_EQ(html.find("barriers.png"), std::string::npos);
}

}  // namespace
}  // namespace talus::analysis
