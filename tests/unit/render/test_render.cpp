// Off-screen stereo rendering: the calibration must describe the rendered
// pixels (projection, principal point, triangulation), depth must be metric,
// rendering must be deterministic, and the files must round-trip.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "render/calibration.hpp"
#include "render/gl_context.hpp"
#include "render/image_io.hpp"
#include "render/stereo_renderer.hpp"

namespace {

using namespace oac::render;

constexpr int kWidth = 1024;
constexpr int kHeight = 768;
constexpr double kBaseline = 0.12;
constexpr double kFovy = 51.1;  // Bumblebee2 65 deg horizontal lens at 4:3
constexpr double kFloorZ = -0.25;
constexpr double kMarkerRadius = 0.008;

struct Vec3 {
  double x, y, z;
};

Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Vec3 normalized(Vec3 a) {
  const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z);
  return {a.x / n, a.y / n, a.z / n};
}

std::string str(Vec3 v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x << ' ' << v.y << ' ' << v.z;
  return s.str();
}

// Emissive, non-specular green spheres: their pixels are pure green whatever
// the lighting, so a colour threshold finds them.
const std::vector<Vec3> kMarkers = {
    {0.45, 0.12, -0.17 + kMarkerRadius},   // on the red box's top centre
    {0.60, -0.15, -0.20 + kMarkerRadius},  // on the blue box's top centre
    {0.60, 0.00, 0.10},  {0.30, -0.25, -0.10}, {0.50, 0.30, 0.00},
    {0.80, -0.20, 0.20}, {0.35, 0.22, -0.22},  {0.75, 0.25, -0.05},
};

// A thin white emissive tile on the floor: its corners are sharp, known points.
constexpr double kTileCenter[2] = {0.38, -0.05};
constexpr double kTileHalf[2] = {0.05, 0.035};
constexpr double kTileYawDeg = 20.0;
constexpr double kTileHalfThickness = 0.001;
// Sunk into the floor but for 0.2 mm, so its side faces (0.1 px high here) do
// not move the silhouette corners off the top face's corners.
constexpr double kTileTopAboveFloor = 0.0002;

std::vector<Vec3> tile_corners() {
  const double yaw = kTileYawDeg * M_PI / 180.0, c = std::cos(yaw), s = std::sin(yaw);
  std::vector<Vec3> corners;
  for (const auto& [sx, sy] : std::array<std::pair<int, int>, 4>{{{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}}) {
    const double lx = sx * kTileHalf[0], ly = sy * kTileHalf[1];
    corners.push_back({kTileCenter[0] + c * lx - s * ly, kTileCenter[1] + s * lx + c * ly,
                       kFloorZ + kTileTopAboveFloor});
  }
  return corners;
}

struct RigPose {
  Vec3 position;
  Vec3 look_at;
};

// The test scene in the robot base frame, with the rig written the way the
// scene assembler writes it.
struct SceneOptions {
  int offwidth = kWidth, offheight = kHeight;
  int offsamples = 4;  // MuJoCo's default multisampling
  bool with_rig = true;
};

std::string scene_xml(const RigPose& rig, const SceneOptions& options = {}) {
  const Vec3 forward = normalized(rig.look_at - rig.position);
  Vec3 x_axis = normalized(cross(forward, {0, 0, 1}));  // image x stays horizontal
  if (std::abs(forward.z) > 0.999) x_axis = {1, 0, 0};  // straight down
  const Vec3 y_axis = cross({-forward.x, -forward.y, -forward.z}, x_axis);

  std::ostringstream xml;
  xml << R"(<mujoco model="render_test">
  <statistic extent="1" center="0.5 0 0"/>
  <visual>
    <global offwidth=")" << options.offwidth << R"(" offheight=")" << options.offheight << R"("/>
    <map znear="0.05" zfar="5"/>
    <quality shadowsize="2048" offsamples=")" << options.offsamples << R"("/>
  </visual>
  <asset>
    <material name="marker" rgba="0 1 0 1" emission="1" specular="0" shininess="0"/>
    <material name="tile" rgba="1 1 1 1" emission="1" specular="0"/>
    <material name="floor" rgba="0.2 0.2 0.22 1" specular="0"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0.5 0 2" dir="0 0 -1" directional="true" diffuse="0.6 0.6 0.6"/>
    <geom name="floor" type="plane" size="3 3 0.01" pos="0 0 -0.25" material="floor"/>
    <geom name="red_box" type="box" size="0.04 0.04 0.04" pos="0.45 0.12 -0.21" rgba="0.9 0.1 0.1 1"/>
    <geom name="blue_box" type="box" size="0.05 0.03 0.025" pos="0.60 -0.15 -0.225" euler="0 0 30"
          rgba="0.1 0.2 0.9 1"/>
    <geom name="tile" type="box" material="tile" size=")"
      << kTileHalf[0] << ' ' << kTileHalf[1] << ' ' << kTileHalfThickness << R"(" pos=")" << kTileCenter[0] << ' '
      << kTileCenter[1] << ' ' << kFloorZ + kTileTopAboveFloor - kTileHalfThickness << R"(" euler="0 0 )" << kTileYawDeg << R"("/>
)";
  for (std::size_t i = 0; i < kMarkers.size(); ++i)
    xml << "    <geom name=\"marker" << i << "\" type=\"sphere\" size=\"" << kMarkerRadius << "\" pos=\""
        << str(kMarkers[i]) << "\" material=\"marker\" contype=\"0\" conaffinity=\"0\"/>\n";
  // A marker straight below the rig's optical centre, for the straight-down rig.
  xml << "    <geom name=\"axis_marker\" type=\"sphere\" size=\"" << kMarkerRadius << "\" pos=\"" << rig.position.x - kBaseline / 2
      << ' ' << rig.position.y << ' ' << kFloorZ + 0.3 << "\" material=\"marker\" contype=\"0\" conaffinity=\"0\"/>\n";
  if (options.with_rig) {
    xml << "    <body name=\"bumblebee2\" pos=\"" << str(rig.position) << "\" xyaxes=\"" << str(x_axis) << ' '
        << str(y_axis) << "\">\n"
        << "      <camera name=\"bumblebee2_left\" pos=\"" << -kBaseline / 2 << " 0 0\" fovy=\"" << kFovy << "\"/>\n"
        << "      <camera name=\"bumblebee2_right\" pos=\"" << kBaseline / 2 << " 0 0\" fovy=\"" << kFovy << "\"/>\n"
        << "    </body>\n";
  }
  xml << "  </worldbody>\n</mujoco>\n";
  return xml.str();
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using Model = std::unique_ptr<mjModel, ModelDeleter>;
using Data = std::unique_ptr<mjData, DataDeleter>;

Model compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "render_test.xml";
  EXPECT_EQ(mj_addBufferVFS(vfs.get(), name, xml.data(), static_cast<int>(xml.size())), 0);
  char error[1000] = "";
  Model m(mj_loadXML(name, vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!m) ADD_FAILURE() << "MJCF did not compile: " << error;
  return m;
}

const RigPose kObliqueRig{{1.2, 0, 0.45}, {0.45, 0, -0.25}};
const RigPose kDownRig{{0.5, 0.0, 0.75}, {0.5, 0.0, -0.25}};  // 1 m above the floor, looking down

struct Scene {
  Model model;
  Data data;
  explicit Scene(const RigPose& rig, const SceneOptions& options = {})
      : model(compile(scene_xml(rig, options))), data(mj_makeData(model.get())) {
    mj_forward(model.get(), data.get());
  }
};

// Centroids of the pure-green marker blobs in a BGR image.
std::vector<cv::Point2d> marker_centroids(const cv::Mat& bgr) {
  // Green well above red and blue: a marker pixel, or an edge pixel covered
  // by at least about a fifth of a marker.
  std::vector<cv::Mat> channels;
  cv::split(bgr, channels);
  cv::Mat blue, green, red;
  channels[0].convertTo(blue, CV_16S);
  channels[1].convertTo(green, CV_16S);
  channels[2].convertTo(red, CV_16S);
  const cv::Mat mask = (green - cv::max(red, blue)) > 40;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(mask, labels, stats, centroids, 8, CV_32S);
  std::vector<cv::Point2d> found;
  for (int i = 1; i < n; ++i)
    if (stats.at<int>(i, cv::CC_STAT_AREA) >= 20) found.emplace_back(centroids.at<double>(i, 0), centroids.at<double>(i, 1));
  return found;
}

cv::Point2d nearest(const std::vector<cv::Point2d>& candidates, const cv::Point2d& p) {
  cv::Point2d best(1e9, 1e9);
  for (const auto& c : candidates)
    if (cv::norm(c - p) < cv::norm(best - p)) best = c;
  return best;
}

cv::Vec3d vec(Vec3 v) { return {v.x, v.y, v.z}; }

bool inside(const cv::Point2d& p, int margin) {
  return p.x >= margin && p.y >= margin && p.x < kWidth - margin && p.y < kHeight - margin;
}

// One renderer per test binary thread: creating the GL context and uploading
// the model costs more than a frame.
struct Rendered {
  Scene scene;
  StereoRenderer renderer;
  StereoFrame frame;
  StereoCalibration calib;
  Rendered(const RigPose& rig, const RenderOptions& options)
      : scene(rig),
        renderer(scene.model.get(), "bumblebee2", kWidth, kHeight, options),
        frame(renderer.render(scene.data.get())),
        calib(renderer.calibration(scene.data.get())) {}
};

// Without shadows: a marker's shadow on a box top would tint one side of its
// edge and move the measured centroid by a tenth of a pixel.
Rendered& oblique() {
  static Rendered r(kObliqueRig, {.shadows = false});
  return r;
}
Rendered& straight_down() {
  static Rendered r(kDownRig, {});
  return r;
}

TEST(RenderCalibration, IntrinsicsAndRigGeometry) {
  const StereoCalibration& c = oblique().calib;
  const double focal = (kHeight / 2.0) / std::tan(kFovy / 2 * M_PI / 180);
  EXPECT_EQ(c.image_size, cv::Size(kWidth, kHeight));
  EXPECT_DOUBLE_EQ(c.fovy_deg, kFovy);
  for (const CameraModel* cam : {&c.left, &c.right}) {
    EXPECT_NEAR(cam->K(0, 0), focal, 1e-9);
    EXPECT_NEAR(cam->K(1, 1), focal, 1e-9);
    EXPECT_DOUBLE_EQ(cam->K(0, 2), (kWidth - 1) / 2.0);
    EXPECT_DOUBLE_EQ(cam->K(1, 2), (kHeight - 1) / 2.0);
    EXPECT_EQ(cv::norm(cam->D), 0.0);
    // OpenCV z (forward) points from the rig at the look-at point.
    const cv::Vec3d z(cam->R_base_cam(0, 2), cam->R_base_cam(1, 2), cam->R_base_cam(2, 2));
    const cv::Vec3d expected = cv::normalize(vec(kObliqueRig.look_at - kObliqueRig.position));
    EXPECT_LT(cv::norm(z - expected), 1e-9);
    // OpenCV y (down) has a negative world z component; x is horizontal.
    EXPECT_LT(cam->R_base_cam(2, 1), 0);
    EXPECT_NEAR(cam->R_base_cam(2, 0), 0, 1e-12);
  }
  // Parallel rig: R = I and the right camera sits at +x of the left one, so
  // the left origin is at x = -baseline in right-camera coordinates.
  EXPECT_LT(cv::norm(c.R - cv::Matx33d::eye()), 1e-9);
  EXPECT_LT(cv::norm(c.T - cv::Vec3d(-kBaseline, 0, 0)), 1e-9);
  EXPECT_NEAR(c.baseline, kBaseline, 1e-12);
  EXPECT_NEAR(cv::norm(c.left.t_base_cam - vec(kObliqueRig.position)), kBaseline / 2, 1e-9);
}

TEST(RenderCalibration, StereoRectifyAcceptsTheCalibrationDirectly) {
  const StereoCalibration& c = oblique().calib;
  cv::Mat R1, R2, P1, P2, Q;
  cv::stereoRectify(cv::Mat(c.left.K), cv::Mat(c.left.D), cv::Mat(c.right.K), cv::Mat(c.right.D), c.image_size,
                    cv::Mat(c.R), cv::Mat(c.T), R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
  // Already rectified: no rotation, and P2 carries -f * baseline.
  EXPECT_LT(cv::norm(R1, cv::Mat::eye(3, 3, CV_64F)), 1e-9);
  EXPECT_NEAR(P2.at<double>(0, 3) / P2.at<double>(0, 0), -kBaseline, 1e-9);
}

TEST(RenderCalibration, ProjectedMarkersMatchRenderedPixels) {
  const Rendered& r = oblique();
  const auto left_found = marker_centroids(r.frame.left);
  const auto right_found = marker_centroids(r.frame.right);
  ASSERT_EQ(left_found.size(), kMarkers.size());
  ASSERT_EQ(right_found.size(), kMarkers.size());

  double worst_px = 0, worst_3d = 0;
  for (const Vec3& marker : kMarkers) {
    const cv::Point2d left_px = project(r.calib.left, vec(marker));
    const cv::Point2d right_px = project(r.calib.right, vec(marker));
    ASSERT_TRUE(inside(left_px, 20) && inside(right_px, 20)) << "marker " << str(marker) << " leaves the image";
    const cv::Point2d left_seen = nearest(left_found, left_px), right_seen = nearest(right_found, right_px);
    EXPECT_LT(cv::norm(left_seen - left_px), 0.3) << "left, marker " << str(marker);
    EXPECT_LT(cv::norm(right_seen - right_px), 0.3) << "right, marker " << str(marker);
    worst_px = std::max({worst_px, cv::norm(left_seen - left_px), cv::norm(right_seen - right_px)});

    // Markers are 0.9-1.4 m away; 0.1 px of disparity is about 2 mm of depth there.
    const cv::Vec3d back = triangulate(r.calib, left_seen, right_seen);
    EXPECT_LT(cv::norm(back - vec(marker)), 0.003) << "marker " << str(marker);
    worst_3d = std::max(worst_3d, cv::norm(back - vec(marker)));
  }
  RecordProperty("worst_reprojection_px", std::to_string(worst_px));
  RecordProperty("worst_triangulation_m", std::to_string(worst_3d));
}

TEST(RenderCalibration, TriangulationInvertsProjection) {
  const StereoCalibration& c = oblique().calib;
  std::vector<cv::Point2d> left_px, right_px;
  for (const Vec3& p : kMarkers) {
    left_px.push_back(project(c.left, vec(p)));
    right_px.push_back(project(c.right, vec(p)));
  }
  const auto points = triangulate(c, left_px, right_px);
  ASSERT_EQ(points.size(), kMarkers.size());
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_LT(cv::norm(points[i] - vec(kMarkers[i])), 1e-6);
  EXPECT_THROW(project(c.left, vec(kObliqueRig.position) + cv::Vec3d(0.5, 0, 0.5)), std::domain_error);
}

TEST(RenderCalibration, TileCornersFoundWhereProjected) {
  const Rendered& r = oblique();
  for (const auto& [image, cam] : {std::pair{&r.frame.left, &r.calib.left}, std::pair{&r.frame.right, &r.calib.right}}) {
    cv::Mat gray;
    cv::cvtColor(*image, gray, cv::COLOR_BGR2GRAY);
    for (const Vec3& corner : tile_corners()) {
      const cv::Point2d expected = project(*cam, vec(corner));
      // Start off the corner so cornerSubPix has to find it.
      std::vector<cv::Point2f> refined{cv::Point2f(static_cast<float>(expected.x + 2.5), static_cast<float>(expected.y - 2.0))};
      cv::cornerSubPix(gray, refined, cv::Size(5, 5), cv::Size(-1, -1),
                       cv::TermCriteria(cv::TermCriteria::EPS + cv::TermCriteria::COUNT, 100, 0.001));
      EXPECT_LT(cv::norm(cv::Point2d(refined[0]) - expected), 0.6) << "tile corner " << str(corner);
    }
  }
}

TEST(RenderCalibration, PrincipalPointIsTheImageCentreInOpenCvPixels) {
  // A marker straight below the left camera: MuJoCo draws it where the
  // optical axis meets the image. With (width-1)/2, (height-1)/2 the blob is
  // symmetric about that point; width/2 would be half a pixel off.
  const Rendered& r = straight_down();
  const auto found = marker_centroids(r.frame.left);
  const cv::Point2d centre((kWidth - 1) / 2.0, (kHeight - 1) / 2.0);
  const cv::Point2d seen = nearest(found, centre);
  EXPECT_LT(std::abs(seen.x - centre.x), 0.1);
  EXPECT_LT(std::abs(seen.y - centre.y), 0.1);
  EXPECT_LT(cv::norm(project(r.calib.left, {kDownRig.position.x - kBaseline / 2, 0, kFloorZ + 0.3}) - centre), 1e-9);
}

TEST(RenderDepth, FrontoParallelFloorAtOneMetre) {
  const Rendered& r = straight_down();
  EXPECT_NEAR(r.renderer.near_clip(), 0.05, 1e-7);  // znear * extent
  EXPECT_NEAR(r.renderer.far_clip(), 5.0, 1e-6);
  const double expected = kDownRig.position.z - kFloorZ;  // 1 m
  double worst = 0;
  for (const cv::Mat* depth : {&r.frame.left_depth, &r.frame.right_depth}) {
    ASSERT_EQ(depth->type(), CV_32FC1);
    // Floor pixels away from the axis marker and its shadow.
    for (const cv::Point px : {cv::Point(20, 20), cv::Point(1000, 30), cv::Point(100, 700), cv::Point(900, 740),
                               cv::Point(300, 500)}) {
      const double z = depth->at<float>(px);
      EXPECT_NEAR(z, expected, 1e-4) << "pixel " << px;
      worst = std::max(worst, std::abs(z - expected));
    }
  }
  RecordProperty("worst_depth_error_m", std::to_string(worst));
}

// Depth of the floor plane z = kFloorZ seen through image point (u, v) of `cam`.
double floor_depth(const CameraModel& cam, double u, double v) {
  const cv::Vec3d ray = cam.K.inv() * cv::Vec3d(u, v, 1.0);  // camera frame, ray z = 1
  const cv::Vec3d ray_base = cam.R_base_cam * ray;
  return (kFloorZ - cam.t_base_cam[2]) / ray_base[2];
}

// Floor pixels clear of every object and shadow, from near the top (far,
// grazing) to the bottom (near) of the oblique view.
const std::vector<cv::Point> kObliqueFloorPixels = {cv::Point(100, 100), cv::Point(980, 60), cv::Point(250, 450),
                                                    cv::Point(512, 600), cv::Point(50, 700),  cv::Point(950, 700)};

TEST(RenderDepth, ObliqueFloorWithMultisampling) {
  // With multisampling the depth of a pixel is that of one of its samples, not
  // of its centre, so on a slanted surface it may be off by up to half a
  // pixel's worth of depth change (docs/rendering.md).
  const Rendered& r = oblique();
  const CameraModel& cam = r.calib.left;
  for (const cv::Point& px : kObliqueFloorPixels) {
    const double z = floor_depth(cam, px.x, px.y);
    const double per_pixel = std::abs(floor_depth(cam, px.x, px.y + 0.5) - floor_depth(cam, px.x, px.y - 0.5));
    EXPECT_NEAR(r.frame.left_depth.at<float>(px), z, 0.5 * per_pixel + 1e-4) << "pixel " << px;
  }
}

TEST(RenderDepth, ObliqueFloorWithoutMultisamplingIsThePixelCentre) {
  Scene scene(kObliqueRig, {.offsamples = 0});
  StereoRenderer renderer(scene.model.get(), "bumblebee2", kWidth, kHeight);
  const StereoFrame frame = renderer.render(scene.data.get());
  const StereoCalibration calib = renderer.calibration(scene.data.get());
  double worst = 0;
  for (const auto& [depth, cam] : {std::pair{&frame.left_depth, &calib.left}, std::pair{&frame.right_depth, &calib.right}})
    for (const cv::Point& px : kObliqueFloorPixels) {
      const double z = floor_depth(*cam, px.x, px.y), rendered = depth->at<float>(px);
      EXPECT_NEAR(rendered, z, 1e-4) << "pixel " << px;  // 0.1 mm at 1.2-1.8 m
      worst = std::max(worst, std::abs(rendered - z));
    }
  RecordProperty("worst_oblique_depth_error_m", std::to_string(worst));
}

TEST(RenderDepth, FormulaAndEmptyPixels) {
  EXPECT_DOUBLE_EQ(depth_from_buffer(0.0, 0.05, 5.0), 0.05);
  EXPECT_NEAR(depth_from_buffer(1.0, 0.05, 5.0), 5.0, 1e-12);
  // Looking up at nothing gives no depth: put the rig under the floor looking down.
  Scene scene(RigPose{{0.5, 0, -1.0}, {0.5, 0, -2.0}});
  StereoRenderer renderer(scene.model.get(), "bumblebee2", kWidth, kHeight, {.shadows = true, .reflections = true,
                                                                               .skybox = false});
  const StereoFrame frame = renderer.render(scene.data.get());
  EXPECT_EQ(cv::countNonZero(frame.left_depth), 0);
}

TEST(RenderImage, ColoursAreBgrAndRowsTopDown) {
  const Rendered& r = oblique();
  ASSERT_EQ(r.frame.left.type(), CV_8UC3);
  // The red box's side faces the camera below its top-centre marker.
  const cv::Point2d top = project(r.calib.left, {0.45 + 0.04, 0.12, -0.21});
  const cv::Vec3b bgr = r.frame.left.at<cv::Vec3b>(cv::Point(static_cast<int>(top.x), static_cast<int>(top.y)));
  EXPECT_GT(bgr[2], 2 * bgr[0]) << "red box not red at " << top;
  EXPECT_GT(bgr[2], 2 * bgr[1]);
  // The blue box is at -y, i.e. left in the image for a camera looking along -x.
  const cv::Point2d blue = project(r.calib.left, {0.60, -0.15, -0.225});
  EXPECT_LT(blue.x, kWidth / 2.0);
  const cv::Vec3b b = r.frame.left.at<cv::Vec3b>(cv::Point(static_cast<int>(blue.x), static_cast<int>(blue.y)));
  EXPECT_GT(b[0], 2 * b[2]) << "blue box not blue at " << blue;
  EXPECT_DOUBLE_EQ(r.frame.time, r.scene.data->time);
}

TEST(RenderDeterminism, SameStateSameImages) {
  for (Rendered* r : {&oblique(), &straight_down()}) {
    const StereoFrame again = r->renderer.render(r->scene.data.get());
    EXPECT_EQ(cv::norm(again.left, r->frame.left, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(again.right, r->frame.right, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(again.left_depth, r->frame.left_depth, cv::NORM_INF), 0);
    EXPECT_EQ(cv::norm(again.right_depth, r->frame.right_depth, cv::NORM_INF), 0);
    // The left and right views differ (the rig really has a baseline).
    EXPECT_GT(cv::norm(again.left, again.right, cv::NORM_L1), 0);
  }
  // Reusing a frame's buffers gives the same pixels in the same memory.
  Rendered& r = oblique();
  StereoFrame reused = r.renderer.render(r.scene.data.get());
  const uchar* left_memory = reused.left.data;
  const float* depth_memory = reused.right_depth.ptr<float>();
  r.renderer.render(r.scene.data.get(), reused);
  EXPECT_EQ(reused.left.data, left_memory);
  EXPECT_EQ(reused.right_depth.ptr<float>(), depth_memory);
  EXPECT_EQ(cv::norm(reused.left, r.frame.left, cv::NORM_INF), 0);
}

TEST(RenderThreads, WorkerThreadWithItsOwnContextRendersTheSameFrame) {
  const Rendered& r = straight_down();  // with shadows: two more passes that must agree
  StereoFrame from_worker;
  std::shared_ptr<OffscreenContext> worker_context;
  std::thread worker([&] {
    worker_context = thread_offscreen_context();
    StereoRenderer renderer(r.scene.model.get(), "bumblebee2", kWidth, kHeight);
    from_worker = renderer.render(r.scene.data.get());
  });
  worker.join();
  EXPECT_NE(worker_context, thread_offscreen_context());
  EXPECT_EQ(cv::norm(from_worker.left, r.frame.left, cv::NORM_INF), 0);
  EXPECT_EQ(cv::norm(from_worker.right_depth, r.frame.right_depth, cv::NORM_INF), 0);
}

TEST(RenderThreads, ARendererRefusesAForeignThread) {
  Rendered& r = oblique();
  bool refused = false;
  std::thread other([&] {
    try {
      r.renderer.render(r.scene.data.get());
    } catch (const std::logic_error&) {
      refused = true;
    }
  });
  other.join();
  EXPECT_TRUE(refused);
}

TEST(RenderErrors, MissingCamerasAndSmallBuffer) {
  const Model no_rig = compile(scene_xml(kObliqueRig, {.with_rig = false}));
  EXPECT_THROW(StereoRenderer(no_rig.get(), "bumblebee2", kWidth, kHeight), std::invalid_argument);
  const Model with_rig = compile(scene_xml(kObliqueRig));
  EXPECT_THROW(StereoRenderer(with_rig.get(), "stereo_head", kWidth, kHeight), std::invalid_argument);
  const Model small = compile(scene_xml(kObliqueRig, {.offwidth = 640, .offheight = 480}));
  try {
    StereoRenderer renderer(small.get(), "bumblebee2", kWidth, kHeight);
    ADD_FAILURE() << "a 640x480 off-screen buffer accepted a 1024x768 image";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("640x480"), std::string::npos) << e.what();
  }
  // A smaller image than the buffer is fine, and its intrinsics follow the image.
  StereoRenderer renderer(small.get(), "bumblebee2", 321, 240);
  Data d(mj_makeData(small.get()));
  mj_forward(small.get(), d.get());
  const StereoFrame frame = renderer.render(d.get());
  EXPECT_EQ(frame.left.size(), cv::Size(321, 240));
  EXPECT_DOUBLE_EQ(renderer.calibration(d.get()).left.K(0, 2), 160.0);
}

class RenderFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("oac_test_render_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(RenderFiles, CalibrationRoundTrip) {
  const StereoCalibration& c = oblique().calib;
  save_calibration(c, dir_ / "calib.yaml");
  const StereoCalibration back = load_calibration(dir_ / "calib.yaml");
  EXPECT_EQ(back.image_size, c.image_size);
  EXPECT_DOUBLE_EQ(back.fovy_deg, c.fovy_deg);
  EXPECT_DOUBLE_EQ(back.baseline, c.baseline);
  EXPECT_LT(cv::norm(back.left.K - c.left.K), 1e-12);
  EXPECT_LT(cv::norm(back.right.K - c.right.K), 1e-12);
  EXPECT_LT(cv::norm(back.left.D - c.left.D), 1e-12);
  EXPECT_LT(cv::norm(back.R - c.R), 1e-12);
  EXPECT_LT(cv::norm(back.T - c.T), 1e-12);
  EXPECT_LT(cv::norm(back.left.R_base_cam - c.left.R_base_cam), 1e-12);
  EXPECT_LT(cv::norm(back.right.t_base_cam - c.right.t_base_cam), 1e-12);

  // Other tools read it with plain FileStorage under the documented keys.
  cv::FileStorage fs((dir_ / "calib.yaml").string(), cv::FileStorage::READ);
  cv::Mat K1, T;
  fs["K1"] >> K1;
  fs["T"] >> T;
  EXPECT_EQ(K1.size(), cv::Size(3, 3));
  EXPECT_NEAR(T.at<double>(0), -kBaseline, 1e-12);
  for (const char* key : {"image_width", "image_height", "D1", "K2", "D2", "R", "baseline", "R_base_left",
                          "t_base_left", "R_base_right", "t_base_right", "fovy_deg"})
    EXPECT_FALSE(fs[key].empty()) << key;
}

TEST_F(RenderFiles, LoadingABrokenCalibrationNamesTheKey) {
  {
    cv::FileStorage fs((dir_ / "broken.yaml").string(), cv::FileStorage::WRITE);
    fs << "image_width" << 1024 << "image_height" << 768 << "K1" << cv::Mat::eye(2, 2, CV_64F);
  }
  try {
    load_calibration(dir_ / "broken.yaml");
    ADD_FAILURE() << "broken calibration loaded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("K1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(load_calibration(dir_ / "missing.yaml"), std::runtime_error);
}

TEST_F(RenderFiles, DepthPngIsSixteenBitMillimetres) {
  cv::Mat depth(2, 3, CV_32FC1);
  depth.at<float>(0, 0) = 1.2344f;   // -> 1234 mm
  depth.at<float>(0, 1) = 0.0f;      // no depth stays 0
  depth.at<float>(0, 2) = 70.0f;     // beyond 65.535 m: no depth
  depth.at<float>(1, 0) = 0.0506f;   // -> 51 mm
  depth.at<float>(1, 1) = 65.535f;
  depth.at<float>(1, 2) = std::nanf("");
  save_depth_png(depth, dir_ / "depth.png");
  const cv::Mat raw = cv::imread((dir_ / "depth.png").string(), cv::IMREAD_ANYDEPTH);
  ASSERT_EQ(raw.type(), CV_16UC1);
  EXPECT_EQ(raw.at<std::uint16_t>(0, 0), 1234);
  EXPECT_EQ(raw.at<std::uint16_t>(0, 1), 0);
  EXPECT_EQ(raw.at<std::uint16_t>(0, 2), 0);
  EXPECT_EQ(raw.at<std::uint16_t>(1, 0), 51);
  EXPECT_EQ(raw.at<std::uint16_t>(1, 1), 65535);
  EXPECT_EQ(raw.at<std::uint16_t>(1, 2), 0);
  const cv::Mat back = load_depth_png(dir_ / "depth.png");
  EXPECT_NEAR(back.at<float>(0, 0), 1.234f, 1e-6);
  EXPECT_EQ(back.at<float>(0, 1), 0.0f);
}

TEST_F(RenderFiles, RenderedFrameRoundTrip) {
  const StereoFrame& frame = oblique().frame;
  save_stereo_frame(frame, dir_ / "frames", "000000");
  const cv::Mat left = cv::imread((dir_ / "frames" / "000000_left.png").string(), cv::IMREAD_COLOR);
  EXPECT_EQ(cv::norm(left, frame.left, cv::NORM_INF), 0);
  const cv::Mat depth = load_depth_png(dir_ / "frames" / "000000_right_depth.png");
  ASSERT_EQ(depth.size(), frame.right_depth.size());
  cv::Mat diff;
  cv::absdiff(depth, frame.right_depth, diff);
  double worst = 0;
  cv::minMaxLoc(diff, nullptr, &worst);
  EXPECT_LE(worst, 0.0005 + 1e-6);  // rounding to the millimetre
  EXPECT_TRUE(std::filesystem::exists(dir_ / "frames" / "000000_right.png"));
  EXPECT_TRUE(std::filesystem::exists(dir_ / "frames" / "000000_left_depth.png"));
}

}  // namespace
