// `oacbench validate FILES...`: checks scenario files against the schema and
// their experiments' declarations, and prints every problem as FILE:LINE: field: reason.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/command_support.hpp"
#include "app/subcommands.hpp"
#include "harness/scenario.hpp"

namespace oac::app {

namespace {

struct ValidateArgs {
  std::vector<std::string> files;
};

int execute_validate(const ValidateArgs& a) {
  int rc = 0;
  for (const auto& f : a.files) {
    try {
      load_checked(f);
      std::printf("%s: ok\n", f.c_str());
    } catch (const harness::InputError& err) {
      print_input_error(err);
      rc = 2;
    }
  }
  return rc;
}

}  // namespace

Subcommand add_validate(CLI::App& app) {
  auto a = std::make_shared<ValidateArgs>();
  auto* validate = app.add_subcommand("validate", "Check scenario files against the schema (exit 2 with FILE:LINE: field: reason)");
  validate->add_option("files", a->files, "scenario files")->required()->check(CLI::ExistingFile);
  return {validate, [a](const std::string&) { return execute_validate(*a); }};
}

}  // namespace oac::app
