#pragma once
// A child process spoken to through pipes, one line at a time, with a
// deadline on every read and write: what an external strategy
// (external.hpp) runs on. POSIX only (posix_spawn, poll, waitpid).
//
// The child gets its own process group, so that killing it also ends what it
// started (a shell script's python, say); its stderr is appended to a file.
// Writing to a child that has gone never raises SIGPIPE in this process: the
// write reports the broken pipe instead.
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace oac::strategies {

class ChildProcess {
 public:
  using Clock = std::chrono::steady_clock;

  // Starts argv[0] (searched in PATH when it has no '/') with `argv` in the
  // working directory `cwd`, its stderr appended to `stderr_log`. A line the
  // child writes may be at most `max_line_bytes` long. Throws
  // std::runtime_error with the reason when it cannot start (no such
  // program, not executable, no such folder).
  ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
               const std::filesystem::path& stderr_log, std::size_t max_line_bytes);
  ~ChildProcess();  // kill_and_reap()
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  enum class Io {
    ok,
    timeout,   // the deadline passed
    closed,    // the child closed its end (exited, crashed, or closed the stream)
    too_long,  // read_line: more than max_line_bytes without a newline
  };

  // Writes all of `data` to the child's stdin. While it waits for the pipe it
  // keeps reading the child's stdout, so that a child that writes before it
  // reads cannot deadlock the two.
  Io write_all(std::string_view data, Clock::time_point deadline);
  // The next line of the child's stdout, without its '\n'.
  Io read_line(std::string& line, Clock::time_point deadline);
  // EOF on the child's stdin: the polite way to ask it to finish.
  void close_stdin();
  // Waits until `deadline` for the child to exit. Returns how it ended
  // ("exited with status 3", "was killed by signal 11 (Segmentation fault)"),
  // or an empty string when it is still running.
  std::string wait_exit(Clock::time_point deadline);
  // SIGKILL to the child's process group, then waits for the child.
  void kill_and_reap();

  pid_t pid() const { return pid_; }
  bool running() const { return !reaped_; }

 private:
  // Moves what the child's stdout has now into buffer_; false at EOF.
  bool drain_stdout();

  pid_t pid_ = -1;
  int stdin_fd_ = -1;   // our end of the child's stdin
  int stdout_fd_ = -1;  // our end of the child's stdout
  bool stdout_eof_ = false;
  bool reaped_ = false;
  int status_ = 0;      // waitpid's status once reaped_
  std::size_t max_line_bytes_;
  std::string buffer_;  // read from stdout, not yet returned
};

}  // namespace oac::strategies
