#pragma once
// report.html: the figures and tables of a summary.json; every number in it carries data-key,
// the json pointer of the same number in summary.json, and reads back as that number.
#include <nlohmann/json.hpp>
#include <string>

namespace talus::analysis {

// text for html: & < > " as their entities.
std::string escaped(const std::string& text);

// the page of summary_json's summary; the figures linked from figures/.
std::string report_html(const nlohmann::ordered_json& summary);

}  // namespace talus::analysis
