#pragma once
// Novelty ([G] §4.1, process G): what in the scene is new. The robot
// remembers every primitive it has seen that was not its body; a primitive of
// the current frame is new when none of those lies near it. New primitives
// close to one another (single linkage) form a group, and a group large
// enough is a new object: the trigger of the reflex's grasp, or of a push
// while a tool is held.
//
// What moves with the body is the body's own business, not something new in
// the world: primitives labelled body, proximate to the TCP or to a body
// point (the body image's proximity, BodyImageParams) are never new. New
// objects are looked for on the table only: the arm's links, which move but
// are not body (they do not move rigidly with the TCP), rise above it.
#include <Eigen/Geometry>

#include <vector>

#include "embodiment/body_image.hpp"

namespace oac::embodiment {

struct NoveltyParams {
  // m above the table plane up to which new primitives are looked for.
  double max_height = 0.12;
  // Primitives a group of new ones needs to be a new object.
  int min_group_size = 10;
  // m: a primitive this close to one seen before is known.
  double known_radius = 0.02;
  // m: new primitives this close to one another are one group (single linkage).
  double group_radius = 0.03;
};

// A group of new primitives of one frame.
struct NovelGroup {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // mean position (robot base frame)
  std::vector<int> members;  // indices into the frame's primitives, as given to NoveltyDetector::observe
  int size() const { return static_cast<int>(members.size()); }
};

class NoveltyDetector {
 public:
  // `table_z`: the height of the table plane (robot base frame), which the
  // robot knows.
  NoveltyDetector(NoveltyParams p, double table_z) : params_(p), table_z_(table_z) {}

  // One frame: the primitives' positions (robot base frame), their body
  // labels after this frame's update of `body`, and the TCP pose from the
  // joint sensors. Finds the frame's new primitives, then remembers those
  // that are not body.
  void observe(const std::vector<Eigen::Vector3d>& primitives, const std::vector<bool>& is_body,
               const Eigen::Isometry3d& tcp, const BodyImage& body);

  // The largest group of the last frame's new primitives (the first of
  // equally large ones; no members when nothing was new).
  NovelGroup largest_new_group() const;
  // Whether a group is large enough to be a new object (min_group_size).
  bool is_new_object(const NovelGroup& group) const { return group.size() >= params_.min_group_size; }

  // The last frame's new primitives (indices into its primitives).
  const std::vector<int>& last_new() const { return last_new_; }
  const NoveltyParams& params() const { return params_; }

 private:
  NoveltyParams params_;
  double table_z_;
  std::vector<Eigen::Vector3d> seen_;   // every non-body primitive of earlier frames
  std::vector<int> last_new_;
  std::vector<Eigen::Vector3d> last_new_positions_;
};

}  // namespace oac::embodiment
