#include "harness/trial_sinks.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <stdexcept>

#include "core/paths.hpp"
#include "core/rng.hpp"
#include "harness/scenario.hpp"

namespace oac::harness {

namespace fs = std::filesystem;
using nlohmann::json;

TrialLog::TrialLog(const fs::path& path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error("cannot open " + path.string() + " for writing");
}

TrialLog::~TrialLog() {
  if (fd_ >= 0) ::close(fd_);
}

void TrialLog::append(const TrialRecord& record) {
  const std::string text = to_json(record).dump() + "\n";
  std::lock_guard lock(mutex_);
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

std::vector<TrialRecord> read_finished_trials(const fs::path& path, std::uint64_t run_seed, int trials) {
  std::vector<TrialRecord> out;
  if (!fs::exists(path)) return out;
  const std::string text = read_text_file(path);
  std::size_t keep = 0, pos = 0;
  while (pos < text.size()) {
    const auto nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // a half line from a killed run
    json line;
    try {
      line = json::parse(text.substr(pos, nl - pos));
    } catch (const json::exception&) {
      break;
    }
    const auto not_this_run = [&] {
      return InputError(path.string(), static_cast<int>(out.size()) + 1, "trial",
                        "--resume: this trials.jsonl belongs to another run (different seed or trial count)");
    };
    TrialRecord record;
    try {
      record = trial_record_from_json(line);
    } catch (const std::exception&) {
      throw not_this_run();
    }
    if (record.index < 0 || record.index >= trials ||
        record.seed != trial_seed(run_seed, static_cast<std::uint64_t>(record.index)))
      throw not_this_run();
    out.push_back(std::move(record));
    pos = nl + 1;
    keep = pos;
  }
  if (keep < text.size()) fs::resize_file(path, keep);
  return out;
}

void write_in_trial_order(const fs::path& path, std::vector<TrialRecord> records) {
  std::sort(records.begin(), records.end(), [](const TrialRecord& a, const TrialRecord& b) { return a.index < b.index; });
  std::string text;
  for (const auto& r : records) text += to_json(r).dump() + "\n";
  write_file_atomic(path, text);
}

namespace {

std::string format_eta(double s) {
  char buf[32];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.0f s", s);
  return buf;
}

}  // namespace

ProgressLine::ProgressLine(std::string scenario, int total_trials, int already_done, int to_run, bool enabled)
    : scenario_(std::move(scenario)),
      total_(total_trials),
      already_done_(already_done),
      to_run_(to_run),
      enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {}

void ProgressLine::trial_finished(int finished_in_this_run) {
  if (!enabled_) return;
  std::lock_guard lock(mutex_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = finished_in_this_run / std::max(elapsed, 1e-9);
  const double eta = (static_cast<double>(to_run_) - finished_in_this_run) / std::max(rate, 1e-9);
  std::fprintf(stderr, "\r%s: %d/%zu trials, %.2f trials/s, ETA %s   ", scenario_.c_str(), finished_in_this_run + already_done_,
               static_cast<std::size_t>(total_), rate, format_eta(eta).c_str());
  std::fflush(stderr);
}

void ProgressLine::end() {
  if (enabled_) std::fprintf(stderr, "\n");
}

TrialSinks::TrialSinks(const fs::path& trials_path, OnTrial on_trial, ProgressLine& progress)
    : log_(trials_path), on_trial_(std::move(on_trial)), progress_(progress) {}

void TrialSinks::finished(const TrialRecord& record) {
  log_.append(record);
  if (on_trial_) {
    std::lock_guard lock(on_trial_mutex_);
    on_trial_(record);
  }
  progress_.trial_finished(finished_.fetch_add(1) + 1);
}

int TrialSinks::finished_count() const { return finished_.load(); }

}  // namespace oac::harness
