// Grasp files (strategies/grasps_file.hpp): saved grasps replayed per scene,
// trial and cycle. A file is read and checked whole before any trial: every
// bad line is an InputError at FILE:LINE naming the field; the entry a cycle
// gets is the most specific one; a cycle without an entry proposes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "strategies/grasp_json.hpp"
#include "strategies/grasps_file.hpp"
#include "strategies/registry.hpp"

namespace oac::strategies {
namespace {

namespace fs = std::filesystem;

// A top-down closing grasp at x (m), as a JSON object of the protocol.
std::string grasp_text(double x, const std::string& label = "top") {
  return R"({"position": [)" + std::to_string(x) +
         R"(, 0.0, 0.10], "rotation": [[1,0,0],[0,-1,0],[0,0,-1]], "grasp_type": "closing", "opening": 0.06, "score": 0.5, "label": ")" +
         label + R"("})";
}

class GraspsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oacbench_test_grasps_file_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }

  // The problems a file has, as read_grasp_file reports them.
  std::vector<harness::InputError> problems_of(const std::string& text) {
    std::vector<harness::InputError> errors;
    read_grasp_file(write("g.jsonl", text), errors);
    return errors;
  }

  StrategySetup setup_for(const std::string& grasps_file, const std::string& scene = "cup_alone") {
    StrategySetup s;
    s.params.values["grasps_file"] = grasps_file;
    s.scenario_name = scene;
    s.scenario_dir = dir_;
    return s;
  }

  fs::path dir_;
};

TEST_F(GraspsFile, ReadsEveryEntryWithItsGraspsInOrder) {
  const auto path = write("g.jsonl", "# saved by a planner\n"
                                     "{\"scene\": \"cup_alone\", \"trial\": 0, \"cycle\": 0, \"grasps\": [" +
                                         grasp_text(0.4, "a") + ", " + grasp_text(0.5, "b") +
                                         "]}\n"
                                         "\n"
                                         "{\"trial\": 1, \"grasps\": []}\n");
  const GraspFile f = read_grasp_file(path);
  ASSERT_EQ(f.entries.size(), 2u);
  EXPECT_EQ(f.entries[0].scene, "cup_alone");
  EXPECT_EQ(f.entries[0].line, 2);
  EXPECT_EQ(f.entries[0].cycle, 0);
  ASSERT_EQ(f.entries[0].grasps.size(), 2u);
  EXPECT_EQ(f.entries[0].grasps[0].label, "a");
  EXPECT_EQ(f.entries[0].grasps[1].label, "b");
  EXPECT_DOUBLE_EQ(f.entries[0].grasps[1].tcp.translation().x(), 0.5);
  EXPECT_DOUBLE_EQ(f.entries[0].grasps[0].tcp.linear()(2, 2), -1.0);
  EXPECT_EQ(f.entries[1].scene, "");
  EXPECT_EQ(f.entries[1].cycle, -1);
  EXPECT_EQ(f.entries[1].line, 4);
}

TEST_F(GraspsFile, EveryBadLineIsAnErrorAtItsLineNamingTheField) {
  const auto errors = problems_of("{\"trial\": 0, \"grasps\": [" + grasp_text(0.4) +
                                  "]}\n"                                                     // 1: fine
                                  "{\"trial\": 0, \"grasps\": [\n"                           // 2: not JSON
                                  "{\"grasps\": []}\n"                                       // 3: no trial
                                  "{\"trial\": -1, \"grasps\": []}\n"                        // 4: negative trial
                                  "{\"trial\": 2, \"cycle\": 0.5, \"grasps\": []}\n"         // 5: cycle not whole
                                  "{\"trial\": 3, \"grasps\": [" + grasp_text(0.4) +         // 6: bad rotation
                                  ", {\"position\": [0.4, 0, 0.1], \"rotation\": [[1,0,0],[0,1,0]], "
                                  "\"grasp_type\": \"closing\", \"opening\": 0.06}]}\n"
                                  "{\"trial\": 4, \"grasps\": [], \"cylce\": 1}\n"           // 7: unknown key
                                  "{\"trial\": 5, \"grasps\": [{\"position\": [0.4, 0, 0.1], \"rotation\": "
                                  "[[1,0,0],[0,1,0],[0,0,1]], \"grasp_type\": \"pinch\", \"opening\": 0.06}]}\n"  // 8
                                  "{\"trial\": 0, \"grasps\": []}\n");                       // 9: second entry
  ASSERT_EQ(errors.size(), 8u);
  const std::vector<std::pair<int, std::string>> expected{{2, ""},
                                                          {3, "trial"},
                                                          {4, "trial"},
                                                          {5, "cycle"},
                                                          {6, "grasps[1].rotation"},
                                                          {7, "cylce"},
                                                          {8, "grasps[0].grasp_type"},
                                                          {9, "trial"}};
  for (std::size_t k = 0; k < expected.size(); ++k) {
    SCOPED_TRACE(errors[k].what());
    EXPECT_EQ(errors[k].line, expected[k].first);
    EXPECT_EQ(errors[k].field, expected[k].second);
    EXPECT_NE(std::string(errors[k].what()).find("g.jsonl:" + std::to_string(expected[k].first)), std::string::npos);
  }
  EXPECT_NE(errors[0].reason.find("not JSON"), std::string::npos);
  EXPECT_NE(errors[7].reason.find("line 1"), std::string::npos);  // names the first entry
}

TEST_F(GraspsFile, ThrowsAllItsProblemsAtOnce) {
  const auto path = write("g.jsonl", "{\"grasps\": []}\n{\"trial\": \"x\", \"grasps\": []}\n");
  try {
    read_grasp_file(path);
    FAIL() << "a bad file was read";
  } catch (const harness::InputErrors& e) {
    EXPECT_EQ(e.problems.size(), 2u);
  }
}

TEST_F(GraspsFile, TheMostSpecificEntryServesACycle) {
  const auto path = write("g.jsonl", "{\"trial\": 0, \"grasps\": [" + grasp_text(0.30, "any-any") +
                                         "]}\n"
                                         "{\"trial\": 0, \"cycle\": 1, \"grasps\": [" + grasp_text(0.31, "any-c1") +
                                         "]}\n"
                                         "{\"scene\": \"cup_alone\", \"trial\": 0, \"grasps\": [" +
                                         grasp_text(0.32, "scene-any") +
                                         "]}\n"
                                         "{\"scene\": \"cup_alone\", \"trial\": 0, \"cycle\": 2, \"grasps\": [" +
                                         grasp_text(0.33, "scene-c2") +
                                         "]}\n"
                                         "{\"scene\": \"other\", \"trial\": 0, \"cycle\": 3, \"grasps\": [" +
                                         grasp_text(0.34, "other-c3") + "]}\n");
  const GraspFile f = read_grasp_file(path);
  auto label = [&](const std::string& scene, int trial, int cycle) {
    const GraspFileEntry* e = find_entry(f, scene, trial, cycle);
    return e ? e->grasps.at(0).label : std::string("(none)");
  };
  EXPECT_EQ(label("cup_alone", 0, 2), "scene-c2");
  EXPECT_EQ(label("cup_alone", 0, 1), "scene-any");  // the scene's every-cycle entry before any scene's cycle 1
  EXPECT_EQ(label("cup_alone", 0, 3), "scene-any");
  EXPECT_EQ(label("mug", 0, 1), "any-c1");
  EXPECT_EQ(label("mug", 0, 0), "any-any");
  EXPECT_EQ(label("other", 0, 3), "other-c3");
  EXPECT_EQ(label("mug", 1, 0), "(none)");
}

TEST_F(GraspsFile, TheStrategyProposesTheCyclesGraspsOnceAndNothingWithoutAnEntry) {
  write("saved/g.jsonl", "");
  fs::create_directories(dir_ / "saved");
  write("saved/g.jsonl", "{\"scene\": \"cup_alone\", \"trial\": 2, \"cycle\": 0, \"grasps\": [" + grasp_text(0.4, "a") +
                             ", " + grasp_text(0.45, "b") + "]}\n");
  const StrategyEntry* entry = builtin_strategies().find("grasps_file");
  ASSERT_NE(entry, nullptr);
  // The relative path is the scenario folder's.
  auto strategy = entry->make(setup_for("saved/g.jsonl"));
  EXPECT_EQ(strategy->info().name, "grasps_file");
  EXPECT_FALSE(strategy->info().needs.images);
  EXPECT_FALSE(strategy->info().needs.oracle);

  TrialStart start;
  start.trial = 2;
  strategy->begin_trial(start);
  Observation obs;
  obs.trial = 2;
  obs.cycle = 0;
  const Proposal first = strategy->propose(obs);
  ASSERT_EQ(first.grasps.size(), 2u);
  EXPECT_EQ(first.grasps[0].label, "a");
  EXPECT_EQ(first.grasps[1].label, "b");
  obs.batch = 1;  // none was executable: the file has no more
  EXPECT_TRUE(strategy->propose(obs).grasps.empty());
  obs.batch = 0;
  obs.cycle = 1;
  EXPECT_TRUE(strategy->propose(obs).grasps.empty());
  const StrategyReport report = strategy->end_trial();
  EXPECT_EQ(report.details.at("cycles_with_grasps"), 1);
  EXPECT_EQ(report.details.at("cycles_without_grasps"), 1);
  EXPECT_EQ(report.details.at("grasps_file"), "g.jsonl");

  start.trial = 3;
  strategy->begin_trial(start);
  obs.trial = 3;
  obs.cycle = 0;
  EXPECT_TRUE(strategy->propose(obs).grasps.empty());
}

TEST_F(GraspsFile, CheckedBeforeAnyTrialMakingIsRefusedToo) {
  write("g.jsonl", "{\"trial\": 0}\n");
  const StrategyEntry* entry = builtin_strategies().find("grasps_file");
  ASSERT_NE(entry, nullptr);
  ASSERT_TRUE(entry->check_setup);
  std::vector<harness::InputError> errors;
  entry->check_setup(setup_for("g.jsonl"), "s.yaml", 7, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].line, 1);
  EXPECT_EQ(errors[0].field, "grasps");
  EXPECT_EQ(errors[0].file, (dir_ / "g.jsonl").string());
  EXPECT_THROW(entry->make(setup_for("g.jsonl")), harness::InputError);

  // A missing file is the scenario's error, at its `strategy:` line.
  errors.clear();
  entry->check_setup(setup_for("missing.jsonl"), "s.yaml", 7, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].file, "s.yaml");
  EXPECT_EQ(errors[0].line, 7);
  EXPECT_EQ(errors[0].field, "strategy.grasps_file");
  EXPECT_NE(errors[0].reason.find("missing.jsonl"), std::string::npos);
}

TEST_F(GraspsFile, AFileOnlyForOtherScenesIsBadInput) {
  write("g.jsonl", "{\"scene\": \"mug_alone\", \"trial\": 0, \"grasps\": []}\n"
                   "{\"scene\": \"box_pile\", \"trial\": 0, \"grasps\": []}\n");
  const StrategyEntry* entry = builtin_strategies().find("grasps_file");
  std::vector<harness::InputError> errors;
  entry->check_setup(setup_for("g.jsonl", "cup_alone"), "s.yaml", 7, errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].field, "scene");
  EXPECT_NE(errors[0].reason.find("mug_alone, box_pile"), std::string::npos);
  errors.clear();
  entry->check_setup(setup_for("g.jsonl", "box_pile"), "s.yaml", 7, errors);
  EXPECT_TRUE(errors.empty());
}

TEST_F(GraspsFile, TheFileParameterMustBeGiven) {
  const StrategyEntry* entry = builtin_strategies().find("grasps_file");
  ASSERT_TRUE(entry->check_params);
  harness::Params p;
  p.values["grasps_file"] = std::string("");
  const auto problems = entry->check_params(p);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].name, "grasps_file");
}

TEST(GraspJson, ReadsWhatItWritesAndRefusesWhatIsMisshapen) {
  ProposedGrasp g;
  g.tcp.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  g.tcp.translation() = Eigen::Vector3d(0.4, -0.1, 0.12);
  g.type = grasp::GraspType::opening;
  g.opening = 0.01;
  g.approach_distance = 0.08;
  g.target_point = Eigen::Vector3d(0.4, -0.1, 0.05);
  g.target_radius = 0.04;
  g.score = 0.7;
  g.label = "inside";
  ProposedGrasp back;
  ASSERT_EQ(grasp_from_json(grasp_to_json(g), "g", back), "");
  EXPECT_TRUE(back.tcp.isApprox(g.tcp, 1e-15));
  EXPECT_EQ(back.type, grasp::GraspType::opening);
  EXPECT_EQ(back.opening, 0.01);
  EXPECT_EQ(*back.approach_distance, 0.08);
  EXPECT_TRUE(back.target_point->isApprox(*g.target_point));
  EXPECT_EQ(back.target_radius, 0.04);
  EXPECT_EQ(back.score, 0.7);
  EXPECT_EQ(back.label, "inside");

  auto problem = [](const std::string& text) {
    ProposedGrasp out;
    return grasp_from_json(nlohmann::json::parse(text), "grasps[0]", out);
  };
  const std::string pose = R"("position": [0.4, 0, 0.1], "rotation": [[1,0,0],[0,1,0],[0,0,1]])";
  EXPECT_EQ(problem("{" + pose + R"(, "grasp_type": "closing", "opening": 0.06})"), "");
  EXPECT_EQ(problem(R"({"rotation": [[1,0,0],[0,1,0],[0,0,1]], "grasp_type": "closing", "opening": 0.06})").rfind("grasps[0].position:", 0), 0u);
  EXPECT_EQ(problem("{" + pose + R"(, "opening": 0.06})").rfind("grasps[0].grasp_type:", 0), 0u);
  EXPECT_EQ(problem("{" + pose + R"(, "grasp_type": "closing"})").rfind("grasps[0].opening:", 0), 0u);
  EXPECT_EQ(problem("{" + pose + R"(, "grasp_type": "closing", "opening": "wide"})").rfind("grasps[0].opening:", 0), 0u);
  EXPECT_EQ(problem("{" + pose + R"(, "grasp_type": "closing", "opening": 0.06, "score": null})").rfind("grasps[0].score:", 0), 0u);
  EXPECT_EQ(problem("{" + pose + R"(, "grasp_type": "closing", "opening": 0.06, "label": 3})").rfind("grasps[0].label:", 0), 0u);
  EXPECT_EQ(problem("{" + pose + R"(, "grasp_type": "closing", "opening": 0.06, "target_point": [1, 2]})").rfind("grasps[0].target_point:", 0), 0u);
  EXPECT_EQ(problem(R"({"position": [0.4, "0", 0.1], "rotation": [[1,0,0],[0,1,0],[0,0,1]], "grasp_type": "closing", "opening": 0.06})").rfind("grasps[0].position:", 0), 0u);
  EXPECT_EQ(problem("[1, 2]").rfind("grasps[0]:", 0), 0u);
  // Well-formed but impossible: read as given, for invalid_grasp_reason to count.
  ProposedGrasp skewed;
  ASSERT_EQ(grasp_from_json(nlohmann::json::parse(R"({"position": [0.4, 0, 0.1], "rotation": [[2,0,0],[0,1,0],[0,0,1]], "grasp_type": "closing", "opening": 0.5})"), "g", skewed), "");
  EXPECT_FALSE(invalid_grasp_reason(skewed).empty());
}

}  // namespace
}  // namespace oac::strategies
