#pragma once
// Parameters shared by the grasping experiments (thesis §5.2, ch. 6, §7),
// declared once so every grasping scenario names them the same way.
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "experiments/exploration.hpp"
#include "grasp/ega.hpp"
#include "harness/experiment.hpp"
#include "render/calibration.hpp"
#include "vision/primitives.hpp"

namespace oac::experiments {

std::vector<harness::ParamDecl> attempt_param_decls();
std::vector<harness::ParamDecl> exploration_param_decls();   // includes the attempt ones
AttemptSettings attempt_settings(const harness::Params& p);
ExplorationSettings exploration_settings(const harness::Params& p);

// Metric names of a scene (exploration) run.
std::vector<harness::MetricDecl> exploration_metric_names();

// The camera rig of the grasping experiments when a scenario gives no
// `cameras:`: the Bumblebee2 with the 43 deg lens about 1 m from the objects,
// as every shipped grasping scene places it (the thesis gives no pose).
sim::StereoCameraSpec grasping_camera_rig();

// What a run of an exploration experiment did (Experiment::diagnose): the
// totals of `attempts` and `successful`, and a warning naming the cause when
// trials made no grasp attempt, from their cycle counts (CycleCounts).
harness::RunDiagnosis diagnose_exploration_run(const std::vector<nlohmann::json>& trials);

// The same for scripted_grasp, whose trial makes one attempt when its grasp
// plans (details.plan_status "ok").
harness::RunDiagnosis diagnose_scripted_run(const std::vector<nlohmann::json>& trials);

// The robot and the static cell as the planner models them (floor lowered by
// the `floor_lowering` parameter), without object knowledge.
robot::CollisionWorld cell_collision_world(const harness::TrialContext& ctx, const harness::Params& p);

// The trial's set-up common to grasping with its robot: settle the scene,
// calibrate the F/T dead load (thesis §6.2); returns the detector to arm.
CollisionDetector prepare_grasping(harness::TrialContext& ctx, RobotSession& robot, const harness::Params& p,
                                   Rng& sensor_noise);

// The record every exploration experiment starts from: the exploration's
// metrics and details, the objects in storage and lifted (scoring only), the
// F/T events, and the trial's images (`cycle_images` first, then the after
// pictures).
harness::TrialResult exploration_trial_result(harness::TrialContext& ctx, const RobotSession& robot,
                                              const ExplorationResult& result, const std::vector<double>& heights_before,
                                              const std::vector<std::string>& cycle_images = {});

// The robot's object knowledge from one perception pass (thesis Fig. 5.7):
// every 3D contour primitive inside the region of interest (outside it lie
// the robot's own arm and the background), for SceneKnowledge::perceived.
std::vector<Eigen::Vector3d> perceived_contour_points(const vision::SceneRepresentation& scene,
                                                      const grasp::RegionOfInterest& roi);

// The pixel of a base-frame point in `cam`, NaN behind the camera.
cv::Point2d project_or_nan(const render::CameraModel& cam, const Eigen::Vector3d& p);

// Each hypothesis drawn into a cycle's picture: the two finger ends, the
// approach direction, and "<rank> <label>" (rank from 1, in list order).
void draw_hypotheses(cv::Mat& img, const render::CameraModel& cam, const std::vector<grasp::GraspHypothesis>& chosen,
                     cv::Scalar colour);

}  // namespace oac::experiments
