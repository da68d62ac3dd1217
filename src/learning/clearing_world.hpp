#pragma once
// The box-pushing world of [G] §5.1 (Fig. 5), in MuJoCo: a planar pusher on
// a corridor of cells that should clear its path of boxes, seen by a camera
// above the corridor. [G] used "a much simpler robot" than the RX60; this is
// a disc on two force-limited slide drives (docs/discovery.md says why).
//
// Cells: row i along +x (x = i * cell_length), lane j across (y = j *
// lane_width); lane 0 is the path, lane 1 the one to its left (the robot's
// view looks along +x). The pusher starts in row 0 of the path.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/rng.hpp"
#include "sim/world.hpp"

namespace oac::learning {

class TopViewRenderer;

struct ClearingWorldSpec {
  int rows = 7;                      // cells along the corridor; row rows-1 is the goal
  double cell_length = 0.15;         // m
  double lane_width = 0.09;          // m: 2 cm between boxes side by side
  double box_size = 0.07;            // m, cube side (ours)
  double box_height = 0.05;          // m
  double box_mass = 0.4;             // kg
  double box_friction = 0.5;         // box-floor: one box resists with about 2 N
  // N per drive axis: more than one box's friction, less than two, so a box
  // pushed against another one does not move ([G]'s PFR against a blocked side).
  double pusher_force = 3.0;
  double pusher_radius = 0.035;      // m
  double speed = 0.12;               // m/s of the pusher's reference (slow: an impact would shove a box)
  double timestep = 0.002;           // s
  int image_size = 320;              // px, square top view
  double camera_height = 1.6;        // m
  double camera_fovy_deg = 40.0;
  // The drive force for walking ("Go"): less than a box's friction, so the
  // robot does not shove a box along the corridor but stops at it and steps
  // back; the pushes use pusher_force.
  double walk_force = 1.0;
  // Perception: the fraction of a cell's central area whose pixels have the
  // boxes' colour (red well above blue) above which the cell is occupied.
  double occupied_fraction = 0.3;
};

// What the robot sees of one cell's central area in the top view: the
// fractions of pixels of the boxes' colour and of its own (blue).
struct CellView {
  double box = 0;
  double robot = 0;
  bool occupied = false;
};

// Occupancy of the corridor's two lanes as perceived, [row][lane].
using LaneGrid = std::vector<std::array<bool, 2>>;

// The pre-programmed, reflex-like actions the teacher can name ([G] Fig. 5).
enum class PushAction { go, push_from_right, push_left };
const char* action_name(PushAction a);  // "Go", "PFR", "PL"

class ClearingWorld {
 public:
  explicit ClearingWorld(ClearingWorldSpec spec);
  ~ClearingWorld();
  ClearingWorld(const ClearingWorld&) = delete;
  ClearingWorld& operator=(const ClearingWorld&) = delete;

  const ClearingWorldSpec& spec() const { return spec_; }
  const mjModel* model() const { return model_.get(); }

  // Puts the boxes on the cells given ([row][lane]; boxes beyond the model's
  // count are an error), the others off the corridor, and the pusher at row 0.
  void reset(const LaneGrid& boxes);
  // A random arrangement: a box on each path row 1..rows-2 with `p_path`,
  // and beside it (lane 1) with `p_left`: at most one box beside the path,
  // and not right after a path box (so that "PL" has room to push it along).
  static LaneGrid random_arrangement(const ClearingWorldSpec& spec, double p_path, double p_left, Rng& rng);

  // The robot's row from its own drives (proprioception), rounded.
  int robot_row() const;
  // Renders the top view and reads every cell of lanes 0 and 1.
  std::vector<std::array<CellView, 2>> perceive();
  const cv::Mat& last_view() const { return last_view_; }

  // Executes an action from the robot's current row; returns the simulated
  // seconds it took. The drives are force-limited: a push against too much
  // resistance stalls, and the action ends when its motion time is up.
  double perform(PushAction a);

  // Truth, for scoring and tests only: the cells (rounded) of the boxes' centres.
  LaneGrid true_occupancy() const;
  int boxes() const { return static_cast<int>(box_qpos_.size()); }
  double simulated_time() const { return simulated_; }

 private:
  void step();
  // Moves the drives' reference to (x, y) at `speed` and waits until the disc
  // rests; with `stop_when_held` it stops where it is as soon as the drive
  // lags its reference (a bump) and returns false.
  bool move_to(double x, double y, bool stop_when_held = false);
  void set_drive_force(double force);
  double pusher_x() const;
  void settle(double seconds);
  cv::Rect2d cell_pixels(int row, int lane) const;

  ClearingWorldSpec spec_;
  sim::ModelPtr model_;
  sim::DataPtr data_;
  int pusher_qpos_x_ = 0, pusher_qpos_y_ = 0, pusher_dof_x_ = 0, pusher_dof_y_ = 0;
  double reference_x_ = 0, reference_y_ = 0;  // the drives' set point
  double force_limit_ = 0;                    // N per axis, now
  std::vector<int> box_qpos_;
  std::unique_ptr<TopViewRenderer> renderer_;
  cv::Mat last_view_, last_depth_;
  double camera_x_ = 0, camera_y_ = 0;
  double simulated_ = 0;
};

}  // namespace oac::learning
