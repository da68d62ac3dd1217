#pragma once
// The `oacbench` command line. Each command returns the process exit code:
// 0 success / all expectations hold, 1 an expectation failed, 2 bad input.
// The subcommands live one per file (cmd_NAME.cpp, declared in subcommands.hpp).

namespace oac::app {

int main_entry(int argc, char** argv);

}  // namespace oac::app
