// What a params struct checks beyond kinds and ranges is bad input with the
// file, line and field, found when the file is validated: before, an even
// StereoSGBM window threw inside the trial and stopped the run as a bug.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "experiments/experiments.hpp"
#include "harness/experiment.hpp"
#include "harness/scenario.hpp"

namespace fs = std::filesystem;

namespace {

const oac::harness::Experiment& experiment(const std::string& name) {
  return *oac::experiments::builtin_registry().find(name);
}

// The errors validate_against collects for a box_grasp/mvbb file with `params`.
std::vector<oac::harness::InputError> errors_of(const std::string& name, const std::string& experiment_name,
                                                const std::string& params) {
  const fs::path dir = oac::test::fresh_dir("param_checks", name);
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  oac::write_file_atomic(file, "experiment: " + experiment_name + "\nparams:\n" + params);
  const auto s = oac::harness::load_scenario(file);
  std::vector<oac::harness::InputError> errors;
  oac::harness::validate_against(s, experiment(experiment_name), errors);
  return errors;
}

TEST(ParamChecks, AnEvenStereoWindowIsBadInputAtItsLine) {
  const auto errors = errors_of("even_window", "box_grasp", "  attempts: 1\n  sgbm_block_size: 6\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 4);
  EXPECT_EQ(errors[0].field, "params.sgbm_block_size");
  EXPECT_NE(std::string(errors[0].what()).find("odd"), std::string::npos) << errors[0].what();
  EXPECT_TRUE(errors_of("odd_window", "box_grasp", "  sgbm_block_size: 7\n").empty());
}

TEST(ParamChecks, DenseStereoNeedsItsNearestDepthBeforeItsFarthest) {
  const auto errors = errors_of("depths", "mvbb_decomposition",
                                "  input: camera\n  stereo_min_depth: 2.0\n  stereo_max_depth: 1.0\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "params.stereo_min_depth");
  EXPECT_EQ(errors[0].line, 4);
  // The model's own points need no stereo: nothing to check there.
  EXPECT_TRUE(errors_of("depths_model", "mvbb_decomposition",
                        "  input: model\n  stereo_min_depth: 2.0\n  stereo_max_depth: 1.0\n")
                  .empty());
}

}  // namespace
