#pragma once
// The test helpers, one copy every test uses so that a fix here reaches them
// all: fresh folders, running a shell command and reading what it printed,
// reading trials.jsonl, and running the oacbench CLI. Only the tests of
// tests/e2e/ are given OACBENCH_BINARY (tests/CMakeLists.txt), so a unit test
// that tries to run the binary does not compile: it belongs in tests/e2e/.
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace oac::test {

// An empty-to-be folder under the temp directory, unique per test process.
inline std::filesystem::path fresh_dir(const std::string& suite, const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("oacbench_test_" + suite + "_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  return dir;
}

struct CliResult {
  int exit_code = -1;  // -1 when it did not exit normally
  std::string output;  // what it printed: stdout and stderr, or stderr alone (run_cli_stderr)
};

namespace detail {
// Runs a shell command line as given (its redirections included) and reads its stdout.
inline CliResult run_piped(const std::string& command_line) {
  CliResult r;
  FILE* pipe = ::popen(command_line.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int rc = ::pclose(pipe);
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}
}  // namespace detail

// A shell command's exit code and its stdout and stderr; run from folder `dir` when given.
inline CliResult run_shell_captured(const std::string& command, const std::filesystem::path& dir = {}) {
  return detail::run_piped((dir.empty() ? "" : "cd '" + dir.string() + "' && ") + command + " 2>&1");
}

#ifdef OACBENCH_BINARY
// The shell command line that runs the CLI with `args`, each in single quotes.
inline std::string cli_command(const std::vector<std::string>& args) {
  std::string cmd = OACBENCH_BINARY;
  for (const auto& a : args) cmd += " '" + a + "'";
  return cmd;
}

// The CLI's exit code (output discarded), -1 when it did not exit normally.
inline int run_cli(const std::vector<std::string>& args) {
  const int rc = std::system((cli_command(args) + " >/dev/null 2>&1").c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// The CLI's exit code and its stdout and stderr.
inline CliResult run_cli_captured(const std::vector<std::string>& args) {
  return run_shell_captured(cli_command(args));
}

// The CLI's exit code and its stderr alone (stdout discarded).
inline CliResult run_cli_stderr(const std::vector<std::string>& args) {
  return detail::run_piped(cli_command(args) + " 2>&1 >/dev/null");
}
#endif  // OACBENCH_BINARY

// Removes every key named wall_* from the objects inside `j`, at any depth
// (the strategy's time per cycle, details.cycles[k].wall_strategy_ms, ...).
inline void drop_wall_fields(nlohmann::json& j) {
  if (j.is_array())
    for (auto& item : j) drop_wall_fields(item);
  if (!j.is_object()) return;
  for (auto it = j.begin(); it != j.end();) {
    if (it.key().rfind("wall_", 0) == 0) {
      it = j.erase(it);
    } else {
      drop_wall_fields(it.value());
      ++it;
    }
  }
}

// trials.jsonl without what depends on the machine: the trial's wall time,
// the wall_* fields of its details and, when asked, the metrics named wall_*.
inline std::vector<nlohmann::json> records(const std::filesystem::path& file, bool drop_wall_metrics) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("wall_seconds");
    if (j.contains("details")) drop_wall_fields(j["details"]);
    if (drop_wall_metrics)
      for (auto it = j["metrics"].begin(); it != j["metrics"].end();)
        it = it.key().rfind("wall_", 0) == 0 ? j["metrics"].erase(it) : std::next(it);
    out.push_back(j);
  }
  return out;
}

}  // namespace oac::test
