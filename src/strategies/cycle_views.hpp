#pragma once
// What the perceiving strategies share: the robot's object knowledge from
// the 3D contours (thesis Fig. 5.7), and the cycle's picture with the
// chosen grasps drawn in.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include <vector>

#include "grasp/hypothesis.hpp"
#include "grasp/ega.hpp"
#include "render/calibration.hpp"
#include "vision/primitives.hpp"

namespace oac::strategies {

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

}  // namespace oac::strategies
