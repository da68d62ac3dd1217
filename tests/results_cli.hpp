#pragma once
// Running the CLI with its output captured (check and compare report on stdout).
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace oac::test {

struct CliResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr
};

inline CliResult run_cli_captured(const std::vector<std::string>& args) {
  std::string cmd = OACBENCH_BINARY;
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " 2>&1";
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), pipe)) > 0) r.output.append(buf.data(), n);
  const int rc = ::pclose(pipe);
  r.exit_code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

}  // namespace oac::test
