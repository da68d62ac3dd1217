#pragma once
// Saved grasps as a strategy: a JSON-lines file of grasps per scene, trial
// and cycle, made by another tool or taken from a dataset, which the
// exploration cycle plans and executes as it does any strategy's, and the
// harness scores from physics, as GraspNet's API scores saved grasps
// (docs/strategies.md, "Grasp files"). It needs no images.
//
// One JSON object a line:
//   {"scene": "<scenario name>", "trial": 0, "cycle": 0, "grasps": [ <grasp>, ... ]}
// `scene` optional (the entry serves every scene), `cycle` optional (every
// cycle of the trial), grasps as in the protocol's propose answer
// (grasp_json.hpp). Blank lines and lines starting with '#' are skipped.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "harness/scenario.hpp"
#include "strategies/registry.hpp"
#include "strategies/strategy.hpp"

namespace oac::strategies {

struct GraspsFileParams {
  std::string grasps_file;  // relative to the scenario file's folder

  template <class Visitor>
  void visit(Visitor& v) {
    v("grasps_file", grasps_file,
      {.meaning = "the JSON-lines file of saved grasps, relative to the scenario file's folder", .source = "ours"});
  }
  void check(std::vector<harness::ParamProblem>& problems) const {
    if (grasps_file.empty()) problems.push_back({"grasps_file", "must name a file of saved grasps"});
  }
};

// One line of a grasp file.
struct GraspFileEntry {
  std::string scene;  // empty: every scene
  int trial = 0;
  int cycle = -1;     // -1: every cycle
  std::vector<ProposedGrasp> grasps;
  int line = 0;       // 1-based, for messages
};

// A grasp file, read and checked whole.
struct GraspFile {
  std::filesystem::path path;
  std::vector<GraspFileEntry> entries;
  std::uint64_t content_hash = 0;  // FNV-1a 64 of the bytes, recorded so a record names the file it replayed
};

// Reads and checks `path`: every problem an InputError at FILE:LINE naming the
// field (a line that is not JSON, a missing or mistyped key, two entries for
// the same scene, trial and cycle). Throws harness::InputErrors with them all.
GraspFile read_grasp_file(const std::filesystem::path& path);
// The same, with the problems added to `errors`.
GraspFile read_grasp_file(const std::filesystem::path& path, std::vector<harness::InputError>& errors);

// The grasp file's path of a setup: `grasps_file` resolved against the scenario's folder.
std::filesystem::path grasp_file_path(const std::string& grasps_file, const StrategySetup& setup);

// The grasps the file gives scene `scene`, trial `trial`, cycle `cycle`: the
// most specific entry (a named scene before any scene, a given cycle before
// every cycle), or none (an empty list: the cycle proposes nothing).
const GraspFileEntry* find_entry(const GraspFile& file, const std::string& scene, int trial, int cycle);

class GraspsFileStrategy : public Strategy {
 public:
  GraspsFileStrategy(GraspFile file, std::string scene);
  StrategyInfo info() const override;
  void begin_trial(const TrialStart& start) override;
  Proposal propose(const Observation& obs) override;
  StrategyReport end_trial() override;

 private:
  GraspFile file_;
  std::string scene_;
  int trial_ = 0;
  int cycles_with_grasps_ = 0, cycles_without_ = 0;
};

}  // namespace oac::strategies
