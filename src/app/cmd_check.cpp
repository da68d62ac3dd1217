// `oacbench check DIR --against FILE`: fails when a metric moved beyond its
// noise from a baseline, a scenario of it is missing, or nothing was compared.
#include <cstdio>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "app/subcommands.hpp"
#include "results/baseline.hpp"

namespace oac::app {

namespace {

struct CheckArgs {
  std::string dir, against;
  results::CheckRule rule;
};

int execute_check(const CheckArgs& a) {
  const nlohmann::json b = results::load_baseline(a.against);
  const results::CheckReport r = results::check_against(a.dir, b, a.rule);
  std::fputs(results::format_check_report(r).c_str(), stdout);
  return r.passed() ? 0 : 1;
}

}  // namespace

Subcommand add_check(CLI::App& app) {
  auto a = std::make_shared<CheckArgs>();
  auto* check = app.add_subcommand("check", "Fail (exit 1) when a metric moved beyond its noise from a baseline, a scenario of it "
                                             "is missing, or nothing was compared");
  check->add_option("dir", a->dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);
  check->add_option("--against", a->against, "baseline file (baseline save)")->required()->check(CLI::ExistingFile);
  check->add_option("--z", a->rule.z, "z of the interval (default 3.29, two-sided 99.9 %)")->check(CLI::PositiveNumber);
  check->add_flag("--allow-missing", a->rule.allow_missing_scenarios,
                  "scenarios of the baseline that are not in DIR are reported, not failures (checking part of a suite)");
  check->add_flag("--allow-nothing-compared", a->rule.allow_nothing_compared,
                  "pass even when no metric of the baseline was found in DIR");
  return {check, [a](const std::string&) { return execute_check(*a); }};
}

}  // namespace oac::app
