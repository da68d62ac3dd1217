// What a command throws becomes the exit code of docs (app/commands.hpp):
// a bug that stopped a run is 3 with its message on stderr, bad input 2 as
// FILE:LINE: field: reason, and what returns normally keeps its code.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "app/commands.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"

namespace {

// The exit code of `command` and what it printed on stderr.
std::pair<int, std::string> exit_code_and_stderr(const std::function<int()>& command) {
  testing::internal::CaptureStderr();
  const int code = oac::app::exit_code_of(command);
  return {code, testing::internal::GetCapturedStderr()};
}

}  // namespace

TEST(ExitCodes, ABugThatStoppedARunIsThreeAndSaysWhere) {
  const auto [code, message] = exit_code_and_stderr([]() -> int {
    throw oac::harness::TrialBug("fake_scene", "fake_drop", 1, "parameter 'mass_kgg' is not declared",
                                 "out/trials.jsonl");
  });
  EXPECT_EQ(code, oac::harness::kBugExitCode);
  EXPECT_EQ(code, 3);
  for (const char* part : {"bug", "fake_scene", "trial 1", "mass_kgg", "out/trials.jsonl"})
    EXPECT_NE(message.find(part), std::string::npos) << part << " not in: " << message;
}

TEST(ExitCodes, BadInputIsTwoAsFileLineField) {
  const auto [code, message] = exit_code_and_stderr([]() -> int {
    throw oac::harness::InputError("scene.yaml", 5, "mass", "must be positive");
  });
  EXPECT_EQ(code, 2);
  EXPECT_NE(message.find("scene.yaml:5: mass: must be positive"), std::string::npos) << message;
}

TEST(ExitCodes, ACommandThatReturnsKeepsItsCode) {
  EXPECT_EQ(oac::app::exit_code_of([] { return 0; }), 0);
  EXPECT_EQ(oac::app::exit_code_of([] { return 1; }), 1);
  EXPECT_EQ(oac::app::exit_code_of([] { return 130; }), 130);
}
