#pragma once
// The grasp strategy: one interface between what the robot senses
// (Observation) and what it tries (Proposal), as OMPL makes the planner one
// interface over a problem. The exploration cycle (skills/grasp_exploration)
// calls it; it sees nothing of the simulation but what the Observation
// carries. Built-in strategies register by name (registry.hpp); an external
// process speaks the JSON-lines protocol of docs/strategies.md
// (external.hpp); a grasp file replays saved grasps (grasps_file.hpp).
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "strategies/observation.hpp"
#include "strategies/proposal.hpp"

namespace oac::strategies {

// What a strategy asks the harness to put into its observations.
struct StrategyNeeds {
  bool images = true;   // the stereo pair (false: a strategy blind to the scene, as the random baseline)
  bool cloud = false;   // the dense-stereo cloud from the pixels
  // The early cognitive vision representation of the pair (2D and 3D
  // primitives, 3D contours; vision/perceive.hpp with its defaults), computed
  // from the pixels.
  bool early_vision = false;
  // Ground truth (Observation::oracle). A strategy that asks for it runs in
  // an oracle mode: its trials' records say `observation: oracle`.
  bool oracle = false;
};

struct StrategyInfo {
  std::string name;      // as registered, or as an external strategy's hello names itself
  std::string version;   // the strategy's own version, recorded with every attempt
  StrategyNeeds needs;
  std::string picture_kind;  // names the cycle pictures (trialNNNN_cycleKK_<kind>.png); empty: the name
};

// Where a trial begins, for the strategy: its index and the trial's named
// random streams (Rng(trial seed, name)), so that a strategy's own
// randomness repeats with the trial without it seeing the trial's seed.
struct TrialStart {
  int trial = 0;
  std::function<Rng(const char* stream)> named_stream;
  // The seed of a numbered stream of the trial (core/rng.hpp stream_seed),
  // for a library that takes a seed (e.g. the MVBB's sampling).
  std::function<std::uint64_t(std::uint64_t stream)> stream_seed;
  std::filesystem::path work_dir;  // a folder of the run the strategy may write into (its files, logs)
};

// What a strategy reports of a trial at its end: metrics (declared by its
// registry entry) and details, both into the trial's record.
struct StrategyReport {
  std::map<std::string, double> metrics;
  nlohmann::json details = nlohmann::json::object();
};

// A strategy that misbehaved (crashed, hung, broke the protocol, answered
// what cannot be a grasp list): the trial ends with status strategy_error and
// this message, which names the strategy and what it did.
class StrategyError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Strategy {
 public:
  virtual ~Strategy() = default;
  virtual StrategyInfo info() const = 0;
  // A trial begins (the same object may serve many trials of one worker).
  virtual void begin_trial(const TrialStart& start) { (void)start; }
  // The grasps to try this cycle (and batch), best first.
  virtual Proposal propose(const Observation& obs) = 0;
  // Which of the cycle's proposed grasps the cycle will execute (reachable,
  // collision-free, with a path), in order; returns an optional picture of
  // the cycle (drawn on the left image) that the harness saves when the run
  // keeps images.
  virtual cv::Mat accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) {
    (void)obs, (void)chosen;
    return {};
  }
  // After every attempt, what the robot saw of it.
  virtual void outcome(const AttemptFeedback& feedback) { (void)feedback; }
  // The trial ends (also after a failed one; not after a StrategyError).
  virtual StrategyReport end_trial() { return {}; }
};

}  // namespace oac::strategies
