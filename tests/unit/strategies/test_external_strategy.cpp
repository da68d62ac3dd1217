// The external strategy against small python3 programs (tests/data/strategies/):
// one that behaves, and one per misbehaviour of docs/strategies.md's list.
// Each misbehaviour must give a StrategyError that names the strategy and
// what it did, kill the process, and leave the next trial to a fresh one.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <thread>

#include "harness/typed_params.hpp"
#include "render/calibration.hpp"
#include "strategies/builtin.hpp"
#include "strategies/external.hpp"

namespace {

namespace fs = std::filesystem;
using namespace oac::strategies;

const fs::path kScripts = fs::path(OACBENCH_TEST_DATA) / "strategies";

// A run folder of the test's own (the strategy's files and stderr go there).
fs::path fresh_run_dir() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path dir = fs::temp_directory_path() / ("oac_external_" + std::string(test->name()) + "_" +
                                                    std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// Made through the registry, as a run makes it: the entry's parameters and
// its resolution of the command against the scenario's folder.
std::unique_ptr<ExternalStrategy> make_external(std::vector<std::string> command, ExternalStrategyParams p = {},
                                                fs::path run_dir = fresh_run_dir(), int worker = 0) {
  const StrategyEntry* entry = builtin_strategies().find("external");
  EXPECT_NE(entry, nullptr);
  StrategySetup setup;
  setup.params = oac::harness::params_of(p);
  setup.command = std::move(command);
  setup.scenario_dir = kScripts;
  setup.run_dir = std::move(run_dir);
  setup.worker = worker;
  std::unique_ptr<Strategy> s = entry->make(setup);
  auto* external = dynamic_cast<ExternalStrategy*>(s.get());
  EXPECT_NE(external, nullptr);
  s.release();
  return std::unique_ptr<ExternalStrategy>(external);
}

std::unique_ptr<ExternalStrategy> make_script(const std::string& script, ExternalStrategyParams p = {}) {
  return make_external({"python3", script}, p);
}

constexpr std::uint64_t kRunSeed = 20240;

TrialStart trial_start(int trial) {
  TrialStart start;
  start.trial = trial;
  start.named_stream = [trial](const char* stream) { return oac::Rng(kRunSeed + trial, stream); };
  return start;
}

// A small synthetic observation: a 64 x 48 pair, a calibration, a robot state.
Observation observation(int trial, int cycle, int batch = 0) {
  Observation obs;
  obs.trial = trial;
  obs.cycle = cycle;
  obs.batch = batch;
  obs.left = cv::Mat(48, 64, CV_8UC3, cv::Scalar(10, 20, 30));
  obs.right = cv::Mat(48, 64, CV_8UC3, cv::Scalar(40, 50, 60));
  obs.image_time = 1.25;
  obs.calibration.image_size = cv::Size(64, 48);
  obs.calibration.fovy_deg = 45;
  obs.calibration.left.K = oac::render::mujoco_intrinsics(45, 64, 48);
  obs.calibration.right.K = obs.calibration.left.K;
  obs.calibration.left.t_base_cam = {0.3, 0.0, 1.2};
  obs.calibration.right.t_base_cam = {0.3, -0.12, 1.2};
  obs.calibration.T = {0.12, 0, 0};
  obs.calibration.baseline = 0.12;
  obs.robot.joints = {0.1, -0.2, 0.3, 0, 0.5, 0};
  obs.robot.gripper_opening = 0.068;
  return obs;
}

// What good.py's second grasp echoes of the observe message it got.
nlohmann::json echo_of(const Proposal& p) {
  EXPECT_EQ(p.grasps.size(), 2u);
  return nlohmann::json::parse(p.grasps.at(1).label);
}

std::string read_text(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool process_exists(pid_t pid) { return pid > 0 && ::kill(pid, 0) == 0; }

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The StrategyError's message of `call`, or a failure when there is none.
template <class F>
std::string strategy_error_of(F call) {
  try {
    call();
  } catch (const StrategyError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no StrategyError";
  return "";
}

TEST(ExternalStrategy, GoodStrategyReturnsExactlyTheGraspsItSent) {
  auto s = make_script("good.py");
  s->begin_trial(trial_start(7));
  EXPECT_EQ(s->info().name, "external:good");
  EXPECT_EQ(s->info().version, "1.2");
  const Proposal p = s->propose(observation(7, 0));
  ASSERT_EQ(p.grasps.size(), 2u);

  const ProposedGrasp& a = p.grasps[0];
  EXPECT_EQ(a.tcp.translation(), Eigen::Vector3d(0.5, -0.2, 0.3));
  Eigen::Matrix3d Ra;
  Ra << 0, 1, 0, 1, 0, 0, 0, 0, -1;
  EXPECT_EQ(a.tcp.linear(), Ra);
  EXPECT_EQ(a.type, oac::grasp::GraspType::closing);
  EXPECT_EQ(a.opening, 0.05);
  EXPECT_FALSE(a.approach_distance);
  EXPECT_FALSE(a.target_point);
  EXPECT_EQ(a.target_object, -1);
  EXPECT_EQ(a.target_radius, 0.05);
  EXPECT_EQ(a.score, 0);
  EXPECT_EQ(a.label, "");
  EXPECT_FALSE(a.pinch || a.side_contact_expected || a.approach_until_touch);

  const ProposedGrasp& b = p.grasps[1];
  EXPECT_EQ(b.tcp.translation(), Eigen::Vector3d(0.45, 0.125, 0.0625));
  Eigen::Matrix3d Rb;
  Rb << 0.8660254037844387, -0.5, 0, 0.5, 0.8660254037844387, 0, 0, 0, 1;
  EXPECT_EQ(b.tcp.linear(), Rb);  // bit for bit: the numbers cross as JSON text
  EXPECT_EQ(b.type, oac::grasp::GraspType::opening);
  EXPECT_EQ(b.opening, 0.01);
  ASSERT_TRUE(b.approach_distance);
  EXPECT_EQ(*b.approach_distance, 0.12);
  ASSERT_TRUE(b.target_point);
  EXPECT_EQ(*b.target_point, Eigen::Vector3d(0.45, 0.125, 0.02));
  EXPECT_EQ(b.target_radius, 0.03);
  EXPECT_EQ(b.target_object, 1);
  EXPECT_EQ(b.score, 0.75);
  EXPECT_TRUE(b.pinch);
  EXPECT_FALSE(b.side_contact_expected);
  EXPECT_TRUE(b.approach_until_touch);
  EXPECT_EQ(invalid_grasp_reason(a), "");
  EXPECT_EQ(invalid_grasp_reason(b), "");

  ASSERT_EQ(p.perceived_points.size(), 2u);
  EXPECT_EQ(p.perceived_points[1], Eigen::Vector3d(0.5, 0.1, 0.01));

  // What the strategy was told: the trial, the cycle, the seed of the
  // trial's stream "strategy", the files it could open.
  const nlohmann::json echo = echo_of(p);
  EXPECT_EQ(echo["trial"], 7);
  EXPECT_EQ(echo["cycle"], 0);
  EXPECT_EQ(echo["batch"], 0);
  EXPECT_EQ(echo["seed"].get<std::uint64_t>(), oac::Rng(kRunSeed + 7, "strategy").next_u64());
  EXPECT_EQ(echo["width"], 64);
  EXPECT_EQ(echo["height"], 48);
  EXPECT_EQ(echo["files"], nlohmann::json::parse(R"(["calibration", "left", "right"])"));
  EXPECT_EQ(echo["earlier"], 0);
  EXPECT_EQ(echo["cloud_points"], -1);
  // The calibration it was given is the observation's.
  const auto calibration = oac::render::load_calibration(s->io_dir() / "calibration.yaml");
  EXPECT_EQ(calibration.image_size, cv::Size(64, 48));
  EXPECT_EQ(calibration.right.t_base_cam, cv::Vec3d(0.3, -0.12, 1.2));
  s->end_trial();
  EXPECT_NE(read_text(s->stderr_log()).find("good: started"), std::string::npos);
}

TEST(ExternalStrategy, TellsBatchesAndOutcomes) {
  auto s = make_script("good.py");
  s->begin_trial(trial_start(0));
  EXPECT_EQ(echo_of(s->propose(observation(0, 0, 1)))["batch"], 1);
  AttemptFeedback f;
  f.outcome = "collision";
  f.label = "top";
  s->outcome(f);
  Observation next = observation(0, 1);
  next.earlier.push_back(f);
  const nlohmann::json echo = echo_of(s->propose(next));
  EXPECT_EQ(echo["cycle"], 1);
  EXPECT_EQ(echo["earlier"], 1);
  EXPECT_EQ(echo["outcomes"], 1);
  const StrategyReport report = s->end_trial();
  EXPECT_EQ(report.details["hello"]["name"], "good");
  EXPECT_EQ(report.details["hello"]["version"], "1.2");
}

TEST(ExternalStrategy, OneProcessAcrossTrialsEndedAtDestruction) {
  auto s = make_script("good.py");
  s->begin_trial(trial_start(0));
  const pid_t pid = s->process_id();
  ASSERT_GT(pid, 0);
  s->propose(observation(0, 0));
  s->end_trial();
  s->begin_trial(trial_start(1));
  EXPECT_EQ(s->process_id(), pid);
  EXPECT_EQ(echo_of(s->propose(observation(1, 0)))["seed"].get<std::uint64_t>(),
            oac::Rng(kRunSeed + 1, "strategy").next_u64());
  s->end_trial();
  s.reset();
  EXPECT_FALSE(process_exists(pid));
}

TEST(ExternalStrategy, ATrialThatDidNotEndGetsAFreshProcess) {
  auto s = make_script("good.py");
  s->begin_trial(trial_start(0));
  const pid_t pid = s->process_id();
  s->propose(observation(0, 0));
  s->begin_trial(trial_start(1));  // no end_trial: the harness gave up on trial 0
  EXPECT_NE(s->process_id(), pid);
  EXPECT_EQ(echo_of(s->propose(observation(1, 0)))["trial"], 1);
}

TEST(ExternalStrategy, RelativeProgramIsTheScenarioFoldersAndRunsThere) {
  auto s = make_external({"./good.py"});
  s->begin_trial(trial_start(0));
  EXPECT_EQ(s->propose(observation(0, 0)).grasps.size(), 2u);
}

// A run folder given relative to the harness's working directory (`--out
// runs/x`) must reach the strategy as absolute paths: it runs elsewhere.
TEST(ExternalStrategy, RelativeRunFolderGivesAbsolutePaths) {
  const fs::path relative = "oac_external_relative_run_" + std::to_string(::getpid());
  fs::remove_all(relative);
  {
    auto s = make_external({"python3", "good.py"}, {}, relative);
    s->begin_trial(trial_start(0));
    EXPECT_EQ(echo_of(s->propose(observation(0, 0)))["files"],
              nlohmann::json::parse(R"(["calibration", "left", "right"])"));
    EXPECT_TRUE(fs::exists(relative / "strategy_stderr" / "worker0.log"));
  }
  fs::remove_all(relative);
}

TEST(ExternalStrategy, PythonThatNeverFlushesStillSpeaks) {
  // Whatever the environment the tests run in says (a CI may set it itself).
  const char* outer = std::getenv("PYTHONUNBUFFERED");
  const std::string saved = outer ? outer : "";
  ::unsetenv("PYTHONUNBUFFERED");
  struct Restore {
    bool had;
    std::string value;
    ~Restore() {
      if (had) ::setenv("PYTHONUNBUFFERED", value.c_str(), 1);
    }
  } restore{outer != nullptr, saved};
  ExternalStrategyParams params;
  params.start_timeout_s = 2;
  params.call_timeout_s = 2;
  auto s = make_script("unflushed.py", params);
  s->begin_trial(trial_start(0));
  EXPECT_TRUE(s->propose(observation(0, 0)).grasps.empty());
}

// A descriptor this process holds without O_CLOEXEC (a library's file) does
// not reach the strategy.
TEST(ExternalStrategy, TheProcessInheritsNoneOfOurDescriptors) {
  const int opened = ::open("/dev/null", O_RDONLY);  // no O_CLOEXEC on purpose
  ASSERT_GE(opened, 0);
  const int leaked = ::fcntl(opened, F_DUPFD, 200);  // far above what the child opens itself
  ::close(opened);
  ASSERT_GE(leaked, 200);
  auto s = make_script("open_fds.py");
  s->begin_trial(trial_start(0));
  const Proposal p = s->propose(observation(0, 0));
  ::close(leaked);
  ASSERT_EQ(p.grasps.size(), 1u);
  const auto fds = nlohmann::json::parse(p.grasps[0].label).get<std::vector<int>>();
  EXPECT_EQ(std::count(fds.begin(), fds.end(), leaked), 0) << p.grasps[0].label;
  EXPECT_EQ(std::vector<int>(fds.begin(), fds.begin() + 3), (std::vector<int>{0, 1, 2}));
}

TEST(ExternalStrategy, CloudAndOracleFiles) {
  ExternalStrategyParams params;
  params.cloud = true;
  params.observation = ExternalObservation::oracle;
  auto s = make_script("good.py", params);
  EXPECT_TRUE(s->info().needs.cloud);
  EXPECT_TRUE(s->info().needs.oracle);
  s->begin_trial(trial_start(0));
  Observation obs = observation(0, 0);
  ColouredCloud cloud;
  cloud.points = {{0.5, 0.1, 0.02}, {0.25, -0.5, 0.125}, {0.75, 0, 0}};
  cloud.colours = {{{1, 2, 3}}, {{4, 5, 6}}, {{7, 8, 9}}};
  obs.cloud = cloud;
  OracleView oracle;
  oracle.left_depth = cv::Mat(48, 64, CV_32FC1, cv::Scalar(1.5));
  oracle.right_depth = cv::Mat(48, 64, CV_32FC1, cv::Scalar(1.25));
  TrueObject cup;
  cup.name = "cup";
  cup.type = "mug";
  oracle.objects.push_back(cup);
  obs.oracle = oracle;
  const nlohmann::json echo = echo_of(s->propose(obs));
  EXPECT_EQ(echo["files"], nlohmann::json::parse(R"(["calibration", "cloud", "left", "left_depth", "right", "right_depth"])"));
  EXPECT_EQ(echo["cloud_points"], 3);
  EXPECT_EQ(echo["oracle_objects"], nlohmann::json::parse(R"(["cup"])"));

  // The PLY: the header the protocol names, then x y z float, red green blue.
  const std::string ply = read_text(s->io_dir() / "cloud.ply");
  const std::string end = "end_header\n";
  const std::size_t body = ply.find(end) + end.size();
  ASSERT_EQ(ply.size() - body, 3u * 15u);
  EXPECT_NE(ply.find("format binary_little_endian 1.0\nelement vertex 3\n"), std::string::npos);
  float xyz[3];
  std::memcpy(xyz, ply.data() + body + 15, sizeof xyz);
  EXPECT_EQ(xyz[0], 0.25f);
  EXPECT_EQ(xyz[1], -0.5f);
  EXPECT_EQ(xyz[2], 0.125f);
  EXPECT_EQ(ply[body + 15 + 12], 6);  // red: the last of the BGR colour
  EXPECT_EQ(ply[body + 15 + 14], 4);  // blue
}

TEST(ExternalStrategy, CrashAtStartNamesItsCommandAndStatus) {
  auto s = make_script("crash_at_start.py");
  EXPECT_EQ(s->info().name, "external");
  const std::string message = strategy_error_of([&] { s->begin_trial(trial_start(0)); });
  EXPECT_NE(message.find("external strategy `python3 crash_at_start.py` exited with status 3 before saying hello"),
            std::string::npos)
      << message;
  // The last line it wrote to stderr, which a traceback ends with.
  EXPECT_NE(message.find("; its stderr ends: crash_at_start: giving up"), std::string::npos) << message;
  EXPECT_EQ(s->process_id(), -1);
}

// Only what this process wrote: the worker's log has earlier processes' lines.
TEST(ExternalStrategy, CrashQuotesOnlyItsOwnStderr) {
  const fs::path run_dir = fresh_run_dir();
  fs::create_directories(run_dir / "strategy_stderr");
  std::ofstream(run_dir / "strategy_stderr" / "worker0.log") << "an earlier process's last words\n";
  auto s = make_external({"python3", "crash_mid.py"}, {}, run_dir);
  s->begin_trial(trial_start(0));
  s->propose(observation(0, 0));
  const std::string message = strategy_error_of([&] { s->propose(observation(0, 1)); });
  EXPECT_NE(message.find("exited with status 5"), std::string::npos) << message;
  EXPECT_EQ(message.find("its stderr ends"), std::string::npos) << message;
}

TEST(ExternalStrategy, NoHelloWithinTheStartTimeout) {
  ExternalStrategyParams params;
  params.start_timeout_s = 1;
  auto s = make_script("silent_start.py", params);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string message = strategy_error_of([&] { s->begin_trial(trial_start(0)); });
  EXPECT_NE(message.find("`python3 silent_start.py` said no hello within 1 s (start_timeout_s)"), std::string::npos)
      << message;
  EXPECT_LT(seconds_since(t0), 3.0);
}

TEST(ExternalStrategy, MissingProgramCannotStart) {
  auto s = make_external({"./no_such_strategy.py"});
  const std::string message = strategy_error_of([&] { s->begin_trial(trial_start(0)); });
  EXPECT_NE(message.find("no_such_strategy.py` cannot start: No such file or directory"), std::string::npos) << message;
}

TEST(ExternalStrategy, CrashMidRunThenTheNextTrialWorksWithAFreshProcess) {
  auto s = make_script("crash_mid.py");
  s->begin_trial(trial_start(0));
  const pid_t first = s->process_id();
  EXPECT_TRUE(s->propose(observation(0, 0)).grasps.empty());
  const std::string message = strategy_error_of([&] { s->propose(observation(0, 1)); });
  EXPECT_NE(message.find("external strategy 'crash_mid' exited with status 5 while asked to observe "
                         "(trial 0, cycle 1, batch 0)"),
            std::string::npos)
      << message;
  EXPECT_EQ(s->process_id(), -1);
  EXPECT_FALSE(process_exists(first));
  s->begin_trial(trial_start(1));
  EXPECT_NE(s->process_id(), first);
  EXPECT_TRUE(s->propose(observation(1, 0)).grasps.empty());
  s->end_trial();
}

TEST(ExternalStrategy, HangIsKilledAfterTheCallTimeout) {
  ExternalStrategyParams params;
  params.call_timeout_s = 1;
  auto s = make_script("hang.py", params);
  s->begin_trial(trial_start(0));
  const pid_t pid = s->process_id();
  const auto t0 = std::chrono::steady_clock::now();
  const std::string message = strategy_error_of([&] { s->propose(observation(0, 0)); });
  EXPECT_LT(seconds_since(t0), 2.5);
  EXPECT_NE(message.find("external strategy 'hang' gave no answer to observe (trial 0, cycle 0, batch 0) "
                         "within 1 s (call_timeout_s)"),
            std::string::npos)
      << message;
  EXPECT_FALSE(process_exists(pid));
  // The next trial starts a fresh process (which hangs again).
  s->begin_trial(trial_start(1));
  EXPECT_GT(s->process_id(), 0);
  EXPECT_NE(s->process_id(), pid);
}

TEST(ExternalStrategy, WritingToAProcessThatHasGoneIsAnErrorNotASignal) {
  auto s = make_script("exit_after_hello.py");
  // Whether begin_trial's line still reaches the pipe or meets the closed
  // end, the observe after the process has surely gone meets EPIPE.
  const std::string message = strategy_error_of([&] {
    s->begin_trial(trial_start(0));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    s->propose(observation(0, 0));
  });
  EXPECT_NE(message.find("external strategy 'exit_after_hello' exited with status 0"), std::string::npos) << message;
}

struct Misbehaviour {
  const char* script;
  const char* message;  // a part of the StrategyError's
};

class ExternalMisbehaviour : public ::testing::TestWithParam<Misbehaviour> {};

TEST_P(ExternalMisbehaviour, GivesItsMessageAndAFreshProcessNextTrial) {
  const Misbehaviour m = GetParam();
  auto s = make_script(m.script);
  const std::string message = strategy_error_of([&] {
    s->begin_trial(trial_start(0));
    s->propose(observation(0, 0));
  });
  EXPECT_NE(message.find(m.message), std::string::npos) << message;
  EXPECT_EQ(s->process_id(), -1);
  // The next trial starts a fresh process: it says hello again (and a
  // strategy of another protocol is refused again).
  if (std::string(m.script) == "protocol2.py") {
    EXPECT_EQ(strategy_error_of([&] { s->begin_trial(trial_start(1)); }), message);
  } else {
    s->begin_trial(trial_start(1));
    EXPECT_GT(s->process_id(), 0);
  }
}

INSTANTIATE_TEST_SUITE_P(
    Protocol, ExternalMisbehaviour,
    ::testing::Values(
        Misbehaviour{"malformed.py",
                     "external strategy 'malformed' answered observe (trial 0, cycle 0, batch 0) with a line that is "
                     "not JSON: {\"type\": \"propose\", \"grasps\": [{\"position\": [0.5, 0, 0.2"},
        Misbehaviour{"protocol2.py", "external strategy 'future' speaks protocol 2; oacbench speaks 1"},
        Misbehaviour{"nan.py", "external strategy 'nan' answered observe (trial 0, cycle 0, batch 0) with NaN, but "
                               "NaN is not a JSON number"},
        Misbehaviour{"million.py", "external strategy 'million' answered a line longer than 67108864 bytes "
                                   "(max_line_bytes) while asked to observe (trial 0, cycle 0, batch 0)"},
        Misbehaviour{"missing_field.py", "external strategy 'missing_field' answered observe (trial 0, cycle 0, "
                                         "batch 0): grasp 3 has no 'position'"}),
    [](const ::testing::TestParamInfo<Misbehaviour>& info) {
      std::string name = info.param.script;
      return name.substr(0, name.find('.'));
    });

// A process that stops reading: the outcome messages fill the pipe (64 KiB),
// and the write that cannot finish within call_timeout_s is the error.
TEST(ExternalStrategy, ProcessThatDoesNotReadTimesOut) {
  ExternalStrategyParams params;
  params.call_timeout_s = 0.5;
  auto s = make_script("deaf.py", params);
  s->begin_trial(trial_start(0));
  AttemptFeedback f;
  f.label = std::string(1000, 'x');  // about 1.4 kB per message
  const auto t0 = std::chrono::steady_clock::now();
  const std::string message = strategy_error_of([&] {
    for (int k = 0; k < 1000; ++k) {
      f.attempt = k;
      s->outcome(f);
    }
  });
  EXPECT_LT(seconds_since(t0), 2.0);
  EXPECT_NE(message.find("external strategy 'deaf' took no input for 0.5 s (call_timeout_s) when told the outcome "
                         "of attempt "),
            std::string::npos)
      << message;
  EXPECT_EQ(s->process_id(), -1);
}

struct BadAnswer {
  const char* name;
  const char* line;     // the strategy's answer to observe
  const char* message;  // a part of the StrategyError's
};

class ExternalBadAnswer : public ::testing::TestWithParam<BadAnswer> {};

TEST_P(ExternalBadAnswer, NamesTheGraspAndTheField) {
  const BadAnswer b = GetParam();
  auto s = make_external({"python3", "answers.py", b.line});
  s->begin_trial(trial_start(0));
  const std::string message = strategy_error_of([&] { s->propose(observation(0, 0)); });
  EXPECT_EQ(message.rfind("external strategy 'answers' answered observe (trial 0, cycle 0, batch 0)", 0), 0u) << message;
  EXPECT_NE(message.find(b.message), std::string::npos) << message;
}

constexpr const char* kDown = R"("rotation": [[1, 0, 0], [0, -1, 0], [0, 0, -1]])";
std::string grasp_line(const std::string& fields) {
  return std::string(R"({"type": "propose", "grasps": [{"position": [0.5, 0, 0.2], )") + kDown + fields + "}]}";
}
const std::string kOpeningText = grasp_line(R"(, "grasp_type": "closing", "opening": "wide")");
const std::string kBadType = grasp_line(R"(, "grasp_type": "pinch", "opening": 0.05)");
const std::string kUnknownField = grasp_line(R"(, "grasp_type": "closing", "opening": 0.05, "aproach_distance": 0.1)");
const std::string kNoOpening = grasp_line(R"(, "grasp_type": "closing")");
const std::string kShortPosition =
    std::string(R"({"type": "propose", "grasps": [{"position": [0.5, 0], )") + kDown +
    R"(, "grasp_type": "closing", "opening": 0.05}]})";
const std::string kTwoRowRotation =
    R"({"type": "propose", "grasps": [{"position": [0.5, 0, 0.2], "rotation": [[1, 0, 0], [0, 1, 0]], )"
    R"("grasp_type": "closing", "opening": 0.05}]})";

INSTANTIATE_TEST_SUITE_P(
    Protocol, ExternalBadAnswer,
    ::testing::Values(
        BadAnswer{"wrong_type", R"({"type": "hello"})",
                  "answered observe (trial 0, cycle 0, batch 0) with a 'hello' message, not 'propose'"},
        BadAnswer{"no_type", R"([1, 2, 3])", "with a line that is not a message (a JSON object with a \"type\")"},
        BadAnswer{"no_grasps", R"({"type": "propose"})", "the answer has no 'grasps'"},
        BadAnswer{"grasps_not_a_list", R"({"type": "propose", "grasps": {}})", "the answer's 'grasps' is not a list"},
        BadAnswer{"unknown_top_field", R"({"type": "propose", "grasps": [], "graps": []})",
                  "the answer has an unknown field 'graps'"},
        BadAnswer{"grasp_not_object", R"({"type": "propose", "grasps": [7]})", "grasp 0 is not a JSON object"},
        BadAnswer{"opening_text", kOpeningText.c_str(), "grasp 0's 'opening' is not a number"},
        BadAnswer{"grasp_type", kBadType.c_str(),
                  "grasp 0's 'grasp_type' is \"pinch\"; expected \"closing\" or \"opening\""},
        BadAnswer{"unknown_field", kUnknownField.c_str(), "grasp 0 has an unknown field 'aproach_distance'"},
        BadAnswer{"no_opening", kNoOpening.c_str(), "grasp 0 has no 'opening'"},
        BadAnswer{"short_position", kShortPosition.c_str(), "grasp 0's 'position' is not three numbers [x, y, z]"},
        BadAnswer{"two_row_rotation", kTwoRowRotation.c_str(), "grasp 0's 'rotation' is not three rows of three numbers"},
        BadAnswer{"infinity", R"({"type": "propose", "grasps": [], "perceived_points": [[-Infinity, 0, 0]]})",
                  "with -Infinity, but -Infinity is not a JSON number"},
        BadAnswer{"nan_in_string_is_fine_but_not_json", R"({"type": "propose", "label": "NaN", "grasps": [)",
                  "with a line that is not JSON: "}),
    [](const ::testing::TestParamInfo<BadAnswer>& info) { return std::string(info.param.name); });

// Impossible but well-formed values are the cycle's business: the answer is
// used, and invalid_grasp_reason names what is wrong with that grasp alone.
TEST(ExternalStrategy, NonOrthonormalRotationIsOneInvalidGrasp) {
  auto s = make_script("non_orthonormal.py");
  s->begin_trial(trial_start(0));
  const Proposal p = s->propose(observation(0, 0));
  ASSERT_EQ(p.grasps.size(), 2u);
  EXPECT_NE(invalid_grasp_reason(p.grasps[0]).find("not orthonormal"), std::string::npos);
  EXPECT_EQ(invalid_grasp_reason(p.grasps[1]), "");
}

TEST(ExternalStrategy, PoseOutsideTheWorkspaceIsOneInvalidGrasp) {
  auto s = make_script("outside_workspace.py");
  s->begin_trial(trial_start(0));
  const Proposal p = s->propose(observation(0, 0));
  ASSERT_EQ(p.grasps.size(), 2u);
  EXPECT_NE(invalid_grasp_reason(p.grasps[0]).find("outside the robot's workspace"), std::string::npos);
  EXPECT_EQ(invalid_grasp_reason(p.grasps[1]), "");
}

// The command's problems before the run, at the scenario's `strategy:` line.
std::vector<std::string> setup_problems(std::vector<std::string> command) {
  const StrategyEntry* entry = builtin_strategies().find("external");
  StrategySetup setup;
  setup.params = oac::harness::params_of(ExternalStrategyParams{});
  setup.command = std::move(command);
  setup.scenario_dir = kScripts;
  std::vector<oac::harness::InputError> errors;
  entry->check_setup(setup, "scenario.yaml", 7, errors);
  std::vector<std::string> out;
  for (const auto& e : errors) {
    EXPECT_EQ(e.file, "scenario.yaml");
    EXPECT_EQ(e.line, 7);
    EXPECT_EQ(e.field, "strategy.external");
    out.push_back(e.reason);
  }
  return out;
}

TEST(ExternalStrategy, SetupCheckFindsTheCommandsProblemsBeforeTheRun) {
  EXPECT_TRUE(setup_problems({"python3", "good.py"}).empty());
  EXPECT_TRUE(setup_problems({"./good.py"}).empty());
  const auto none = setup_problems({});
  ASSERT_EQ(none.size(), 1u);
  EXPECT_NE(none[0].find("needs a program"), std::string::npos);
  const auto missing = setup_problems({"./no_such_strategy.py"});
  ASSERT_EQ(missing.size(), 1u);
  EXPECT_NE(missing[0].find("no program './no_such_strategy.py'"), std::string::npos) << missing[0];
  const auto not_executable = setup_problems({"./crash_mid.py"});
  ASSERT_EQ(not_executable.size(), 1u);
  EXPECT_NE(not_executable[0].find("is not an executable file"), std::string::npos) << not_executable[0];
  const auto not_in_path = setup_problems({"no_such_program_for_oacbench"});
  ASSERT_EQ(not_in_path.size(), 1u);
  EXPECT_NE(not_in_path[0].find("no program 'no_such_program_for_oacbench' in PATH"), std::string::npos);
  const auto no_script = setup_problems({"python3", "godo.py", "--fast"});
  ASSERT_EQ(no_script.size(), 1u);
  EXPECT_NE(no_script[0].find("no script 'godo.py'"), std::string::npos) << no_script[0];
}

TEST(ExternalStrategy, RegistryEntryKeepsOneProcessPerWorker) {
  EXPECT_TRUE(builtin_strategies().find("external")->keep_across_trials);
}

TEST(ExternalStrategy, RegistryEntryDeclaresItsParameters) {
  const StrategyEntry* entry = builtin_strategies().find("external");
  ASSERT_NE(entry, nullptr);
  std::vector<std::string> names;
  for (const auto& d : entry->params) names.push_back(d.name);
  EXPECT_EQ(names, (std::vector<std::string>{"call_timeout_s", "start_timeout_s", "cloud", "observation",
                                             "max_line_bytes"}));
}

}  // namespace
