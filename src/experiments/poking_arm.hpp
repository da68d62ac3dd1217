#pragma once
// The poking finger as a tool on the RX60 ([E] executed by the arm; issue 8,
// docs/poking.md "Execution on the RX60"): the robot bundle
// rx60_poking_finger (arm, FTACL 50-80, a 20 mm cylinder) beside a table that
// carries the poking world's object and its top-view camera. A poke is the
// free finger's poke made by the arm: the tool, vertical, is placed above the
// start point by IK, lowered along a straight tool line, pushed the approach
// plus the poke length at the poke speed along a straight tool line, backed
// off, lifted, and the arm parks out of the camera's way before the object's
// pose is measured from the rendered top view (a blind poke, which is not
// measured, goes on from the lifted tool to the next). The RobotSession's joint
// controller tracks every motion at each 1 ms physics step.
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <vector>

#include <nlohmann/json.hpp>

#include "skills/session.hpp"
#include "learning/poking_world.hpp"
#include "learning/top_view.hpp"
#include "robot/rx60.hpp"
#include "sim/stepper.hpp"
#include "sim/world.hpp"

namespace oac::experiments {

struct ArmPokingSpec {
  // The table frame of the poking world (the point under the camera) in the
  // robot base frame: its top 0.10 m above the floor, 0.33 m in front of the
  // robot, its x axis along the robot's +y, so the 30 cm paths run across the
  // robot's front, where the vertical tool reaches every point (docs/poking.md).
  double table_z = -0.15;
  Eigen::Vector2d table_origin{0.33, 0.0};
  double table_yaw = 1.5707963267948966;
  double tip_clearance = 0.0035;        // m: the tip above the table while pushing (the free finger's bottom)
  double hover = 0.03;                  // m above the object's top face: where the tip comes down from
  double vertical_speed = 0.2;          // m/s of the lowering and lifting tool lines
  double transit_speed_fraction = 1.0;  // of the nominal joint speeds, park <-> hover
  double transit_speed = 0.3;           // m/s: blind, from one lifted tool to the next hover (a tool line)
  double line_step = 0.005;             // m of TCP travel between IK solutions on a tool line
  // Parked between pokes: the tool drawn back over the robot's base, out of
  // the camera's rays to the table region (docs/poking.md).
  robot::Joints park = {0.0, robot::deg(-40), robot::deg(120), 0.0, robot::deg(100), 0.0};
};

// What one arm poke did besides moving the object (its diagnostics).
struct ArmPokeStats {
  bool reachable = true;                // every tool line had an IK solution without a branch jump
  double push_force_max = 0;            // N: horizontal force at the F/T sensor during the push
  double tcp_tracking_error_max = 0;    // m: TCP vs the reference's TCP during the push (lag and compliance)
  double line_deviation_max = 0;        // m: TCP off the straight push line (horizontal)
  double push_speed_mean = 0;           // m/s: TCP travel over time while pushing
  double cycle_seconds = 0;             // simulated s from park to park
};

class ArmPokingWorld : public learning::PokeScene {
 public:
  ArmPokingWorld(learning::PokingWorldSpec spec, learning::Measurement measurement, ArmPokingSpec arm = {});
  ~ArmPokingWorld() override;
  ArmPokingWorld(const ArmPokingWorld&) = delete;
  ArmPokingWorld& operator=(const ArmPokingWorld&) = delete;

  const learning::PokingWorldSpec& spec() const { return spec_; }
  const ArmPokingSpec& arm() const { return arm_; }
  const learning::Shape& shape() const { return shape_; }
  const mjModel* model() const { return workcell_.model.get(); }
  mjData* data() { return data_.get(); }
  const std::string& xml() const { return workcell_.xml; }

  double perimeter() const override { return perimeter_; }
  bool feasible(const learning::Poke& poke) const override;
  // Also within the arm's reach: IK for the vertical tool at the poke's
  // hover, start, end and lifted points (the inverse then avoids pokes the
  // arm cannot make, as it avoids the L's hidden ones).
  bool feasible_from(const learning::Poke& poke, const learning::Pose2& believed) const override;
  // The object at rest at `pose` (table frame), the arm parked.
  void reset(const learning::Pose2& pose);
  learning::Pose2 true_pose() const override;
  learning::Pose2 measure() override;
  learning::Pose2 measure_from_image();
  // The rendered top view (BGR) and its depth (m), current state.
  cv::Mat top_view(cv::Mat* depth = nullptr);
  learning::PokeRecord execute(const learning::Poke& poke, const learning::Pose2& believed, bool measure_end) override;

  // Table frame <-> robot base frame (at the table's top).
  Eigen::Vector3d to_world(const learning::Vec2& p, double height_above_table) const;
  learning::Vec2 to_table(const Eigen::Vector3d& world) const;
  // The vertical tool with its tip at `tip` (robot base frame).
  Eigen::Isometry3d tool_pose(const Eigen::Vector3d& tip) const;
  // IK for the vertical tool, the solution closest to `reference` (empty if none).
  std::optional<robot::Joints> solve(const Eigen::Vector3d& tip, const robot::Joints& reference) const;

  const ArmPokeStats& last_stats() const { return last_; }
  const std::vector<ArmPokeStats>& all_stats() const { return stats_; }
  // F/T overload events of the robot sessions so far.
  std::vector<nlohmann::json> events() const;
  double simulated_time() const;

 private:
  void new_session(const robot::Joints& q);

  learning::PokingWorldSpec spec_;
  ArmPokingSpec arm_;
  learning::Shape shape_;
  double perimeter_ = 0;
  learning::Measurement measurement_;
  sim::Workcell workcell_;
  sim::DataPtr data_;
  std::optional<sim::Stepper> physics_;  // steps data_: what the skills::RobotSession drives
  std::unique_ptr<skills::RobotSession> robot_;
  int object_qpos_ = 0, object_dof_ = 0, finger_geom_ = 0, object_geom_first_ = 0, object_geom_count_ = 0;
  std::unique_ptr<learning::TopViewRenderer> renderer_;
  cv::Mat last_view_, last_depth_;
  double simulated_before_ = 0;          // s simulated before the last reset
  bool parked_ = true;                   // else the tool is lifted above the last poke (blind)
  int record_every_ = 20;
  ArmPokeStats last_;
  std::vector<ArmPokeStats> stats_;
  std::vector<nlohmann::json> events_;
};

}  // namespace oac::experiments
