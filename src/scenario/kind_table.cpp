#include "scenario/kind_table.h"

#include <memory>

#include "scenario/shared_keys.h"

namespace talus::scenario {
namespace {

// a list of pointers, so that a table handed out stays where it is when another is added.
std::vector<std::unique_ptr<KindTable>>& tables() {
  static std::vector<std::unique_ptr<KindTable>> added;
  return added;
}

const KindTable* find_table(std::string_view kind) {
  for (const auto& t : tables())
    if (t->kind == kind) return t.get();
  return nullptr;
}

KindTable build_shared_table() {
  std::vector<Key> keys = {kind_key("which scenario kind runs it", {})};
  for (auto block : {grain_keys, contact_keys, run_keys, report_keys})
    for (Key& k : block()) keys.push_back(std::move(k));
  std::vector<KeyRule> rules;
  for (auto block : {grain_rules, run_rules, report_rules})
    for (KeyRule& r : block()) rules.push_back(std::move(r));
  return {"", std::move(keys), std::move(rules)};
}

}  // namespace

void add_kind_table(KindTable table) {
  for (auto& t : tables())
    if (t->kind == table.kind) {
      *t = std::move(table);
      return;
    }
  tables().push_back(std::make_unique<KindTable>(std::move(table)));
}

const KindTable& kind_table(std::string_view kind) {
  if (const KindTable* t = find_table(kind)) return *t;
  if (const KindTable* t = find_table(default_kind)) return *t;
  return shared_table();
}

const KindTable& shared_table() {
  static const KindTable shared = build_shared_table();
  return shared;
}

}  // namespace talus::scenario
