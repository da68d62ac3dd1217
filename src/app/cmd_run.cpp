// `oacbench run FILE --out DIR`: one scenario's trials, written to trials.jsonl
// and summary.json and appended to the results database.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "skills/trial_rendering.hpp"
#include "harness/runner.hpp"
#include "results/shards.hpp"

namespace oac::app {

namespace {

struct RunArgs {
  std::string file;
  harness::RunOptions opts;  // the options CLI11 fills in directly
  std::string out;
  skills::FrameRecording frames;      // --frames DIR, --every
  int trials = 0;
  long long seed = -1;
  std::string shard, db;
};

int execute_run(const RunArgs& a, const std::string& command_line) {
  Loaded l = load_checked(a.file);
  harness::RunOptions run_opts = a.opts;
  run_opts.out = a.out;
  if (!a.frames.dir.empty())
    run_opts.prepare_trial = [frames = a.frames](harness::TrialContext& ctx) { skills::record_frames(ctx, frames); };
  if (a.trials > 0) run_opts.trials = a.trials;
  if (a.seed >= 0) run_opts.seed = static_cast<std::uint64_t>(a.seed);
  run_opts.command_line = command_line;
  if (!a.shard.empty()) {
    const results::Shard shard = results::parse_shard(a.shard);
    run_opts.shard_index = shard.index;
    run_opts.shard_count = shard.count;
  }
  Recorder rec = open_recorder(a.db, a.out, "run", run_opts.command_line);
  harness::install_interrupt_handlers();
  const auto outcome = run_recorded(rec, l, run_opts, l.scenario.name);
  if (outcome.exit_code == 130) {
    std::fprintf(stderr, "interrupted: finished trials are in %s/trials.jsonl; --resume continues\n", a.out.c_str());
    return 130;
  }
  print_summary_line(outcome.summary);
  if (run_opts.shard_count > 1 && outcome.exit_code == 1 && outcome.summary.value("trials_errored", 0) == 0) {
    // A shard holds only some trials; its expectations are judged after merge.
    std::printf("    (shard %d/%d: expectations are judged on the merged run)\n", run_opts.shard_index, run_opts.shard_count);
    return 0;
  }
  return outcome.exit_code;
}

}  // namespace

Subcommand add_run(CLI::App& app) {
  auto a = std::make_shared<RunArgs>();
  auto* run = app.add_subcommand("run", "Run one scenario's trials and write trials.jsonl and summary.json");
  run->add_option("file", a->file, "scenario file")->required();
  run->add_option("--out", a->out, "output folder")->required();
  run->add_option("--trials", a->trials, "number of trials (default: the scenario's)")->check(CLI::Range(1, 10000000));
  run->add_option("--seed", a->seed, "run seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  run->add_option("--jobs,-j", a->opts.jobs, "worker threads (default: the core count)")->check(CLI::Range(0, 1024));
  run->add_option("--frames", a->frames.dir, "also record a stereo image sequence of every trial into this folder");
  run->add_option("--every", a->frames.every, "seconds of simulated time between recorded frames")->check(CLI::PositiveNumber);
  run->add_flag("--resume", a->opts.resume, "run only the trials missing from an interrupted run in --out");
  run->add_option("--shard", a->shard, "K/N: run only the trials i with i % N == K (0-based; merge puts the shards together)");
  run->add_option("--db", a->db, "results database to append to (default: OUT/results.sqlite)");
  return {run, [a](const std::string& command_line) { return execute_run(*a, command_line); }};
}

}  // namespace oac::app
