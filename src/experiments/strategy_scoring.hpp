#pragma once
// Scoring beside the strategies (DESIGN.md: scoring sits beside, never
// above, the strategy): what a built-in strategy perceived, scored against
// the truth by the experiment that runs it. The strategy never sees these.
#include <optional>
#include <vector>

#include "harness/experiment.hpp"
#include "scoring/circle_scoring.hpp"
#include "skills/grasp_exploration.hpp"
#include "experiments/camera_objects.hpp"
#include "strategies/box_faces.hpp"
#include "strategies/circle_brim.hpp"

namespace oac::experiments {

// The circle_brim strategy's first look against the scene's true circles
// ([B]; issue 5's metrics): the truth is taken when the first cycle's pair is
// rendered (with the left depth buffer, for each circle's visibility).
class CircleFirstLookScorer {
 public:
  skills::CycleScorer scorer();
  // Adds the scoring metrics and the first look's details to `r`.
  void score(const strategies::CircleBrimStrategy& strategy, const skills::ExplorationResult& result,
             harness::TrialResult& r) const;

 private:
  std::vector<scoring::TrueCircle> truth_;
  bool taken_ = false;
};

std::vector<harness::MetricDecl> circle_scoring_metric_decls();

// The box_faces strategy's first clusters against the true objects ([C]'s
// camera path, docs/boxes.md): the truth is taken when the first cycle's pair
// is rendered. Also the share of successful attempts.
class BoxClusterScorer {
 public:
  explicit BoxClusterScorer(vision::WorkspaceBox workspace) : workspace_(workspace) {}
  skills::CycleScorer scorer();
  void score(const strategies::BoxFacesStrategy& strategy, const skills::ExplorationResult& result,
             harness::TrialResult& r) const;

 private:
  vision::WorkspaceBox workspace_;
  std::vector<TrueObject> truth_;
  bool taken_ = false;
};

std::vector<harness::MetricDecl> box_scoring_metric_decls();

// The scoring beside whichever strategy a trial runs: the scorer of the
// built-in strategy it is (circle_brim, box_faces), none for the others.
class ScoringBeside {
 public:
  explicit ScoringBeside(const strategies::Strategy& strategy);
  // For skills::explore (empty when the strategy has no scorer).
  skills::CycleScorer scorer();
  void score(const skills::ExplorationResult& result, harness::TrialResult& r) const;

 private:
  const strategies::CircleBrimStrategy* circles_;
  const strategies::BoxFacesStrategy* boxes_;
  CircleFirstLookScorer circle_scorer_;
  std::optional<BoxClusterScorer> box_scorer_;
};

}  // namespace oac::experiments
