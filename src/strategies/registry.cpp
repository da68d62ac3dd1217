#include "strategies/registry.hpp"

#include <stdexcept>

#include "strategies/builtin.hpp"

namespace oac::strategies {

void StrategyRegistry::add(StrategyEntry e) {
  if (find(e.name)) throw std::logic_error("strategy '" + e.name + "' registered twice");
  entries_.push_back(std::move(e));
}

const StrategyEntry* StrategyRegistry::find(const std::string& name) const {
  for (const auto& e : entries_)
    if (e.name == name) return &e;
  return nullptr;
}

std::vector<std::string> StrategyRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

const StrategyRegistry& builtin_strategies() {
  static const StrategyRegistry registry = [] {
    StrategyRegistry r;
    r.add(reflex_strategy_entry());
    r.add(random_strategy_entry());
    r.add(circle_brim_strategy_entry());
    r.add(box_faces_strategy_entry());
    r.add(oracle_strategy_entry());
    r.add(external_strategy_entry());
    r.add(grasps_file_strategy_entry());
    return r;
  }();
  return registry;
}

}  // namespace oac::strategies
