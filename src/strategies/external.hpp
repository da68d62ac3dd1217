#pragma once
// A strategy in another program: a process that speaks the JSON-lines
// protocol of docs/strategies.md ("The protocol (version 1)") on its stdin
// and stdout. The harness writes each observation's images, calibration and
// (when asked) cloud into files, sends their paths, and reads back a ranked
// list of grasps. One process per worker, started at the worker's first trial
// and kept across its trials; whatever it does wrong (crash, hang, a line
// that is not the protocol) becomes a StrategyError naming it and what it
// did, and the next trial starts a fresh process.
#include <array>
#include <cstddef>
#include <filesystem>
#include <ios>
#include <memory>
#include <string>
#include <vector>

#include "core/choices.hpp"
#include "strategies/child_process.hpp"
#include "strategies/strategy.hpp"

namespace oac::strategies {

// The protocol version this harness speaks (the hello's "protocol").
inline constexpr int kExternalProtocolVersion = 1;

// What the observe message gives: the sensors only, or also the ground
// truth (depth images and true object poses; the records say `oracle`).
enum class ExternalObservation { sensors, oracle };
inline constexpr std::array<Choice<ExternalObservation>, 2> kExternalObservationNames{
    {{"sensors", ExternalObservation::sensors}, {"oracle", ExternalObservation::oracle}}};

struct ExternalStrategyParams {
  double call_timeout_s = 30;   // an observe's answer (and every write to the process)
  double start_timeout_s = 30;  // the hello after start
  bool cloud = false;           // the harness computes the dense-stereo cloud and sends it as a PLY file
  ExternalObservation observation = ExternalObservation::sensors;
  std::size_t max_line_bytes = 64u << 20;  // a longer answer is a strategy error

  template <class Visitor>
  void visit(Visitor& v) {
    v("call_timeout_s", call_timeout_s,
      {.unit = "s", .meaning = "longest wait for the answer to an observe (and for the process to take a message)",
       .source = "ours", .min = 0.01, .max = 86400.0});
    v("start_timeout_s", start_timeout_s,
      {.unit = "s", .meaning = "longest wait for the hello after the process starts", .source = "ours",
       .min = 0.01, .max = 86400.0});
    v("cloud", cloud,
      {.meaning = "send the harness's dense-stereo cloud of the pair (PLY, base frame) with every observation",
       .source = "ours"});
    v("observation", observation,
      {.meaning = "sensors: what the robot senses; oracle: also depth images and true object poses (recorded)",
       .source = "ours"},
      kExternalObservationNames);
    v("max_line_bytes", max_line_bytes,
      {.unit = "bytes", .meaning = "longest line the process may answer", .source = "ours", .min = 1024.0,
       .max = 4294967296.0});
  }
};

class ExternalStrategy : public Strategy {
 public:
  // `command`: the program and its arguments (argv[0] searched in PATH when
  // it has no '/'), run in `working_dir`; its files go to
  // run_dir/strategy_io/worker<worker>/, its stderr to
  // run_dir/strategy_stderr/worker<worker>.log.
  ExternalStrategy(ExternalStrategyParams p, std::vector<std::string> command, std::filesystem::path working_dir,
                   std::filesystem::path run_dir, int worker);
  ~ExternalStrategy() override;  // closes the process's stdin, waits a moment, then kills it

  // name "external:<hello name>" (plain "external" before the first hello),
  // version the hello's.
  StrategyInfo info() const override;
  void begin_trial(const TrialStart& start) override;
  Proposal propose(const Observation& obs) override;
  void outcome(const AttemptFeedback& feedback) override;
  StrategyReport end_trial() override;

  // The running process's id, -1 when none runs (for tests: a fresh one
  // after an error).
  pid_t process_id() const;
  const std::filesystem::path& io_dir() const { return io_dir_; }
  const std::filesystem::path& stderr_log() const { return stderr_log_; }

 private:
  void start_process();
  void stop_process();
  // Kills the process and throws the StrategyError "<who> <what>".
  [[noreturn]] void fail(const std::string& what);
  // How the message names the strategy: its hello name, or its command.
  std::string who() const;
  void send(const nlohmann::json& message, const std::string& context);
  // The next line; `no_answer` says what a timeout means, `during` when the
  // process stopped or overran the line limit.
  std::string receive_line(double timeout_s, const char* timeout_param, const std::string& no_answer,
                           const std::string& during);
  // The line as a message; `answered` begins the error ("answered observe
  // (trial 0, cycle 1, batch 0) with").
  nlohmann::json parse_line(const std::string& line, const std::string& answered);
  // Why the process stopped talking: its exit, or that it closed the stream.
  std::string gone(const std::string& context);
  std::string last_stderr_line() const;
  nlohmann::json observe_message(const Observation& obs);
  Proposal read_proposal(const nlohmann::json& message, const std::string& what);

  ExternalStrategyParams p_;
  std::vector<std::string> command_;
  std::filesystem::path working_dir_, io_dir_, stderr_log_;
  std::unique_ptr<ChildProcess> process_;
  std::string hello_name_, hello_version_;
  int trial_ = 0;
  bool trial_open_ = false;              // begin_trial sent, end_trial not yet
  int files_trial_ = -1, files_cycle_ = -1;  // the observation whose files io_dir_ holds
  std::streamoff stderr_start_ = 0;          // the log's size when the process started
};

}  // namespace oac::strategies
