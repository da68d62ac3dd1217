#pragma once
// The `oacbench` command line. Each command returns the process exit code:
// 0 success / all expectations hold, 1 an expectation failed, 2 bad input,
// 3 a bug stopped a run (harness::TrialBug), 130 interrupted.
// The subcommands live one per file (cmd_NAME.cpp, declared in subcommands.hpp).

#include <functional>

namespace oac::app {

int main_entry(int argc, char** argv);

// Runs a parsed command and turns what it throws into the exit codes above,
// with the message on stderr (main_entry's error handling, callable by tests).
int exit_code_of(const std::function<int()>& command);

}  // namespace oac::app
