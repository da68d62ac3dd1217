#pragma once
// The subcommands of `oacbench`, one file each (cmd_NAME.cpp). Each add_NAME
// declares its subcommand on `app`, with its options and help texts, and
// returns it with the function that executes it once the command line is
// parsed. main_entry (commands.cpp) adds them in the order `oacbench --help`
// lists them and executes the one that was given.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace oac::app {

struct Subcommand {
  // Parsed when this subcommand was given (for `baseline save`, the nested one).
  CLI::App* cli = nullptr;
  // Returns the process exit code. `command_line` is the whole command as
  // given, which runs record with their results.
  std::function<int(const std::string& command_line)> execute;
};

Subcommand add_list(CLI::App& app);
Subcommand add_docs(CLI::App& app);
Subcommand add_validate(CLI::App& app);
Subcommand add_run(CLI::App& app);
Subcommand add_suite(CLI::App& app);
Subcommand add_compare(CLI::App& app);
Subcommand add_merge(CLI::App& app);
Subcommand add_baseline(CLI::App& app);  // `baseline save`
Subcommand add_check(CLI::App& app);
Subcommand add_render(CLI::App& app);
Subcommand add_report(CLI::App& app);

}  // namespace oac::app
