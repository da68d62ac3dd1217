#pragma once
// [B]'s brim grasp (Başeski et al.; deliverable §3.1) as a strategy: every
// cycle it builds the early cognitive vision representation from the stereo
// pair, detects 3D circles (vision/circles.hpp) and offers brim grasps on them
// (grasp/brim.hpp), the standard t of each circle first. Its proposal carries
// the perceived contour primitives for the planner, as the reflex's.
#include <array>
#include <vector>

#include <opencv2/core.hpp>

#include "grasp/brim.hpp"
#include "harness/typed_params.hpp"
#include "strategies/strategy.hpp"
#include "vision/circles.hpp"
#include "vision/perceive.hpp"

namespace oac::strategies {

// The two perception modes the circle detector runs on (it needs the 2D
// primitives of the left image, which oracle_edges has none of).
constexpr std::array<Choice<vision::PerceptionMode>, 2> kCirclePerceptionModes{
    {{"stereo", vision::PerceptionMode::stereo}, {"oracle_depth", vision::PerceptionMode::oracle_depth}}};

// The strategy's parameters: the perception, [B]'s circle detection and the
// brim grasp (the approach until touch is the exploration cycle's).
struct CircleBrimStrategyParams {
  vision::PerceptionParams perception;
  vision::CircleParams circles;
  double alpha2_deg = 10.0;  // α2 as a scenario gives it; circles.significance.max_angle is in rad
  grasp::BrimParams brim;
  bool brim_touch = true;

  template <class Visitor>
  void visit(Visitor& v) {
    v("perception", perception.mode,
      {.meaning = "stereo (the robot's own) or oracle_depth (3D from the true depth buffer)", .source = "ours"},
      kCirclePerceptionModes);
    v("alpha1_px", circles.significance.max_distance_px,
      {.unit = "px", .meaning = "α1 of [B] eq. (2): a supporting primitive's distance to the ellipse",
       .source = "[B] eq. (2); value ours ([B] names no value)", .min = 0.1, .max = 10.0});
    v("alpha2_deg", alpha2_deg,
      {.unit = "deg", .meaning = "α2 of [B] eq. (3): its orientation against the ellipse's tangent",
       .source = "[B] eq. (3); value ours ([B] names no value)", .min = 0.5, .max = 45.0});
    v("alpha3", circles.min_significance,
      {.meaning = "α3 of [B] §2.2: the covered share of the perimeter a true ellipse needs",
       .source = "[B] §2.2; value ours ([B] names no value)", .min = 0.05, .max = 1.0});
    v("min_projected_significance", circles.min_projected_significance,
      {.meaning = "[B] §2.4: the projected 3D circle's significance a group's best needs to be kept",
       .source = "ours, measured: docs/circles.md ([B] gives none)", .min = 0.0, .max = 1.0});
    v("merge_distance_px", circles.merge_distance_px,
      {.meaning = "[B] §2.1: contours are merged when their closest end points are this close",
       .source = "ours: 3 primitive spacings", .min = 1.0, .max = 100.0});
    v("brim_depth", brim.depth,
      {.unit = "m", .meaning = "h of [B] eq. (6): the finger ends this far below the brim", .source = "[B] eq. (6)",
       .min = 0.0, .max = 0.06});
    v("brim_touch", brim_touch,
      {.meaning = "the approach stops where the wrist F/T sensor first feels a touch (a closed lid, a bottom "
                  "nearer than h) and the grasp is made there; false: always h",
       .source = "ours ([B] §3.2 leaves h to \"the requirements of the scene\")"});
    v("brim_samples", brim.samples,
      {.meaning = "t sampled around each circle (the manifold of eq. 6)", .source = "ours", .min = 1.0, .max = 72.0});
  }

  // The detection's parameters, with α2 in rad.
  vision::CircleParams circle_detection() const {
    vision::CircleParams c = circles;
    c.significance.max_angle = alpha2_deg * CV_PI / 180.0;
    return c;
  }
};

// The strategy's metrics of a trial (its first look), declared for its registry entry.
std::vector<harness::MetricDecl> circle_brim_metric_decls();

class CircleBrimStrategy : public Strategy {
 public:
  explicit CircleBrimStrategy(CircleBrimStrategyParams p) : p_(std::move(p)), circles_(p_.circle_detection()) {}
  StrategyInfo info() const override;
  void begin_trial(const TrialStart& start) override;
  Proposal propose(const Observation& obs) override;
  cv::Mat accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) override;
  StrategyReport end_trial() override;

  // The circles of the first cycle, before the robot touched the scene (for
  // scoring them against the true circles, beside the strategy).
  const std::vector<vision::DetectedCircle>& first_circles() const { return first_.circles; }

 private:
  CircleBrimStrategyParams p_;
  vision::CircleParams circles_;
  struct FirstLook {
    bool done = false;
    std::vector<vision::DetectedCircle> circles;
    double circles_ms = 0, perception_ms = 0;
    vision::CircleTimings timings;
    std::size_t primitives_2d = 0, primitives_3d = 0;
  };
  FirstLook first_;
  std::vector<vision::DetectedCircle> last_circles_;
};

}  // namespace oac::strategies
