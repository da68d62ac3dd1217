#include "skills/observe.hpp"

#include <Eigen/Geometry>

#include <cmath>

#include "render/stereo_renderer.hpp"
#include "robot/ft_sensor.hpp"
#include "robot/kinematics.hpp"
#include "scoring/circle_scoring.hpp"
#include "skills/trial_rendering.hpp"
#include "vision/dense_stereo.hpp"
#include "vision/perceive.hpp"

namespace oac::skills {

strategies::RobotState robot_state(const RobotSession& robot, Rng& ft_noise) {
  strategies::RobotState s;
  const mjData* d = robot.data();
  robot::Joints q{};
  for (int k = 0; k < 6; ++k) q[k] = d->qpos[robot.ids().qpos[k]];
  for (int k = 0; k < 6; ++k) s.joints[k] = q[k];
  s.tcp = robot::fk_tcp(q);
  if (robot.ids().has_gripper()) s.gripper_opening = robot::finger_distance(d, robot.ids());
  if (robot.ids().ft_site >= 0) {
    const robot::FtReading ft = robot::read_ft(d, robot.ids(), &ft_noise);
    for (int k = 0; k < 3; ++k) s.ft[k] = ft.force[k], s.ft[3 + k] = ft.torque[k];
  }
  return s;
}

namespace {

// A geom's box in its body's frame: its half sizes along the geom's own axes
// (a mesh's from its vertices, in the geom's frame once compiled), turned into
// the body frame; another shape: its bounding sphere.
void add_geom_box(const mjModel* m, int g, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  const mjtNum* size = m->geom_size + 3 * g;
  Eigen::Vector3d half;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // of the box's centre from the geom's origin, geom frame
  if (m->geom_type[g] == mjGEOM_MESH && m->geom_dataid[g] >= 0) {
    const int mesh = m->geom_dataid[g];
    Eigen::Vector3d vlo = Eigen::Vector3d::Constant(1e300), vhi = Eigen::Vector3d::Constant(-1e300);
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      const Eigen::Vector3d q(p[0], p[1], p[2]);
      vlo = vlo.cwiseMin(q);
      vhi = vhi.cwiseMax(q);
    }
    if (vlo[0] <= vhi[0]) {
      half = (vhi - vlo) / 2;
      offset = (vhi + vlo) / 2;
    } else {
      half = Eigen::Vector3d::Constant(m->geom_rbound[g]);
    }
  } else {
    switch (m->geom_type[g]) {
      case mjGEOM_BOX: half = {size[0], size[1], size[2]}; break;
      case mjGEOM_CYLINDER: half = {size[0], size[0], size[1]}; break;
      case mjGEOM_CAPSULE: half = {size[0], size[0], size[1] + size[0]}; break;
      case mjGEOM_SPHERE: half = {size[0], size[0], size[0]}; break;
      case mjGEOM_ELLIPSOID: half = {size[0], size[1], size[2]}; break;
      default: half = Eigen::Vector3d::Constant(m->geom_rbound[g]); break;
    }
  }
  const mjtNum* q = m->geom_quat + 4 * g;
  const Eigen::Matrix3d R = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).toRotationMatrix();
  const Eigen::Vector3d extent = R.cwiseAbs() * half;
  const Eigen::Vector3d centre =
      Eigen::Vector3d(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]) + R * offset;
  lo = lo.cwiseMin(centre - extent);
  hi = hi.cwiseMax(centre + extent);
}

}  // namespace

std::vector<strategies::TrueObject> true_objects_of(const harness::TrialContext& ctx) {
  std::vector<strategies::TrueObject> out;
  const mjModel* m = ctx.model();
  const mjData* d = ctx.data;
  for (std::size_t i = 0; i < ctx.workcell.objects.size(); ++i) {
    const int body = ctx.workcell.object_body[i];
    strategies::TrueObject o;
    o.name = ctx.workcell.objects[i].name;
    o.type = ctx.workcell.objects[i].type;
    o.pose = body_pose(d, body);
    o.com = Eigen::Vector3d(d->xipos[3 * body], d->xipos[3 * body + 1], d->xipos[3 * body + 2]);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (int g = 0; g < m->ngeom; ++g)
      if (m->geom_bodyid[g] == body) add_geom_box(m, g, lo, hi);
    if (lo[0] <= hi[0]) {
      o.half_extents = (hi - lo) / 2;
      o.box_centre = (hi + lo) / 2;
    }
    out.push_back(o);
  }
  return out;
}

strategies::Observation observe(harness::TrialContext& ctx, const RobotSession& robot,
                                const strategies::StrategyNeeds& needs, int cycle, Rng& ft_noise,
                                render::StereoFrame* rendered) {
  strategies::Observation obs;
  obs.trial = ctx.index;
  obs.cycle = cycle;
  obs.robot = robot_state(robot, ft_noise);
  if (!needs.images && !needs.cloud && !needs.early_vision && !needs.oracle && !rendered) return obs;
  auto& renderer = trial_renderer(ctx);
  render::StereoFrame frame = renderer.render(ctx.data);
  obs.calibration = renderer.calibration(ctx.data);
  obs.left = frame.left;
  obs.right = frame.right;
  obs.image_time = frame.time;
  if (needs.cloud) {
    const vision::DenseCloud cloud = vision::dense_stereo_cloud(frame, obs.calibration, vision::DenseStereoParams{});
    strategies::ColouredCloud c;
    c.points = cloud.points;
    c.colours.reserve(cloud.colours.size());
    for (const auto& bgr : cloud.colours) c.colours.push_back({bgr[0], bgr[1], bgr[2]});
    obs.cloud = std::move(c);
  }
  if (needs.early_vision) {
    render::StereoFrame pixels_only;  // the harness's perception sees the pixels alone
    pixels_only.left = frame.left;
    pixels_only.right = frame.right;
    pixels_only.time = frame.time;
    obs.early_vision = vision::perceive(pixels_only, obs.calibration, vision::PerceptionParams{});
  }
  if (needs.oracle) {
    strategies::OracleView oracle;
    oracle.left_depth = frame.left_depth;
    oracle.right_depth = frame.right_depth;
    oracle.objects = true_objects_of(ctx);
    for (const scoring::TrueCircle& c : scoring::true_circles(ctx.workcell, ctx.data, obs.calibration, frame.left_depth)) {
      strategies::TrueCircle t;
      for (std::size_t i = 0; i < oracle.objects.size(); ++i)
        if (oracle.objects[i].name == c.object) t.object = static_cast<int>(i);
      t.name = c.name;
      t.centre = c.centre;
      t.normal = c.normal;
      t.outer_radius = c.outer_radius;
      t.inner_radius = c.inner_radius;
      t.brim = c.brim;
      oracle.circles.push_back(t);
    }
    oracle.model = ctx.model();
    oracle.data = ctx.data;
    oracle.object_body = ctx.workcell.object_body;
    obs.oracle = std::move(oracle);
  }
  if (rendered) *rendered = std::move(frame);
  return obs;
}

}  // namespace oac::skills
