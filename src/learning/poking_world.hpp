#pragma once
// The poking world of [E] (Fig. 1) in MuJoCo instead of ODE: one planar
// polygonal prism on a table, a free cylindrical finger moved along straight
// lines at a fixed speed (prescribed motion: the finger stands for a position-
// controlled robot), and a top-down camera whose image gives the object's pose.
//
// The object rests on small support spheres (a grid under its face, or three
// points for an uneven pressure distribution), so the pressure distribution is
// known to the scene and the same points feed the quasi-static reference.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/choices.hpp"
#include "learning/shapes.hpp"
#include "sim/model_builder.hpp"
#include "sim/world.hpp"

namespace oac::learning {

class TopViewRenderer;

struct PokingWorldSpec {
  std::string shape = "square";
  double mass = 0.2;                        // kg (ours; [E] gives none)
  double height = 0.03;                     // m, prism height
  double friction = 0.4;                    // object-table sliding friction coefficient
  double finger_friction = 0.3;             // finger-object friction coefficient
  double finger_radius = 0.01;              // m
  std::string support = "grid";             // "grid": spheres every 2 cm under the face; "tripod": three of them
  Vec2 com_offset{0, 0};                    // centre of mass relative to the area centroid (uneven pressure)
  double timestep = 0.002;                  // s
  double push_length = 0.03;                // m of finger travel after nominal contact
  double push_speed = 0.1;                  // m/s
  double approach = 0.005;                  // m between finger and boundary at the start of a poke
  double retract = 0.01;                    // m the finger backs off after the push
  double settle_time = 0.1;                 // s of rest before the end image
  int image_size = 400;                     // px, square top view
  double camera_height = 1.0;               // m above the table
  double camera_fovy_deg = 34.0;            // the view covers ~0.6 m of table
  // The measurement looks for the object's top face no higher than this above
  // the table (a region of interest: on the arm's table the robot's base and
  // the parked arm are in view, higher up).
  double max_object_height = 0.1;           // m
  // The table's top in the table frame (the free world's is a plane): the
  // measurement searches only pixels whose ray meets the table there (on the
  // arm's table, the robot's pedestal is in view beyond its edge).
  Vec2 table_min{-1e9, -1e9}, table_max{1e9, 1e9};
};

struct Pose2 {
  double x = 0, y = 0, theta = 0;
};

// A poke ([E]): the contact point as arc length along the outline from vertex
// 0 and the push angle relative to the inward normal there (rad, + is CCW).
// The finger disc arrives tangent to the outline at that point and pushes
// along the angle (its centre on the line through point - normal · radius).
struct Poke {
  double s = 0;
  double angle = 0;
};

// The object's motion in its own frame at the start of the poke.
struct Outcome {
  double dx = 0, dy = 0, dtheta = 0;
};
Outcome relative_motion(const Pose2& before, const Pose2& after);
Pose2 compose(const Pose2& pose, const Outcome& motion);
double wrap_angle(double a);

enum class Measurement { Image, Oracle };
// The names a scenario writes (`measurement: image | oracle`).
inline constexpr std::array<Choice<Measurement>, 2> kMeasurementNames{
    {{"image", Measurement::Image}, {"oracle", Measurement::Oracle}}};

struct PokeRecord {
  Poke poke;
  Pose2 start_true, end_true;
  Pose2 start_measured, end_measured;       // equal to the true poses in oracle mode
  Outcome measured, truth;
  std::vector<Vec2> finger_path;            // world xy of the finger centre (when recorded)
  std::vector<Vec2> object_path;            // world xy of the object centroid (when recorded)
  bool touched = false;                     // the finger touched the object
  bool blocked = false;                     // the start position was on the object: nothing done
};

// A support point of the object and its normal load at rest (for the
// quasi-static reference): position in the object frame, force in N.
struct SupportLoad {
  Vec2 point;
  double normal_force = 0;
};

// The free-finger world's model: a table plane, the object, the finger on two
// slide joints, the top-view camera over the origin.
sim::SpecPtr build_poking_spec(const PokingWorldSpec& spec, const Shape& shape);
// The support sphere centres (object frame) the spec gives a shape.
std::vector<Vec2> support_points(const PokingWorldSpec& spec, const Shape& shape);

// Parts of the poking scene, shared by the free-finger world and the arm's
// poking table (experiments/poking_arm): the prism's meshes (assets), the
// object body (free joint, pieces, marker, supports; a top-level body at
// `origin`, the table point under the camera), and the top-view camera
// `camera_height` above that point. contype/conaffinity: table and supports 1,
// prism and pusher 2.
void add_poking_object_meshes(mjSpec* model, const PokingWorldSpec& spec, const Shape& shape);
mjsBody* add_poking_object(mjsBody* world, const PokingWorldSpec& spec, const Shape& shape, const Eigen::Vector3d& origin);
// `yaw`: the table frame's x axis in the world (the image's x axis).
mjsBody* add_poking_camera(mjsBody* world, const PokingWorldSpec& spec, const Eigen::Vector3d& origin, double yaw = 0.0);
// The top view's statistic (extent 2 m about the origin), offscreen size,
// depth range and headlight.
void set_poking_view(mjSpec* model, const PokingWorldSpec& spec);
// The camera's name in those models.
const char* poking_camera_name();

// The object's pose, in the frame of the table point under the camera, from
// the top view's colour and depth (PokingWorld::measure_from_image).
Pose2 pose_from_top_view(const cv::Mat& bgr, const cv::Mat& depth, const PokingWorldSpec& spec, const Shape& shape);

// Whether the finger's start disc and approach path stay clear of the outline.
bool poke_feasible(const PokingWorldSpec& spec, const Shape& shape, const Poke& poke);

// Where a poke placed relative to `believed` puts the finger centre: it starts
// at `start` and runs along `direction` (unit, world plane) for approach +
// push length; the disc touches the outline at the contact point after
// `approach`.
struct PokeLine {
  Vec2 start, direction;
};
PokeLine poke_line(const PokingWorldSpec& spec, const Shape& shape, const Poke& poke, const Pose2& believed);
// A finger coming down at `start` would land on the object at `object` (its top face).
bool lands_on_object(const PokingWorldSpec& spec, const Shape& shape, const Pose2& object, const Vec2& start);

// What feedback control needs of a world with one object and a pusher: the
// free finger (PokingWorld) or the RX60 with a finger tool
// (experiments/poking_arm.hpp). Poses are in the table frame of the camera.
class PokeScene {
 public:
  virtual ~PokeScene() = default;
  virtual double perimeter() const = 0;
  virtual bool feasible(const Poke& poke) const = 0;
  // Whether the pusher can make `poke` on the object believed at `believed`:
  // the free finger can wherever it is feasible; the arm only within reach.
  virtual bool feasible_from(const Poke& poke, const Pose2& believed) const {
    (void)believed;
    return feasible(poke);
  }
  virtual Pose2 measure() = 0;
  virtual Pose2 true_pose() const = 0;
  // A poke as PokingWorld::poke, with the finger and object paths recorded
  // every 20 ms of simulated time.
  virtual PokeRecord execute(const Poke& poke, const Pose2& believed, bool measure_end) = 0;
};

class PokingWorld : public PokeScene {
 public:
  explicit PokingWorld(PokingWorldSpec spec, Measurement measurement = Measurement::Image);
  ~PokingWorld();
  PokingWorld(const PokingWorld&) = delete;
  PokingWorld& operator=(const PokingWorld&) = delete;

  const PokingWorldSpec& spec() const { return spec_; }
  const Shape& shape() const { return shape_; }
  double perimeter() const override { return perimeter_; }
  const mjModel* model() const { return model_.get(); }
  mjData* data() { return data_.get(); }
  Measurement measurement() const { return measurement_; }

  // Puts the object at rest at `pose` and parks the finger away from it.
  void reset(const Pose2& pose);
  Pose2 true_pose() const override;
  // The pose from the top view (image mode) or the truth (oracle mode).
  Pose2 measure() override;
  // The object's pose from the rendered top view: centroid of the top face
  // (depth band, contour filled) back-projected with the measured depth,
  // orientation from the marker's direction.
  Pose2 measure_from_image();
  cv::Mat top_view();                       // BGR, the last rendered image when available

  // Whether the finger's start disc and approach path stay clear of the
  // object (the L-shape's inner corner hides some pokes).
  bool feasible(const Poke& poke) const override;
  // Executes a poke placed relative to `believed` (where the robot thinks the
  // object is: the measured pose); `start_measured` is that measurement.
  // A start position on the object itself (a blind placement can put it there)
  // would land the finger on the top face: the poke is then not executed
  // (`blocked`). Without `measure_end` the end pose is not measured (blind
  // execution); end_measured is then the truth and must not be used.
  PokeRecord poke(const Poke& poke, const Pose2& believed, bool record_paths = false, int record_every = 10,
                  bool measure_end = true);
  PokeRecord execute(const Poke& poke, const Pose2& believed, bool measure_end) override;
  // Contact normal forces of the support spheres at rest (object at the
  // current state, after a settle).
  std::vector<SupportLoad> support_loads();

  // Simulated seconds over the world's life (resets included).
  double simulated_time() const { return simulated_; }

 private:
  void set_finger(const Vec2& p, const Vec2& v);
  void step_finger(const Vec2& from, const Vec2& velocity, double duration, PokeRecord* rec, int record_every);

  PokingWorldSpec spec_;
  Shape shape_;
  double perimeter_ = 0;
  Measurement measurement_;
  sim::ModelPtr model_;
  sim::DataPtr data_;
  int object_qpos_ = 0, object_dof_ = 0, finger_qpos_ = 0, finger_dof_ = 0;
  int object_body_ = 0, object_geom_first_ = 0, object_geom_count_ = 0, finger_geom_ = 0;
  std::vector<int> support_geoms_;
  std::unique_ptr<TopViewRenderer> renderer_;
  cv::Mat last_view_, last_depth_;
  double simulated_ = 0;
};

}  // namespace oac::learning
