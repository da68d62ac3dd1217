#pragma once
// [C]'s box-face grasps on the robot (Huebner et al. §IV-B; docs/boxes.md) as
// a strategy for the RX60 and the PG70: every cycle the camera path of [C]
// Fig. 5(j) (strategies/camera_path.hpp) gives the objects' clusters above
// the support plane; each is decomposed into boxes (fit-and-split, [C] §III)
// and the graspable faces of the leaf boxes give parallel-gripper grasps,
// ranked over all objects. The planner's knowledge is the clusters' points,
// one per voxel, per object, so that a grasp is checked against the other
// objects' points and not its own target's. `input: camera_oracle` reads the
// true depth buffer: an oracle mode.
#include <vector>

#include "grasp/box_decomposition.hpp"
#include "grasp/box_grasps.hpp"
#include "harness/typed_params.hpp"
#include "strategies/camera_path.hpp"
#include "strategies/strategy.hpp"

namespace oac::strategies {

// The decomposition of box_grasp: [C] Table I's middle gain, t = 0.94.
inline grasp::DecompositionParams box_grasp_decomposition_defaults() {
  grasp::DecompositionParams d;
  d.gain_threshold = 0.94;
  return d;
}

// The strategy's parameters: the camera path, the decomposition of [C] §III,
// the box-face grasps for the PG70 and the planner's knowledge of the clusters.
struct BoxFacesStrategyParams {
  CameraPathSettings camera;
  grasp::DecompositionParams decomposition = box_grasp_decomposition_defaults();
  grasp::BoxGraspParams grasps;
  double knowledge_voxel = 0.01;  // m

  template <class Visitor>
  void visit(Visitor& v) {
    v("input", camera.input,
      {.meaning = "camera (dense stereo on the rendered pair) or camera_oracle (the true depth buffer)",
       .source = "ours"},
      kCloudInputNames);
    camera.visit(v);
    v("gain", decomposition.gain_threshold,
      {.meaning = "t of [C] eq. 2 for the decomposition", .source = "[C] Table I (its middle value)", .min = 0.0,
       .max = 1.0});
    v("min_points", decomposition.min_points,
      {.meaning = "a child box with fewer points is dropped as noise", .source = "ours", .min = 1.0,
       .max = 100000.0});
    v("opening_margin", grasps.opening_margin,
      {.unit = "m", .meaning = "box width + this must fit the 68 mm opening", .source = "ours", .min = 0.0,
       .max = 0.06});
    v("tip_depth_share", grasps.tip_depth_share,
      {.meaning = "finger ends this share of the box depth past the face", .source = "ours", .min = 0.05,
       .max = 1.0});
    v("max_tip_depth", grasps.max_tip_depth,
      {.unit = "m", .meaning = "how far at most the finger ends reach past the face", .source = "ours",
       .min = 0.005, .max = 0.06});
    v("knowledge_voxel", knowledge_voxel,
      {.unit = "m", .meaning = "the planner gets one cluster point per voxel of this edge", .source = "ours",
       .min = 0.002, .max = 0.1});
  }

  void check(std::vector<harness::ParamProblem>& problems) const { camera.check(problems); }
};

std::vector<harness::MetricDecl> box_faces_metric_decls();

class BoxFacesStrategy : public Strategy {
 public:
  explicit BoxFacesStrategy(BoxFacesStrategyParams p) : p_(std::move(p)) {}
  StrategyInfo info() const override;
  void begin_trial(const TrialStart& start) override;
  Proposal propose(const Observation& obs) override;
  cv::Mat accepted(const Observation& obs, const std::vector<ProposedGrasp>& chosen) override;
  StrategyReport end_trial() override;

  // What the first cycle saw (for scoring its clusters against the true
  // objects, beside the strategy): the clusters and their root boxes.
  const std::vector<std::vector<Eigen::Vector3d>>& first_clusters() const { return first_.clusters; }
  const std::vector<grasp::OrientedBox>& first_root_boxes() const { return first_.roots; }
  const BoxFacesStrategyParams& params() const { return p_; }

 private:
  BoxFacesStrategyParams p_;
  TrialStart start_;
  struct FirstLook {
    bool done = false;
    double cloud_points = 0, boxes = 0, hypotheses = 0, cloud_ms = 0, segment_ms = 0, boxes_ms = 0;
    grasp::BoxGraspCounts counts;
    std::vector<std::vector<Eigen::Vector3d>> clusters;
    std::vector<grasp::OrientedBox> roots;
  };
  FirstLook first_;
  CameraObjects last_seen_;
  std::vector<grasp::BoxTree> last_trees_;
};

}  // namespace oac::strategies
