#pragma once
// Running the oacbench CLI from a test and reading what it wrote: shared by
// the end-to-end tests of the grasping experiments.
#include <sys/wait.h>
#include <unistd.h>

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

// The CLI's exit code (output discarded), -1 when it did not exit normally.
inline int run_cli(const std::vector<std::string>& args) {
  std::string cmd = OACBENCH_BINARY;
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " >/dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// trials.jsonl without what depends on the machine: the trial's wall time and,
// when asked, the metrics named wall_*.
inline std::vector<nlohmann::json> records(const std::filesystem::path& file, bool drop_wall_metrics) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    nlohmann::json j = nlohmann::json::parse(line);
    j.erase("wall_seconds");
    if (drop_wall_metrics)
      for (auto it = j["metrics"].begin(); it != j["metrics"].end();)
        it = it.key().rfind("wall_", 0) == 0 ? j["metrics"].erase(it) : std::next(it);
    out.push_back(j);
  }
  return out;
}

}  // namespace oac::test
