#pragma once
// Where a finished trial goes: the trials.jsonl log (and reading it back for
// --resume), the progress line on a terminal and the caller's on_trial hook
// (the results database). The runner's pool hands each finished trial to
// TrialSinks::finished and knows nothing else about them.
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <atomic>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "harness/trial_record.hpp"

namespace oac::harness {

// Appends whole lines with one write() each, so a killed process leaves no half line.
class TrialLog {
 public:
  explicit TrialLog(const std::filesystem::path& path);
  ~TrialLog();
  TrialLog(const TrialLog&) = delete;
  TrialLog& operator=(const TrialLog&) = delete;
  void append(const TrialRecord& record);
 private:
  int fd_ = -1;
  std::mutex mutex_;
};

// The complete trial records already in a trials.jsonl (none when it does
// not exist); truncates a half-written last line so appending continues
// cleanly. Throws InputError when a record is not of this run (its index
// outside [0, trials) or its seed not trial_seed(run_seed, index)).
std::vector<TrialRecord> read_finished_trials(const std::filesystem::path& path, std::uint64_t run_seed, int trials);

// Rewrites trials.jsonl with the records sorted by trial index, so the file
// does not depend on scheduling.
void write_in_trial_order(const std::filesystem::path& path, std::vector<TrialRecord> records);

// "NAME: done/total trials, rate, ETA" on stderr, rewritten in place.
class ProgressLine {
 public:
  ProgressLine(std::string scenario, int total_trials, int already_done, int to_run, bool enabled);
  void trial_finished(int finished_in_this_run);
  void end();  // the newline after the last update
 private:
  std::string scenario_;
  int total_, already_done_, to_run_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

// Everything a finished trial is handed to, in order: the log line first (so
// the hook never sees a trial that is not on disk), then the hook, then the
// progress line. Called from worker threads.
class TrialSinks {
 public:
  using OnTrial = std::function<void(const TrialRecord& record)>;
  TrialSinks(const std::filesystem::path& trials_path, OnTrial on_trial, ProgressLine& progress);
  void finished(const TrialRecord& record);
  int finished_count() const;
 private:
  TrialLog log_;
  OnTrial on_trial_;
  std::mutex on_trial_mutex_;  // the hook sees one trial at a time
  ProgressLine& progress_;
  std::atomic<int> finished_{0};
};

}  // namespace oac::harness
