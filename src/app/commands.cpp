#include "app/commands.hpp"

#include <CLI/CLI.hpp>
#include <mujoco/mujoco.h>

#include <cstdio>
#include <exception>
#include <functional>
#include <string>
#include <vector>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "harness/scenario.hpp"
#include "sim/world.hpp"

namespace oac::app {

namespace {

std::string joined_command(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) {
    if (i) s += ' ';
    s += argv[i];
  }
  return s;
}

}  // namespace

int main_entry(int argc, char** argv) {
  // Built against one MuJoCo (the pinned wheel's headers); a different
  // library found at run time would simulate other physics without a word.
  if (mj_version() != mjVERSION_HEADER) {
    std::fprintf(stderr,
                 "oacbench: built for MuJoCo %d.%d.%d but loaded the MuJoCo library %s; run tools/setup.sh, which "
                 "installs the pinned version (tools/requirements.txt) into .venv\n",
                 mjVERSION_HEADER / 1000000, mjVERSION_HEADER / 1000 % 1000, mjVERSION_HEADER % 1000, mj_versionString());
    return 1;
  }
  sim::install_mujoco_handlers();
  CLI::App app{"oacbench: the PACO-PLUS D4.1.2 experiments as scored, repeatable MuJoCo scenarios"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("oacbench ") + OACBENCH_VERSION + ", MuJoCo " + mj_versionString());

  // In the order `oacbench --help` lists them.
  const std::vector<Subcommand> subcommands = {
      add_list(app),  add_docs(app),     add_validate(app), add_run(app),    add_suite(app),  add_compare(app),
      add_merge(app), add_baseline(app), add_check(app),    add_render(app), add_report(app),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;
  }

  return exit_code_of([&] {
    for (const auto& sub : subcommands)
      if (sub.cli->parsed()) return sub.execute(joined_command(argc, argv));
    return 0;
  });
}

int exit_code_of(const std::function<int()>& command) {
  try {
    return command();
  } catch (const harness::InputError& err) {
    print_input_error(err);
    return 2;
  } catch (const sim::ModelError& err) {
    std::fprintf(stderr, "model error: %s\n", err.what());
    return 2;
  } catch (const harness::TrialBug& err) {
    std::fprintf(stderr, "oacbench: %s\n", err.what());
    return harness::kBugExitCode;
  } catch (const std::exception& err) {
    std::fprintf(stderr, "error: %s\n", err.what());
    return 2;
  }
}

}  // namespace oac::app
