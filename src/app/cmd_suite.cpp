// `oacbench suite --out DIR [--quick]`: every shipped scenario (or those
// --filter names), several at once when asked, then the report.
#include <algorithm>
#include <cstddef>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct SuiteArgs {
  bool quick = false;
  std::string out;
  int jobs = 0, scenarios_at_once = 1;
  std::string filter;
  std::string db;
};

int execute_suite(const SuiteArgs& a, const std::string& command_line) {
  std::vector<Loaded> scenarios;
  bool bad = false;
  for (const auto& f : shipped_scenarios()) {
    if (!a.filter.empty() && suite_name(f).find(a.filter) == std::string::npos) continue;
    try {
      scenarios.push_back(load_checked(f, a.quick));
    } catch (const harness::InputError& err) {
      print_input_error(err);
      bad = true;
    }
  }
  if (bad) return 2;
  Recorder rec = open_recorder(a.db, a.out, "suite", command_line);
  harness::install_interrupt_handlers();
  // Most quick scenarios are one trial, so one at a time leaves cores idle;
  // each scenario's numbers depend only on its own seed and trials.
  int rc = 0;
  bool interrupted = false;
  std::exception_ptr failure;
  std::mutex progress;
  std::size_t next = 0;
  auto worker = [&] {
    for (;;) {
      std::size_t k = 0;
      {
        const std::lock_guard lock(progress);
        if (next >= scenarios.size() || interrupted || failure) return;
        k = next++;
      }
      const Loaded& l = scenarios[k];
      harness::RunOptions o;
      o.out = fs::path(a.out) / suite_name(l.scenario.file);
      o.jobs = a.jobs;
      o.command_line = command_line;
      try {
        const auto outcome = run_recorded(rec, l, o, suite_name(l.scenario.file));
        const std::lock_guard lock(progress);
        if (outcome.exit_code == 130) {
          interrupted = true;
          return;
        }
        print_summary_line(outcome.summary);
        std::fflush(stdout);
        rc = std::max(rc, outcome.exit_code);
      } catch (...) {
        const std::lock_guard lock(progress);
        if (!failure) failure = std::current_exception();
        return;
      }
    }
  };
  const std::size_t workers = std::min<std::size_t>(static_cast<std::size_t>(a.scenarios_at_once), scenarios.size());
  if (workers <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  if (interrupted) return 130;
  // The quick suite is the tests' run: its report draws the source figures
  // (their code runs on real results) but not one plot per metric, which
  // took about 8 of its 18 minutes; the full suite draws everything.
  const int report_rc = run_report(a.out, a.quick ? "--source-figures-only" : "");
  return std::max(rc, report_rc == 0 ? 0 : 1);
}

}  // namespace

Subcommand add_suite(CLI::App& app) {
  auto a = std::make_shared<SuiteArgs>();
  auto* suite = app.add_subcommand("suite", "Run every shipped scenario, then write the report");
  suite->add_flag("--quick", a->quick, "fewer trials per scenario (the test suite uses this)");
  suite->add_option("--out", a->out, "output folder")->required();
  suite->add_option("--jobs,-j", a->jobs, "worker threads per scenario")->check(CLI::Range(0, 1024));
  suite->add_option("--scenarios-at-once", a->scenarios_at_once,
                    "scenarios run at the same time, each with --jobs threads (default 1; results do not depend on it)")
      ->check(CLI::Range(1, 64));
  suite->add_option("--filter", a->filter, "only scenarios whose name contains this text");
  suite->add_option("--db", a->db, "results database to append to (default: OUT/results.sqlite)");
  return {suite, [a](const std::string& command_line) { return execute_suite(*a, command_line); }};
}

}  // namespace oac::app
