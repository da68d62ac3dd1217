// The reflex's grasps in temporary_embodiment stop short of the table
// (docs/embodiment.md, step 3): no corner of the open fingers' ends goes
// below the clearance. With the closing axis tilted a few degrees, as the
// spoon's EGA1 of scenarios/embodiment/spoon_and_cup.yaml is (3.8 deg), the
// outer corners of the fully open fingers lie millimetres below the point on
// the TCP axis; that corner touching the floor made the F/T detector stop the
// grasp (R_fe).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "experiments/embodiment_grasps.hpp"
#include "robot/kinematics.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

using namespace oac;

namespace {

constexpr double kTcpToFingerEnd = 0.018;  // mjcf/grippers/pg70.xml
constexpr double kClearance = 0.003;

// Fingers down, the closing axis (X_TCP) tilted by `tilt` about Y_TCP, the
// point on the TCP axis at the finger ends `end_height` above the floor.
grasp::GraspHypothesis fingers_down(double tilt, double end_height, const Eigen::Vector2d& at = {0.42, 0.10}) {
  grasp::GraspHypothesis g;
  g.type = grasp::GraspType::closing;
  g.initial_opening = robot::PG70::max_opening;
  g.tcp.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitY()))
                       .toRotationMatrix();
  const double z = sim::CellLayout::floor_z + end_height - kTcpToFingerEnd * g.tcp.linear()(2, 2);
  g.tcp.translation() = Eigen::Vector3d(at.x(), at.y(), z);
  return g;
}

// The lowest corner of the compiled model's two finger boxes with the arm at
// the grasp pose and the fingers at its opening.
double lowest_model_finger_corner(const grasp::GraspHypothesis& g) {
  sim::WorkcellSpec spec;
  spec.scene.floor = "hard";
  const auto wc = sim::make_workcell(spec, 1);
  const mjModel* m = wc.model.get();
  mjData* d = mj_makeData(m);
  const auto ids = robot::find_rx60(m);
  const auto q = robot::choose_closest(robot::ik_tcp(g.tcp), robot::kHome);
  EXPECT_TRUE(q.has_value());
  double lowest = std::numeric_limits<double>::infinity();
  if (q) {
    robot::set_configuration(m, d, ids, *q, g.initial_opening / 2);
    for (const char* name : {"pg70_finger_pos", "pg70_finger_neg"}) {
      const int id = mj_name2id(m, mjOBJ_GEOM, name);
      EXPECT_GE(id, 0) << name;
      if (id < 0) continue;
      const double* x = d->geom_xpos + 3 * id;
      const double* R = d->geom_xmat + 9 * id;  // row-major, columns the geom's axes
      const double* h = m->geom_size + 3 * id;
      for (int sx : {-1, 1})
        for (int sy : {-1, 1})
          for (int sz : {-1, 1})
            lowest = std::min(lowest, x[2] + sx * h[0] * R[6] + sy * h[1] * R[7] + sz * h[2] * R[8]);
    }
  }
  mj_deleteData(d);
  return lowest;
}

}  // namespace

TEST(StopShortOfTable, TheFingersLowestCornerIsTheModels) {
  // The constants behind lowest_finger_end against the PG70 as compiled.
  const auto g = fingers_down(3.8 * M_PI / 180, 0.02);
  EXPECT_NEAR(experiments::lowest_finger_end(g), lowest_model_finger_corner(g), 1e-4);
}

TEST(StopShortOfTable, ATiltedClosingAxisBacksOffUntilTheLowestCornerClears) {
  // The axis end exactly at the clearance: 3.8 deg of tilt puts the outer
  // corner of the lower open finger (34 + 20 mm out) 3.6 mm lower.
  const double tilt = 3.8 * M_PI / 180;
  auto g = fingers_down(tilt, kClearance);
  const double back = experiments::stop_short_of_table(g, kClearance);
  EXPECT_NEAR(back, (robot::PG70::max_opening / 2 + 0.020) * std::tan(tilt), 1e-9);
  EXPECT_NEAR(experiments::lowest_finger_end(g), sim::CellLayout::floor_z + kClearance, 1e-9);
}

TEST(StopShortOfTable, ALevelGraspBacksOffByTheAxisEndsDepth) {
  auto g = fingers_down(0.0, -0.002);
  EXPECT_NEAR(experiments::stop_short_of_table(g, kClearance), kClearance + 0.002, 1e-12);
  auto clear = fingers_down(0.0, kClearance + 0.001);
  EXPECT_EQ(experiments::stop_short_of_table(clear, kClearance), 0.0);
}
