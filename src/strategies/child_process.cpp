#include "strategies/child_process.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace oac::strategies {

namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// Milliseconds until `deadline` for poll(), at least 0, rounded up so that a
// wait does not end a little before its deadline.
int poll_ms(ChildProcess::Clock::time_point deadline) {
  const auto left = deadline - ChildProcess::Clock::now();
  if (left <= ChildProcess::Clock::duration::zero()) return 0;
  const auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(left).count() + 1;
  return ms > 1000000 ? 1000000 : static_cast<int>(ms);
}

// write() with SIGPIPE blocked for this thread: a pipe whose reader has gone
// gives EPIPE, and the SIGPIPE the kernel raised for it is taken back, so
// that neither kills the process nor reaches a handler of the program that
// embeds us (the usual way when the signal's disposition is not ours to set).
ssize_t write_without_sigpipe(int fd, const char* data, std::size_t size) {
  sigset_t pipe_only, old_mask;
  sigemptyset(&pipe_only);
  sigaddset(&pipe_only, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_only, &old_mask);
  sigset_t pending;
  sigpending(&pending);
  const bool was_pending = sigismember(&pending, SIGPIPE) == 1;
  const ssize_t n = ::write(fd, data, size);
  const int error = errno;
  if (n < 0 && error == EPIPE && !was_pending) {
    const timespec no_wait{0, 0};
    while (sigtimedwait(&pipe_only, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }
  pthread_sigmask(SIG_SETMASK, &old_mask, nullptr);
  errno = error;
  return n;
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    const char* name = strsignal(sig);
    return "was killed by signal " + std::to_string(sig) + (name ? std::string(" (") + name + ")" : std::string());
  }
  return "ended with wait status " + std::to_string(status);
}

}  // namespace

ChildProcess::ChildProcess(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                           const std::filesystem::path& stderr_log, std::size_t max_line_bytes)
    : max_line_bytes_(max_line_bytes) {
  if (argv.empty()) throw std::invalid_argument("ChildProcess: no program");
  // O_CLOEXEC: children that other workers start at the same time must not
  // inherit our ends, or the child's EOF would never come.
  int to_child[2], from_child[2];
  if (::pipe2(to_child, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  if (::pipe2(from_child, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(to_child[0]);
    ::close(to_child[1]);
    throw std::runtime_error(std::string("pipe: ") + std::strerror(error));
  }
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, to_child[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, from_child[1], STDOUT_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
#if defined(__GLIBC__) && __GLIBC_PREREQ(2, 34)
  // Nothing else of ours: a descriptor some library opened without
  // O_CLOEXEC (a database, a renderer's file) stays out of the strategy.
  posix_spawn_file_actions_addclosefrom_np(&actions, STDERR_FILENO + 1);
#endif
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);  // the child gets the usual SIGPIPE, whatever ours is
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // Our environment, and PYTHONUNBUFFERED=1 unless it is set: Python buffers
  // a pipe's stdout in blocks, so a print() without flush would otherwise
  // never reach us and look like a hang.
  static char unbuffered[] = "PYTHONUNBUFFERED=1";
  std::vector<char*> env;
  bool python_set = false;
  for (char** e = environ; e && *e; ++e) {
    env.push_back(*e);
    if (std::strncmp(*e, "PYTHONUNBUFFERED=", 17) == 0) python_set = true;
  }
  if (!python_set) env.push_back(unbuffered);
  env.push_back(nullptr);
  // glibc's posix_spawnp reports a failed exec (and a failed chdir or open)
  // as its result, so a missing program is an error here, not a child that
  // exits with 127.
  const int spawned = ::posix_spawnp(&pid_, argv[0].c_str(), &actions, &attr, args.data(), env.data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(to_child[0]);
  ::close(from_child[1]);
  if (spawned != 0) {
    ::close(to_child[1]);
    ::close(from_child[0]);
    pid_ = -1;
    reaped_ = true;
    throw std::runtime_error(std::strerror(spawned));
  }
  stdin_fd_ = to_child[1];
  stdout_fd_ = from_child[0];
  ::fcntl(stdin_fd_, F_SETFL, ::fcntl(stdin_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(stdout_fd_, F_SETFL, ::fcntl(stdout_fd_, F_GETFL) | O_NONBLOCK);
}

ChildProcess::~ChildProcess() { kill_and_reap(); }

bool ChildProcess::drain_stdout() {
  char chunk[65536];
  while (buffer_.size() <= max_line_bytes_) {
    const ssize_t n = ::read(stdout_fd_, chunk, sizeof chunk);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
      continue;
    }
    if (n == 0) {
      stdout_eof_ = true;
      return false;
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return true;
    stdout_eof_ = true;  // a read error: the stream is as good as closed
    return false;
  }
  return true;
}

ChildProcess::Io ChildProcess::write_all(std::string_view data, Clock::time_point deadline) {
  if (stdin_fd_ < 0) return Io::closed;
  while (!data.empty()) {
    const ssize_t n = write_without_sigpipe(stdin_fd_, data.data(), data.size());
    if (n > 0) {
      data.remove_prefix(static_cast<std::size_t>(n));
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return Io::closed;  // EPIPE: the child has gone
    // The pipe is full: wait for room, reading what the child says meanwhile
    // (up to the line limit; read_line reports a longer line).
    pollfd fds[2] = {{stdin_fd_, POLLOUT, 0}, {stdout_fd_, POLLIN, 0}};
    const bool reading = !stdout_eof_ && buffer_.size() <= max_line_bytes_;
    const int r = ::poll(fds, reading ? 2 : 1, poll_ms(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return Io::timeout;
    if (reading && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) drain_stdout();
    if (fds[0].revents & (POLLERR | POLLHUP)) return Io::closed;
    if (Clock::now() >= deadline && !(fds[0].revents & POLLOUT)) return Io::timeout;
  }
  return Io::ok;
}

ChildProcess::Io ChildProcess::read_line(std::string& line, Clock::time_point deadline) {
  std::size_t searched = 0;
  for (;;) {
    const std::size_t newline = buffer_.find('\n', searched);
    if (newline != std::string::npos) {
      if (newline > max_line_bytes_) return Io::too_long;
      line.assign(buffer_, 0, newline);
      buffer_.erase(0, newline + 1);
      return Io::ok;
    }
    searched = buffer_.size();
    if (buffer_.size() > max_line_bytes_) return Io::too_long;
    if (stdout_eof_) return Io::closed;
    pollfd fd{stdout_fd_, POLLIN, 0};
    const int r = ::poll(&fd, 1, poll_ms(deadline));
    if (r < 0 && errno == EINTR) continue;
    if (r == 0) return Io::timeout;
    drain_stdout();
  }
}

void ChildProcess::close_stdin() { close_fd(stdin_fd_); }

std::string ChildProcess::wait_exit(Clock::time_point deadline) {
  if (pid_ < 0) return "never started";
  for (;;) {
    if (!reaped_) {
      const pid_t r = ::waitpid(pid_, &status_, WNOHANG);
      if (r == pid_ || (r < 0 && errno == ECHILD)) reaped_ = true;
    }
    if (reaped_) return describe_status(status_);
    if (Clock::now() >= deadline) return "";
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

void ChildProcess::kill_and_reap() {
  close_fd(stdin_fd_);
  close_fd(stdout_fd_);
  if (pid_ > 0 && !reaped_) {
    // The group first (what the child started), then the child itself, in
    // case it left its group.
    ::kill(-pid_, SIGKILL);
    ::kill(pid_, SIGKILL);
    while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
    }
    reaped_ = true;
  }
}

}  // namespace oac::strategies
