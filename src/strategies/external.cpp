#include "strategies/external.hpp"

#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdlib>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <exception>
#include <stdexcept>
#include <thread>

#include "core/text.hpp"
#include "render/image_io.hpp"
#include "strategies/builtin.hpp"
#include "strategies/grasp_json.hpp"

namespace oac::strategies {

using nlohmann::json;

namespace {

// How long the process may take to exit after its stdin closes at the end,
// and to show its exit status after it closed its stdout.
constexpr auto kExitGrace = std::chrono::seconds(1);

ChildProcess::Clock::time_point after(double seconds) {
  return ChildProcess::Clock::now() +
         std::chrono::duration_cast<ChildProcess::Clock::duration>(std::chrono::duration<double>(seconds));
}

json vec3(const Eigen::Vector3d& v) { return json::array({v[0], v[1], v[2]}); }

json rows(const Eigen::Matrix3d& R) {
  json out = json::array();
  for (int r = 0; r < 3; ++r) out.push_back(json::array({R(r, 0), R(r, 1), R(r, 2)}));
  return out;
}

json pose(const Eigen::Isometry3d& T) { return {{"position", vec3(T.translation())}, {"rotation", rows(T.linear())}}; }

json attempt_json(const AttemptFeedback& f) {
  return {{"attempt", f.attempt},
          {"cycle", f.cycle},
          {"rank", f.rank},
          {"label", f.label},
          {"outcome", f.outcome},
          {"tcp", pose(f.tcp)},
          {"finger_distance", f.finger_distance},
          {"finger_distance_home", f.finger_distance_home},
          {"ft_peak_force", f.ft_peak_force},
          {"ft_peak_torque", f.ft_peak_torque}};
}

// The cloud as a binary little-endian PLY: x y z float (m, base frame),
// red green blue uchar, which numpy reads with one np.fromfile past the header.
void save_cloud_ply(const ColouredCloud& cloud, const std::filesystem::path& file) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << cloud.points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  static_assert(std::endian::native == std::endian::little, "the PLY is written as the machine's floats");
  std::vector<char> body(cloud.points.size() * 15);
  char* p = body.data();
  for (std::size_t k = 0; k < cloud.points.size(); ++k) {
    for (int c = 0; c < 3; ++c) {
      const float v = static_cast<float>(cloud.points[k][c]);
      std::memcpy(p, &v, 4);
      p += 4;
    }
    const auto& bgr = k < cloud.colours.size() ? cloud.colours[k] : std::array<unsigned char, 3>{0, 0, 0};
    *p++ = static_cast<char>(bgr[2]);
    *p++ = static_cast<char>(bgr[1]);
    *p++ = static_cast<char>(bgr[0]);
  }
  out.write(body.data(), static_cast<std::streamsize>(body.size()));
  if (!out) throw std::runtime_error("cannot write " + file.string());
}

// The first NaN or Infinity outside a string of `line`, which Python's json
// writes by default and JSON has not: it deserves its own message.
std::string non_json_number(const std::string& line) {
  bool in_string = false;
  for (std::size_t k = 0; k < line.size(); ++k) {
    const char c = line[k];
    if (in_string) {
      if (c == '\\') ++k;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    else if (line.compare(k, 3, "NaN") == 0) return "NaN";
    else if (line.compare(k, 8, "Infinity") == 0) return k > 0 && line[k - 1] == '-' ? "-Infinity" : "Infinity";
  }
  return "";
}

std::string first_chars(const std::string& line, std::size_t n = 80) {
  return line.size() <= n ? line : line.substr(0, n) + "...";
}

// One grasp of a propose message, every problem naming the grasp and the
// field ("grasp 3 has no 'position'", "grasp 0's 'rotation' is not three rows
// of three numbers").
ProposedGrasp read_answer_grasp(const json& g, std::size_t index) {
  const std::string name = "grasp " + std::to_string(index);
  try {
    return read_grasp_json(g);
  } catch (const GraspJsonError& e) {
    switch (e.kind) {
      case GraspJsonError::Kind::not_object: throw std::invalid_argument(name + " is not a JSON object");
      case GraspJsonError::Kind::unknown_key: throw std::invalid_argument(name + " has an unknown field '" + e.field + "'");
      case GraspJsonError::Kind::missing: throw std::invalid_argument(name + " has no '" + e.field + "'");
      case GraspJsonError::Kind::malformed: break;
    }
    throw std::invalid_argument(name + "'s '" + e.field + "' " + e.reason);
  }
}

std::vector<Eigen::Vector3d> points_of(const json& v, const std::string& what) {
  if (!v.is_array()) throw std::invalid_argument("'" + what + "' is not a list of [x, y, z]");
  std::vector<Eigen::Vector3d> out;
  out.reserve(v.size());
  for (const auto& p : v) {
    if (!p.is_array() || p.size() != 3 || !p[0].is_number() || !p[1].is_number() || !p[2].is_number())
      throw std::invalid_argument("'" + what + "' has an entry that is not three numbers [x, y, z]");
    out.emplace_back(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  }
  return out;
}

}  // namespace

ExternalStrategy::ExternalStrategy(ExternalStrategyParams p, std::vector<std::string> command,
                                   std::filesystem::path working_dir, std::filesystem::path run_dir, int worker)
    // Absolute: the process runs elsewhere (its working directory), and the
    // protocol gives it absolute paths.
    : p_(std::move(p)), command_(std::move(command)), working_dir_(std::filesystem::absolute(working_dir)),
      io_dir_(std::filesystem::absolute(run_dir / "strategy_io" / ("worker" + std::to_string(worker)))),
      stderr_log_(std::filesystem::absolute(run_dir / "strategy_stderr" / ("worker" + std::to_string(worker) + ".log"))) {
  if (command_.empty()) throw std::invalid_argument("an external strategy needs a command");
}

ExternalStrategy::~ExternalStrategy() { stop_process(); }

StrategyInfo ExternalStrategy::info() const {
  StrategyInfo i;
  i.name = hello_name_.empty() ? "external" : "external:" + hello_name_;
  i.version = hello_version_;
  i.needs.images = true;
  i.needs.cloud = p_.cloud;
  i.needs.oracle = p_.observation == ExternalObservation::oracle;
  i.picture_kind = "external";
  return i;
}

pid_t ExternalStrategy::process_id() const { return process_ && process_->running() ? process_->pid() : -1; }

std::string ExternalStrategy::who() const {
  if (!hello_name_.empty()) return "external strategy '" + hello_name_ + "'";
  return "external strategy `" + join(command_, " ") + "`";
}

void ExternalStrategy::fail(const std::string& what) {
  const std::string message = who() + " " + what;
  if (process_) process_->kill_and_reap();
  process_.reset();
  trial_open_ = false;
  throw StrategyError(message);
}

std::string ExternalStrategy::gone(const std::string& context) {
  const std::string exit = process_->wait_exit(ChildProcess::Clock::now() + kExitGrace);
  std::string out = (exit.empty() ? "closed its stdout" : exit) + " " + context;
  // The last line this process wrote to its stderr: a traceback's last line
  // says what went wrong (ModuleNotFoundError: No module named 'cv2').
  if (const std::string last = last_stderr_line(); !last.empty()) out += "; its stderr ends: " + last;
  // Not the log's own name: it has the worker's index, which depends on --jobs.
  return out + " (the run's strategy_stderr/ has it all)";
}

std::string ExternalStrategy::last_stderr_line() const {
  std::ifstream in(stderr_log_, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff end = in.tellg();
  // At most the last 4 kB of what this process wrote.
  const std::streamoff from = std::max<std::streamoff>(stderr_start_, end - 4096);
  if (end <= from) return "";
  std::string tail(static_cast<std::size_t>(end - from), '\0');
  in.seekg(from);
  in.read(tail.data(), static_cast<std::streamsize>(tail.size()));
  while (!tail.empty() && (tail.back() == '\n' || tail.back() == '\r' || tail.back() == ' ')) tail.pop_back();
  const std::size_t newline = tail.rfind('\n');
  return first_chars(newline == std::string::npos ? tail : tail.substr(newline + 1), 200);
}

void ExternalStrategy::send(const json& message, const std::string& context) {
  const std::string line = message.dump() + "\n";
  switch (process_->write_all(line, after(p_.call_timeout_s))) {
    case ChildProcess::Io::ok: return;
    case ChildProcess::Io::timeout:
      fail("took no input for " + num_text(p_.call_timeout_s) + " s (call_timeout_s) " + context);
    case ChildProcess::Io::closed:
    case ChildProcess::Io::too_long: break;
  }
  fail(gone(context));
}

std::string ExternalStrategy::receive_line(double timeout_s, const char* timeout_param, const std::string& no_answer,
                                          const std::string& during) {
  std::string line;
  switch (process_->read_line(line, after(timeout_s))) {
    case ChildProcess::Io::ok: return line;
    case ChildProcess::Io::timeout:
      fail(no_answer + " within " + num_text(timeout_s) + " s (" + timeout_param + ")");
    case ChildProcess::Io::too_long:
      fail("answered a line longer than " + std::to_string(p_.max_line_bytes) + " bytes (max_line_bytes) " + during);
    case ChildProcess::Io::closed: break;
  }
  fail(gone(during));
}

json ExternalStrategy::parse_line(const std::string& line, const std::string& answered) {
  try {
    json message = json::parse(line);
    if (!message.is_object() || !message.contains("type") || !message["type"].is_string())
      fail(answered + " a line that is not a message (a JSON object with a \"type\"): " + first_chars(line));
    return message;
  } catch (const json::parse_error&) {
    if (const std::string bad = non_json_number(line); !bad.empty())
      fail(answered + " " + bad + ", but " + bad +
           " is not a JSON number (in Python, json.dumps(..., allow_nan=False) finds it)");
    fail(answered + " a line that is not JSON: " + first_chars(line));
  }
}

void ExternalStrategy::start_process() {
  std::error_code ec;
  std::filesystem::create_directories(io_dir_, ec);
  std::filesystem::create_directories(stderr_log_.parent_path(), ec);
  hello_name_.clear();
  hello_version_.clear();
  // Where this process's stderr begins in the worker's log.
  const auto log_size = std::filesystem::file_size(stderr_log_, ec);
  stderr_start_ = ec ? 0 : static_cast<std::streamoff>(log_size);
  try {
    process_ = std::make_unique<ChildProcess>(command_, working_dir_, stderr_log_, p_.max_line_bytes);
  } catch (const std::runtime_error& e) {
    fail(std::string("cannot start: ") + e.what() + " (in " + working_dir_.string() + ")");
  }
  const json hello = parse_line(
      receive_line(p_.start_timeout_s, "start_timeout_s", "said no hello", "before saying hello"), "began with");
  if (hello["type"] != "hello")
    fail("began with a '" + hello["type"].get<std::string>() + "' message, not 'hello'");
  // The name first, so that the messages below can use it.
  if (hello.contains("name") && hello["name"].is_string()) hello_name_ = hello["name"].get<std::string>();
  if (!hello.contains("protocol") || !hello["protocol"].is_number_integer())
    fail("said hello without an integer 'protocol'");
  if (hello["protocol"].get<long long>() != kExternalProtocolVersion)
    fail("speaks protocol " + hello["protocol"].dump() + "; oacbench speaks " +
         std::to_string(kExternalProtocolVersion));
  if (hello_name_.empty()) fail("said hello without a 'name'");
  if (!hello.contains("version") || !hello["version"].is_string()) fail("said hello without a 'version' string");
  hello_version_ = hello["version"].get<std::string>();
}

void ExternalStrategy::stop_process() {
  if (!process_) return;
  process_->close_stdin();
  process_->wait_exit(ChildProcess::Clock::now() + kExitGrace);
  process_->kill_and_reap();
  process_.reset();
}

void ExternalStrategy::begin_trial(const TrialStart& start) {
  // A trial that did not reach end_trial (the harness gave up on it) leaves
  // the process mid-trial: a fresh one starts this trial in a known state.
  if (trial_open_) stop_process();
  trial_ = start.trial;
  files_trial_ = files_cycle_ = -1;
  if (!process_) start_process();
  Rng stream = start.named_stream("strategy");
  send({{"type", "begin_trial"}, {"trial", start.trial}, {"seed", stream.next_u64()}},
       "when told begin_trial (trial " + std::to_string(start.trial) + ")");
  trial_open_ = true;
}

json ExternalStrategy::observe_message(const Observation& obs) {
  // The files change only with the cycle: a batch k > 0 is the same scene.
  const bool write = files_trial_ != obs.trial || files_cycle_ != obs.cycle;
  json files = json::object();
  auto file = [&](const char* key, const char* name) {
    const std::filesystem::path path = io_dir_ / name;
    files[key] = path.string();
    return path;
  };
  try {
    if (!obs.left.empty()) {
      const auto left = file("left", "left.png"), right = file("right", "right.png");
      if (write) {
        // The PNG encoder is most of a cycle's cost (docs/performance.md,
        // "The external strategy protocol"): the right image on a second
        // thread halves it when a core is free.
        std::exception_ptr right_failed;
        std::thread right_writer([&] {
          try {
            render::save_color_png(obs.right, right);
          } catch (...) {
            right_failed = std::current_exception();
          }
        });
        try {
          render::save_color_png(obs.left, left);
        } catch (...) {
          right_writer.join();
          throw;
        }
        right_writer.join();
        if (right_failed) std::rethrow_exception(right_failed);
      }
    }
    const auto calibration = file("calibration", "calibration.yaml");
    if (write) render::save_calibration(obs.calibration, calibration);
    if (obs.cloud) {
      const auto cloud = file("cloud", "cloud.ply");
      if (write) save_cloud_ply(*obs.cloud, cloud);
    }
    if (obs.oracle && !obs.oracle->left_depth.empty()) {
      const auto left = file("left_depth", "left_depth.png"), right = file("right_depth", "right_depth.png");
      if (write) {
        render::save_depth_png(obs.oracle->left_depth, left);
        render::save_depth_png(obs.oracle->right_depth, right);
      }
    }
  } catch (const std::exception& e) {
    // The harness's own failure (a full disk), not the strategy's.
    throw std::runtime_error(std::string("the external strategy's observation files: ") + e.what());
  }
  files_trial_ = obs.trial;
  files_cycle_ = obs.cycle;
  json earlier = json::array();
  for (const auto& f : obs.earlier) earlier.push_back(attempt_json(f));
  json message{{"type", "observe"},
               {"trial", obs.trial},
               {"cycle", obs.cycle},
               {"batch", obs.batch},
               {"files", files},
               {"image_time", obs.image_time},
               {"camera_pose", pose(obs.left_camera_pose())},
               {"robot",
                {{"joints", obs.robot.joints},
                 {"tcp", pose(obs.robot.tcp)},
                 {"gripper_opening", obs.robot.gripper_opening},
                 {"ft", obs.robot.ft}}},
               {"earlier", earlier}};
  if (obs.oracle) {
    json objects = json::array();
    for (const auto& o : obs.oracle->objects)
      objects.push_back({{"name", o.name},
                         {"type", o.type},
                         {"position", vec3(o.pose.translation())},
                         {"rotation", rows(o.pose.linear())},
                         {"com", vec3(o.com)},
                         {"half_extents", vec3(o.half_extents)},
                         {"box_centre", vec3(o.box_centre)}});
    message["oracle"] = {{"objects", objects}};
  }
  return message;
}

Proposal ExternalStrategy::read_proposal(const json& message, const std::string& what) {
  if (message["type"] != "propose")
    fail("answered " + what + " with a '" + message["type"].get<std::string>() + "' message, not 'propose'");
  Proposal out;
  try {
    for (const auto& [key, value] : message.items()) {
      (void)value;
      if (key != "type" && key != "grasps" && key != "perceived_points" && key != "perceived_objects")
        throw std::invalid_argument("the answer has an unknown field '" + key + "'");
    }
    const auto grasps = message.find("grasps");
    if (grasps == message.end()) throw std::invalid_argument("the answer has no 'grasps'");
    if (!grasps->is_array()) throw std::invalid_argument("the answer's 'grasps' is not a list");
    out.grasps.reserve(grasps->size());
    for (std::size_t k = 0; k < grasps->size(); ++k) out.grasps.push_back(read_answer_grasp((*grasps)[k], k));
    if (const auto it = message.find("perceived_points"); it != message.end())
      out.perceived_points = points_of(*it, "perceived_points");
    if (const auto it = message.find("perceived_objects"); it != message.end()) {
      if (!it->is_array()) throw std::invalid_argument("'perceived_objects' is not a list of point lists");
      for (const auto& object : *it) out.perceived_objects.push_back(points_of(object, "perceived_objects"));
      // Proposal's rule: the union of the objects is perceived_points.
      if (out.perceived_points.empty())
        for (const auto& object : out.perceived_objects)
          out.perceived_points.insert(out.perceived_points.end(), object.begin(), object.end());
    }
  } catch (const std::invalid_argument& e) {
    fail("answered " + what + ": " + e.what());
  }
  return out;
}

Proposal ExternalStrategy::propose(const Observation& obs) {
  if (!process_) fail("was not running when asked to observe (no begin_trial, or an earlier error)");
  const std::string what = "observe (trial " + std::to_string(obs.trial) + ", cycle " + std::to_string(obs.cycle) +
                           ", batch " + std::to_string(obs.batch) + ")";
  send(observe_message(obs), "while asked to " + what);
  const json answer = parse_line(
      receive_line(p_.call_timeout_s, "call_timeout_s", "gave no answer to " + what, "while asked to " + what),
      "answered " + what + " with");
  return read_proposal(answer, what);
}

void ExternalStrategy::outcome(const AttemptFeedback& f) {
  if (!process_) return;
  json message = attempt_json(f);
  message["type"] = "outcome";
  message["trial"] = trial_;
  send(message, "when told the outcome of attempt " + std::to_string(f.attempt) + " (trial " +
                    std::to_string(trial_) + ")");
}

StrategyReport ExternalStrategy::end_trial() {
  StrategyReport report;
  if (process_) {
    send({{"type", "end_trial"}, {"trial", trial_}}, "when told end_trial (trial " + std::to_string(trial_) + ")");
  }
  trial_open_ = false;
  // What the process said of itself (not its process id nor how many were
  // started: those depend on the machine and on which trials a worker got).
  report.details["protocol"] = kExternalProtocolVersion;
  report.details["hello"] = {{"name", hello_name_}, {"version", hello_version_}};
  return report;
}

namespace {

// A relative program path is the scenario file's, as every path in it; a
// bare name is looked up in PATH (python3), as a shell does. The arguments
// stay as written: the process runs in the scenario's folder.
std::vector<std::string> resolved_command(std::vector<std::string> command, const std::filesystem::path& scenario_dir) {
  if (!command.empty() && command[0].find('/') != std::string::npos && std::filesystem::path(command[0]).is_relative())
    command[0] = std::filesystem::absolute(scenario_dir / command[0]).lexically_normal().string();
  return command;
}

bool executable_file(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::is_regular_file(p, ec) && ::access(p.c_str(), X_OK) == 0;
}

bool in_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  for (;;) {
    const std::size_t colon = dirs.find(':', start);
    const std::string dir = dirs.substr(start, colon == std::string::npos ? std::string::npos : colon - start);
    if (executable_file(std::filesystem::path(dir.empty() ? "." : dir) / name)) return true;
    if (colon == std::string::npos) return false;
    start = colon + 1;
  }
}

// An argument that names a script (python3 my_strategy.py): a typo there
// would make every trial a strategy error, so it is found before the run.
bool names_a_script(const std::string& arg) {
  if (arg.empty() || arg[0] == '-') return false;
  const std::string ext = std::filesystem::path(arg).extension().string();
  for (const char* e : {".py", ".sh", ".R", ".jl", ".js", ".rb", ".pl", ".lua"})
    if (ext == e) return true;
  return false;
}

// The command's problems before any trial: a program that is not there or
// not executable, a script argument that is not there.
void check_command(const StrategySetup& setup, const std::string& scenario_file, int line,
                   std::vector<harness::InputError>& errors) {
  const std::string field = "strategy.external";
  if (setup.command.empty()) {
    errors.emplace_back(scenario_file, line, field,
                        "an external strategy needs a program: external: [python3, my_strategy.py]");
    return;
  }
  const std::string& program = setup.command[0];
  if (program.find('/') == std::string::npos) {
    if (!in_path(program)) errors.emplace_back(scenario_file, line, field, "no program '" + program + "' in PATH");
  } else {
    const std::filesystem::path resolved = resolved_command(setup.command, setup.scenario_dir)[0];
    std::error_code ec;
    if (!std::filesystem::exists(resolved, ec))
      errors.emplace_back(scenario_file, line, field,
                          "no program '" + program + "' (" + resolved.string() + ", relative to the scenario's folder)");
    else if (!executable_file(resolved))
      errors.emplace_back(scenario_file, line, field,
                          "'" + program + "' is not an executable file (chmod +x it, or name its interpreter: "
                          "external: [python3, " + program + "])");
  }
  for (std::size_t k = 1; k < setup.command.size(); ++k) {
    const std::string& arg = setup.command[k];
    std::error_code ec;
    if (names_a_script(arg) && !std::filesystem::exists(std::filesystem::path(setup.scenario_dir) / arg, ec))
      errors.emplace_back(scenario_file, line, field,
                          "no script '" + arg + "' (the process runs in the scenario's folder, " +
                              std::filesystem::absolute(setup.scenario_dir).lexically_normal().string() + ")");
  }
}

}  // namespace

StrategyEntry external_strategy_entry() {
  StrategyEntry e = entry_with_params<ExternalStrategyParams>(
      "external",
      "A strategy in another program: a process that speaks docs/strategies.md's JSON-lines protocol "
      "(observation files in, ranked grasps out).",
      "ours", [](const ExternalStrategyParams& p, const StrategySetup& setup) {
        return std::make_unique<ExternalStrategy>(p, resolved_command(setup.command, setup.scenario_dir),
                                                  setup.scenario_dir, setup.run_dir, setup.worker);
      });
  e.check_setup = check_command;
  // One process per worker, kept across its trials (a strategy may learn).
  e.keep_across_trials = true;
  return e;
}

}  // namespace oac::strategies
