#pragma once
// Collision checking of the RX60 with its F/T sensor and PG70 gripper (thesis
// [F] §5.2, "Grasp reachability and collision checking", Fig. 5.7): the robot
// against the floor, the static cell, what it knows of the objects, and
// itself. The thesis did this in RobWork with PQP; here it is FCL 0.7 on the
// primitives of the compiled MJCF, so that the checker and the physics see the
// same robot.
//
// A CollisionWorld is immutable after construction: every query is const and
// keeps its scratch state on the stack, so one world may be shared by any
// number of threads. Worlds made from one another share the robot model.
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "robot/rx60.hpp"

namespace oac::robot {

struct CollisionOptions {
  // The thesis lowered the floor by 1 cm in the planner's model so that the
  // fingertips may graze the (soft foam) floor when grasping low objects.
  double floor_lowering = 0.01;        // m
  // Edge of the cube that models one perceived 3D primitive (Fig. 5.7).
  double perceived_cube_edge = 0.010;  // m
};

// What the robot knows of the objects in the cell. The thesis's robot knew
// only what it perceived; `oracle` (the true geometry) exists for scoring and
// to separate perception errors from action errors.
enum class ObjectKnowledge { none, oracle, perceived };
const char* to_string(ObjectKnowledge k);

// What a robot part touched.
enum class CollisionKind {
  floor,            // the (lowered) floor plane
  cell,             // pedestal, storage box: the static cell
  object,           // an object of the oracle knowledge
  perceived_point,  // a cube of the perceived knowledge
  self              // two robot parts
};
const char* to_string(CollisionKind k);

struct CollisionPair {
  CollisionKind kind = CollisionKind::self;
  std::string robot_geom;  // MJCF geom name of the robot part
  std::string other;       // MJCF geom name, "floor", or "perceived_point_<index>"
};

// World pose of one robot geom (MuJoCo's geom frame).
struct RobotGeomPose {
  std::string name;
  Eigen::Isometry3d pose;
};

class CollisionWorld {
 public:
  // The robot (every collidable geom of the body tree that carries rx60_j1,
  // from rx60_base down to the fingers) and the static cell (the collidable
  // geoms welded to the world, the floor plane lowered), with no object
  // knowledge. Throws sim::ModelError for a geom type FCL is not given
  // here (meshes, height fields) or a missing RX60 joint.
  explicit CollisionWorld(const mjModel* m, const CollisionOptions& options = {});

  // The same robot and cell, with the true object geoms (bodies named obj_*)
  // at their poses in `truth`, an mjData of the model this world was built
  // from whose positions are computed (after mj_forward, mj_kinematics or
  // mj_step). Bodies in `ignore_bodies` (body ids) are left out, e.g. an
  // object held in the gripper, which touches the fingers.
  CollisionWorld with_oracle_objects(const mjData* truth, const std::vector<int>& ignore_bodies = {}) const;
  // The same robot and cell, each point (a perceived 3D primitive, robot
  // base frame) modelled as an axis-aligned cube of edge perceived_cube_edge.
  CollisionWorld with_perceived_points(const std::vector<Eigen::Vector3d>& points) const;
  // The same robot and cell with no object knowledge.
  CollisionWorld without_objects() const;

  ObjectKnowledge knowledge() const;
  std::size_t known_object_geoms() const;  // oracle geoms or perceived cubes
  const CollisionOptions& options() const;
  // Height of the floor plane as the checker sees it (floor_z - floor_lowering).
  double floor_height() const;

  // `jaw_opening` is the distance between the finger faces (m), 0 to
  // PG70::max_opening, what finger_distance() reads; each finger joint is at
  // half of it (set_configuration's per-finger `jaw`). Joint limits are not
  // checked here. Throws std::invalid_argument for an opening outside the
  // fingers' range.
  bool in_collision(const Joints& q, double jaw_opening) const;
  // The first colliding pair found (floor, then self, then cell and objects),
  // for reports and debugging; empty when collision-free.
  std::optional<CollisionPair> first_collision(const Joints& q, double jaw_opening) const;
  // Every colliding pair (slower: no early exit).
  std::vector<CollisionPair> all_collisions(const Joints& q, double jaw_opening) const;
  // Smallest distance (m) from the robot's moving parts to the floor, the
  // cell and the known objects; 0 when in collision with any of them.
  // Self-distances are not included.
  double clearance(const Joints& q, double jaw_opening) const;

  // Poses of the robot's collidable geoms, computed from the model's
  // kinematic tree as mj_kinematics does (for tests and visualisation).
  std::vector<RobotGeomPose> robot_geom_poses(const Joints& q, double jaw_opening) const;
  // The robot geom pairs checked for self-collision, by name.
  std::vector<std::pair<std::string, std::string>> self_collision_pairs() const;

  // Opaque (defined in collision.cpp, which holds the FCL objects).
  struct RobotModel;
  struct Environment;

 private:
  CollisionWorld(std::shared_ptr<const RobotModel> robot, std::shared_ptr<const Environment> env);
  std::shared_ptr<const RobotModel> robot_;
  std::shared_ptr<const Environment> env_;
};

}  // namespace oac::robot
