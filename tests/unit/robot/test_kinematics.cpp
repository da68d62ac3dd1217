// RX60 kinematics (issue 3): the forward kinematics against the MuJoCo sites
// of the compiled workcell, the closed-form IK by round trips and against a
// numeric solver started from many seeds, its singular and unreachable
// poses, and the choice of a configuration.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <set>

#include "core/rng.hpp"
#include "robot/kinematics.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

using namespace oac;
using robot::Joints;

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Cell {
  sim::Workcell wc;
  sim::DataPtr d;
  robot::Rx60Ids ids;
  int flange_site, tcp_site;
  Cell() : wc(sim::make_workcell(sim::WorkcellSpec{}, 0)), d(sim::make_data(wc.model.get())), ids(robot::find_rx60(m())) {
    flange_site = sim::require_id(m(), mjOBJ_SITE, "rx60_flange");
    tcp_site = sim::require_id(m(), mjOBJ_SITE, "tcp");
  }
  const mjModel* m() const { return wc.model.get(); }
  Eigen::Isometry3d site_pose(int site) const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 3; ++i) {
      T.translation()[i] = d->site_xpos[3 * site + i];
      for (int j = 0; j < 3; ++j) T.linear()(i, j) = d->site_xmat[9 * site + 3 * i + j];  // row-major
    }
    return T;
  }
  Eigen::Vector3d body_pos(const char* name) const {
    const int b = sim::require_id(m(), mjOBJ_BODY, name);
    return {d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]};
  }
  Eigen::Matrix3d body_rot(const char* name) const {
    const int b = sim::require_id(m(), mjOBJ_BODY, name);
    Eigen::Matrix3d R;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) R(i, j) = d->xmat[9 * b + 3 * i + j];
    return R;
  }
};

Joints random_joints(Rng& rng) {
  Joints q;
  for (std::size_t i = 0; i < 6; ++i) q[i] = rng.uniform(robot::kJointMin[i], robot::kJointMax[i]);
  return q;
}

double position_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}

// Angle of the rotation between two frames, accurate for small angles.
double rotation_error(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  const Eigen::Matrix3d E = a.linear().transpose() * b.linear();
  const Eigen::Vector3d skew(E(2, 1) - E(1, 2), E(0, 2) - E(2, 0), E(1, 0) - E(0, 1));
  return std::atan2(0.5 * skew.norm(), 0.5 * (E.trace() - 1));
}

// Largest joint difference with every angle compared modulo 2 pi (so q4 and
// q6 match their turned equivalents).
double wrapped_distance(const Joints& a, const Joints& b) {
  double worst = 0;
  for (std::size_t i = 0; i < 6; ++i) worst = std::max(worst, std::abs(robot::wrap_angle(a[i] - b[i])));
  return worst;
}

bool contains(const std::vector<Joints>& set, const Joints& q, double tolerance) {
  for (const auto& s : set)
    if (wrapped_distance(s, q) < tolerance) return true;
  return false;
}

bool finite(const Joints& q) {
  for (double v : q)
    if (!std::isfinite(v)) return false;
  return true;
}

void expect_reaches(const std::vector<Joints>& solutions, const Eigen::Isometry3d& flange_pose, const char* what) {
  for (const auto& q : solutions) {
    ASSERT_TRUE(finite(q)) << what;
    EXPECT_TRUE(robot::within_limits(q)) << what;
    const Eigen::Isometry3d T = robot::fk_flange(q);
    EXPECT_LT(position_error(T, flange_pose), 1e-9) << what;
    EXPECT_LT(rotation_error(T, flange_pose), 1e-9) << what;
  }
}

}  // namespace

// The default tool is the compiled model's offset between the flange and TCP sites.
TEST(Kinematics, DefaultToolIsTheMjcfSiteOffset) {
  Cell cell;
  Rng rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    robot::set_configuration(cell.m(), cell.d.get(), cell.ids, random_joints(rng));
    const Eigen::Isometry3d offset = cell.site_pose(cell.flange_site).inverse() * cell.site_pose(cell.tcp_site);
    EXPECT_LT((offset.translation() - robot::default_tool().translation()).norm(), 1e-12);
    EXPECT_LT((offset.linear() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  }
  EXPECT_DOUBLE_EQ(robot::default_tool().translation().z(), 0.205);
}

TEST(Kinematics, ForwardKinematicsMatchesTheMujocoSites) {
  Cell cell;
  Rng rng(2);
  double worst_position = 0, worst_rotation = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const Joints q = random_joints(rng);
    robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q);
    for (const auto& [site, pose] : {std::pair{cell.flange_site, robot::fk_flange(q)}, std::pair{cell.tcp_site, robot::fk_tcp(q)}}) {
      const Eigen::Isometry3d mj = cell.site_pose(site);
      worst_position = std::max(worst_position, position_error(mj, pose));
      // Element-wise on the rotation matrices, the strictest reading of "1e-9 in rotation".
      worst_rotation = std::max(worst_rotation, (mj.linear() - pose.linear()).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst_position, 1e-9);
  EXPECT_LT(worst_rotation, 1e-9);
}

// The Jacobian is the derivative of the FK (the numeric solver relies on it).
TEST(Kinematics, JacobianIsTheDerivativeOfTheForwardKinematics) {
  Rng rng(3);
  for (int trial = 0; trial < 50; ++trial) {
    const Joints q = random_joints(rng);
    const auto J = robot::jacobian_flange(q);
    for (std::size_t i = 0; i < 6; ++i) {
      const double h = 1e-6;
      Joints qp = q, qm = q;
      qp[i] += h;
      qm[i] -= h;
      const Eigen::Isometry3d Tp = robot::fk_flange(qp), Tm = robot::fk_flange(qm);
      const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
      const Eigen::AngleAxisd turn(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d w = turn.angle() * turn.axis() / (2 * h);
      const auto col = static_cast<Eigen::Index>(i);
      EXPECT_LT((J.block<3, 1>(0, col) - v).norm(), 1e-7);
      EXPECT_LT((J.block<3, 1>(3, col) - w).norm(), 1e-7);
    }
  }
}

// 10,000 random configurations inside the limits: every solution of their
// TCP pose reaches it, the labels are those of the solution, every branch at
// most once, and the configuration we started from is among them.
TEST(Kinematics, InverseRoundTripOnRandomReachablePoses) {
  Rng rng(4);
  const Eigen::Isometry3d tool = robot::default_tool();
  std::size_t total_solutions = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    const Joints q = random_joints(rng);
    const Eigen::Isometry3d pose = robot::fk_tcp(q, tool);
    const auto solutions = robot::ik_tcp(pose, tool);
    ASSERT_FALSE(solutions.empty()) << "trial " << trial;
    ASSERT_LE(solutions.size(), 8u);
    total_solutions += solutions.size();
    double worst_p = 0, worst_r = 0;
    for (const auto& s : solutions) {
      ASSERT_TRUE(finite(s));
      ASSERT_TRUE(robot::within_limits(s));
      for (std::size_t i = 0; i < 6; ++i) ASSERT_LE(std::abs(s[i]), kPi) << "canonical range";
      const Eigen::Isometry3d reached = robot::fk_tcp(s, tool);
      worst_p = std::max(worst_p, position_error(reached, pose));
      worst_r = std::max(worst_r, rotation_error(reached, pose));
    }
    ASSERT_LT(worst_p, 1e-9) << "trial " << trial;
    ASSERT_LT(worst_r, 1e-9) << "trial " << trial;
    // The start, with q4 and q6 compared modulo 2 pi (tolerance for the
    // conditioning near singular configurations).
    ASSERT_TRUE(contains(solutions, q, 1e-6)) << "trial " << trial;

    const auto labelled = robot::ik_tcp_symmetric_labelled(pose, tool);
    std::set<std::tuple<int, int, int, bool>> seen;
    for (const auto& s : labelled) {
      EXPECT_EQ(robot::branch_of(s.q), s.branch);
      EXPECT_TRUE(seen.insert({static_cast<int>(s.branch.shoulder), static_cast<int>(s.branch.elbow),
                               static_cast<int>(s.branch.wrist), s.turned})
                      .second)
          << "a branch twice";
    }
  }
  // Poses inside the limits usually have several solutions, not just the start.
  EXPECT_GT(static_cast<double>(total_solutions) / 10000, 2.0);
}

// No solution inside the limits is missed: Levenberg-Marquardt from 200
// random seeds per pose finds nothing the closed form did not, and finds most
// of what it did (so that this check has teeth).
TEST(Kinematics, NumericSolverFindsNoOtherSolution) {
  Rng rng(5);
  int numeric_inside = 0, analytic_total = 0, analytic_found = 0;
  for (int pose_index = 0; pose_index < 50; ++pose_index) {
    const Joints q = random_joints(rng);
    const Eigen::Isometry3d pose = robot::fk_flange(q);
    const auto analytic = robot::ik_flange(pose);
    std::vector<Joints> numeric;
    for (int s = 0; s < 200; ++s) {
      Joints seed;
      for (auto& v : seed) v = rng.uniform(-kPi, kPi);
      const auto solution = robot::ik_numeric(pose, seed);
      if (!solution || !robot::within_limits(*solution)) continue;
      ++numeric_inside;
      EXPECT_TRUE(contains(analytic, *solution, 1e-6)) << "pose " << pose_index << ": numeric solution missed";
      numeric.push_back(*solution);
    }
    analytic_total += static_cast<int>(analytic.size());
    for (const auto& a : analytic) analytic_found += contains(numeric, a, 1e-6) ? 1 : 0;
  }
  std::printf("numeric solutions inside the limits: %d; analytic solutions found by them: %d of %d\n", numeric_inside,
              analytic_found, analytic_total);
  EXPECT_GT(numeric_inside, 1000);
  EXPECT_GE(analytic_found, 0.9 * analytic_total) << analytic_found << " of " << analytic_total;
}

TEST(Kinematics, SymmetricSolutionsReachTheTurnedPoseToo) {
  Rng rng(6);
  const Eigen::Isometry3d tool = robot::default_tool();
  for (int trial = 0; trial < 500; ++trial) {
    const Eigen::Isometry3d pose = robot::fk_tcp(random_joints(rng), tool);
    const Eigen::Isometry3d turned = pose * Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitZ());
    const auto direct = robot::ik_tcp(pose, tool);
    const auto both = robot::ik_tcp_symmetric(pose, tool);
    const auto labelled = robot::ik_tcp_symmetric_labelled(pose, tool);
    ASSERT_LE(both.size(), 16u);
    ASSERT_EQ(both.size(), labelled.size());
    ASSERT_GE(both.size(), direct.size());
    for (std::size_t k = 0; k < both.size(); ++k) {
      EXPECT_EQ(wrapped_distance(both[k], labelled[k].q), 0.0);
      EXPECT_EQ(labelled[k].turned, k >= direct.size());
      const Eigen::Isometry3d target = labelled[k].turned ? turned : pose;
      const Eigen::Isometry3d reached = robot::fk_tcp(both[k], tool);
      EXPECT_LT(position_error(reached, target), 1e-9);
      EXPECT_LT(rotation_error(reached, target), 1e-9);
    }
  }
}

// q5 = 0: only q4 + q6 is fixed; q4 takes the value asked for.
TEST(Kinematics, WristSingularityKeepsTheGivenQ4) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    Joints q = random_joints(rng);
    q[4] = 0;
    const Eigen::Isometry3d pose = robot::fk_flange(q);
    for (const double keep_q4 : {0.0, 0.7, -4.0}) {
      const auto solutions = robot::ik_flange(pose, keep_q4);
      ASSERT_FALSE(solutions.empty());
      expect_reaches(solutions, pose, "q5 = 0");
      bool found = false;
      for (const auto& s : solutions) {
        if (std::abs(s[4]) > 1e-9) continue;
        EXPECT_EQ(s[3], keep_q4);
        Joints expected = q;
        expected[3] = keep_q4;
        expected[5] = q[5] + q[3] - keep_q4;  // the sum is what the pose fixes
        found = found || wrapped_distance(s, expected) < 1e-9;
      }
      EXPECT_TRUE(found) << "trial " << trial;
    }
  }
}

// The wrist centre can never be on the J1 axis: the arm's plane is 49 mm off
// it. The singular set is the wrist centre in the plane of the J1 and J2 axes
// (X = 0), where front and back shoulders meet.
TEST(Kinematics, ShoulderSingularityGivesFiniteSolutions) {
  Rng rng(8);
  int tested = 0;
  while (tested < 200) {
    Joints q = random_joints(rng);
    const double th3 = q[2] - kPi / 2;
    const double x2 = 0.290 - 0.310 * std::sin(th3), y2 = 0.310 * std::cos(th3);
    // Turn J2 so that the J2 -> wrist centre line is vertical (up or down).
    const double th2 = (rng.uniform() < 0.5 ? 1 : -1) * kPi / 2 - std::atan2(y2, x2);
    q[1] = robot::wrap_angle(th2 + kPi / 2);
    if (!robot::within_limits(q)) continue;
    ++tested;
    const Eigen::Isometry3d pose = robot::fk_flange(q);
    const auto solutions = robot::ik_flange(pose);
    ASSERT_FALSE(solutions.empty());
    expect_reaches(solutions, pose, "X = 0");
    EXPECT_TRUE(contains(solutions, q, 1e-6));
  }
  // Wrist centre on the J1 axis: out of reach, and no NaN on the way.
  for (const double z : {0.341, 0.6, 0.9, 0.1}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0, 0, z + robot::kJ5ToFlange);
    EXPECT_TRUE(robot::ik_flange(pose).empty()) << z;
  }
}

TEST(Kinematics, StretchedArmAndStraightUpGiveFiniteSolutions) {
  Rng rng(9);
  for (int trial = 0; trial < 200; ++trial) {
    Joints q = random_joints(rng);
    q[2] = 0;  // forearm in line with the upper arm
    const Eigen::Isometry3d pose = robot::fk_flange(q);
    const auto solutions = robot::ik_flange(pose);
    ASSERT_FALSE(solutions.empty());
    expect_reaches(solutions, pose, "stretched");
    EXPECT_TRUE(contains(solutions, q, 1e-6));
  }
  // Straight up (q = 0) is singular three times over: stretched, X = 0 and q5 = 0.
  const Joints zero{};
  const Eigen::Isometry3d up = robot::fk_flange(zero);
  const auto solutions = robot::ik_flange(up);
  ASSERT_FALSE(solutions.empty());
  expect_reaches(solutions, up, "straight up");
  EXPECT_TRUE(contains(solutions, zero, 1e-6));
}

TEST(Kinematics, UnreachablePosesGiveNoSolution) {
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(1.5, 0.2, 0.3);
  EXPECT_TRUE(robot::ik_flange(far).empty());
  EXPECT_TRUE(robot::ik_tcp_symmetric(far).empty());
  // Just beyond the stretched arm: wrist centre 0.600 m + 1 um from J2, in the arm's plane.
  Joints stretched{0.3, 0.8, 0, 0.2, 0.5, 0.1};
  Eigen::Isometry3d edge = robot::fk_flange(stretched);
  const Eigen::Vector3d shoulder(-std::sin(0.3) * 0.049, std::cos(0.3) * 0.049, 0.341);
  const Eigen::Vector3d wrist = edge.translation() - robot::kJ5ToFlange * edge.linear().col(2);
  EXPECT_NEAR((wrist - shoulder).norm(), 0.600, 1e-12);
  EXPECT_FALSE(robot::ik_flange(edge).empty());
  edge.translation() += 1e-6 * (wrist - shoulder).normalized();
  EXPECT_TRUE(robot::ik_flange(edge).empty());
  // Non-finite input gives nothing rather than NaN joints.
  Eigen::Isometry3d nan_pose = Eigen::Isometry3d::Identity();
  nan_pose.translation().x() = std::nan("");
  for (const auto& q : robot::ik_flange(nan_pose)) EXPECT_TRUE(finite(q));
}

// Branches outside the limits are left out, never clamped in: turning a pose
// about the J1 axis by psi turns its front solutions' q1 by psi, so they
// exist exactly while |psi| <= 160 deg.
TEST(Kinematics, SolutionsOutsideTheLimitsAreLeftOut) {
  const Joints q{0, 0.3, 1.4, 0.2, 0.9, 0.1};
  ASSERT_EQ(robot::branch_of(q).shoulder, robot::Shoulder::front);
  const Eigen::Isometry3d pose = robot::fk_flange(q);
  for (int psi_deg = -180; psi_deg <= 180; psi_deg += 5) {
    const double psi = robot::deg(psi_deg);
    const Eigen::Isometry3d turned = Eigen::Isometry3d(Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ())) * pose;
    const auto solutions = robot::ik_flange(turned);
    expect_reaches(solutions, turned, "turned about J1");
    Joints moved = q;
    moved[0] = psi;
    EXPECT_EQ(contains(solutions, moved, 1e-9), std::abs(psi_deg) <= 160) << psi_deg;
    for (const auto& s : solutions) EXPECT_LE(std::abs(s[0]), robot::kJointMax[0]);
  }
}

TEST(Kinematics, TurnEquivalentsShiftQ4AndQ6Only) {
  const Joints q{0.1, 0.2, 0.3, 2.0, 0.5, -2.0};
  const auto variants = robot::turn_equivalents(q);
  ASSERT_EQ(variants.size(), 4u);  // q4 - 2pi and q6 + 2pi stay inside +-270 deg
  EXPECT_EQ(variants.front(), q);
  for (const auto& v : variants) {
    EXPECT_TRUE(robot::within_limits(v));
    EXPECT_LT(wrapped_distance(v, q), 1e-12);
    EXPECT_LT(position_error(robot::fk_flange(v), robot::fk_flange(q)), 1e-12);
  }
  EXPECT_EQ(robot::turn_equivalents(Joints{0, 0, 0, 0.5, 0, 0.5}).size(), 1u);
  EXPECT_EQ(robot::with_turn_equivalents({q, Joints{}}).size(), 5u);
}

// elbow_up is the geometric notion of thesis Fig. 5.9: the elbow above the
// line from the shoulder (J2 axis) to the wrist centre, looking at the arm's
// plane with the wrist centre in front. Checked on the MuJoCo bodies.
TEST(Kinematics, ElbowUpIsTheElbowAboveTheShoulderWristLine) {
  Cell cell;
  Rng rng(10);
  for (int trial = 0; trial < 500; ++trial) {
    const Joints q = random_joints(rng);
    robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q);
    const Eigen::Vector3d shoulder = cell.body_pos("rx60_link2"), elbow = cell.body_pos("rx60_link3"),
                          wrist = cell.body_pos("rx60_link5");
    const Eigen::Matrix3d R1 = cell.body_rot("rx60_link1");
    const Eigen::Vector3d facing = R1.col(0), left = R1.col(1);  // x1 forward, J2 axis to the left
    const double in_front = (wrist - shoulder).dot(facing);
    // Seen from the arm's right-hand side (looking along +left) with the
    // wrist in front, "above" is a clockwise turn from shoulder->wrist to
    // shoulder->elbow, i.e. a negative component along `left`.
    const double turn = (wrist - shoulder).cross(elbow - shoulder).dot(left);
    if (std::abs(in_front) < 1e-6 || std::abs(turn) < 1e-6) continue;
    EXPECT_EQ(robot::elbow_up(q), (in_front > 0 ? -turn : turn) > 0) << "trial " << trial;
    EXPECT_EQ(robot::branch_of(q).shoulder, in_front > 0 ? robot::Shoulder::front : robot::Shoulder::back);
    if (in_front > 0) {
      EXPECT_EQ(robot::elbow_up(q), q[2] > 0) << "front shoulder: elbow up is q3 > 0";
    }
  }
  // Home (thesis Fig. 5.8) is elbow up, shoulder front.
  EXPECT_TRUE(robot::elbow_up(robot::kHome));
  EXPECT_EQ(robot::branch_of(robot::kHome).shoulder, robot::Shoulder::front);
  // Bending the forearm back from home brings the wrist centre behind the
  // shoulder: that is a back shoulder, and the elbow is still the highest point.
  Joints bent_back = robot::kHome;
  bent_back[2] = -bent_back[2];
  EXPECT_EQ(robot::branch_of(bent_back).shoulder, robot::Shoulder::back);
  EXPECT_TRUE(robot::elbow_up(bent_back));
}

TEST(Kinematics, ChooseClosestUsesTheSpeedWeightedDistance) {
  EXPECT_FALSE(robot::choose_closest({}, robot::kHome).has_value());
  // 0.1 rad on J6 (700 deg/s) is a shorter move than 0.1 rad on J1 (287 deg/s).
  Joints j1 = robot::kHome, j6 = robot::kHome;
  j1[0] += 0.1;
  j6[5] += 0.1;
  EXPECT_EQ(robot::choose_closest({j1, j6}, robot::kHome).value(), j6);
  EXPECT_EQ(robot::choose_closest({j6, j1}, robot::kHome).value(), j6);
  EXPECT_NEAR(robot::joint_distance(j1, robot::kHome), 0.1 / robot::kNominalSpeed[0], 1e-15);
  // On a tie the elbow-up one wins, whatever the order.
  const Joints reference{0, 0.5, 0, 0, 0.5, 0};
  const Joints up{0, 0.5, 0.2, 0, 0.5, 0}, down{0, 0.5, -0.2, 0, 0.5, 0};
  ASSERT_TRUE(robot::elbow_up(up));
  ASSERT_FALSE(robot::elbow_up(down));
  EXPECT_EQ(robot::choose_closest({down, up}, reference).value(), up);
  EXPECT_EQ(robot::choose_closest({up, down}, reference).value(), up);
}

// Thesis §5.2 / Fig. 5.9: for a grasp on the floor in front of the robot, the
// configuration closest to home among the 16 is elbow up, front shoulder,
// and it is the pose's own (the one with the gripper not turned) or the
// turned one, whichever keeps J6 nearer.
TEST(Kinematics, ClosestToHomeOfAFloorGraspIsElbowUp) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
    // Gripper pointing down, turned about the vertical at random.
    grasp.linear() = (Eigen::AngleAxisd(rng.uniform(-kPi, kPi), Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
    grasp.translation() = Eigen::Vector3d(rng.uniform(0.3, 0.45), rng.uniform(-0.25, 0.25), rng.uniform(-0.2, 0.0));
    const auto solutions = robot::ik_tcp_symmetric(grasp);
    ASSERT_GE(solutions.size(), 4u);
    const auto best = robot::choose_closest(solutions, robot::kHome);
    ASSERT_TRUE(best.has_value());
    EXPECT_TRUE(robot::elbow_up(*best));
    EXPECT_EQ(robot::branch_of(*best).shoulder, robot::Shoulder::front);
    EXPECT_LE(std::abs(robot::wrap_angle((*best)[5] - robot::kHome[5])), kPi / 2 + 1e-9);
  }
}
