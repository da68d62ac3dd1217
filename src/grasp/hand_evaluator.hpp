#pragma once
// Grasps of the Karlsruhe five-finger hand (mjcf/hands/karlsruhe_hand.xml;
// [C]'s reference [18], Morales et al.) on an object, evaluated as Huebner
// et al. [C] §IV-B did in GraspIt! (Miller and Allen, [C]'s reference [1];
// D4.1.2 §3.2 and its Fig. 4 summarise the paper):
//
//  1. the hand's grasp centre point (GCP, Simox's "GCP R") starts at a fixed
//     distance from the target along the approach direction, fingers open;
//  2. it moves along the approach until a hand geom touches the object
//     (coarse steps, then bisection), and retreats `retreat`;
//  3. all fingers close uniformly (GraspIt's auto-grasp): both joints of a
//     finger turn together (the joint equality of the model); when the
//     proximal link touches, it stops and the distal joint goes on (GraspIt's
//     breakaway); when the distal link touches or a joint reaches its limit
//     the finger stops (the rules: auto_grasp.hpp);
//  4. ε and V (grasp_quality.hpp) of the contacts of the closed hand.
//
// Kinematic, not dynamic, as GraspIt's auto-grasp is: joint angles are
// stepped with mj_kinematics + MuJoCo's collision functions (hand_contacts.hpp:
// direct_collision, pair by pair, the same contacts mj_collision gives), a
// link "touches" when MuJoCo reports a contact within `contact_margin` and
// the step is bisected so no link penetrates the object. The contacts are
// MuJoCo's contact list of the closed hand (positions, normals from the
// contact frames, μ from the contact's friction), merged to one per hand
// body (palm parts, each finger link), so the hull has at most 12 contacts
// (docs/boxes.md).
//
// The object (grasp_target.hpp) is static at its own frame, given to MuJoCo
// as convex patches (surface_patches, of size `patch_cell`), one mesh geom
// per patch. Where the grasps start: hand_hypotheses.hpp.
//
// One HandGraspEvaluator owns a model and one mjData: one per thread.
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "grasp/auto_grasp.hpp"
#include "grasp/grasp_quality.hpp"
#include "grasp/grasp_target.hpp"
#include "grasp/hand_contacts.hpp"
#include "grasp/hand_hypotheses.hpp"
#include "sim/model_builder.hpp"

namespace oac::grasp {

struct HandGraspParams {
  // The GCP starts this far beyond the object's bounding sphere from the
  // target, (distance to target) = |target - com| + r_max + start_clearance;
  // 0.11 m clears the open hand (its geoms' bounding spheres reach 0.108 m
  // from the GCP), so every start is collision free.
  double start_clearance = 0.11;
  double approach_step = 0.010;       // m, coarse steps along the approach (below a link's 18 mm: none jumps a part)
  double approach_tolerance = 0.0003; // m, bisection of the first contact
  double retreat = 0.005;             // m back after the contact ([C]: "a small distance")
  double close_step = 0.070;          // rad (4 deg) per closing step, then bisected
  double min_close_step = 0.0022;     // rad: a bisected step below this stops the joint
  double contact_margin = 0.001;      // m: a link within this of the object touches
  double patch_cell = 0.012;          // m, surface_patches cell
  // μ of the object's surface; MuJoCo takes the larger of the two geoms', so
  // the links touch with 0.5 and the rubber tips of the tactile pads with 1.0
  // (defaults.xml's tactile_tip). [C] does not give GraspIt's materials.
  double object_friction = 0.5;
  // Whether the fingertip pads' rubber tips collide in the evaluation (they
  // stand 3 mm off the distal links). Off by default: 20 geoms fewer per
  // collision call; the contacts are then the distal boxes' with μ 0.5.
  bool pads_collide = false;
  // Grasps whose contact wrenches are separated from the origin
  // (origin_separated, grasp_quality.hpp) are not force closure for certain;
  // their 6D hull (qhull, most of a grasp's cost) is skipped and V left at 0.
  // [C] Fig. 6 draws only force-closure grasps.
  bool skip_hull_without_closure = true;
  // How the hand's contacts with the object are found (hand_contacts.hpp).
  // true: each hand geom against the object's patches directly through
  // MuJoCo's own narrow-phase functions (mjCOLLISIONFUNC, the pair's margin
  // and bounding-sphere test as mj_collideGeoms has them), and only the links
  // a step needs (a closing step: the fingers still moving); the final
  // contacts in mj_collision's order. false: mj_collision over the whole
  // model on every step (~5x the time with 200-500 patches: it builds every
  // body's box and tests every geom pair). Same contacts either way
  // (test_hand_grasp checks it, bit for bit, over whole grasps).
  bool direct_collision = true;
  QualityParams quality;
};

struct HandGraspResult {
  bool start_free = false;      // the start pose was collision free
  bool touched = false;         // the approach found the object
  double travel = 0;            // m the GCP moved before the first contact
  std::array<double, 10> joints{};  // j0, j1 of thumb, index, middle, ring, pinky at the end
  int raw_contacts = 0;         // MuJoCo contacts hand-object at the end
  std::vector<Contact> contacts;  // merged, one per touching link
  std::vector<int> contact_links; // index into hand_link_names() per merged contact
  GraspQuality quality;
  bool hull_skipped = false;    // not force closure for certain (origin_separated); V not computed
  int collision_calls = 0;      // collision queries (each an mj_collision call when !direct_collision)
};

class HandGraspEvaluator {
 public:
  HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params = {});
  // With a model from compile_model(target, params) before (shared between
  // threads: the model is read-only, the data is this evaluator's).
  HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params, std::shared_ptr<const mjModel> model);
  ~HandGraspEvaluator();
  HandGraspEvaluator(const HandGraspEvaluator&) = delete;
  HandGraspEvaluator& operator=(const HandGraspEvaluator&) = delete;

  HandGraspResult evaluate(const GraspPose& pose);

  const mjModel* model() const { return model_.get(); }
  mjData* data() const { return data_; }
  const GraspTarget& target() const { return target_; }
  // The model (hand on a free joint, object patches in the world) as a spec,
  // and compiled.
  static sim::SpecPtr model_spec(const GraspTarget& target, const HandGraspParams& params);
  static std::shared_ptr<const mjModel> compile_model(const GraspTarget& target, const HandGraspParams& params);
  // Puts the hand (joints as given) with its GCP at `gcp` in the GCP frame
  // `gcp_rotation` (columns x, y, z; z the approach) and runs mj_kinematics
  // (with direct_collision on the hand-only model: then only the poses of
  // the hand geoms that can touch the object are set in data()).
  void place(const Eigen::Vector3d& gcp, const Eigen::Matrix3d& gcp_rotation, const std::array<double, 10>& joints);

 private:
  // The construction, in order.
  void index_finger_joints();
  void measure_open_hand();
  void attach_kinematics_model();
  // The grasp, in order: approach (steps 1-2) returns the travel to the
  // grasp position, none if the start collides or the object is not met;
  // close_fingers (step 3) the closed joints; merge_link_contacts and the
  // quality (step 4).
  std::optional<double> approach(const Eigen::Vector3d& gcp_start, const Eigen::Matrix3d& rotation, HandGraspResult& result);
  HandJoints close_fingers(const Eigen::Vector3d& gcp, const Eigen::Matrix3d& rotation, int& collision_calls);
  void merge_link_contacts(const std::vector<mjContact>& contacts, HandGraspResult& result) const;

  GraspTarget target_;
  HandGraspParams params_;
  std::shared_ptr<const mjModel> model_;
  mjData* data_ = nullptr;
  int free_qpos_ = 0;
  std::array<int, 10> joint_qpos_{};
  HandJoints joint_max_{};
  std::optional<HandContactFinder> contacts_;
  // direct_collision: the hand's poses come from a hand-only model (the same
  // hand text, so the same numbers), copied into data_ for the hand geoms
  // that touch the object; data_'s bodies and other geoms are not updated.
  std::shared_ptr<const mjModel> kin_model_;
  mjData* kin_data_ = nullptr;
  int kin_free_qpos_ = 0;
  std::array<int, 10> kin_joint_qpos_{};
  std::vector<std::pair<int, int>> kin_geoms_;  // (geom in model_, geom in kin_model_)
  Eigen::Isometry3d root_from_gcp_ = Eigen::Isometry3d::Identity();
  double hand_reach_ = 0.10;       // farthest hand geom from the GCP, open hand (m)
};

}  // namespace oac::grasp
