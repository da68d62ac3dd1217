// The camera path of [C] Fig. 5(j) (docs/boxes.md, "The camera path"): dense
// stereo (StereoSGBM) on a rendered pair against the true depth, the oracle
// depth-buffer cloud, support-plane removal and voxel clustering on synthetic
// clouds with known answers.
#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "sim/world.hpp"
#include "vision/dense_stereo.hpp"
#include "vision/point_segmentation.hpp"

namespace {

using namespace oac;
using namespace oac::vision;

constexpr int kWidth = 1024, kHeight = 768;
constexpr double kBaseline = 0.12;
constexpr double kFovy = 51.1;  // Bumblebee2 65 deg lens at 4:3

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(std::floor(q * static_cast<double>(v.size() - 1) + 0.5))];
}

// --- Synthetic clouds ---------------------------------------------------------

// Points on a tilted table plane and on the surfaces of boxes standing on it.
struct SyntheticScene {
  std::vector<Eigen::Vector3d> points;
  Plane truth;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> boxes;  // min, max in the plane frame
  std::vector<int> label;                                          // -1 table, else box index
};

SyntheticScene synthetic_scene(double noise, std::uint64_t seed) {
  SyntheticScene s;
  // The table: z = -0.25 tilted by 3 degrees about x, so "horizontal" is not exact.
  const double tilt = 3.0 * M_PI / 180;
  const Eigen::Matrix3d R = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d origin(0.5, 0, -0.25);
  s.truth.normal = R * Eigen::Vector3d::UnitZ();
  s.truth.offset = -s.truth.normal.dot(origin);
  Rng rng(seed, "synthetic");
  auto add = [&](const Eigen::Vector3d& local, int label) {
    Eigen::Vector3d p = origin + R * local;
    p += noise * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    s.points.push_back(p);
    s.label.push_back(label);
  };
  for (int i = 0; i < 6000; ++i) add({rng.uniform(-0.25, 0.35), rng.uniform(-0.35, 0.35), 0}, -1);
  // Three boxes, 4-12 cm apart, the third a flat one only 2.5 cm high.
  s.boxes = {{{-0.10, -0.20, 0}, {-0.02, -0.12, 0.10}},
             {{0.05, -0.05, 0}, {0.15, 0.03, 0.06}},
             {{-0.05, 0.12, 0}, {0.10, 0.20, 0.025}}};
  for (int b = 0; b < 3; ++b) {
    const auto& [lo, hi] = s.boxes[b];
    const Eigen::Vector3d e = hi - lo;
    // Top and four sides, uniformly by area (what a camera ring would see).
    const double areas[5] = {e.x() * e.y(), e.x() * e.z(), e.x() * e.z(), e.y() * e.z(), e.y() * e.z()};
    const double total = areas[0] + areas[1] + areas[2] + areas[3] + areas[4];
    for (int i = 0; i < 1500; ++i) {
      double r = rng.uniform(0, total);
      int f = 0;
      while (f < 4 && r > areas[f]) r -= areas[f++];
      const double u = rng.uniform(), v = rng.uniform();
      Eigen::Vector3d q;
      switch (f) {
        case 0: q = {lo.x() + u * e.x(), lo.y() + v * e.y(), hi.z()}; break;
        case 1: q = {lo.x() + u * e.x(), lo.y(), lo.z() + v * e.z()}; break;
        case 2: q = {lo.x() + u * e.x(), hi.y(), lo.z() + v * e.z()}; break;
        case 3: q = {lo.x(), lo.y() + u * e.y(), lo.z() + v * e.z()}; break;
        default: q = {hi.x(), lo.y() + u * e.y(), lo.z() + v * e.z()}; break;
      }
      add(q, b);
    }
  }
  // 300 outliers above the table in the free space (speckles).
  for (int i = 0; i < 300; ++i) add({rng.uniform(-0.25, 0.35), rng.uniform(-0.35, 0.35), rng.uniform(0.15, 0.3)}, -2);
  return s;
}

TEST(PlaneFit, RansacFindsTheTiltedTableAmongBoxesAndOutliers) {
  const SyntheticScene s = synthetic_scene(0.002, 3);
  const PlaneFit fit = fit_plane_ransac(s.points, {});
  ASSERT_TRUE(fit.found);
  const double angle_deg = std::acos(std::clamp(fit.plane.normal.dot(s.truth.normal), -1.0, 1.0)) * 180 / M_PI;
  EXPECT_LT(angle_deg, 0.3);
  EXPECT_NEAR(fit.plane.signed_distance(Eigen::Vector3d(0.5, 0, -0.25)), 0.0, 0.001);
  EXPECT_NEAR(fit.rms, 0.002, 0.0006);  // the inliers' spread is the noise (band 6 mm = 3 sigma)
  std::size_t table_inliers = 0, box_inliers = 0;
  for (std::size_t i : fit.inliers) (s.label[i] == -1 ? table_inliers : box_inliers)++;
  EXPECT_GT(table_inliers, 5900u);  // 6000 with 3-sigma noise: 99.7 %
  // Only the bottom rims (height < 6 mm) of the box sides lie in the band:
  // by area about 75 + 110 + 175 of the boxes' 4500 points (the flat box's
  // sides are a quarter in the band).
  EXPECT_LT(box_inliers, 450u);
}

TEST(PlaneFit, LeastSquaresIsExactOnNoiselessPoints) {
  std::vector<Eigen::Vector3d> pts;
  Rng rng(5, "ls");
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.2, 1).normalized();
  const Eigen::Vector3d t1 = n.cross(Eigen::Vector3d::UnitX()).normalized(), t2 = n.cross(t1);
  for (int i = 0; i < 50; ++i) pts.push_back(Eigen::Vector3d(0, 0, 0.3) + rng.uniform(-1, 1) * t1 + rng.uniform(-1, 1) * t2);
  std::vector<std::size_t> idx(pts.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  const Plane p = fit_plane_least_squares(pts, idx, -Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(p.normal.dot(-n), 1.0, 1e-12);  // turned towards the requested side
  for (const auto& q : pts) EXPECT_NEAR(p.signed_distance(q), 0.0, 1e-12);
}

TEST(PlaneFit, RefusesAWallWhenTheExpectedNormalIsUp) {
  // A vertical wall with many points and a small horizontal patch: the wall
  // is tilted 90 degrees from up, so the patch wins.
  std::vector<Eigen::Vector3d> pts;
  Rng rng(9, "wall");
  for (int i = 0; i < 3000; ++i) pts.push_back({0.5, rng.uniform(-0.3, 0.3), rng.uniform(-0.18, 0.25)});
  for (int i = 0; i < 500; ++i) pts.push_back({rng.uniform(0.6, 0.8), rng.uniform(-0.1, 0.1), -0.2});
  const PlaneFit fit = fit_plane_ransac(pts, {});
  ASSERT_TRUE(fit.found);
  EXPECT_GT(fit.plane.normal.z(), 0.999);
  EXPECT_NEAR(fit.plane.offset, 0.2, 1e-9);  // n . p + offset = 0 at z = -0.2
}

TEST(Segmentation, SyntheticSceneGivesOneClusterPerBox) {
  const SyntheticScene s = synthetic_scene(0.002, 11);
  SegmentationParams params;
  params.workspace.min = {-1, -1, -1};
  params.workspace.max = {2, 2, 2};
  const SegmentedScene seg = segment_objects(s.points, params);
  ASSERT_EQ(seg.objects.size(), 3u);
  // Each cluster is one box's points (above 8 mm); clusters are largest first:
  // box 0 (tallest) has the most points above the cut.
  const Eigen::Vector3d origin(0.5, 0, -0.25);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(3.0 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  std::vector<int> box_of_cluster;
  for (const auto& cloud : seg.objects) {
    int owner = -1;
    std::size_t inside_owner = 0;
    for (int b = 0; b < 3; ++b) {
      std::size_t n = 0;
      for (const auto& p : cloud) {
        const Eigen::Vector3d local = R.transpose() * (p - origin);
        if ((local.array() >= s.boxes[b].first.array() - 0.01).all() &&
            (local.array() <= s.boxes[b].second.array() + 0.01).all())
          ++n;
      }
      if (n > inside_owner) inside_owner = n, owner = b;
    }
    EXPECT_EQ(inside_owner, cloud.size()) << "a cluster mixes boxes or holds outliers";
    box_of_cluster.push_back(owner);
  }
  std::sort(box_of_cluster.begin(), box_of_cluster.end());
  EXPECT_EQ(box_of_cluster, (std::vector<int>{0, 1, 2}));
  // The speckles are single points far apart: dropped as noise.
  EXPECT_GE(seg.dropped_as_noise, 290u);
}

TEST(Segmentation, TouchingBoxesMergeAndAGapOfTwoVoxelsSplits) {
  // Two flat patches 1.5 voxels apart join (26-neighbourhood), 2.5 apart do not.
  auto two_patches = [](double gap) {
    std::vector<Eigen::Vector3d> pts;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 20; ++j) {
        pts.push_back({0.001 + 0.002 * i, 0.001 + 0.002 * j, 0.0405});
        pts.push_back({0.0401 + gap + 0.002 * i, 0.001 + 0.002 * j, 0.0405});
      }
    return pts;
  };
  ClusterParams cp;
  cp.voxel_size = 0.01;
  cp.min_points = 10;
  EXPECT_EQ(voxel_clusters(two_patches(0.005), cp).size(), 1u);
  EXPECT_EQ(voxel_clusters(two_patches(0.025), cp).size(), 2u);
  // Same answer whatever the input order.
  auto pts = two_patches(0.025);
  std::reverse(pts.begin(), pts.end());
  const auto a = voxel_clusters(pts, cp);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[0].size(), 400u);
  EXPECT_EQ(a[1].size(), 400u);
}

// --- A rendered box at about one metre -----------------------------------------

struct RenderedScene {
  sim::ModelPtr model;
  sim::DataPtr data;
  render::StereoFrame frame;
  render::StereoCalibration calib;
};

// A 10 x 6 x 8 cm box on a textured floor, the rig 1 m away, as the scene
// assembler writes the Bumblebee2 (right camera at +baseline/2 along image x).
const cv::Vec3d kRig(1.20, -0.30, 0.35);
const cv::Vec3d kBoxCentre(0.45, 0.05, -0.21);
const cv::Vec3d kBoxHalf(0.05, 0.03, 0.04);

const RenderedScene& rendered_box() {
  static RenderedScene* scene = [] {
    auto* s = new RenderedScene;
    const cv::Vec3d forward = (kBoxCentre - kRig) / cv::norm(kBoxCentre - kRig);
    const cv::Vec3d x_axis = forward.cross(cv::Vec3d(0, 0, 1)) / cv::norm(forward.cross(cv::Vec3d(0, 0, 1)));
    const cv::Vec3d y_axis = (-forward).cross(x_axis);
    auto str = [](const cv::Vec3d& v) {
      std::ostringstream o;
      o.precision(17);
      o << v[0] << ' ' << v[1] << ' ' << v[2];
      return o.str();
    };
    std::ostringstream xml;
    xml << R"(<mujoco model="camera_box">
  <visual><global offwidth=")" << kWidth << "\" offheight=\"" << kHeight << R"("/><map znear="0.05" zfar="5"/></visual>
  <asset>
    <texture name="foam_tex" type="2d" builtin="flat" rgb1="0.20 0.22 0.26" rgb2="0.16 0.17 0.20" mark="random" random="0.08" markrgb="0.28 0.30 0.34" width="512" height="512"/>
    <material name="foam" texture="foam_tex" texrepeat="6 6" specular="0.05" shininess="0.05"/>
  </asset>
  <worldbody>
    <light pos="1.5 -1 2" dir="-0.8 -0.1 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" pos="0 0 -0.25" size="6 6 0.1" material="foam"/>
    <geom name="box" type="box" size=")" << str(kBoxHalf) << "\" pos=\"" << str(kBoxCentre) << R"(" rgba="0.95 0.75 0.10 1"/>
    <body name="bumblebee2" pos=")" << str(kRig) << "\" xyaxes=\"" << str(x_axis) << ' ' << str(y_axis) << R"(">
      <camera name="bumblebee2_left" pos=")" << -kBaseline / 2 << " 0 0\" fovy=\"" << kFovy << R"("/>
      <camera name="bumblebee2_right" pos=")" << kBaseline / 2 << " 0 0\" fovy=\"" << kFovy << R"("/>
    </body>
  </worldbody>
</mujoco>)";
    s->model = sim::compile_mjcf(xml.str());
    s->data = sim::make_data(s->model.get());
    mj_forward(s->model.get(), s->data.get());
    render::StereoRenderer renderer(s->model.get(), "bumblebee2", kWidth, kHeight);
    s->frame = renderer.render(s->data.get());
    s->calib = renderer.calibration(s->data.get());
    return s;
  }();
  return *scene;
}

bool on_box_surface(const Eigen::Vector3d& p, double tol) {
  const Eigen::Vector3d c(kBoxCentre[0], kBoxCentre[1], kBoxCentre[2]), h(kBoxHalf[0], kBoxHalf[1], kBoxHalf[2]);
  const Eigen::Vector3d d = (p - c).cwiseAbs() - h;
  return d.maxCoeff() < tol && d.maxCoeff() > -tol;  // within tol of the box's boundary
}

// Depth error of each stereo point on the box: its depth along the left
// optical axis against the true depth buffer at the pixel it projects to.
struct DepthErrors {
  std::vector<double> abs_mm, signed_mm;
  std::size_t box_points = 0;
};

DepthErrors depth_errors(const DenseCloud& cloud, const RenderedScene& s) {
  DepthErrors e;
  for (const auto& p : cloud.points) {
    const cv::Vec3d pc = render::to_camera(s.calib.left, cv::Vec3d(p.x(), p.y(), p.z()));
    if (pc[2] <= 0) continue;
    const cv::Point2d px = render::project(s.calib.left, cv::Vec3d(p.x(), p.y(), p.z()));
    const int u = static_cast<int>(std::lround(px.x)), v = static_cast<int>(std::lround(px.y));
    if (u < 0 || v < 0 || u >= kWidth || v >= kHeight) continue;
    const double z_true = s.frame.left_depth.at<float>(v, u);
    // The true surface point at that pixel must be on the box (not the floor).
    const cv::Vec3d ray((u - s.calib.left.K(0, 2)) / s.calib.left.K(0, 0), (v - s.calib.left.K(1, 2)) / s.calib.left.K(1, 1), 1);
    const cv::Vec3d q = s.calib.left.R_base_cam * (z_true * ray) + s.calib.left.t_base_cam;
    if (!on_box_surface({q[0], q[1], q[2]}, 0.002)) continue;
    ++e.box_points;
    e.signed_mm.push_back((pc[2] - z_true) * 1e3);
    e.abs_mm.push_back(std::abs(pc[2] - z_true) * 1e3);
  }
  return e;
}

TEST(DenseStereo, RenderedBoxAtOneMetreMatchesTheTrueDepth) {
  const RenderedScene& s = rendered_box();
  const double distance = cv::norm(kBoxCentre - s.calib.left.t_base_cam);
  const DenseCloud cloud = dense_stereo_cloud(s.frame, s.calib, {});
  const DepthErrors e = depth_errors(cloud, s);
  std::printf("box %.3f m from the left camera; SGBM disparities %d..%d, valid %.1f %%, %zu points (%zu on the box), %.0f ms\n",
              distance, cloud.min_disparity, cloud.min_disparity + cloud.num_disparities, 100 * cloud.valid_fraction,
              cloud.points.size(), e.box_points, cloud.ms);
  std::printf("depth error on the box (mm): median |e| %.2f, p90 |e| %.2f, median signed %.2f\n", quantile(e.abs_mm, 0.5),
              quantile(e.abs_mm, 0.9), quantile(e.signed_mm, 0.5));
  EXPECT_NEAR(distance, 1.0, 0.1);
  // Measured (default parameters, half resolution, where one pixel of
  // disparity is 21 mm of depth at 1 m): 871 box points (texture validation
  // keeps the box's edges and shading, not its uniform faces), median |e|
  // 4.9 mm, p90 12.1 mm, median signed +1.9 mm. Without texture validation:
  // 1636 points, 7.4 / 24.2 / +4.0 mm. The bounds leave room for that, not
  // for a scale error: 2 % of the baseline or focal length is 20 mm at 1 m.
  ASSERT_GE(e.box_points, 500u);
  EXPECT_LE(quantile(e.abs_mm, 0.5), 10.0);
  EXPECT_LE(quantile(e.abs_mm, 0.9), 25.0);
  EXPECT_LE(std::abs(quantile(e.signed_mm, 0.5)), 6.0);
}

TEST(DenseStereo, AWrongBaselineShowsAsADepthScaleError) {
  // The same pair with the calibration's baseline 10 % short: every depth
  // scales by 0.9, i.e. about 100 mm at 1 m. The bound above must catch it.
  const RenderedScene& s = rendered_box();
  render::StereoCalibration wrong = s.calib;
  wrong.T *= 0.9;
  const DepthErrors e = depth_errors(dense_stereo_cloud(s.frame, wrong, {}), s);
  ASSERT_GE(e.signed_mm.size(), 100u);
  EXPECT_LT(quantile(e.signed_mm, 0.5), -50.0);
}

TEST(DenseStereo, MirroredBaselineFindsNoBox) {
  // The right camera taken for the left: SGBM searches the wrong way and
  // (almost) nothing matches on the box.
  const RenderedScene& s = rendered_box();
  render::StereoFrame swapped = s.frame;
  std::swap(swapped.left, swapped.right);
  const DepthErrors e = depth_errors(dense_stereo_cloud(swapped, s.calib, {}), s);
  const double good = static_cast<double>(std::count_if(e.abs_mm.begin(), e.abs_mm.end(), [](double x) { return x < 5; }));
  EXPECT_LT(good, 100.0);
}

TEST(DenseStereo, OracleDepthBufferCloudIsExact) {
  const RenderedScene& s = rendered_box();
  const DenseCloud cloud = depth_buffer_cloud(s.frame, s.calib.left, 2);
  // The float depth buffer is exact to about 1 mm out to the far floor
  // (measured: median 0.39 mm, max 0.96 mm on the floor).
  std::size_t on_box = 0, on_floor = 0, other = 0;
  for (const auto& p : cloud.points) {
    if (on_box_surface(p, 0.0015)) ++on_box;
    else if (std::abs(p.z() + 0.25) < 0.0015) ++on_floor;
    else ++other;
  }
  EXPECT_GT(on_box, 1000u);
  EXPECT_GT(on_floor, 50000u);
  EXPECT_EQ(other, 0u);
}

TEST(DenseStereo, RenderedBoxSegmentsIntoOneObjectOnTheFloor) {
  const RenderedScene& s = rendered_box();
  for (bool oracle : {false, true}) {
    const DenseCloud cloud = oracle ? depth_buffer_cloud(s.frame, s.calib.left, 2) : dense_stereo_cloud(s.frame, s.calib, {});
    const SegmentedScene seg = segment_objects(cloud.points, {});
    std::printf("%s: %zu points, %zu in the workspace, plane rms %.2f mm, %zu above, %zu clusters\n",
                oracle ? "oracle" : "stereo", cloud.points.size(), seg.workspace_points, seg.support.rms * 1e3,
                seg.above_plane, seg.objects.size());
    EXPECT_NEAR(-seg.support.plane.offset, -0.25, oracle ? 0.001 : 0.004);
    ASSERT_GE(seg.objects.size(), 1u);
    // The biggest cluster is the box: its points near the box surface.
    std::size_t near = 0, near2 = 0;
    for (const auto& p : seg.objects[0]) near += on_box_surface(p, 0.01), near2 += on_box_surface(p, 0.02);
    std::printf("  cluster 0: %zu points, %zu within 1 cm of the box surface, %zu within 2 cm\n", seg.objects[0].size(), near, near2);
    EXPECT_GT(static_cast<double>(near2), 0.9 * static_cast<double>(seg.objects[0].size()));
    EXPECT_EQ(seg.objects.size(), 1u) << (oracle ? "oracle" : "stereo");
  }
}

}  // namespace
namespace {
// The SGBM parameter sweep behind docs/boxes.md ("Dense stereo"): accuracy on
// the box per setting (ms are wall times on a shared machine). Run with
// --gtest_also_run_disabled_tests --gtest_filter=*Sweep*.
TEST(DenseStereoSweep, DISABLED_Parameters) {
  const RenderedScene& s = rendered_box();
  for (double tex : {0.0, 1.0, 2.0, 4.0})
  for (double grad : {0.5})
  for (int ds : {2})
    for (int bs : {5})
      for (int mode : {0})
        for (bool colour : {true}) {
          DenseStereoParams p;
          p.max_disparity_gradient = grad;
          p.min_texture = tex;
          p.downscale = ds;
          p.block_size = bs;
          p.mode = mode;
          p.colour = colour;
          const DenseCloud cloud = dense_stereo_cloud(s.frame, s.calib, p);
          const DepthErrors e = depth_errors(cloud, s);
          std::size_t n1 = 0, n2 = 0;
          const SegmentedScene seg = segment_objects(cloud.points, {});
          if (!seg.objects.empty())
            for (const auto& q : seg.objects[0]) n1 += on_box_surface(q, 0.005), n2 += on_box_surface(q, 0.01);
          std::printf("tex %.1f grad %.2f cluster %zu: %zu within 5 mm, %zu within 1 cm\n", tex, grad, seg.objects.empty() ? 0 : seg.objects[0].size(), n1, n2);
          std::printf("ds %d bs %d mode %d colour %d: valid %.2f box pts %zu median %.2f p90 %.2f signed %.2f  %.0f ms\n", ds, bs,
                      mode, colour, cloud.valid_fraction, e.box_points, quantile(e.abs_mm, 0.5), quantile(e.abs_mm, 0.9),
                      quantile(e.signed_mm, 0.5), cloud.ms);
        }
  const DenseCloud o = depth_buffer_cloud(s.frame, s.calib.left, 2);
  std::vector<double> fl;
  for (const auto& p : o.points) if (!on_box_surface(p, 0.002)) fl.push_back(std::abs(p.z() + 0.25) * 1e3);
  std::printf("oracle floor |z err| mm median %.3f p99 %.3f max %.3f\n", quantile(fl, 0.5), quantile(fl, 0.99), quantile(fl, 1.0));
}
}  // namespace
