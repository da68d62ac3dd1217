// The RX60 model against its DH table, the F/T sensor against the dead-load
// gravity model (thesis eqs. 6.7-6.10), trajectory limits and the gripper's
// force limit, all in the compiled workcell.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/rng.hpp"
#include "robot/controller.hpp"
#include "robot/ft_sensor.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

using namespace oac;

namespace {

Eigen::Matrix4d dh_transform(const robot::DhRow& r, double q) {
  // Craig: RotX(alpha) TransX(a) RotZ(theta) TransZ(d), theta = q + offset.
  const double th = q + r.offset;
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  const double ca = std::cos(r.alpha), sa = std::sin(r.alpha), ct = std::cos(th), st = std::sin(th);
  T << ct, -st, 0, r.a, st * ca, ct * ca, -sa, -sa * r.d, st * sa, ct * sa, ca, ca * r.d, 0, 0, 0, 1;
  return T;
}

// Flange pose from the DH table alone (base frame 0.341 m below DH frame 0).
Eigen::Matrix4d dh_flange(const robot::Joints& q) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(2, 3) = robot::kBaseToJ2;
  for (int i = 0; i < 6; ++i) T = T * dh_transform(robot::kRx60Dh[static_cast<std::size_t>(i)], q[static_cast<std::size_t>(i)]);
  Eigen::Matrix4d flange = Eigen::Matrix4d::Identity();
  flange(2, 3) = robot::kJ5ToFlange;
  return T * flange;
}

struct Cell {
  sim::Workcell wc;
  sim::DataPtr d;
  robot::Rx60Ids ids;
  explicit Cell(double payload = 0) {
    sim::WorkcellSpec spec;
    spec.scene.floor = "hard";
    spec.tool_payload_kg = payload;
    wc = sim::make_workcell(spec, 0);
    d = sim::make_data(wc.model.get());
    ids = robot::find_rx60(wc.model.get());
  }
  const mjModel* m() const { return wc.model.get(); }
};

robot::Joints random_joints(Rng& rng) {
  robot::Joints q;
  for (int i = 0; i < 6; ++i) q[i] = rng.uniform(robot::kJointMin[i], robot::kJointMax[i]);
  return q;
}

}  // namespace

TEST(Rx60Model, MjcfFlangeMatchesTheDhTable) {
  Cell cell;
  const int flange = sim::require_id(cell.m(), mjOBJ_SITE, "rx60_flange");
  Rng rng(42);
  for (int trial = 0; trial < 500; ++trial) {
    const auto q = random_joints(rng);
    robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q);
    const Eigen::Matrix4d T = dh_flange(q);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(cell.d->site_xpos[3 * flange + k], T(k, 3), 1e-9);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) EXPECT_NEAR(cell.d->site_xmat[9 * flange + 3 * i + j], T(i, j), 1e-9);
  }
}

TEST(Rx60Model, JointLimitsAndZeroPoseAreTheManuals) {
  Cell cell;
  for (int i = 0; i < 6; ++i) {
    const int jnt = sim::require_id(cell.m(), mjOBJ_JOINT, "rx60_j" + std::to_string(i + 1));
    EXPECT_NEAR(cell.m()->jnt_range[2 * jnt], robot::kJointMin[i], 1e-12);
    EXPECT_NEAR(cell.m()->jnt_range[2 * jnt + 1], robot::kJointMax[i], 1e-12);
  }
  // At zero the arm stands straight up: 0.341 + 0.290 + 0.310 + 0.065 m.
  robot::set_configuration(cell.m(), cell.d.get(), cell.ids, {0, 0, 0, 0, 0, 0});
  const int flange = sim::require_id(cell.m(), mjOBJ_SITE, "rx60_flange");
  EXPECT_NEAR(cell.d->site_xpos[3 * flange + 2], 1.006, 1e-12);
  EXPECT_NEAR(cell.d->site_xpos[3 * flange + 1], 0.049, 1e-12);
}

TEST(Rx60Model, HomePointsTheGripperDownWithoutContact) {
  Cell cell;
  robot::set_configuration(cell.m(), cell.d.get(), cell.ids, robot::kHome);
  const double* R = cell.d->site_xmat + 9 * cell.ids.tcp_site;
  EXPECT_NEAR(R[8], -1.0, 1e-9);  // Z_TCP . Z_world
  EXPECT_EQ(cell.d->ncon, 0);
  // The TCP lies 18 mm inside the 60 mm fingers: 0.205 m beyond the flange.
  const int flange = sim::require_id(cell.m(), mjOBJ_SITE, "rx60_flange");
  EXPECT_NEAR(cell.d->site_xpos[3 * flange + 2] - cell.d->site_xpos[3 * cell.ids.tcp_site + 2], 0.205, 1e-9);
}

TEST(FtSensor, StaticReadingIsTheDeadLoadsGravity) {
  Cell cell;
  Rng rng(7);
  for (int trial = 0; trial < 5; ++trial) {
    // A wrist orientation where the tool touches nothing (any contact is a
    // real external load that the gravity model rightly does not predict).
    robot::Joints q;
    do {
      q = robot::kHome;
      for (int i = 3; i < 6; ++i) q[i] += rng.uniform(-1.2, 1.2);
      robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q);
    } while (cell.d->ncon > 0);
    // Hold still under computed torque; the reading settles to pure gravity.
    robot::JointSample hold{q, {}, {}};
    robot::GripperDrive gripper;
    for (int k = 0; k < 500; ++k) {
      robot::apply_arm_control(cell.m(), cell.d.get(), cell.ids, hold);
      gripper.apply(cell.m(), cell.d.get(), cell.ids, cell.m()->opt.timestep);
      mj_step(cell.m(), cell.d.get());
    }
    mj_forward(cell.m(), cell.d.get());
    const auto truth = robot::true_dead_load(cell.m(), cell.d.get(), cell.ids);
    const auto predicted = robot::predict_gravity(truth, robot::sensor_rotation(cell.d.get(), cell.ids));
    const auto measured = robot::read_ft(cell.d.get(), cell.ids);
    EXPECT_LT((measured.force - predicted.force).norm(), 0.02) << measured.force.transpose() << " vs " << predicted.force.transpose();
    EXPECT_LT((measured.torque - predicted.torque).norm(), 0.002);
    EXPECT_NEAR(measured.force.norm(), truth.weight, 0.02);
  }
}

TEST(FtSensor, CalibrationRecoversASyntheticLoad) {
  robot::DeadLoad load{17.5, {0.004, -0.006, 0.071}};
  std::vector<robot::FtReading> readings;
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0)}) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(M_PI / 2, axis).toRotationMatrix();
    readings.push_back(robot::predict_gravity(load, R));
  }
  const auto est = robot::calibrate_dead_load(readings);
  EXPECT_NEAR(est.weight, load.weight, 1e-12);
  EXPECT_LT((est.com - load.com).norm(), 1e-12);
}

TEST(FtSensor, OverloadNamesTheAxis) {
  robot::FtReading r;
  EXPECT_FALSE(robot::ft_overload(r));
  r.torque.z() = 14.9;
  EXPECT_FALSE(robot::ft_overload(r));
  r.torque.z() = 15.1;
  EXPECT_EQ(robot::ft_overload(r).value(), "Tz");
  r.torque.z() = 0;
  r.force.y() = -300.5;
  EXPECT_EQ(robot::ft_overload(r).value(), "Fy");
}

TEST(FtSensor, NoiseIsSeededAndOfTheStatedSize) {
  Cell cell;
  robot::set_configuration(cell.m(), cell.d.get(), cell.ids, robot::kHome);
  mj_forward(cell.m(), cell.d.get());
  Rng a(3, "ft"), b(3, "ft");
  const auto clean = robot::read_ft(cell.d.get(), cell.ids);
  double sum_sq = 0;
  for (int k = 0; k < 4000; ++k) {
    const auto ra = robot::read_ft(cell.d.get(), cell.ids, &a);
    const auto rb = robot::read_ft(cell.d.get(), cell.ids, &b);
    EXPECT_EQ(ra.force, rb.force);
    sum_sq += (ra.force.x() - clean.force.x()) * (ra.force.x() - clean.force.x());
  }
  EXPECT_NEAR(std::sqrt(sum_sq / 4000), robot::FtNoise{}.force_std, 0.01);
}

TEST(Trajectory, RespectsTheAccelerationLimit) {
  const std::vector<robot::Joints> pts = {robot::kHome, {0.2, 0.1, 1.5, 0.1, 1.2, 0.1}};
  const robot::TrajectoryLimits limits{1.0, 5.0};
  const auto traj = robot::make_trajectory(pts, 0.0, limits);
  double peak = 0;
  for (double t = traj.start(); t <= traj.end(); t += 1e-4) {
    const auto s = traj.sample(t);
    for (int i = 0; i < 6; ++i) peak = std::max(peak, std::abs(s.qdd[i]));
  }
  EXPECT_LE(peak, limits.max_acceleration * (1 + 1e-6));
  EXPECT_GT(peak, 0.99 * limits.max_acceleration);
}

TEST(Trajectory, RespectsNominalSpeedsAndReachesEveryWaypoint) {
  const std::vector<robot::Joints> pts = {robot::kHome, {1.0, 0.3, 1.2, -1.0, 0.5, 2.0}, robot::kHome};
  // An acceleration limit high enough that the speed limit decides.
  const auto traj = robot::make_trajectory(pts, 0.5, {1.0, 1000.0});
  double peak = 0;
  for (double t = traj.start(); t <= traj.end(); t += 1e-3) {
    const auto s = traj.sample(t);
    for (int i = 0; i < 6; ++i) peak = std::max(peak, std::abs(s.qd[i]) / robot::kNominalSpeed[i]);
  }
  EXPECT_LE(peak, 1.0 + 1e-9);
  EXPECT_GT(peak, 0.95);  // the limiting joint runs at its nominal speed
  for (std::size_t k = 0; k < pts.size(); ++k) {
    const auto s = traj.sample(traj.times[k]);
    for (int i = 0; i < 6; ++i) {
      EXPECT_NEAR(s.q[i], pts[k][i], 1e-12);
      EXPECT_NEAR(s.qd[i], 0.0, 1e-12);
    }
  }
}

// Closing on a box: the drive squeezes with the grip-force limit (Schunk's sum
// over both jaws), so each jaw presses with half of it.
TEST(Gripper, ClosingOnAnObjectSqueezesWithTheForceLimit) {
  for (double limit : {200.0, 80.0}) {
    sim::WorkcellSpec spec;
    spec.scene.floor = "hard";
    spec.scene.storage_box = false;
    auto box = sim::make_instance(*sim::find_object_type("box"), "held");
    box.size["length"] = 0.04;   // along the closing direction (world X at home)
    box.size["width"] = 0.05;
    box.size["height"] = 0.06;
    box.fixed = true;
    // Centred on the TCP at home, computed from a first build of the cell.
    {
      Cell probe;
      robot::set_configuration(probe.m(), probe.d.get(), probe.ids, robot::kHome);
      const double* tcp = probe.d->site_xpos + 3 * probe.ids.tcp_site;
      box.pose.pos = {tcp[0], tcp[1], tcp[2] - 0.03};
    }
    spec.scene.objects.push_back(box);
    auto wc = sim::make_workcell(spec, 0);
    const mjModel* m = wc.model.get();
    auto d = sim::make_data(m);
    const auto ids = robot::find_rx60(m);
    robot::set_configuration(m, d.get(), ids, robot::kHome);
    robot::GripperDrive gripper;
    gripper.force_limit = limit;
    gripper.command(0.0);
    const robot::JointSample hold{robot::kHome, {}, {}};
    for (int k = 0; k < 1500; ++k) {
      robot::apply_arm_control(m, d.get(), ids, hold);
      gripper.apply(m, d.get(), ids, m->opt.timestep);
      mj_step(m, d.get());
    }
    // Fingers stop at the box faces: 40 mm apart.
    EXPECT_NEAR(robot::finger_distance(d.get(), ids), 0.04, 0.002);
    const int finger = sim::require_id(m, mjOBJ_GEOM, "pg70_finger_pos");
    double normal = 0;
    for (int c = 0; c < d->ncon; ++c) {
      if (d->contact[c].geom[0] != finger && d->contact[c].geom[1] != finger) continue;
      mjtNum f[6];
      mj_contactForce(m, d.get(), c, f);
      normal += f[0];
    }
    EXPECT_NEAR(normal, limit / 2, 0.05 * limit) << "grip force limit " << limit;
  }
}
