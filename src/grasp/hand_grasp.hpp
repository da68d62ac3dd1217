#pragma once
// Grasps of the Karlsruhe five-finger hand (mjcf/hands/karlsruhe_hand.xml) on
// an object, evaluated as Huebner et al. [C] §IV-B did in GraspIt!:
//
//  1. the hand's grasp centre point (GCP, Simox's "GCP R") starts at a fixed
//     distance from the target along the approach direction, fingers open;
//  2. it moves along the approach until a hand geom touches the object
//     (coarse steps, then bisection), and retreats `retreat`;
//  3. all fingers close uniformly (GraspIt's auto-grasp): both joints of a
//     finger turn together (the joint equality of the model); when the
//     proximal link touches, it stops and the distal joint goes on (GraspIt's
//     breakaway); when the distal link touches or a joint reaches its limit
//     the finger stops;
//  4. ε and V (grasp_quality.hpp) of the contacts of the closed hand.
//
// Kinematic, not dynamic, as GraspIt's auto-grasp is: joint angles are
// stepped with mj_kinematics + MuJoCo's collision functions (direct_collision:
// pair by pair, the same contacts mj_collision gives), a link "touches" when MuJoCo
// reports a contact within `contact_margin` and the step is bisected so no
// link penetrates the object. The contacts are MuJoCo's contact list of the
// closed hand (positions, normals from the contact frames, μ from the
// contact's friction), merged to one per hand body (palm parts, each finger
// link), so the hull has at most 12 contacts (docs/boxes.md).
//
// The object is static at its own frame. MuJoCo collides a mesh by its
// convex hull, so a non-convex surface is given to it as convex patches: the
// triangles grouped by the cell (of size `patch_cell`) of their centroids,
// one mesh geom per group (`surface_patches`); concavities smaller than a
// cell are filled.
//
// One HandGraspEvaluator owns a model and one mjData: one per thread.
#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include "grasp/box_decomposition.hpp"
#include "grasp/grasp_quality.hpp"
#include "grasp/point_cloud.hpp"

namespace oac::grasp {

// The object of a grasp evaluation, in metres.
struct GraspTarget {
  TriangleMesh mesh;
  Eigen::Vector3d centre_of_mass = Eigen::Vector3d::Zero();
  double r_max = 0;  // largest distance from the centre of mass to a vertex (GraspIt's max radius)
};
// Centre of mass of the solid when the mesh is closed (signed tetrahedra,
// uniform density), else the area-weighted centroid of the surface.
GraspTarget make_grasp_target(TriangleMesh mesh);
// The mesh scaled about the origin so that its largest axis-aligned extent is
// `size` (m).
TriangleMesh scaled_to_size(const TriangleMesh& mesh, double size);
// The triangles' vertices grouped by the cell of their centroids (cubic cells
// of edge `cell`), one vertex list per non-empty cell, in cell order; with
// `thickness` > 0 each vertex also appears moved that far against its
// triangle's normal (inward for outward-oriented meshes), so that flat
// patches have a volume.
std::vector<std::vector<Eigen::Vector3d>> surface_patches(const TriangleMesh& mesh, double cell, double thickness = 0);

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
  // Grasps whose contact forces or torques alone cannot enclose the origin
  // (may_be_force_closure) are not force closure for certain; their 6D hull
  // (qhull, most of a grasp's cost) is skipped and V left at 0. [C] Fig. 6
  // draws only force-closure grasps.
  bool skip_hull_without_closure = true;
  // How the hand's contacts with the object are found. true: each hand geom
  // against the object's patches directly through MuJoCo's own narrow-phase
  // functions (mjCOLLISIONFUNC, the pair's margin and bounding-sphere test as
  // mj_collideGeoms has them), and only the links a step needs (a closing
  // step: the fingers still moving); the final contacts in mj_collision's
  // order. false: mj_collision over the whole model on every step (~5x the
  // time with 200-500 patches: it builds every body's box and tests every
  // geom pair). Same contacts either way (test_hand_grasp checks it, bit for
  // bit, over whole grasps).
  bool direct_collision = true;
  QualityParams quality;
};

// A grasp hypothesis: the hand's approach direction (world, unit), the world
// direction of the GCP's y axis (the axis the fingers spread along; made
// perpendicular to the approach) and the point the GCP starts in front of.
struct GraspPose {
  Eigen::Vector3d approach = -Eigen::Vector3d::UnitZ();
  Eigen::Vector3d spread = Eigen::Vector3d::UnitY();
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
};

// The hand bodies contacts are merged to: palm (the hand's base body and
// palm part 1), palm part 2, then proximal and distal of thumb, index,
// middle, ring, pinky.
constexpr int kHandLinks = 12;
const std::array<const char*, kHandLinks>& hand_link_names();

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
  // With a model compiled from mjcf(target, params) before (shared between
  // threads: the model is read-only, the data is this evaluator's).
  HandGraspEvaluator(const GraspTarget& target, const HandGraspParams& params, std::shared_ptr<const mjModel> model);
  ~HandGraspEvaluator();
  HandGraspEvaluator(const HandGraspEvaluator&) = delete;
  HandGraspEvaluator& operator=(const HandGraspEvaluator&) = delete;

  HandGraspResult evaluate(const GraspPose& pose);

  const mjModel* model() const { return model_.get(); }
  mjData* data() const { return data_; }
  const GraspTarget& target() const { return target_; }
  // The model's MJCF (hand on a free joint, object patches in the world).
  static std::string mjcf(const GraspTarget& target, const HandGraspParams& params);
  // Puts the hand (joints as given) with its GCP at `gcp` in the GCP frame
  // `gcp_rotation` (columns x, y, z; z the approach) and runs mj_kinematics
  // (with direct_collision on the hand-only model: then only the poses of
  // the hand geoms that can touch the object are set in data()).
  void place(const Eigen::Vector3d& gcp, const Eigen::Matrix3d& gcp_rotation, const std::array<double, 10>& joints);

 private:
  // Per hand link the smallest hand-object distance now (1e9: no contact
  // within the margin), for the links in `links` (bit k: link k; the others
  // stay 1e9 when direct_collision).
  std::array<double, kHandLinks> link_distances(unsigned links = ~0u);
  // The hand-object contacts now, in mj_collision's order (hand bodies in
  // id order; per body the patches in id order, then the body's geoms).
  const std::vector<mjContact>& hand_object_contacts();
  // One geom pair as mj_collideGeoms collides it; returns the contacts in con.
  int collide_pair(int hand_geom, int object_geom, mjContact* con) const;

  GraspTarget target_;
  HandGraspParams params_;
  std::shared_ptr<const mjModel> model_;
  mjData* data_ = nullptr;
  int free_qpos_ = 0;
  std::array<int, 10> joint_qpos_{};
  std::array<double, 10> joint_max_{};
  std::vector<int> link_of_body_;  // body id -> hand link or -1
  std::vector<bool> object_geom_;  // geom id -> belongs to the object
  // direct_collision: the object's geoms (static; their world poses are set
  // once), and the hand bodies whose geoms can touch them.
  struct HandBody {
    int link = -1;
    std::vector<int> geoms;
  };
  std::vector<HandBody> hand_bodies_;  // in body id order
  std::vector<int> object_geoms_;      // in geom id order
  std::vector<double> object_centres_; // 3 per object geom, world
  std::vector<double> object_rbound_;
  // Oriented boxes around the object's geoms (world, grown by the largest
  // margin and 0.1 mm) and the hand geoms' half extents in their own frames
  // (by geom id): a pair whose boxes are apart cannot have a contact within
  // the margin, so the narrow phase is skipped for it (~95 % of the pairs the
  // bounding spheres let through).
  std::vector<Eigen::Matrix3d> object_axes_;
  std::vector<Eigen::Vector3d> object_box_centre_, object_box_half_;
  std::vector<Eigen::Vector3d> hand_half_;
  bool boxes_apart(int hand_geom, std::size_t object_index) const;
  double max_margin_ = 0;
  std::vector<mjContact> contacts_;    // scratch of hand_object_contacts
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

// A necessary condition for force closure, exact where it says no: the
// origin strictly inside the hull of the contacts' edge forces and inside
// that of their edge torques (the 6D hull's two 3D projections).
bool may_be_force_closure(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                          int friction_edges = 8);

// --- Hypotheses ([C] §IV-B) ---------------------------------------------

// A box face: centre, outward normal, and the two in-face axes.
struct BoxFace {
  int box = -1;        // index into the box list it came from
  int axis = 0;        // box axis the face is normal to
  int sign = 1;        // +1 or -1 along that axis
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d edge_u = Eigen::Vector3d::UnitX(), edge_v = Eigen::Vector3d::UnitY();
  Eigen::Vector2d half_size = Eigen::Vector2d::Zero();
};
std::vector<BoxFace> box_faces(const OrientedBox& box, int box_index = 0);

// Four grasps per face: approach along the negative normal, the fingers'
// spread axis along +u, +v, -u, -v (the hand rotated in four 90 degree steps).
std::vector<GraspPose> face_grasps(const BoxFace& face);

struct FaceFilter {
  // A face is occluded when its probe points (centre and four points half way
  // to its corners, `probe` outside the face) lie in another box grown by
  // `probe`, three of five or more.
  double probe = 0.01;
  // The table: faces whose normal points down (n_z < -cos 30 deg) with the
  // centre within `probe` of this height are on it. NaN: no table.
  double table_z = std::numeric_limits<double>::quiet_NaN();
};
struct FaceSelection {
  std::vector<BoxFace> graspable;
  int occluded = 0;
  int on_table = 0;
  int total = 0;
};
// Every face of the boxes less occluded and table faces ([C] §IV-B).
FaceSelection graspable_faces(const std::vector<OrientedBox>& boxes, const FaceFilter& filter);

// The spherical baseline ([C] §IV-B): GCP positions on a sphere around the
// centre of mass, approach toward it; polar angle in (0, 180) deg in
// `step_deg` steps plus the two poles, azimuth in [0, 360), and the hand
// rotation about the approach in [0, 360). 10 deg: (17 x 36 + 2) x 36 =
// 22,104, the paper's count. step_deg must divide 180.
std::vector<GraspPose> spherical_grasps(const Eigen::Vector3d& centre, double step_deg);
std::size_t spherical_grasp_count(double step_deg);

// --- Task semantics ([C] §V) --------------------------------------------

enum class GraspTask { MoveStably, ShowToCamera, HandOver };
// "move_stably", "show_to_camera", "hand_over"; std::invalid_argument else.
GraspTask parse_grasp_task(const std::string& name);
const char* grasp_task_name(GraspTask task);
// The box a task grasps ([C] §V): the biggest (volume) to move the object
// stably, the smallest to show the object to a camera least occluded, the
// outermost (centre farthest from `object_centre`) to hand it over. Ties: the
// first. -1 for no boxes.
int box_for_task(const std::vector<OrientedBox>& boxes, GraspTask task, const Eigen::Vector3d& object_centre);

}  // namespace oac::grasp
