#include "harness/runner.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "core/paths.hpp"
#include "render/calibration.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"

namespace oac::harness {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::atomic<int> g_signals{0};

void on_signal(int) {
  // A second interrupt stops at once; finished trials are already on disk.
  if (g_signals.fetch_add(1) >= 1) _exit(130);
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Appends whole lines with one write() each, so a killed process leaves no half line.
class LineAppender {
 public:
  explicit LineAppender(const fs::path& path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot open " + path.string() + " for writing");
  }
  ~LineAppender() { if (fd_ >= 0) ::close(fd_); }
  LineAppender(const LineAppender&) = delete;
  LineAppender& operator=(const LineAppender&) = delete;
  void append(const std::string& line) {
    std::lock_guard lock(mutex_);
    const std::string text = line + "\n";
    std::size_t done = 0;
    while (done < text.size()) {
      const ssize_t n = ::write(fd_, text.data() + done, text.size() - done);
      if (n < 0) {
        if (errno == EINTR) continue;
        throw std::runtime_error("write to trials.jsonl failed");
      }
      done += static_cast<std::size_t>(n);
    }
  }
 private:
  int fd_ = -1;
  std::mutex mutex_;
};

// Complete trial records already in a trials.jsonl; truncates a half-written
// last line so appending continues cleanly.
std::vector<json> read_finished_trials(const fs::path& path, std::uint64_t run_seed, int trials) {
  std::vector<json> out;
  if (!fs::exists(path)) return out;
  std::string text = read_text_file(path);
  std::size_t keep = 0, pos = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // a half line from a killed run
    const std::string line = text.substr(pos, nl - pos);
    json record;
    try {
      record = json::parse(line);
    } catch (const json::exception&) {
      break;
    }
    const int index = record.value("trial", -1);
    const std::uint64_t seed = record.value("seed", std::uint64_t{0});
    if (index < 0 || index >= trials || seed != trial_seed(run_seed, static_cast<std::uint64_t>(index)))
      throw InputError(path.string(), static_cast<int>(out.size()) + 1, "trial",
                       "--resume: this trials.jsonl belongs to another run (different seed or trial count)");
    out.push_back(std::move(record));
    pos = nl + 1;
    keep = pos;
  }
  if (keep < text.size()) fs::resize_file(path, keep);
  return out;
}

json metric_stats(const std::vector<double>& v) {
  if (v.empty()) return json{{"n", 0}, {"mean", nullptr}, {"std", nullptr}, {"min", nullptr}, {"max", nullptr}};
  double sum = 0, lo = v.front(), hi = v.front();
  for (double x : v) {
    sum += x;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  const double sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return json{{"n", v.size()}, {"mean", mean}, {"std", sd}, {"min", lo}, {"max", hi}};
}

std::string format_eta(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.0f s", s);
  return buf;
}

}  // namespace

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool interrupted() { return g_signals.load() > 0; }

int effective_trials(const Scenario& s, const RunOptions& o) {
  if (o.trials) return *o.trials;
  if (o.quick) return s.quick_trials ? *s.quick_trials : std::min(s.trials, 2);
  return s.trials;
}

sim::StereoCameraSpec effective_camera(const Scenario& s, const Experiment& e) {
  if (!e.default_camera) return s.workcell.camera;
  // The experiment's rig, with each key the file gives taken from the file.
  sim::StereoCameraSpec camera = *e.default_camera;
  const sim::StereoCameraSpec& file = s.workcell.camera;
  const auto given = [&](const char* key) {
    return std::find(s.camera_keys.begin(), s.camera_keys.end(), key) != s.camera_keys.end();
  };
  if (given("model")) camera.name = file.name;
  if (given("lens")) camera.lens = file.lens;
  if (given("resolution")) {
    camera.width = file.width;
    camera.height = file.height;
  }
  if (given("baseline")) camera.baseline = file.baseline;
  if (given("position")) camera.position = file.position;
  if (given("look_at")) camera.look_at = file.look_at;
  if (given("znear")) camera.znear = file.znear;
  if (given("zfar")) camera.zfar = file.zfar;
  return camera;
}

sim::WorkcellSpec workcell_spec(const Scenario& s, const Experiment& e, const Params& params) {
  sim::WorkcellSpec spec = s.workcell;
  spec.camera = effective_camera(s, e);
  if (e.prepare_workcell) e.prepare_workcell(spec, params);
  return spec;
}

namespace {

// Trials that did not end ok: their metrics are missing from the summary, so
// the run did less than it was asked to.
std::optional<RunWarning> unfinished_trials_warning(const Experiment& e, const std::vector<json>& trials) {
  int unfinished = 0;
  std::string first;
  for (const auto& t : trials) {
    const std::string status = t.value("status", "");
    if (status == "ok") continue;
    if (unfinished++ == 0)
      first = "trial " + std::to_string(t.value("trial", -1)) + ": " + status +
              (t.contains("message") ? ": " + t["message"].get<std::string>() : std::string());
  }
  if (unfinished == 0) return std::nullopt;
  RunWarning w{std::to_string(unfinished) + " of " + std::to_string(trials.size()) + " trials did not end ok (" + first + ")",
               {}};
  // With no trial left, every expectation fails for this reason.
  if (unfinished == static_cast<int>(trials.size()))
    for (const auto& m : e.metrics) w.metrics.push_back(m.name);
  return w;
}

}  // namespace

namespace {

// The rig as summary.json records it, so a reader sees which camera a run had.
json camera_json(const sim::StereoCameraSpec& c) {
  return json{{"model", c.name},          {"lens", c.lens},         {"resolution", {c.width, c.height}},
              {"baseline_m", c.baseline}, {"position_m", c.position}, {"look_at_m", c.look_at},
              {"znear_m", c.znear},       {"zfar_m", c.zfar}};
}

}  // namespace

json summarise(const Scenario& s, const Experiment& e, const Params& params, std::uint64_t seed,
               const std::vector<json>& trials, double wall_seconds) {
  std::map<std::string, std::vector<double>> values;
  int ok = 0, sim_errors = 0, errors = 0;
  double sim_seconds = 0;
  json images = json::array();
  for (const auto& t : trials) {
    const std::string status = t.value("status", "");
    sim_seconds += t.value("sim_seconds", 0.0);
    if (t.contains("images"))
      for (const auto& img : t["images"]) images.push_back(img);
    if (status == "sim_error") ++sim_errors;
    if (status != "ok") {
      if (status != "sim_error") ++errors;
      continue;
    }
    ++ok;
    for (const auto& [name, v] : t["metrics"].items())
      if (v.is_number()) values[name].push_back(v.get<double>());
  }
  for (const auto& m : e.metrics) values.try_emplace(m.name);
  json metrics = json::object();
  for (const auto& [name, v] : values) metrics[name] = metric_stats(v);

  RunDiagnosis diagnosis = e.diagnose ? e.diagnose(trials) : RunDiagnosis{};
  if (auto w = unfinished_trials_warning(e, trials)) diagnosis.warnings.insert(diagnosis.warnings.begin(), std::move(*w));
  json warnings = json::array();
  for (const auto& w : diagnosis.warnings) warnings.push_back(w.text);
  // The scenario file's own warnings (e.g. objects overlapping at their start
  // poses), printed when it was loaded, kept here for the report.
  json input_warnings = json::array();
  for (const auto& w : s.warnings) input_warnings.push_back(w.text());

  json expect = json::array();
  bool all_pass = true;
  for (const auto& x : s.expect) {
    json row{{"metric", x.metric}, {"stat", x.stat}};
    if (x.min) row["min"] = *x.min;
    if (x.max) row["max"] = *x.max;
    const json& stats = metrics[x.metric];
    bool pass = false;
    if (stats.contains(x.stat) && stats[x.stat].is_number()) {
      const double value = stats[x.stat].get<double>();
      row["value"] = value;
      pass = std::isfinite(value) && (!x.min || value >= *x.min) && (!x.max || value <= *x.max);
    } else {
      row["value"] = nullptr;
    }
    row["pass"] = pass;
    // A failed expectation names the cause when a warning explains its metric.
    std::string cause;
    for (const auto& w : diagnosis.warnings)
      if (!pass && std::find(w.metrics.begin(), w.metrics.end(), x.metric) != w.metrics.end())
        cause += (cause.empty() ? "" : "; ") + w.text;
    if (!cause.empty()) row["cause"] = cause;
    all_pass = all_pass && pass;
    expect.push_back(row);
  }
  char mujoco_version[16];
  std::snprintf(mujoco_version, sizeof mujoco_version, "%s", mj_versionString());
  return json{{"scenario", s.name},
              {"scenario_file", s.file.string()},
              {"experiment", e.name},
              {"description", s.description},
              {"seed", seed},
              {"trials", trials.size()},
              {"trials_ok", ok},
              {"trials_sim_error", sim_errors},
              {"trials_error", errors},
              {"params", params.to_json()},
              {"camera", camera_json(effective_camera(s, e))},
              {"metrics", metrics},
              {"expect", expect},
              {"all_expectations_pass", all_pass},
              {"totals", diagnosis.totals},
              {"warnings", warnings},
              {"input_warnings", input_warnings},
              {"images", images},
              {"timing",
               {{"wall_seconds", wall_seconds},
                {"sim_seconds", sim_seconds},
                {"realtime_factor", wall_seconds > 0 ? sim_seconds / wall_seconds : 0.0}}},
              {"versions", {{"oacbench", OACBENCH_VERSION}, {"mujoco", mujoco_version}}}};
}

RunOutcome run_scenario(const Scenario& s, const Experiment& e, const Params& params, const RunOptions& o) {
  if (o.shard_count < 1 || o.shard_index < 0 || o.shard_index >= o.shard_count)
    throw InputError(s.file.string(), 0, "--shard", "K/N needs 0 <= K < N");
  const auto t0 = std::chrono::steady_clock::now();
  const int n = effective_trials(s, o);
  const std::uint64_t seed = o.seed.value_or(s.seed);
  fs::create_directories(o.out);
  const fs::path trials_path = o.out / "trials.jsonl";

  std::vector<json> finished;
  if (o.resume) {
    finished = read_finished_trials(trials_path, seed, n);
  } else {
    fs::remove(trials_path);
  }
  fs::remove(o.out / "summary.json");
  std::set<int> done;
  for (const auto& t : finished) done.insert(t["trial"].get<int>());

  const sim::WorkcellSpec spec = workcell_spec(s, e, params);
  const sim::Workcell workcell = sim::make_workcell(spec, stream_seed(seed, label_hash("model")));
  write_file_atomic(o.out / "workcell.xml", workcell.xml);

  std::vector<int> pending;
  for (int i = o.shard_index; i < n; i += o.shard_count)
    if (!done.count(i)) pending.push_back(i);

  LineAppender appender(trials_path);
  std::atomic<std::size_t> next{0};
  std::atomic<int> completed{0};
  std::mutex progress_mutex;
  std::mutex on_trial_mutex;
  const bool show_progress = o.progress && ::isatty(STDERR_FILENO);
  const int jobs = std::max(1, std::min<int>(o.jobs > 0 ? o.jobs : static_cast<int>(std::thread::hardware_concurrency()),
                                             static_cast<int>(pending.size())));
  std::exception_ptr fatal;
  std::mutex fatal_mutex;

  auto worker = [&] {
    // One mjData per worker, reset before each trial: identical initial state,
    // without reallocating MuJoCo's constraint arena every trial.
    sim::DataPtr data = sim::make_data(workcell.model.get());
    std::unique_ptr<render::StereoRenderer> renderer;
    const auto& cam = workcell.spec.camera;
    auto get_renderer = [&]() -> render::StereoRenderer& {
      if (!renderer) renderer = std::make_unique<render::StereoRenderer>(workcell.model.get(), cam.name, cam.width, cam.height);
      return *renderer;
    };
    try {
      for (;;) {
        if (interrupted()) return;
        const std::size_t k = next.fetch_add(1);
        if (k >= pending.size()) return;
        const int index = pending[k];
        const auto trial_start = std::chrono::steady_clock::now();
        const std::uint64_t tseed = trial_seed(seed, static_cast<std::uint64_t>(index));
        Rng rng(tseed);
        mj_resetData(workcell.model.get(), data.get());
        TrialContext ctx{s, params, workcell, data.get(), index, tseed, rng, get_renderer, {}, o.out, {}};
        constexpr int kTrialsWithImages = 3;
        if (s.save_images && index < kTrialsWithImages) ctx.image_dir = o.out / "images";
        if (!o.frames.empty()) {
          char name[32];
          std::snprintf(name, sizeof name, "trial%04d", index);
          ctx.frames.dir = o.frames / name;
          ctx.frames.every = o.frame_every;
          ctx.frames.max_frames = o.max_frames;
          ctx.frames.depth = o.frame_depth;
          fs::create_directories(ctx.frames.dir);
        }
        if (!ctx.image_dir.empty()) fs::create_directories(ctx.image_dir);
        TrialResult result;
        try {
          result = e.run_trial(ctx);
        } catch (const sim::SimDivergence& err) {
          result = TrialResult{};
          result.status = "sim_error";
          result.message = err.what();
        } catch (const std::exception& err) {
          // A trial that fails for another reason is recorded; the run goes on.
          result = TrialResult{};
          result.status = "error";
          result.message = err.what();
        }
        // Full contact or constraint buffers drop contacts silently: say so.
        for (const auto& [warning, text] : {std::pair{mjWARN_CONTACTFULL, "contact list full"},
                                            std::pair{mjWARN_CNSTRFULL, "constraint buffer full"}}) {
          if (data->warning[warning].number > 0)
            result.events.push_back({{"type", "mujoco_warning"}, {"warning", text}, {"count", data->warning[warning].number}});
        }
        json record{{"trial", index}, {"seed", tseed}, {"status", result.status}, {"metrics", result.metrics},
                    {"details", result.details}, {"events", result.events}, {"images", result.images},
                    {"sim_seconds", data->time}, {"wall_seconds", seconds_since(trial_start)}};
        if (!result.message.empty()) record["message"] = result.message;
        appender.append(record.dump());
        if (o.on_trial) {
          std::lock_guard lock(on_trial_mutex);
          o.on_trial(record);
        }
        const int c = completed.fetch_add(1) + 1;
        if (show_progress) {
          std::lock_guard lock(progress_mutex);
          const double elapsed = seconds_since(t0);
          const double rate = c / std::max(elapsed, 1e-9);
          const double eta = (static_cast<double>(pending.size()) - c) / std::max(rate, 1e-9);
          std::fprintf(stderr, "\r%s: %d/%zu trials, %.2f trials/s, ETA %s   ", s.name.c_str(),
                       c + static_cast<int>(finished.size()), static_cast<std::size_t>(n), rate, format_eta(eta).c_str());
          std::fflush(stderr);
        }
      }
    } catch (...) {
      std::lock_guard lock(fatal_mutex);
      if (!fatal) fatal = std::current_exception();
    }
  };

  // Mesa's llvmpipe renders on every core by default; with several workers
  // those render threads fight the other workers' physics, so each worker
  // renders on its own thread (docs/performance.md). Set before any context.
  if (jobs > 1) ::setenv("LP_NUM_THREADS", "0", 0);
  std::vector<std::thread> threads;
  for (int j = 1; j < jobs; ++j) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (show_progress) std::fprintf(stderr, "\n");
  if (fatal) std::rethrow_exception(fatal);

  RunOutcome outcome;
  outcome.trials_run = completed.load();
  if (interrupted()) {
    outcome.exit_code = 130;
    return outcome;
  }
  // Put the records in trial order so the file does not depend on scheduling.
  std::vector<json> all = read_finished_trials(trials_path, seed, n);
  std::sort(all.begin(), all.end(), [](const json& a, const json& b) { return a["trial"].get<int>() < b["trial"].get<int>(); });
  std::string text;
  for (const auto& t : all) text += t.dump() + "\n";
  write_file_atomic(trials_path, text);

  outcome.summary = summarise(s, e, params, seed, all, seconds_since(t0));
  if (!o.command_line.empty()) outcome.summary["command"] = o.command_line;
  if (o.shard_count > 1)
    outcome.summary["shard"] = {{"index", o.shard_index}, {"count", o.shard_count}, {"trials_total", n}};
  write_file_atomic(o.out / "summary.json", outcome.summary.dump(2) + "\n");
  outcome.exit_code = outcome.summary["all_expectations_pass"].get<bool>() ? 0 : 1;
  return outcome;
}

}  // namespace oac::harness
