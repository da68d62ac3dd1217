#include "app/commands.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"
#include "sim/objects.hpp"

namespace oac::app {

namespace fs = std::filesystem;

namespace {

struct Loaded {
  harness::Scenario scenario;
  const harness::Experiment* experiment;
  harness::Params params;
};

// Loads and checks a scenario; `quick` gives the variant `suite --quick` runs.
// Both variants are always checked, so a bad quick_params fails validation too.
Loaded load_checked(const fs::path& file, bool quick = false) {
  harness::Scenario s = harness::load_scenario(file);
  harness::check_experiment_known(s, experiments::builtin_registry());
  const harness::Experiment* e = experiments::builtin_registry().find(s.experiment);
  harness::Params params = harness::validate_against(s, *e);
  harness::Scenario q = harness::quick_variant(s);
  harness::Params quick_params = harness::validate_against(q, *e);
  if (quick) return {std::move(q), e, std::move(quick_params)};
  return {std::move(s), e, std::move(params)};
}

void print_input_error(const harness::InputError& err) {
  std::fprintf(stderr, "%s:%d: %s: %s\n", err.file.c_str(), err.line, err.field.c_str(), err.reason.c_str());
}

std::vector<fs::path> shipped_scenarios() {
  std::vector<fs::path> files;
  const fs::path root = scenarios_dir();
  if (!fs::exists(root)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The folder name of a shipped scenario in a suite: its path under scenarios/.
std::string suite_name(const fs::path& file) {
  std::string rel = fs::relative(file, scenarios_dir()).replace_extension("").string();
  std::replace(rel.begin(), rel.end(), '/', '-');
  return rel;
}

std::string python_interpreter() {
  // Debian's python3 has matplotlib; a pyenv python3 first on PATH may not.
  return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

int run_report(const fs::path& dir) {
  const std::string cmd = python_interpreter() + " " + shell_quote((tools_dir() / "report.py").string()) + " " +
                          shell_quote(dir.string());
  const int rc = std::system(cmd.c_str());
  if (rc != 0) {
    std::fprintf(stderr, "report failed (%s)\n", cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : 2;
  }
  return 0;
}

void print_summary_line(const nlohmann::json& summary) {
  int failed = 0;
  for (const auto& x : summary["expect"]) failed += !x["pass"].get<bool>();
  std::printf("%-40s %-16s trials %3d ok %3d sim_error %2d  expectations %zu, failed %d\n",
              summary["scenario"].get<std::string>().c_str(), summary["experiment"].get<std::string>().c_str(),
              summary["trials"].get<int>(), summary["trials_ok"].get<int>(), summary["trials_sim_error"].get<int>(),
              summary["expect"].size(), failed);
  for (const auto& x : summary["expect"])
    if (!x["pass"].get<bool>())
      std::printf("    FAILED %s %s = %s (bound %s..%s)\n", x["metric"].get<std::string>().c_str(),
                  x["stat"].get<std::string>().c_str(), x["value"].dump().c_str(),
                  x.contains("min") ? x["min"].dump().c_str() : "-inf",
                  x.contains("max") ? x["max"].dump().c_str() : "inf");
}

std::string joined_command(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += (i ? " " : "") + std::string(argv[i]);
  return s;
}

}  // namespace

int main_entry(int argc, char** argv) {
  sim::install_mujoco_handlers();
  CLI::App app{"oacbench: the PACO-PLUS D4.1.2 experiments as scored, repeatable MuJoCo scenarios"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("oacbench ") + OACBENCH_VERSION + ", MuJoCo " + mj_versionString());

  auto* list = app.add_subcommand("list", "List the experiments, object types and shipped scenarios");

  std::vector<std::string> validate_files;
  auto* validate = app.add_subcommand("validate", "Check scenario files against the schema (exit 2 with FILE:LINE: field: reason)");
  validate->add_option("files", validate_files, "scenario files")->required()->check(CLI::ExistingFile);

  std::string run_file;
  harness::RunOptions run_opts;
  std::string run_out;
  std::string run_frames;
  int run_trials = 0;
  long long run_seed = -1;
  auto* run = app.add_subcommand("run", "Run one scenario's trials and write trials.jsonl and summary.json");
  run->add_option("file", run_file, "scenario file")->required();
  run->add_option("--out", run_out, "output folder")->required();
  run->add_option("--trials", run_trials, "number of trials (default: the scenario's)")->check(CLI::Range(1, 10000000));
  run->add_option("--seed", run_seed, "run seed (default: the scenario's)")->check(CLI::NonNegativeNumber);
  run->add_option("--jobs,-j", run_opts.jobs, "worker threads (default: the core count)")->check(CLI::Range(0, 1024));
  run->add_option("--frames", run_frames, "also record a stereo image sequence of every trial into this folder");
  run->add_option("--every", run_opts.frame_every, "seconds of simulated time between recorded frames")->check(CLI::PositiveNumber);
  run->add_flag("--resume", run_opts.resume, "run only the trials missing from an interrupted run in --out");

  bool suite_quick = false;
  std::string suite_out;
  int suite_jobs = 0;
  std::string suite_filter;
  auto* suite = app.add_subcommand("suite", "Run every shipped scenario, then write the report");
  suite->add_flag("--quick", suite_quick, "fewer trials per scenario (the test suite uses this)");
  suite->add_option("--out", suite_out, "output folder")->required();
  suite->add_option("--jobs,-j", suite_jobs, "worker threads per scenario")->check(CLI::Range(0, 1024));
  suite->add_option("--filter", suite_filter, "only scenarios whose name contains this text");

  std::string render_file, render_out;
  int render_frames = 50;
  double render_every = 0.1;
  auto* render_cmd = app.add_subcommand("render", "Render a scenario's first trial as a stereo PNG sequence with its calibration");
  render_cmd->add_option("file", render_file, "scenario file")->required();
  render_cmd->add_option("--out", render_out, "output folder")->required();
  render_cmd->add_option("--frames", render_frames, "number of frames")->check(CLI::Range(1, 100000));
  render_cmd->add_option("--every", render_every, "seconds of simulated time between frames")->check(CLI::PositiveNumber);

  std::string report_dir;
  auto* report = app.add_subcommand("report", "Write report.html (tables, plots, images) for a results folder");
  report->add_option("dir", report_dir, "results folder of run or suite")->required()->check(CLI::ExistingDirectory);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  try {
    if (list->parsed()) {
      std::printf("Experiments:\n");
      for (const auto& e : experiments::builtin_registry().all())
        std::printf("  %-18s %s\n", e.name.c_str(), e.description.c_str());
      std::printf("\nRobot bundles:\n");
      for (const auto& b : sim::robot_bundles()) std::printf("  %-18s %s\n", b.name.c_str(), b.description.c_str());
      std::printf("\nObject types:\n");
      for (const auto& t : sim::object_types()) std::printf("  %-18s %s\n", t.name.c_str(), t.description.c_str());
      std::printf("\nShipped scenarios (%s):\n", scenarios_dir().c_str());
      for (const auto& f : shipped_scenarios()) std::printf("  %s\n", fs::relative(f, scenarios_dir()).c_str());
      return 0;
    }
    if (validate->parsed()) {
      int rc = 0;
      for (const auto& f : validate_files) {
        try {
          load_checked(f);
          std::printf("%s: ok\n", f.c_str());
        } catch (const harness::InputError& err) {
          print_input_error(err);
          rc = 2;
        }
      }
      return rc;
    }
    if (run->parsed()) {
      Loaded l = load_checked(run_file);
      run_opts.out = run_out;
      run_opts.frames = run_frames;
      if (run_trials > 0) run_opts.trials = run_trials;
      if (run_seed >= 0) run_opts.seed = static_cast<std::uint64_t>(run_seed);
      run_opts.command_line = joined_command(argc, argv);
      harness::install_interrupt_handlers();
      const auto outcome = harness::run_scenario(l.scenario, *l.experiment, l.params, run_opts);
      if (outcome.exit_code == 130) {
        std::fprintf(stderr, "interrupted: finished trials are in %s/trials.jsonl; --resume continues\n", run_out.c_str());
        return 130;
      }
      print_summary_line(outcome.summary);
      return outcome.exit_code;
    }
    if (suite->parsed()) {
      std::vector<Loaded> scenarios;
      bool bad = false;
      for (const auto& f : shipped_scenarios()) {
        if (!suite_filter.empty() && suite_name(f).find(suite_filter) == std::string::npos) continue;
        try {
          scenarios.push_back(load_checked(f, suite_quick));
        } catch (const harness::InputError& err) {
          print_input_error(err);
          bad = true;
        }
      }
      if (bad) return 2;
      harness::install_interrupt_handlers();
      int rc = 0;
      for (auto& l : scenarios) {
        harness::RunOptions o;
        o.out = fs::path(suite_out) / suite_name(l.scenario.file);
        o.jobs = suite_jobs;
        o.command_line = joined_command(argc, argv);
        const auto outcome = harness::run_scenario(l.scenario, *l.experiment, l.params, o);
        if (outcome.exit_code == 130) return 130;
        print_summary_line(outcome.summary);
        rc = std::max(rc, outcome.exit_code);
      }
      const int report_rc = run_report(suite_out);
      return std::max(rc, report_rc == 0 ? 0 : 1);
    }
    if (render_cmd->parsed()) {
      Loaded l = load_checked(render_file);
      harness::RunOptions o;
      o.out = fs::path(render_out) / "run";
      o.trials = 1;
      o.jobs = 1;
      o.frames = render_out;
      o.frame_every = render_every;
      o.max_frames = render_frames;
      harness::install_interrupt_handlers();
      harness::run_scenario(l.scenario, *l.experiment, l.params, o);
      const fs::path frames = fs::path(render_out) / "trial0000";
      // The calibration of the rig as it stands in the cell.
      {
        sim::Workcell wc = sim::make_workcell(l.scenario.workcell, 0);
        sim::DataPtr d = sim::make_data(wc.model.get());
        mj_forward(wc.model.get(), d.get());
        render::StereoRenderer r(wc.model.get(), l.scenario.workcell.camera.name, l.scenario.workcell.camera.width,
                                 l.scenario.workcell.camera.height);
        render::save_calibration(r.calibration(d.get()), frames / "calibration.yaml");
      }
      if (std::system("command -v ffmpeg >/dev/null 2>&1") == 0) {
        const double fps = std::clamp(1.0 / render_every, 1.0, 60.0);
        for (const char* side : {"left", "right"}) {
          const std::string cmd = "ffmpeg -loglevel error -y -framerate " + std::to_string(fps) + " -i " +
                                  shell_quote((frames / (std::string("frame%05d_") + side + ".png")).string()) +
                                  " -pix_fmt yuv420p -vf 'scale=trunc(iw/2)*2:trunc(ih/2)*2' " +
                                  shell_quote((frames / (std::string(side) + ".mp4")).string());
          if (std::system(cmd.c_str()) != 0) std::fprintf(stderr, "ffmpeg failed for the %s sequence\n", side);
        }
      }
      std::printf("frames: %s\n", frames.c_str());
      return 0;
    }
    if (report->parsed()) return run_report(report_dir);
  } catch (const harness::InputError& err) {
    print_input_error(err);
    return 2;
  } catch (const sim::ModelError& err) {
    std::fprintf(stderr, "model error: %s\n", err.what());
    return 2;
  } catch (const std::exception& err) {
    std::fprintf(stderr, "error: %s\n", err.what());
    return 2;
  }
  return 0;
}

}  // namespace oac::app
