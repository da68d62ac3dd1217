#pragma once
// Scoring the body image's labels against what each 3D primitive truly lies
// on ([G] §4.1; docs/embodiment.md): a ray cast (mj_ray) into the true
// geometry names the owner of a primitive. Ground truth only scores here:
// nothing in this file feeds the body image, the novelty or the reflex.
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include <vector>

namespace oac::scoring {

// What a primitive truly lies on.
struct TrueOwner {
  enum class Kind {
    nothing,  // no geometry near the primitive's depth along the rays
    robot,    // a body of the robot
    object,   // a scene object: `object` is its index
    other,    // the floor or the static cell
  };
  Kind kind = Kind::nothing;
  int object = -1;
};

// The owner of primitive `p` (robot base frame) seen from `camera`: a ray
// from the camera towards it (and four rays 3 mm beside it, since edge
// primitives sit on an outline) names the geom whose hit lies closest to the
// primitive's depth, within 2 cm. `object_body`: the scene objects' bodies;
// `robot_root`: the root body of the robot.
TrueOwner true_owner(const mjModel* m, const mjData* d, const Eigen::Vector3d& camera, const Eigen::Vector3d& p,
                     const std::vector<int>& object_body, int robot_root);

// One frame's labels tallied by their true owners: of the primitives on each
// kind of owner, how many the body image labelled body.
struct BodyLabelScore {
  int robot = 0, robot_body = 0;        // on the robot within `gripper_radius` of the TCP (gripper and wrist)
  int tool = 0, tool_body = 0;          // on the held tool (while held)
  int world = 0, world_body = 0;        // on anything else (floor, cell, other objects)
  int drifting = 0, drifting_body = 0;  // of those, on the object that moves on its own
};

// Who is who in the scored scene.
struct ScoredScene {
  std::vector<int> object_body;  // the scene objects' bodies
  int robot_root = 0;            // the root body of the robot
  int tool = -1;                 // object index of the held tool (-1: none held)
  int drifting = -1;             // object index of the object that moves on its own (-1: none)
  double gripper_radius = 0.12;  // m from the TCP: the robot's primitives that count as gripper and wrist
};

// Scores `points` (robot base frame) and their labels `is_body`, seen from
// `camera` with the TCP at `tcp`.
BodyLabelScore score_body_labels(const mjModel* m, const mjData* d, const Eigen::Vector3d& camera,
                                 const std::vector<Eigen::Vector3d>& points, const std::vector<bool>& is_body,
                                 const Eigen::Isometry3d& tcp, const ScoredScene& scene);

}  // namespace oac::scoring
