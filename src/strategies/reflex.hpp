#pragma once
// The early grasping reflex ([A]; thesis [F] ch. 4, 5, 7) as a strategy:
// every cycle it builds the early cognitive vision representation from the
// stereo pair (2D primitives, stereo, 3D contours), makes EGA hypotheses from
// pairs of co-planar, co-colour contours (or primitive pairs, [A]) and ranks
// them. It knows nothing of the objects but what it perceived: its proposal
// carries the perceived contour primitives for the planner (thesis Fig. 5.7).
// Its perception modes oracle_depth and oracle_edges are oracle modes.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "grasp/ega.hpp"
#include "grasp/selection.hpp"
#include "harness/typed_params.hpp"
#include "strategies/strategy.hpp"
#include "vision/perceive.hpp"

namespace oac::strategies {

// The reflex's grasp generation as this testbed runs it: [A]'s large groups
// need 5 primitives here, not the grouping's general 10 (our contours break
// at facet and shadow edges; 5 keeps an object's rim pieces).
inline grasp::EgaParams reflex_ega_defaults() {
  grasp::EgaParams ega;
  ega.aarno.grouping.min_large_group_size = 5;
  return ega;
}

// The reflex's own parameters: the perception, the EGA generation and the
// ranking (the exploration cycle's are the experiment's).
struct ReflexStrategyParams {
  vision::PerceptionParams perception;
  grasp::EgaParams ega = reflex_ega_defaults();
  grasp::SelectionParams selection;
  std::string only_ega = "all";

  template <class Visitor>
  void visit(Visitor& v) {
    v("perception", perception.mode,
      {.meaning = "stereo (the robot's own), oracle_depth (3D from the true depth buffer) or oracle_edges (3D "
                  "primitives sampled from the true object edges)",
       .source = "ours"},
      vision::kPerceptionModeNames);
    v("ega_definition", ega.definition,
      {.meaning = "popovic2008 (thesis §5.1, EGA1-4 from similar contours) or aarno2007 ([A] §5-8, EGA1-5)",
       .source = "thesis §5.1"},
      grasp::kEgaDefinitionNames);
    v("selection", selection.method,
      {.meaning = "verticality (the thesis's ranking) or diverse (verticality, near-duplicates of earlier ones "
                  "last)",
       .source = "thesis §7"},
      grasp::kSelectionMethodNames);
    v("orthogonality_c", ega.popovic.ega.orthogonality_c,
      {.meaning = "C of eq. 5.5, |Θ·D| < C for EGA1/2", .source = "thesis eq. 5.5; value ours (the thesis gives no C)",
       .min = 0.0, .max = 1.0});
    v("min_coplanarity", ega.popovic.similarity.min_coplanarity,
      {.meaning = "co-planarity threshold", .source = "ours (the source gives none)", .min = 0.0, .max = 1.0});
    v("min_cocolority", ega.popovic.similarity.min_cocolority,
      {.meaning = "co-colority threshold", .source = "ours (the source gives none)", .min = 0.0, .max = 1.0});
    v("min_similar_share", ega.popovic.similarity.min_similar_share,
      {.meaning = "N_s/N_t above which two contours are similar",
       .source = "thesis §4.4; value ours (\"a threshold value\")", .min = 0.0, .max = 1.0});
    v("aarno_relations", ega.aarno.combination,
      {.meaning = "aarno2007: relations a pair must fulfil (pl co-planarity, col co-colority)",
       .source = "[A] Table 1"},
      grasp::kRelationCombinationNames);
    v("aarno_grouping", ega.aarno.use_grouping, {.meaning = "aarno2007: use [A] §8's grouping", .source = "[A] §8"});
    v("aarno_min_group_size", ega.aarno.grouping.min_large_group_size,
      {.meaning = "aarno2007: primitives a large group needs to be kept (our contours break at facet and "
                  "shadow edges, 5 keeps an object's rim pieces)",
       .source = "ours ([A] §8: \"sufficiently large\", no number)", .min = 1.0, .max = 1000.0});
    v("only_ega", only_ega,
      {.meaning = "try only this EGA type's hypotheses (all are still generated and counted), to study one "
                  "type as [A] Figs. 8-9 do",
       .source = "ours"},
      {"all", "EGA1", "EGA2", "EGA3", "EGA4", "EGA5"});
  }

  // The generation's parameters: [A]'s relations between primitives take the
  // thresholds of the thesis's contour similarity (min_coplanarity,
  // min_cocolority), one pair for both definitions.
  grasp::EgaParams generation() const {
    grasp::EgaParams g = ega;
    g.aarno.relations.min_coplanarity = ega.popovic.similarity.min_coplanarity;
    g.aarno.relations.min_cocolority = ega.popovic.similarity.min_cocolority;
    return g;
  }
};

// The reflex's metrics of a trial (what its first cycle saw, the EGA types
// of the successful grasps), declared for its registry entry.
std::vector<harness::MetricDecl> reflex_metric_decls();

class ReflexStrategy : public Strategy {
 public:
  explicit ReflexStrategy(ReflexStrategyParams p);
  StrategyInfo info() const override;
  void begin_trial(const TrialStart& start) override;
  Proposal propose(const Observation& obs) override;
  cv::Mat accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) override;
  void outcome(const AttemptFeedback& feedback) override;
  StrategyReport end_trial() override;

 private:
  ReflexStrategyParams p_;
  grasp::EgaParams ega_;  // p_.generation()
  // What the first cycle saw: the scene before the robot touched it.
  struct FirstLook {
    bool done = false;
    double primitives_2d = 0, primitives_3d = 0, contours = 0, similar_contour_pairs = 0;
    double hypotheses = 0, hypotheses_no_grouping = 0;
    double perception_ms = 0, hypotheses_ms = 0;
    grasp::AarnoCounts aarno_counts;  // [A] Table 2, every combination of relations
  };

  FirstLook first_;
  std::vector<ProposedGrasp> cycle_;
  std::vector<Eigen::Isometry3d> tried_;
  vision::SceneRepresentation last_scene_;
  std::map<std::string, int> generated_by_type_;
  std::map<std::string, int> successful_by_type_;
};

}  // namespace oac::strategies
