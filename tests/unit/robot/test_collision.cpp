// Collision checking (issue 3, thesis [F] §5.2, Fig. 5.7): the checker's robot
// against MuJoCo's (poses and contacts), the floor and its 1 cm lowering, the
// oracle and perceived object knowledge, self-collision, thread safety.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <set>
#include <string>
#include <thread>

#include "core/rng.hpp"
#include "robot/collision.hpp"
#include "robot/kinematics.hpp"
#include "robot/rx60.hpp"
#include "sim/world.hpp"

using namespace oac;
using robot::CollisionKind;
using robot::CollisionWorld;
using robot::Joints;

namespace {

constexpr double kFloorZ = sim::CellLayout::floor_z;
constexpr double kFingerBelowTcp = 0.018;  // pg70.xml: the TCP lies 18 mm inside the 60 mm fingers
constexpr double kOpen = robot::PG70::max_opening;

struct Cell {
  sim::Workcell wc;
  sim::DataPtr d;
  robot::Rx60Ids ids;
  explicit Cell(std::vector<sim::ObjectInstance> objects = {}) {
    sim::WorkcellSpec spec;
    spec.scene.floor = "hard";
    spec.scene.objects = std::move(objects);
    wc = sim::make_workcell(spec, 0);
    d = sim::make_data(wc.model.get());
    ids = robot::find_rx60(wc.model.get());
    mj_forward(m(), d.get());
  }
  const mjModel* m() const { return wc.model.get(); }
};

Joints random_joints(Rng& rng) {
  Joints q;
  for (std::size_t i = 0; i < 6; ++i) q[i] = rng.uniform(robot::kJointMin[i], robot::kJointMax[i]);
  return q;
}

// TCP pointing straight down (Z_TCP = -Z), X_TCP along the world X.
Eigen::Isometry3d tcp_down(double x, double y, double z) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.translation() = Eigen::Vector3d(x, y, z);
  return T;
}

Joints ik_near_home(const Eigen::Isometry3d& tcp) {
  const auto q = robot::choose_closest(robot::ik_tcp(tcp), robot::kHome);
  if (!q) throw std::runtime_error("test pose unreachable");
  return *q;
}

bool is_robot_body(const mjModel* m, int b) {
  const int base = sim::require_id(m, mjOBJ_BODY, "rx60_base");
  for (; b > 0; b = m->body_parentid[b])
    if (b == base) return true;
  return false;
}

bool is_moving_robot_body(const mjModel* m, int b) {
  return is_robot_body(m, b) && b != sim::require_id(m, mjOBJ_BODY, "rx60_base");
}

std::string name_of(const mjModel* m, int g) { return mj_id2name(m, mjOBJ_GEOM, g); }

bool starts_with(const std::string& s, const char* prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace

TEST(Collision, GeomPosesAreMujocosKinematics) {
  Cell cell;
  const CollisionWorld world(cell.m());
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Joints q = random_joints(rng);
    const double opening = rng.uniform(0, kOpen);
    robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q, opening / 2);
    for (const auto& g : world.robot_geom_poses(q, opening)) {
      const int id = sim::require_id(cell.m(), mjOBJ_GEOM, g.name);
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(g.pose.translation()[i], cell.d->geom_xpos[3 * id + i], 1e-12) << g.name;
        for (int j = 0; j < 3; ++j) EXPECT_NEAR(g.pose.linear()(i, j), cell.d->geom_xmat[9 * id + 3 * i + j], 1e-12);
      }
    }
  }
}

TEST(Collision, RobotModelHasEveryPartAndNoAdjacentPairs) {
  Cell cell;
  const CollisionWorld world(cell.m());
  std::set<std::string> names;
  for (const auto& g : world.robot_geom_poses(robot::kHome, kOpen)) names.insert(g.name);
  for (const char* expected : {"rx60_link1_column", "rx60_link2_arm", "rx60_link3_forearm", "rx60_link4_sleeve",
                               "rx60_link5_hub", "rx60_link6_flange", "ftacl_arm_side", "ftacl_tool_side",
                               "pg70_housing", "pg70_finger_pos", "pg70_finger_neg"})
    EXPECT_TRUE(names.count(expected)) << expected;
  std::set<std::pair<std::string, std::string>> pairs;
  for (auto p : world.self_collision_pairs()) {
    if (p.first > p.second) std::swap(p.first, p.second);
    pairs.insert(p);
  }
  auto checked = [&](std::string a, std::string b) {
    if (a > b) std::swap(a, b);
    return pairs.count({a, b}) > 0;
  };
  // Welded together or joined by a joint: never checked.
  EXPECT_FALSE(checked("ftacl_tool_side", "pg70_housing"));
  EXPECT_FALSE(checked("ftacl_arm_side", "rx60_link6_flange"));
  EXPECT_FALSE(checked("pg70_finger_pos", "pg70_housing"));
  EXPECT_FALSE(checked("pg70_finger_pos", "pg70_finger_neg"));
  EXPECT_FALSE(checked("rx60_link2_arm", "rx60_link3_forearm"));
  EXPECT_FALSE(checked("rx60_link1_column", "rx60_base_housing"));
  // The gripper against the upper arm and forearm, the sensor against the forearm: checked.
  EXPECT_TRUE(checked("pg70_housing", "rx60_link2_arm"));
  EXPECT_TRUE(checked("pg70_finger_neg", "rx60_link3_forearm"));
  EXPECT_TRUE(checked("ftacl_arm_side", "rx60_link3_forearm"));
  EXPECT_TRUE(checked("pg70_housing", "rx60_base_housing"));
  std::printf("%zu robot geoms, %zu self-collision pairs\n", names.size(), pairs.size());
}

TEST(Collision, HomeIsFreeAtEveryOpening) {
  Cell cell;
  const CollisionWorld world(cell.m());
  const CollisionWorld oracle = world.with_oracle_objects(cell.d.get());
  for (double opening : {0.0, kOpen / 2, kOpen}) {
    EXPECT_FALSE(world.in_collision(robot::kHome, opening));
    EXPECT_FALSE(oracle.in_collision(robot::kHome, opening));
    EXPECT_TRUE(world.all_collisions(robot::kHome, opening).empty());
    EXPECT_GT(world.clearance(robot::kHome, opening), 0.1);
  }
  // MuJoCo sees no robot contact at home either.
  robot::set_configuration(cell.m(), cell.d.get(), cell.ids, robot::kHome);
  for (int c = 0; c < cell.d->ncon; ++c) {
    const auto& con = cell.d->contact[c];
    EXPECT_FALSE(is_moving_robot_body(cell.m(), cell.m()->geom_bodyid[con.geom[0]]) ||
                 is_moving_robot_body(cell.m(), cell.m()->geom_bodyid[con.geom[1]]))
        << name_of(cell.m(), con.geom[0]) << " / " << name_of(cell.m(), con.geom[1]);
  }
}

TEST(Collision, GripperPushedIntoTheFloorCollidesWithTheFloor) {
  Cell cell;
  const CollisionWorld world(cell.m());
  const Joints q = ik_near_home(tcp_down(0.4, 0.0, kFloorZ + kFingerBelowTcp - 0.05));
  const auto pair = world.first_collision(q, kOpen);
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->kind, CollisionKind::floor);
  EXPECT_TRUE(starts_with(pair->robot_geom, "pg70_")) << pair->robot_geom;
  EXPECT_EQ(world.clearance(q, kOpen), 0.0);
}

TEST(Collision, TheFloorIsLoweredByOneCentimetre) {
  Cell cell;
  const CollisionWorld lowered(cell.m());  // floor_lowering 0.01, the thesis's value
  const CollisionWorld true_floor(cell.m(), robot::CollisionOptions{.floor_lowering = 0.0});
  EXPECT_DOUBLE_EQ(lowered.floor_height(), kFloorZ - 0.01);
  EXPECT_DOUBLE_EQ(true_floor.floor_height(), kFloorZ);

  // Fingertips 5 mm below the true floor (the TCP 13 mm above it): inside the
  // centimetre the checker gives away, so allowed; the true floor refuses it.
  const Joints graze = ik_near_home(tcp_down(0.5, 0.1, kFloorZ + kFingerBelowTcp - 0.005));
  EXPECT_FALSE(lowered.in_collision(graze, kOpen));
  EXPECT_NEAR(lowered.clearance(graze, kOpen), 0.005, 1e-9);  // the fingertips are the lowest point
  const auto pair = true_floor.first_collision(graze, kOpen);
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->kind, CollisionKind::floor);
  EXPECT_TRUE(starts_with(pair->robot_geom, "pg70_finger")) << pair->robot_geom;

  // 15 mm below: beyond the lowering as well.
  const Joints deep = ik_near_home(tcp_down(0.5, 0.1, kFloorZ + kFingerBelowTcp - 0.015));
  EXPECT_TRUE(lowered.in_collision(deep, kOpen));
  // 5 mm above: free for both.
  const Joints above = ik_near_home(tcp_down(0.5, 0.1, kFloorZ + kFingerBelowTcp + 0.005));
  EXPECT_FALSE(true_floor.in_collision(above, kOpen));
  EXPECT_NEAR(true_floor.clearance(above, kOpen), 0.005, 1e-9);
}

TEST(Collision, TheStorageBoxIsPartOfTheCell) {
  Cell cell;
  const CollisionWorld world(cell.m());
  // Fingertips 8 mm into the top of the storage box's +Y wall (120 mm high, 6 mm thick).
  const double wall_y = sim::CellLayout::storage_box_center[1] + 0.12;
  const Joints q = ik_near_home(tcp_down(sim::CellLayout::storage_box_center[0], wall_y, kFloorZ + 0.12 + kFingerBelowTcp - 0.008));
  const auto pair = world.first_collision(q, kOpen);
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->kind, CollisionKind::cell);
  EXPECT_EQ(pair->other, "storage_box_wall_yp");
  robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q);
  bool mujoco_agrees = false;
  for (int c = 0; c < cell.d->ncon; ++c)
    mujoco_agrees |= name_of(cell.m(), cell.d->contact[c].geom[0]) == "storage_box_wall_yp" ||
                     name_of(cell.m(), cell.d->contact[c].geom[1]) == "storage_box_wall_yp";
  EXPECT_TRUE(mujoco_agrees);
  // 5 mm above the wall: free, and the wall is the nearest thing.
  const Joints above = ik_near_home(tcp_down(sim::CellLayout::storage_box_center[0], wall_y, kFloorZ + 0.12 + kFingerBelowTcp + 0.005));
  EXPECT_FALSE(world.in_collision(above, kOpen));
  EXPECT_NEAR(world.clearance(above, kOpen), 0.005, 1e-6);
}

TEST(Collision, OracleObjectAtTheTcpCollides) {
  auto box = sim::make_instance(*sim::find_object_type("box"), "target");  // 100 x 50 x 60 mm
  box.pose.pos = {0.5, -0.1, kFloorZ};
  Cell cell({box});
  const CollisionWorld world(cell.m());
  const CollisionWorld oracle = world.with_oracle_objects(cell.d.get());
  EXPECT_EQ(oracle.knowledge(), robot::ObjectKnowledge::oracle);
  EXPECT_EQ(oracle.known_object_geoms(), 1u);
  // TCP at the centre of the box, jaws closed: the fingers are inside it.
  const Joints q = ik_near_home(tcp_down(0.5, -0.1, kFloorZ + 0.03));
  EXPECT_FALSE(world.in_collision(q, 0.0));  // no knowledge: only the floor, 12 mm below the fingertips
  const auto pair = oracle.first_collision(q, 0.0);
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->kind, CollisionKind::object);
  EXPECT_EQ(pair->other, "obj_target_body");
  EXPECT_TRUE(starts_with(pair->robot_geom, "pg70_finger")) << pair->robot_geom;
  // A held object is left out on request.
  const int body = sim::require_id(cell.m(), mjOBJ_BODY, "obj_target");
  EXPECT_FALSE(world.with_oracle_objects(cell.d.get(), {body}).in_collision(q, 0.0));
  // 10 cm above the box: free, and the clearance is the gap to its top face
  // (fingertips 18 mm below the TCP).
  const Joints above = ik_near_home(tcp_down(0.5, -0.1, kFloorZ + 0.06 + 0.1));
  EXPECT_FALSE(oracle.in_collision(above, 0.0));
  EXPECT_NEAR(oracle.clearance(above, 0.0), 0.1 - kFingerBelowTcp, 1e-6);
}

TEST(Collision, PerceivedPrimitivesAreSmallCubes) {
  Cell cell;
  const CollisionWorld world(cell.m());
  const Eigen::Vector3d tcp(0.45, 0.05, kFloorZ + 0.08);
  const Joints q = ik_near_home(tcp_down(tcp.x(), tcp.y(), tcp.z()));
  const CollisionWorld seen = world.with_perceived_points({Eigen::Vector3d(0.3, 0.4, kFloorZ + 0.01), tcp});
  EXPECT_EQ(seen.knowledge(), robot::ObjectKnowledge::perceived);
  EXPECT_EQ(seen.known_object_geoms(), 2u);
  // Between the open fingers a 10 mm cube at the TCP is free; closed jaws hit it.
  EXPECT_FALSE(seen.in_collision(q, kOpen));
  const auto pair = seen.first_collision(q, 0.0);
  ASSERT_TRUE(pair);
  EXPECT_EQ(pair->kind, CollisionKind::perceived_point);
  EXPECT_EQ(pair->other, "perceived_point_1");
  // Open jaws: a point on a finger (X_TCP = world X, the positive finger at
  // +X) collides, one 5 mm beyond the finger's outer face does not.
  const double finger_centre = kOpen / 2 + 0.010;
  EXPECT_TRUE(world.with_perceived_points({tcp + Eigen::Vector3d(finger_centre, 0, 0)}).in_collision(q, kOpen));
  EXPECT_FALSE(world.with_perceived_points({tcp + Eigen::Vector3d(kOpen / 2 + 0.020 + 0.005 + 0.005, 0, 0)})
                   .in_collision(q, kOpen));
  // A bigger cube reaches it.
  const CollisionWorld big(cell.m(), robot::CollisionOptions{.perceived_cube_edge = 0.03});
  EXPECT_TRUE(big.with_perceived_points({tcp + Eigen::Vector3d(kOpen / 2 + 0.020 + 0.010, 0, 0)}).in_collision(q, kOpen));
}

TEST(Collision, FindsTheGripperHittingTheArm) {
  Cell cell;
  const CollisionWorld world(cell.m());
  Rng rng(2024);
  int found = 0, trial = 0;
  for (; trial < 20000 && found < 3; ++trial) {
    const Joints q = random_joints(rng);
    for (const auto& pair : world.all_collisions(q, kOpen)) {
      if (pair.kind != CollisionKind::self) continue;
      const bool tool = starts_with(pair.robot_geom, "pg70") || starts_with(pair.other, "pg70");
      const bool arm = starts_with(pair.robot_geom, "rx60_link2") || starts_with(pair.other, "rx60_link2") ||
                       starts_with(pair.robot_geom, "rx60_link3") || starts_with(pair.other, "rx60_link3");
      if (!tool || !arm) continue;
      // MuJoCo finds the same two geoms in contact.
      robot::set_configuration(cell.m(), cell.d.get(), cell.ids, q);
      bool mujoco_agrees = false;
      for (int c = 0; c < cell.d->ncon; ++c) {
        const auto a = name_of(cell.m(), cell.d->contact[c].geom[0]), b = name_of(cell.m(), cell.d->contact[c].geom[1]);
        if ((a == pair.robot_geom && b == pair.other) || (b == pair.robot_geom && a == pair.other)) mujoco_agrees = true;
      }
      EXPECT_TRUE(mujoco_agrees) << pair.robot_geom << " / " << pair.other;
      ++found;
      break;
    }
  }
  EXPECT_EQ(found, 3);
  std::printf("three gripper-arm collisions within %d random configurations\n", trial);
}

// The checker's verdict against MuJoCo's contacts on random configurations:
// self-collision (robot-robot contacts) and the true floor and cell
// (robot-world contacts, floor not lowered). FCL and MuJoCo handle cylinders
// differently (GJK/EPA against MPR), so grazing contacts may differ.
TEST(Collision, AgreesWithMujocoOnRandomConfigurations) {
  Cell cell;
  const CollisionWorld world(cell.m(), robot::CollisionOptions{.floor_lowering = 0.0});
  const mjModel* m = cell.m();
  Rng rng(99);
  const int n = 1000;
  int self_agree = 0, env_agree = 0, self_hits = 0, env_hits = 0;
  for (int trial = 0; trial < n; ++trial) {
    const Joints q = random_joints(rng);
    const double opening = rng.uniform(0, kOpen);
    robot::set_configuration(m, cell.d.get(), cell.ids, q, opening / 2);
    bool mj_self = false, mj_env = false;
    for (int c = 0; c < cell.d->ncon; ++c) {
      const int b1 = m->geom_bodyid[cell.d->contact[c].geom[0]], b2 = m->geom_bodyid[cell.d->contact[c].geom[1]];
      const bool r1 = is_robot_body(m, b1), r2 = is_robot_body(m, b2);
      if (r1 && r2) mj_self = true;
      else if (is_moving_robot_body(m, b1) || is_moving_robot_body(m, b2)) mj_env = true;
    }
    bool fcl_self = false, fcl_env = false;
    for (const auto& p : world.all_collisions(q, opening)) (p.kind == CollisionKind::self ? fcl_self : fcl_env) = true;
    self_hits += fcl_self;
    env_hits += fcl_env;
    self_agree += fcl_self == mj_self;
    env_agree += fcl_env == mj_env;
    if (fcl_self != mj_self || fcl_env != mj_env) {
      std::printf("disagreement at q = [%.4f %.4f %.4f %.4f %.4f %.4f]: self FCL %d MuJoCo %d, world FCL %d MuJoCo %d\n",
                  q[0], q[1], q[2], q[3], q[4], q[5], fcl_self, mj_self, fcl_env, mj_env);
      for (const auto& p : world.all_collisions(q, opening))
        std::printf("  FCL %s: %s / %s\n", robot::to_string(p.kind), p.robot_geom.c_str(), p.other.c_str());
      for (int c = 0; c < cell.d->ncon; ++c)
        std::printf("  MuJoCo: %s / %s dist %.2e\n", name_of(m, cell.d->contact[c].geom[0]).c_str(),
                    name_of(m, cell.d->contact[c].geom[1]).c_str(), cell.d->contact[c].dist);
    }
  }
  std::printf("self-collision: %d of %d configurations, agreement %.1f %%; floor/cell: %d, agreement %.1f %%\n",
              self_hits, n, 100.0 * self_agree / n, env_hits, 100.0 * env_agree / n);
  EXPECT_GT(self_hits, n / 20);  // the sample exercises both verdicts
  EXPECT_GT(env_hits, n / 20);
  EXPECT_GT(self_agree, 0.99 * n);
  EXPECT_GT(env_agree, 0.99 * n);
}

// Where a straight joint-space segment from a free configuration into a
// colliding one changes verdict, found by bisection with each checker: the
// two boundaries differ by how the primitives differ (e.g. FCL's GJK/EPA
// cylinders against MuJoCo's), in practice by micro-radians.
TEST(Collision, BoundaryAgreesWithMujoco) {
  Cell cell;
  const CollisionWorld world(cell.m(), robot::CollisionOptions{.floor_lowering = 0.0});
  const mjModel* m = cell.m();
  auto mujoco_hit = [&](const Joints& q) {
    robot::set_configuration(m, cell.d.get(), cell.ids, q);
    for (int c = 0; c < cell.d->ncon; ++c) {
      const int b1 = m->geom_bodyid[cell.d->contact[c].geom[0]], b2 = m->geom_bodyid[cell.d->contact[c].geom[1]];
      if (is_moving_robot_body(m, b1) || is_moving_robot_body(m, b2)) return true;
    }
    return false;
  };
  auto lerp = [](const Joints& a, const Joints& b, double t) {
    Joints q;
    for (std::size_t i = 0; i < 6; ++i) q[i] = a[i] + t * (b[i] - a[i]);
    return q;
  };
  auto boundary = [&](const Joints& a, const Joints& b, auto&& hit) {
    double lo = 0, hi = 1;
    for (int k = 0; k < 40; ++k) {
      const double mid = (lo + hi) / 2;
      (hit(lerp(a, b, mid)) ? hi : lo) = mid;
    }
    return hi;
  };
  Rng rng(17);
  std::vector<double> gaps;
  while (gaps.size() < 200) {
    const Joints a = random_joints(rng), b = random_joints(rng);
    if (world.in_collision(a, kOpen) || !world.in_collision(b, kOpen) || mujoco_hit(a) || !mujoco_hit(b)) continue;
    const double t_fcl = boundary(a, b, [&](const Joints& q) { return world.in_collision(q, kOpen); });
    const double t_mj = boundary(a, b, mujoco_hit);
    double length = 0;
    for (std::size_t i = 0; i < 6; ++i) length += (b[i] - a[i]) * (b[i] - a[i]);
    gaps.push_back(std::abs(t_fcl - t_mj) * std::sqrt(length));  // rad along the segment
  }
  std::sort(gaps.begin(), gaps.end());
  std::printf("verdict boundary, FCL vs MuJoCo, 200 segments: median %.2e rad, 99th %.2e rad, max %.2e rad\n",
              gaps[100], gaps[197], gaps.back());
  EXPECT_LT(gaps[197], 1e-3);
}

TEST(Collision, ClearanceIsConsistentWithTheVerdict) {
  auto box = sim::make_instance(*sim::find_object_type("box"), "b");
  box.pose.pos = {0.45, 0.0, kFloorZ};
  Cell cell({box});
  const CollisionWorld world = CollisionWorld(cell.m()).with_oracle_objects(cell.d.get());
  Rng rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    const Joints q = random_joints(rng);
    bool env_hit = false;
    for (const auto& p : world.all_collisions(q, kOpen)) env_hit |= p.kind != CollisionKind::self;
    const double c = world.clearance(q, kOpen);
    if (env_hit) EXPECT_EQ(c, 0.0);
    else EXPECT_GT(c, 0.0);
  }
}

TEST(Collision, ConcurrentQueriesOnASharedWorld) {
  Cell cell;
  std::vector<Eigen::Vector3d> points;
  Rng prng(3);
  for (int i = 0; i < 500; ++i)
    points.emplace_back(prng.uniform(0.2, 0.7), prng.uniform(-0.4, 0.4), prng.uniform(kFloorZ, kFloorZ + 0.15));
  const CollisionWorld world = CollisionWorld(cell.m()).with_perceived_points(points);
  std::vector<Joints> qs;
  Rng rng(11);
  for (int i = 0; i < 2000; ++i) qs.push_back(random_joints(rng));
  std::vector<char> serial(qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i) serial[i] = world.in_collision(qs[i], kOpen);
  std::vector<char> a(qs.size()), b(qs.size());
  std::thread t1([&] { for (std::size_t i = 0; i < qs.size(); ++i) a[i] = world.in_collision(qs[i], kOpen); });
  std::thread t2([&] { for (std::size_t i = qs.size(); i-- > 0;) b[i] = world.in_collision(qs[i], kOpen); });
  t1.join();
  t2.join();
  EXPECT_EQ(a, serial);
  EXPECT_EQ(b, serial);
}

TEST(Collision, RejectsAnOpeningOutsideTheJaws) {
  Cell cell;
  const CollisionWorld world(cell.m());
  EXPECT_THROW(world.in_collision(robot::kHome, kOpen + 0.01), std::invalid_argument);
  EXPECT_THROW(world.in_collision(robot::kHome, -0.01), std::invalid_argument);
}
