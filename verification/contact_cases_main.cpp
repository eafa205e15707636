// writes the contact-level cases and talus' runs of them, for yade and the tables:
//   contact_cases --out build/verification/contact_cases.json
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

#include "contact_cases.h"

int main(int argc, char** argv) {
  using namespace talus::verification;
  CLI::App app{"talus' contact-level verification cases (docs/verification.md)"};
  std::string out = "build/verification/contact_cases.json";
  app.add_option("--out", out, "the json file to write");
  CLI11_PARSE(app, argc, argv);
  nlohmann::json cases = nlohmann::json::array();
  for (const CaseSpec& c : all_cases()) cases.push_back(case_record(c));
  std::ofstream(out) << nlohmann::json{{"cases", cases}}.dump(1) << "\n";
  std::cout << "contact_cases: " << cases.size() << " cases written to " << out << "\n";
  return 0;
}
