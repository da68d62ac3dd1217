// The scenario schema: a full valid file reads back every key, and each class of
// malformed file fails with the exact line and field of its problem.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <string>

#include "cli_run.hpp"
#include "core/paths.hpp"
#include "harness/experiment.hpp"
#include "harness/scenario.hpp"
#include "harness/typed_params.hpp"
#include "core/rng.hpp"
#include "sim/objects.hpp"
#include "sim/world.hpp"

namespace oac::harness {
namespace {

std::filesystem::path data(const std::string& name) {
  return std::filesystem::path(OACBENCH_TEST_DATA) / "scenarios" / name;
}

// The InputError a file raises (fails the test when it loads).
InputError load_error(const std::string& name) {
  try {
    load_scenario(data(name));
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << name << " loaded without an error";
  return InputError(name, -1, "", "");
}

TEST(ScenarioLoad, FullFileReadsEveryKey) {
  const Scenario s = load_scenario(data("valid_full.yaml"));
  EXPECT_EQ(s.experiment, "settle");
  EXPECT_EQ(s.experiment_line, 2);
  EXPECT_EQ(s.name, "settle_full");
  EXPECT_EQ(s.description, "A mug, a can and a box on the hard floor, plus five random drops.");
  EXPECT_EQ(s.workcell.robot, "rx60_pg70");

  const auto& cam = s.workcell.camera;
  EXPECT_EQ(cam.name, "bumblebee2");
  EXPECT_EQ(cam.lens, "43deg");
  EXPECT_EQ(cam.width, 640);
  EXPECT_EQ(cam.height, 480);
  EXPECT_DOUBLE_EQ(cam.baseline, 0.12);
  EXPECT_DOUBLE_EQ(cam.position[0], 1.2);
  EXPECT_DOUBLE_EQ(cam.position[2], 0.45);
  EXPECT_DOUBLE_EQ(cam.look_at[2], -0.25);
  EXPECT_DOUBLE_EQ(cam.znear, 0.1);
  EXPECT_DOUBLE_EQ(cam.zfar, 4.0);

  const auto& scene = s.workcell.scene;
  EXPECT_EQ(scene.floor, "hard");
  EXPECT_FALSE(scene.storage_box);
  ASSERT_EQ(scene.objects.size(), 3u);
  const auto& mug = scene.objects[0];
  EXPECT_EQ(mug.name, "red_mug");
  EXPECT_EQ(mug.type, "mug");
  EXPECT_DOUBLE_EQ(mug.size.at("radius"), 0.04);
  EXPECT_DOUBLE_EQ(mug.size.at("height"), 0.1);
  EXPECT_DOUBLE_EQ(mug.mass, 0.3);
  EXPECT_DOUBLE_EQ(mug.friction, 0.9);
  EXPECT_FALSE(mug.fixed);
  EXPECT_GT(mug.rgba[0], 0.5);  // "red"
  EXPECT_LT(mug.rgba[1], 0.5);
  EXPECT_DOUBLE_EQ(mug.pose.pos[0], 0.45);
  EXPECT_DOUBLE_EQ(mug.pose.pos[2], -0.25);
  // Yaw 90 deg about Z: q = (cos 45, 0, 0, sin 45).
  EXPECT_NEAR(mug.pose.quat[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(mug.pose.quat[1], 0.0, 1e-12);
  EXPECT_NEAR(mug.pose.quat[2], 0.0, 1e-12);
  EXPECT_NEAR(mug.pose.quat[3], std::sqrt(0.5), 1e-12);

  // Size parameters the file leaves out keep the type's defaults.
  const sim::ObjectType* mug_type = sim::find_object_type("mug");
  ASSERT_NE(mug_type, nullptr);
  for (const auto& p : mug_type->params) {
    if (p.name == "radius" || p.name == "height") continue;
    EXPECT_DOUBLE_EQ(mug.size.at(p.name), p.default_value) << p.name;
  }

  const auto& can = scene.objects[1];
  EXPECT_EQ(can.name, "can1");  // default: type + list index
  EXPECT_TRUE(can.fixed);
  EXPECT_DOUBLE_EQ(can.rgba[2], 0.3);
  EXPECT_DOUBLE_EQ(can.rgba[3], 0.5);
  EXPECT_EQ(can.pose.quat, (std::array<double, 4>{1, 0, 0, 0}));  // [2,0,0,0] normalised
  const sim::ObjectType* can_type = sim::find_object_type("can");
  ASSERT_NE(can_type, nullptr);
  EXPECT_DOUBLE_EQ(can.mass, can_type->default_mass);
  EXPECT_DOUBLE_EQ(can.friction, can_type->default_friction);
  EXPECT_EQ(can.size.size(), can_type->params.size());

  const auto& box = scene.objects[2];
  EXPECT_EQ(box.name, "box2");
  EXPECT_DOUBLE_EQ(box.size.at("length"), 0.12);
  // Roll 90 deg about X: q = (cos 45, sin 45, 0, 0).
  EXPECT_NEAR(box.pose.quat[0], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(box.pose.quat[1], std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(box.pose.quat[2], 0.0, 1e-12);

  ASSERT_TRUE(scene.randomiser.has_value());
  EXPECT_EQ(scene.randomiser->count, 5);
  EXPECT_EQ(scene.randomiser->pool, (std::vector<std::string>{"mug", "can", "box"}));
  EXPECT_DOUBLE_EQ(scene.randomiser->region_min[0], 0.3);
  EXPECT_DOUBLE_EQ(scene.randomiser->region_max[1], 0.3);
  EXPECT_DOUBLE_EQ(scene.randomiser->drop_height, 0.15);
  EXPECT_EQ(scene.randomiser->seed, std::optional<std::uint64_t>(18446744073709551615ULL));  // exact, not via double

  ASSERT_EQ(s.params.size(), 5u);
  EXPECT_EQ(s.params.at("settle_time"), ParamValue(2.5));
  EXPECT_EQ(s.params.at("count"), ParamValue(3.0));
  EXPECT_EQ(s.params.at("verbose"), ParamValue(true));
  EXPECT_EQ(s.params.at("label"), ParamValue(std::string("7")));  // quoted: a string, not a number
  EXPECT_EQ(s.params.at("mode"), ParamValue(std::string("fast")));
  EXPECT_EQ(s.param_lines.at("settle_time"), 45);
  EXPECT_EQ(s.param_lines.at("mode"), 49);

  EXPECT_EQ(s.trials, 10);
  EXPECT_EQ(s.quick_trials, std::optional<int>(2));
  EXPECT_EQ(s.seed, 42u);
  EXPECT_TRUE(s.save_images);

  ASSERT_EQ(s.expect.size(), 2u);
  EXPECT_EQ(s.expect[0].metric, "at_rest_fraction");
  EXPECT_EQ(s.expect[0].stat, "mean");
  EXPECT_EQ(s.expect[0].min, std::optional<double>(0.9));
  EXPECT_FALSE(s.expect[0].max.has_value());
  EXPECT_EQ(s.expect[0].line, 55);
  EXPECT_EQ(s.expect[1].metric, "max_penetration_mm");
  EXPECT_EQ(s.expect[1].stat, "max");
  EXPECT_EQ(s.expect[1].max, std::optional<double>(5.0));
  EXPECT_EQ(s.expect[1].line, 56);  // the metric's line, not its first bound's
}

TEST(ScenarioLoad, RandomiserUprightProbabilityReachesTheDrops) {
  const Scenario s = load_scenario(data("minimal_randomiser_upright.yaml"));
  ASSERT_TRUE(s.workcell.scene.randomiser.has_value());
  EXPECT_DOUBLE_EQ(s.workcell.scene.randomiser->upright_probability, 1.0);
  EXPECT_DOUBLE_EQ(sim::RandomiserSpec{}.upright_probability, 0.7);
  const auto wc = sim::make_workcell(s.workcell, 3);
  auto d = sim::make_data(wc.model.get());
  // Every drop upright, whatever the seed; the default (0.7) tilts some of 60.
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(seed);
    sim::place_random_objects(wc, d.get(), rng);
    mj_forward(wc.model.get(), d.get());
    for (int body : wc.object_body) EXPECT_GT(d->xmat[9 * body + 8], 1 - 1e-9);  // body Z along world Z
  }
  int tilted = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Rng rng(seed);
    sim::place_random_objects(wc, d.get(), rng, 0.7);
    mj_forward(wc.model.get(), d.get());
    for (int body : wc.object_body) tilted += d->xmat[9 * body + 8] < 0.99;
  }
  EXPECT_GT(tilted, 5);
}

TEST(ScenarioLoad, MinimalFileGetsDefaults) {
  const Scenario s = load_scenario(data("minimal.yaml"));
  const sim::WorkcellSpec defaults;
  EXPECT_EQ(s.experiment, "settle");
  EXPECT_EQ(s.experiment_line, 1);
  EXPECT_EQ(s.name, "minimal");  // the file stem
  EXPECT_EQ(s.workcell.robot, defaults.robot);
  EXPECT_EQ(s.workcell.camera.lens, defaults.camera.lens);
  EXPECT_EQ(s.workcell.camera.position, defaults.camera.position);
  EXPECT_EQ(s.workcell.scene.floor, "foam");
  EXPECT_TRUE(s.workcell.scene.storage_box);
  EXPECT_TRUE(s.workcell.scene.objects.empty());
  EXPECT_FALSE(s.workcell.scene.randomiser.has_value());
  EXPECT_TRUE(s.params.empty());
  EXPECT_EQ(s.trials, 1);
  EXPECT_FALSE(s.quick_trials.has_value());
  EXPECT_EQ(s.seed, 1u);
  EXPECT_FALSE(s.save_images);
  EXPECT_TRUE(s.expect.empty());
}

TEST(ScenarioLoad, SceneFromTakesTheOtherFilesSceneOnly) {
  const Scenario full = load_scenario(data("valid_full.yaml"));
  const Scenario s = load_scenario(data("minimal_scene_from.yaml"));
  EXPECT_EQ(s.scene_from, data("valid_full.yaml").lexically_normal());
  ASSERT_EQ(s.workcell.scene.objects.size(), full.workcell.scene.objects.size());
  ASSERT_FALSE(full.workcell.scene.objects.empty());
  for (std::size_t i = 0; i < full.workcell.scene.objects.size(); ++i)
    EXPECT_EQ(s.workcell.scene.objects[i].name, full.workcell.scene.objects[i].name);
  EXPECT_EQ(s.workcell.scene.floor, full.workcell.scene.floor);
  EXPECT_EQ(s.workcell.scene.randomiser.has_value(), full.workcell.scene.randomiser.has_value());
  // Everything else is this file's own.
  EXPECT_EQ(s.trials, 2);
  EXPECT_EQ(s.name, "minimal_scene_from");
  EXPECT_NE(s.workcell.camera.lens, full.workcell.camera.lens);
}

// An error inside the referenced file is reported at this file's scene_from
// line, and names the other file, its line and field.
TEST(ScenarioLoad, SceneFromReportsErrorsOfTheReferencedFile) {
  const InputError e = load_error("scene_from_bad_target.yaml");
  EXPECT_EQ(std::filesystem::path(e.file), data("scene_from_bad_target.yaml"));
  EXPECT_EQ(e.line, 2);
  EXPECT_EQ(e.field, "scene_from");
  const std::string inner = data("negative_mass.yaml").string() + ":5: scene.objects[0].mass:";
  EXPECT_NE(e.reason.find(inner), std::string::npos) << e.reason;
}

struct BadFile {
  const char* file;
  int line;
  const char* field;
  const char* reason_part;  // a phrase the reason must contain
};

void PrintTo(const BadFile& b, std::ostream* os) { *os << b.file; }

class ScenarioRejects : public ::testing::TestWithParam<BadFile> {};

TEST_P(ScenarioRejects, AtTheExactLineAndField) {
  const BadFile& b = GetParam();
  const InputError e = load_error(b.file);
  EXPECT_EQ(e.line, b.line) << e.what();
  EXPECT_EQ(e.field, b.field) << e.what();
  EXPECT_NE(e.reason.find(b.reason_part), std::string::npos) << e.what();
  EXPECT_EQ(std::filesystem::path(e.file), data(b.file));
  // The message the CLI prints: FILE:LINE: field: reason.
  const std::string where = data(b.file).string() + (b.line > 0 ? ":" + std::to_string(b.line) : "") + ": ";
  EXPECT_EQ(std::string(e.what()).rfind(where, 0), 0u) << e.what();
}

INSTANTIATE_TEST_SUITE_P(
    MalformedFiles, ScenarioRejects,
    ::testing::Values(
        // A '}' closing a '[': yaml-cpp reports the line of the '}'.
        // The key on the error line names it; or, when it has none, the last key above.
        BadFile{"syntax_error.yaml", 5, "scene.objects[0].pose", "YAML syntax error"},
        BadFile{"indentation_error.yaml", 5, "scene.objects.pose", "YAML syntax error"},
        BadFile{"syntax_error_no_key.yaml", 7, "scene.objects[0].pose.position", "YAML syntax error"},
        BadFile{"unknown_top_key.yaml", 3, "trails", "did you mean 'trials'"},
        BadFile{"unknown_nested_key.yaml", 8, "scene.objects[1].colour", "unknown key 'colour'"},
        BadFile{"nan_pose.yaml", 6, "scene.objects[0].pose.position[1]", "finite"},
        BadFile{"inf_value.yaml", 5, "cameras.stereo.baseline", "finite"},
        BadFile{"negative_mass.yaml", 5, "scene.objects[0].mass", "> 0"},
        BadFile{"zero_size.yaml", 7, "scene.objects[0].size.radius", "> 0"},
        BadFile{"unknown_object_type.yaml", 6, "scene.objects[1].type", "unknown object type 'teapot'"},
        BadFile{"unknown_colour.yaml", 5, "scene.objects[0].color", "unknown colour 'mauve'"},
        BadFile{"outside_workspace.yaml", 9, "scene.objects[0].pose.position[2]", "below the floor"},
        BadFile{"duplicate_name.yaml", 7, "scene.objects[1].name", "duplicate object name 'mug0'"},
        BadFile{"trials_fraction.yaml", 3, "trials", "must be an integer"},
        BadFile{"wrong_type.yaml", 5, "scene.objects[0].friction", "expected a number"},
        BadFile{"wrong_length.yaml", 4, "cameras.stereo.position", "list of 3 values, got 2"},
        BadFile{"empty.yaml", 0, "", "empty file"},
        BadFile{"comment_only.yaml", 0, "", "empty file"},
        BadFile{"top_level_list.yaml", 1, "", "top level must be a map"},
        BadFile{"expect_no_bound.yaml", 4, "expect.max_penetration_mm", "needs min, max or both"},
        BadFile{"expect_min_above_max.yaml", 3, "expect.at_rest_fraction.max", "below min"},
        BadFile{"unknown_robot.yaml", 2, "robot", "unknown robot bundle 'rx90_pg70'"},
        BadFile{"bad_lens.yaml", 5, "cameras.stereo.lens", "must be one of 65deg, 43deg"},
        BadFile{"missing_experiment.yaml", 1, "experiment", "required key 'experiment' is missing"},
        BadFile{"vertical_camera.yaml", 5, "cameras.stereo.look_at", "vertical"},
        BadFile{"rpy_and_quat.yaml", 8, "scene.objects[0].pose.quat", "not both"},
        BadFile{"randomiser_bad_region.yaml", 6, "scene.randomiser.region.max[1]", "greater than min"},
        BadFile{"randomiser_bad_upright.yaml", 6, "scene.randomiser.upright_probability", "1.5"},
        BadFile{"quick_above_trials.yaml", 3, "quick_trials", "within [1, 4]"},
        BadFile{"two_documents.yaml", 3, "", "one YAML document"},
        BadFile{"param_nan.yaml", 3, "params.gain", "finite"},
        BadFile{"no_such_file.yaml", 0, "", "no such file"},
        BadFile{"scene_from_missing.yaml", 3, "scene_from", "no scenario file"},
        BadFile{"scene_from_and_scene.yaml", 4, "scene_from", "not both"}),
    [](const ::testing::TestParamInfo<BadFile>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      return name;
    });

// ---------------------------------------------------------------------------
// validate_against, with an experiment made for the test.

struct HandMadeParams {
  double alpha = 0.5;
  int n_hypotheses = 10;
  bool use_foam = true;
  std::string strategy = "ega";
  template <class V>
  void visit(V& v) {
    v("alpha", alpha, {.meaning = "a fraction", .source = "ours", .min = 0.0, .max = 1.0});
    v("n_hypotheses", n_hypotheses, {.meaning = "a count", .source = "ours", .min = 1.0, .max = 100.0});
    v("use_foam", use_foam, {.meaning = "a switch", .source = "ours"});
    v("strategy", strategy, {.meaning = "a choice", .source = "ours"}, {"ega", "random"});
  }
};

Experiment hand_made_experiment() {
  Experiment e;
  e.name = "hand_made";
  set_params<HandMadeParams>(e);
  e.metrics = {"success_rate", "attempts"};
  return e;
}

InputError validate_error(const std::string& name) {
  const Scenario s = load_scenario(data(name));
  try {
    validate_against(s, hand_made_experiment());
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << name << " validated without an error";
  return InputError(name, -1, "", "");
}

TEST(ValidateAgainst, FillsDefaultsAndKeepsGivenValues) {
  const Scenario s = load_scenario(data("validate_params.yaml"));
  const Params p = validate_against(s, hand_made_experiment());
  EXPECT_EQ(p.values.size(), 4u);
  const auto typed = read_params<HandMadeParams>(p);
  EXPECT_DOUBLE_EQ(typed.alpha, 0.25);             // from the file
  EXPECT_EQ(typed.strategy, "random");             // from the file
  EXPECT_EQ(typed.n_hypotheses, 10);               // default
  EXPECT_TRUE(typed.use_foam);                     // default
  const nlohmann::json j = p.to_json();
  EXPECT_EQ(j.at("alpha"), 0.25);
  EXPECT_TRUE(j.at("n_hypotheses").is_number_integer());
  EXPECT_EQ(j.at("n_hypotheses"), 10);
  EXPECT_EQ(j.at("use_foam"), true);
  EXPECT_EQ(j.at("strategy"), "random");
}

TEST(ValidateAgainst, UnknownParameterNamesTheKeyAndItsLine) {
  const InputError e = validate_error("validate_unknown_param.yaml");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.field, "params.beta");
  EXPECT_NE(e.reason.find("alpha, n_hypotheses, use_foam, strategy"), std::string::npos) << e.reason;
}

TEST(ValidateAgainst, WrongKind) {
  const InputError e = validate_error("validate_wrong_kind.yaml");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.field, "params.use_foam");
  EXPECT_NE(e.reason.find("expected true or false"), std::string::npos) << e.reason;
}

TEST(ValidateAgainst, IntegerMustBeWhole) {
  const InputError e = validate_error("validate_not_whole.yaml");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.field, "params.n_hypotheses");
  EXPECT_NE(e.reason.find("expected an integer"), std::string::npos) << e.reason;
}

TEST(ValidateAgainst, OutOfRange) {
  const InputError e = validate_error("validate_out_of_range.yaml");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.field, "params.alpha");
  EXPECT_NE(e.reason.find("within [0, 1]"), std::string::npos) << e.reason;
}

TEST(ValidateAgainst, StringAmongChoices) {
  const InputError e = validate_error("validate_bad_choice.yaml");
  EXPECT_EQ(e.line, 3);
  EXPECT_EQ(e.field, "params.strategy");
  EXPECT_NE(e.reason.find("ega, random"), std::string::npos) << e.reason;
}

TEST(ValidateAgainst, UnknownMetric) {
  const InputError e = validate_error("validate_unknown_metric.yaml");
  EXPECT_EQ(e.line, 4);
  EXPECT_EQ(e.field, "expect.grasp_quality");
  EXPECT_NE(e.reason.find("success_rate, attempts"), std::string::npos) << e.reason;
}

// A misspelt parameter or metric gets the near name, as a misspelt key does.
TEST(ValidateAgainst, NearMisspellingsOfParametersAndMetricsAreSuggested) {
  const auto file = oac::test::fresh_dir("scenario", "misspelt").replace_extension(".yaml");
  oac::write_file_atomic(file, "experiment: hand_made\nparams:\n  alpah: 0.3\nexpect:\n  atempts: {min: 1}\n");
  try {
    validate_against(load_scenario(file), hand_made_experiment());
    ADD_FAILURE() << "validated without an error";
  } catch (const InputError& e) {
    const std::string all = e.what();
    EXPECT_NE(all.find("no parameter 'alpah' (did you mean 'alpha'?)"), std::string::npos) << all;
    EXPECT_NE(all.find("no metric 'atempts' (did you mean 'attempts'?)"), std::string::npos) << all;
  }
  // A name far from every declared one gets no guess.
  const InputError far = validate_error("validate_unknown_param.yaml");
  EXPECT_EQ(far.reason.find("did you mean"), std::string::npos) << far.reason;
  std::filesystem::remove(file);
}

TEST(CheckExperimentKnown, ThrowsAtTheExperimentLine) {
  Registry registry;
  registry.add(hand_made_experiment());
  EXPECT_THROW(registry.add(hand_made_experiment()), std::logic_error);  // one name, one experiment

  const Scenario known = load_scenario(data("validate_params.yaml"));
  EXPECT_NO_THROW(check_experiment_known(known, registry));

  const Scenario unknown = load_scenario(data("valid_full.yaml"));  // experiment: settle, line 2
  try {
    check_experiment_known(unknown, registry);
    ADD_FAILURE() << "settle is not registered here";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line, 2);
    EXPECT_EQ(e.field, "experiment");
    EXPECT_NE(e.reason.find("hand_made"), std::string::npos) << e.reason;
  }
}


// ---------------------------------------------------------------------------
// Every problem of a file in one go, and warnings

// three_mistakes.yaml: an undeclared parameter (line 3, the experiment's
// check), an unknown top-level key (line 4) and a negative mass (line 7).
TEST(ScenarioErrors, EveryMistakeOfAFileInOneGoInFileOrder) {
  std::vector<InputError> errors;
  const Scenario s = read_scenario(data("three_mistakes.yaml"), errors);
  ASSERT_EQ(errors.size(), 2u);  // the schema's two
  EXPECT_EQ(s.experiment, "settle");
  validate_against(s, hand_made_experiment(), errors);
  // load_checked checks the `suite --quick` variant too: one problem, once.
  validate_against(quick_variant(s), hand_made_experiment(), errors);
  ASSERT_EQ(errors.size(), 4u);
  const InputErrors all(std::move(errors));
  ASSERT_EQ(all.problems.size(), 3u) << all.what();
  EXPECT_EQ(all.total, 3u);
  const std::vector<std::pair<int, std::string>> expected = {
      {3, "params.max_settle"}, {4, "trails"}, {7, "scene.objects[0].mass"}};
  std::string text;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(all.problems[i].line, expected[i].first) << all.what();
    EXPECT_EQ(all.problems[i].field, expected[i].second) << all.what();
    EXPECT_EQ(std::filesystem::path(all.problems[i].file), data("three_mistakes.yaml"));
    text += std::string(i ? "\n" : "") + all.problems[i].what();
  }
  // The first problem in the fields an InputError catch reads; all in what().
  EXPECT_EQ(all.line, 3);
  EXPECT_EQ(all.field, "params.max_settle");
  EXPECT_EQ(std::string(all.what()), text);
}

TEST(ScenarioErrors, LoadScenarioThrowsEverySchemaProblem) {
  try {
    load_scenario(data("three_mistakes.yaml"));
    ADD_FAILURE() << "three_mistakes.yaml loaded";
  } catch (const InputErrors& e) {
    ASSERT_EQ(e.problems.size(), 2u) << e.what();
    EXPECT_EQ(e.problems[0].field, "trails");
    EXPECT_EQ(e.problems[1].field, "scene.objects[0].mass");
    EXPECT_EQ(e.line, 4);
  }
}

// A value at fault does not hide the next one in the same object, and a
// check of two values is not made on a default that stands in for a bad one.
TEST(ScenarioErrors, ProblemsInOneObjectAreReportedEach) {
  const auto file = oac::test::fresh_dir("scenario", "one_object").replace_extension(".yaml");
  {
    std::ofstream out(file);
    out << "experiment: settle\n"
           "scene:\n"
           "  objects:\n"
           "    - type: mug\n"
           "      mass: -1\n"
           "      friction: 9\n"
           "      pose: {position: [.nan, 0.0, -0.25]}\n"
           "cameras:\n"
           "  stereo: {position: [1, 0, .inf], look_at: [0.4, 0, -0.2]}\n";
  }
  try {
    load_scenario(file);
    ADD_FAILURE() << "loaded";
  } catch (const InputErrors& e) {
    std::vector<std::string> fields;
    for (const auto& p : e.problems) fields.push_back(p.field);
    EXPECT_EQ(fields, (std::vector<std::string>{"scene.objects[0].mass", "scene.objects[0].friction",
                                                "scene.objects[0].pose.position[0]", "cameras.stereo.position[2]"}))
        << e.what();
  }
  std::filesystem::remove(file);
}

TEST(ScenarioErrors, AtMostTwentyAreListedThenHowManyMore) {
  const auto file = oac::test::fresh_dir("scenario", "many").replace_extension(".yaml");
  {
    std::ofstream out(file);
    out << "experiment: settle\n";
    for (int i = 0; i < 25; ++i) out << "bad_key_" << i << ": 1\n";
  }
  try {
    load_scenario(file);
    ADD_FAILURE() << "loaded";
  } catch (const InputErrors& e) {
    EXPECT_EQ(e.total, 25u);
    ASSERT_EQ(e.problems.size(), InputErrors::kMaxReported);
    EXPECT_EQ(InputErrors::kMaxReported, 20u);
    for (std::size_t i = 0; i < e.problems.size(); ++i) EXPECT_EQ(e.problems[i].line, static_cast<int>(i) + 2);
    const std::string text = e.what();
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 20);
    const std::string last = text.substr(text.rfind('\n') + 1);
    EXPECT_EQ(last, file.string() + ": ... and 5 more errors (the first 20 are listed)");
  }
  std::filesystem::remove(file);
}

// A cup standing in a bowl is apart, though their bounding spheres overlap:
// the test is on the objects' geoms.
TEST(ScenarioWarnings, NestedVesselsDoNotOverlap) {
  const Scenario s = load_scenario(oac::scenarios_dir() / "circle_grasp/nested/cup_in_bowl.yaml");
  const auto& objects = s.workcell.scene.objects;
  ASSERT_EQ(objects.size(), 2u);
  const double distance = std::hypot(objects[0].pose.pos[0] - objects[1].pose.pos[0],
                                     objects[0].pose.pos[1] - objects[1].pose.pos[1],
                                     objects[0].pose.pos[2] - objects[1].pose.pos[2]);
  EXPECT_LT(distance, sim::find_object_type(objects[0].type)->bounding_radius(objects[0]) +
                          sim::find_object_type(objects[1].type)->bounding_radius(objects[1]));
  EXPECT_TRUE(s.warnings.empty()) << s.warnings.front().text();
}

// The shipped scenes whose objects really overlap at their start poses (the
// complex random-grasp scenes 2-4 and the reflex scenes taking their scene);
// every other shipped scene gives no warning.
TEST(ScenarioWarnings, ShippedScenesWarnOnlyWhereObjectsReallyOverlap) {
  const std::set<std::string> overlapping = {"random_grasp/complex_scene_2.yaml", "random_grasp/complex_scene_3.yaml",
                                             "random_grasp/complex_scene_4.yaml"};
  const auto root = oac::scenarios_dir();
  int files = 0, warned = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    ++files;
    const Scenario s = load_scenario(entry.path());
    const std::string scene_file =
        std::filesystem::relative(s.scene_from.empty() ? entry.path() : s.scene_from, root).string();
    const bool expected = overlapping.count(scene_file) > 0;
    EXPECT_EQ(!s.warnings.empty(), expected) << entry.path() << (s.warnings.empty() ? "" : ": " + s.warnings[0].text());
    warned += !s.warnings.empty();
  }
  EXPECT_GT(files, 100);
  EXPECT_GE(warned, 3);
}

}  // namespace
}  // namespace oac::harness
