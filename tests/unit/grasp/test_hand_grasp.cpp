// The Karlsruhe five-finger hand (mjcf/hands/), its GraspIt-style grasp
// procedure and quality from MuJoCo contacts, box-face and spherical
// hypotheses, and the task semantics of [C] §V.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "core/paths.hpp"
#include "grasp/grasp_quality.hpp"
#include "grasp/grasp_target.hpp"
#include "grasp/hand_evaluator.hpp"
#include "grasp/hand_hypotheses.hpp"
#include "grasp/task_semantics.hpp"
#include "sim/objects.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"
#include "tactile/elements.hpp"

namespace oac::grasp {
namespace {

// An axis-aligned box mesh (outward triangles) of half extents h at c.
TriangleMesh box_mesh(const Eigen::Vector3d& h, const Eigen::Vector3d& c = Eigen::Vector3d::Zero()) {
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(c + Eigen::Vector3d((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z()));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.push_back({q[0], q[1], q[2]});
    m.triangles.push_back({q[0], q[2], q[3]});
  }
  return m;
}

std::string hand_test_mjcf(const std::string& extra_world) {
  const auto root = mjcf_dir();
  return "<mujoco model=\"hand_test\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
         "  <option timestep=\"0.001\" cone=\"elliptic\" impratio=\"2\"/>\n"
         "  <include file=\"" + (root / "scenes/defaults.xml").string() + "\"/>\n"
         "  <include file=\"" + (root / "scenes/assets.xml").string() + "\"/>\n"
         "  <worldbody>\n    <body name=\"mount\" pos=\"0 0 0.3\">\n"
         "      <include file=\"" + (root / "hands/karlsruhe_hand.xml").string() + "\"/>\n    </body>\n" +
         extra_world + "  </worldbody>\n  <include file=\"" + (root / "hands/karlsruhe_hand.top.xml").string() +
         "\"/>\n</mujoco>\n";
}

TEST(KarlsruheHand, LoadsWithSimoxKinematicsAndCouplingsHold) {
  const sim::ModelPtr model = sim::compile_mjcf(hand_test_mjcf(""));
  const mjModel* m = model.get();
  EXPECT_EQ(m->nu, 5);     // one actuator per finger
  EXPECT_EQ(m->neq, 5);    // distal coupled to proximal
  EXPECT_EQ(m->njnt, 10);  // two joints per finger, palm parts rigid
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());
  const auto pos = [&](const char* body) {
    const int id = mj_name2id(m, mjOBJ_BODY, body);
    EXPECT_GE(id, 0) << body;
    return Eigen::Vector3d(d->xpos[3 * id], d->xpos[3 * id + 1], d->xpos[3 * id + 2]);
  };
  // Simox: finger bases from palm part 2, the thumb base from palm part 1 (mm).
  const Eigen::Vector3d palm1 = pos("karlsruhe_palm1"), palm2 = pos("karlsruhe_palm2");
  EXPECT_LT((pos("karlsruhe_index_proximal") - palm2 - Eigen::Vector3d(0, 0, 0.0402)).norm(), 1e-9);
  EXPECT_LT((pos("karlsruhe_middle_proximal") - palm2 - Eigen::Vector3d(0, 0.027, 0.0404)).norm(), 1e-9);
  EXPECT_LT((pos("karlsruhe_ring_proximal") - palm2 - Eigen::Vector3d(0, 0.051, 0.0404)).norm(), 1e-9);
  EXPECT_LT((pos("karlsruhe_pinky_proximal") - palm2 - Eigen::Vector3d(0, 0.073, 0.0404)).norm(), 1e-9);
  EXPECT_LT((pos("karlsruhe_thumb_proximal") - palm1 - Eigen::Vector3d(-0.0489, 0, 0.02925)).norm(), 1e-9);
  EXPECT_NEAR((pos("karlsruhe_middle_distal") - pos("karlsruhe_middle_proximal")).norm(), 0.0402, 1e-9);
  EXPECT_NEAR((pos("karlsruhe_thumb_distal") - pos("karlsruhe_thumb_proximal")).norm(), 0.0402, 1e-9);

  // Close every finger by its one actuator in free air (gravity on, the hand
  // fixed): the distal joints follow their proximal ones.
  for (int a = 0; a < m->nu; ++a) d->ctrl[a] = 1.0;
  for (int i = 0; i < 1500; ++i) mj_step(m, d.get());
  for (const char* f : {"thumb", "index", "middle", "ring", "pinky"}) {
    const int j0 = mj_name2id(m, mjOBJ_JOINT, (std::string("karlsruhe_") + f + "_j0").c_str());
    const int j1 = mj_name2id(m, mjOBJ_JOINT, (std::string("karlsruhe_") + f + "_j1").c_str());
    const double q0 = d->qpos[m->jnt_qposadr[j0]], q1 = d->qpos[m->jnt_qposadr[j1]];
    EXPECT_NEAR(q0, 1.0, 0.05) << f;
    EXPECT_NEAR(q1, q0, 0.01) << f;
  }
  for (int i = 0; i < m->nv; ++i) EXPECT_TRUE(std::isfinite(d->qvel[i]));
}

TEST(KarlsruheHand, FingertipPadReadsThroughTheTactileModel) {
  // A fixed block in front of the index fingertip's closing path; the index
  // closes on it; its pad's elements read from the contact forces.
  const std::string block =
      "    <body name=\"block\" pos=\"-0.045 -0.0135 0.3\">\n"
      "      <geom name=\"block\" type=\"box\" size=\"0.01 0.02 0.2\" pos=\"0 0 0.14\" class=\"object\"/>\n    </body>\n";
  const sim::ModelPtr model = sim::compile_mjcf(hand_test_mjcf(block));
  const mjModel* m = model.get();
  tactile::TactileSensors sensors(m, tactile::MicronavParams{}, 7);
  const auto index = sensors.array("index_tip");
  ASSERT_EQ(index.size(), 4u);
  ASSERT_EQ(sensors.array("thumb_tip").size(), 4u);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
  mj_forward(m, d.get());
  auto before = sensors.read(d.get(), nullptr);
  for (int k : index) EXPECT_EQ(before[static_cast<std::size_t>(k)].element_force(), 0.0);
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "karlsruhe_index")] = 1.5;
  for (int i = 0; i < 2000; ++i) mj_step(m, d.get());
  const auto after = sensors.read(d.get(), nullptr);
  double index_force = tactile::array_force(after, index);
  EXPECT_GT(index_force, 0.5);
  EXPECT_EQ(tactile::array_force(after, sensors.array("middle_tip")), 0.0);
}

TEST(KarlsruheHand, RobotBundlesBuildAndStayStable) {
  for (const char* bundle : {"rx60_karlsruhe_hand", "cartesian_karlsruhe_hand"}) {
    sim::WorkcellSpec spec;
    spec.robot = bundle;
    const sim::ModelPtr model = sim::compile_mjcf(sim::build_mjcf(spec));
    const mjModel* m = model.get();
    EXPECT_GE(mj_name2id(m, mjOBJ_SITE, "karlsruhe_gcp"), 0) << bundle;
    // The fingers close in the cell (gravity on) for 0.5 s without diverging.
    std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(m), mj_deleteData);
    for (const char* f : {"thumb", "index", "middle", "ring", "pinky"})
      d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, (std::string("karlsruhe_") + f).c_str())] = 1.2;
    for (int i = 0; i < 500; ++i) mj_step(m, d.get());
    for (int i = 0; i < m->nv; ++i) ASSERT_TRUE(std::isfinite(d->qvel[i])) << bundle;
    const int j0 = mj_name2id(m, mjOBJ_JOINT, "karlsruhe_index_j0"), j1 = mj_name2id(m, mjOBJ_JOINT, "karlsruhe_index_j1");
    EXPECT_NEAR(d->qpos[m->jnt_qposadr[j1]], d->qpos[m->jnt_qposadr[j0]], 0.02) << bundle;
    EXPECT_GT(d->qpos[m->jnt_qposadr[j0]], 0.5) << bundle;
  }
}

TEST(HandGrasp, BoxGraspIsForceClosureFingertipsOnOneFaceIsNot) {
  // A 5 x 5 x 8 cm block, grasped from the side: the thumb opposes the fingers.
  HandGraspParams params;
  HandGraspEvaluator block(make_grasp_target(box_mesh({0.025, 0.025, 0.04})), params);
  GraspPose side;
  side.approach = Eigen::Vector3d(-1, 0, 0);
  side.spread = Eigen::Vector3d(0, 0, 1);
  side.target = Eigen::Vector3d(0.025, 0, 0);
  const HandGraspResult good = block.evaluate(side);
  ASSERT_TRUE(good.start_free);
  ASSERT_TRUE(good.touched);
  EXPECT_GE(good.contacts.size(), 3u);
  EXPECT_TRUE(good.quality.force_closure);
  EXPECT_GT(good.quality.epsilon, 0.01);
  EXPECT_GT(good.quality.volume, 0);

  // A wide slab approached on its big face: only its top face is reached,
  // every contact normal is the same, no force closure.
  HandGraspEvaluator slab(make_grasp_target(box_mesh({0.2, 0.2, 0.01})), params);
  GraspPose top;
  top.approach = Eigen::Vector3d(0, 0, -1);
  top.spread = Eigen::Vector3d(0, 1, 0);
  top.target = Eigen::Vector3d(0, 0, 0.01);
  const HandGraspResult bad = slab.evaluate(top);
  ASSERT_TRUE(bad.touched);
  EXPECT_GE(bad.contacts.size(), 1u);
  for (const auto& c : bad.contacts) EXPECT_GT(-c.normal.z(), 0.99);
  EXPECT_FALSE(bad.quality.force_closure);
  EXPECT_EQ(bad.quality.epsilon, 0.0);
}

// The speed-ups of the spherical sweep (direct collision, the separation test
// before the hull, qhull's Q0) against the path they replaced (mj_collision on
// every step, every hull, Qx), whole grasps on a published mesh: the same
// approach, closing, contacts (bit for bit) and verdict; ε and V equal where
// force closure holds (V is not computed for separated grasps).
TEST(HandGrasp, FastPathGivesTheReferenceGrasps) {
  TriangleMesh mesh = scaled_to_size(reference_mesh("duck"), 0.15);
  const GraspTarget target = make_grasp_target(mesh);
  HandGraspParams fast_params, reference_params;
  reference_params.direct_collision = false;
  reference_params.skip_hull_without_closure = false;
  reference_params.quality.qhull_attempts = {"Pp Qx FA", "Pp Qx C-0.0001 FA"};
  HandGraspEvaluator fast(target, fast_params);
  HandGraspEvaluator reference(target, reference_params, std::shared_ptr<const mjModel>(fast.model(), [](const mjModel*) {}));
  int closures = 0, skipped = 0, touched = 0;
  const auto poses = spherical_grasps(target.centre_of_mass, 45);
  for (std::size_t i = 0; i < poses.size(); i += 2) {
    const HandGraspResult a = fast.evaluate(poses[i]), b = reference.evaluate(poses[i]);
    ASSERT_EQ(a.start_free, b.start_free) << i;
    ASSERT_EQ(a.touched, b.touched) << i;
    EXPECT_EQ(a.travel, b.travel) << i;
    EXPECT_EQ(a.joints, b.joints) << i;
    EXPECT_EQ(a.collision_calls, b.collision_calls) << i;
    EXPECT_EQ(a.raw_contacts, b.raw_contacts) << i;
    ASSERT_EQ(a.contacts.size(), b.contacts.size()) << i;
    EXPECT_EQ(a.contact_links, b.contact_links) << i;
    for (std::size_t k = 0; k < a.contacts.size(); ++k) {
      EXPECT_EQ(a.contacts[k].position, b.contacts[k].position) << i << " contact " << k;
      EXPECT_EQ(a.contacts[k].normal, b.contacts[k].normal) << i << " contact " << k;
      EXPECT_EQ(a.contacts[k].friction, b.contacts[k].friction) << i << " contact " << k;
    }
    ASSERT_EQ(a.quality.force_closure, b.quality.force_closure) << i;
    touched += a.touched;
    if (a.quality.force_closure) {
      ++closures;
      EXPECT_NEAR(a.quality.epsilon, b.quality.epsilon, 1e-12) << i;
      EXPECT_NEAR(a.quality.volume, b.quality.volume, 1e-9 * b.quality.volume) << i;
    } else {
      EXPECT_EQ(a.quality.epsilon, 0.0) << i;
      skipped += a.hull_skipped;
    }
  }
  EXPECT_GT(touched, 80);
  EXPECT_GT(closures, 5);
  EXPECT_GT(skipped, 40);
}

TEST(BoxGrasps, RootBoxGivesTwentyFourHypotheses) {
  OrientedBox box;
  box.half_extents = {0.03, 0.02, 0.05};
  box.rotation = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  std::vector<GraspPose> all;
  for (const auto& f : box_faces(box)) {
    const auto g = face_grasps(f);
    all.insert(all.end(), g.begin(), g.end());
    // The face centre lies on the face, the normal points out.
    EXPECT_NEAR(std::abs(box.to_local(f.centre)(f.axis)), box.half_extents(f.axis), 1e-12);
    EXPECT_GT(f.normal.dot(f.centre - box.center), 0);
    for (const auto& p : g) EXPECT_NEAR(p.approach.dot(f.normal), -1.0, 1e-12);
  }
  EXPECT_EQ(all.size(), 24u);
  EXPECT_EQ(graspable_faces({box}, FaceFilter{}).graspable.size(), 6u);
}

TEST(BoxGrasps, OccludedAndTableFacesAreDropped) {
  // A small box standing on a wide one on a table at z = 0: the upper box's
  // bottom face lies on the lower box (occluded), the lower one's bottom face
  // on the table; the lower one's top face is mostly free (only its centre
  // probe is under the upper box), so it stays.
  OrientedBox lower, upper;
  lower.center = {0, 0, 0.02};
  lower.half_extents = {0.06, 0.06, 0.02};
  upper.center = {0, 0, 0.06};
  upper.half_extents = {0.02, 0.02, 0.02};
  FaceFilter filter;
  filter.probe = 0.005;
  filter.table_z = 0.0;
  const FaceSelection s = graspable_faces({lower, upper}, filter);
  EXPECT_EQ(s.total, 12);
  EXPECT_EQ(s.on_table, 1);
  EXPECT_EQ(s.occluded, 1);
  EXPECT_EQ(s.graspable.size(), 10u);
  for (const auto& f : s.graspable) EXPECT_FALSE(f.normal.z() < -0.9) << "box " << f.box;  // both bottoms dropped
  // The same small box on a box of its own size: the lower top is covered too.
  lower.half_extents = {0.02, 0.02, 0.02};
  EXPECT_EQ(graspable_faces({lower, upper}, filter).occluded, 2);
  lower.half_extents = {0.06, 0.06, 0.02};
  // Same boxes, no table: the lower box's bottom face comes back.
  filter.table_z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(graspable_faces({lower, upper}, filter).graspable.size(), 11u);
  // Two equal boxes side by side: both shared faces are occluded.
  OrientedBox a, b;
  a.half_extents = b.half_extents = {0.02, 0.02, 0.02};
  b.center = {0.04, 0, 0};
  EXPECT_EQ(graspable_faces({a, b}, FaceFilter{}).occluded, 2);
}

TEST(SphericalGrasps, TenDegreesGiveThePapersCount) {
  EXPECT_EQ(spherical_grasp_count(10), 22104u);
  const auto g = spherical_grasps(Eigen::Vector3d(0.1, 0, 0), 10);
  EXPECT_EQ(g.size(), 22104u);
  for (const auto& p : g) {
    EXPECT_NEAR(p.approach.norm(), 1.0, 1e-12);
    EXPECT_NEAR(p.spread.dot(p.approach), 0.0, 1e-12);
  }
  EXPECT_EQ(spherical_grasps(Eigen::Vector3d::Zero(), 45).size(), spherical_grasp_count(45));
  EXPECT_THROW(spherical_grasp_count(7), std::invalid_argument);
}

TEST(TaskSemantics, BiggestSmallestOutermost) {
  std::vector<OrientedBox> boxes(3);
  boxes[0].half_extents = {0.05, 0.04, 0.03};  // biggest, at the centre
  boxes[1].half_extents = {0.01, 0.01, 0.01};  // smallest
  boxes[1].center = {0.06, 0, 0};
  boxes[2].half_extents = {0.02, 0.02, 0.02};  // outermost
  boxes[2].center = {0, 0.12, 0};
  const Eigen::Vector3d centre(0.0, 0.01, 0.0);
  EXPECT_EQ(box_for_task(boxes, *choice_value(kGraspTaskNames, "move_stably"), centre), 0);
  EXPECT_EQ(box_for_task(boxes, *choice_value(kGraspTaskNames, "show_to_camera"), centre), 1);
  EXPECT_EQ(box_for_task(boxes, *choice_value(kGraspTaskNames, "hand_over"), centre), 2);
  EXPECT_EQ(box_for_task({}, GraspTask::HandOver, centre), -1);
  EXPECT_FALSE(choice_value(kGraspTaskNames, "throw"));
  EXPECT_STREQ(grasp_task_name(GraspTask::ShowToCamera), "show_to_camera");
}

}  // namespace
}  // namespace oac::grasp
