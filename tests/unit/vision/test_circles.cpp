// The 3D circle detector of paper [B] (vision/circles.hpp): conic algebra,
// significance on synthetic primitives, the ellipse fit on a near-circle, and
// the brim of a rendered cup recovered in 3D from stereo perception.
//
// CIRCLES_DEBUG=<dir> writes pictures of the rendered cases (primitives, 2D
// contours, detected circles). The disabled test MeasureRenderedPoses prints
// the accuracy over upright and tilted vessels:
//   test_circles --gtest_also_run_disabled_tests --gtest_filter='*Measure*'
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "sim/objects.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"
#include "vision/circles.hpp"
#include "vision/draw.hpp"
#include "vision/perceive.hpp"

namespace {

using namespace oac;
using namespace oac::vision;

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

double orientation_difference(double a, double b) {
  double d = std::fmod(std::abs(a - b), kPi);
  return std::min(d, kPi - d);
}

cv::Point2d ellipse_point(const Ellipse2D& e, double t) {
  const double x = e.semi_major * std::cos(t), y = e.semi_minor * std::sin(t);
  return e.centre + cv::Point2d(std::cos(e.angle) * x - std::sin(e.angle) * y,
                                std::sin(e.angle) * x + std::cos(e.angle) * y);
}

// Tangent orientation of the ellipse at eccentric anomaly t, reduced to [0, pi).
double ellipse_tangent(const Ellipse2D& e, double t) {
  const double x = -e.semi_major * std::sin(t), y = e.semi_minor * std::cos(t);
  double a = std::atan2(std::sin(e.angle) * x + std::cos(e.angle) * y, std::cos(e.angle) * x - std::sin(e.angle) * y);
  a = std::fmod(a, kPi);
  return a < 0 ? a + kPi : a;
}

void expect_same_ellipse(const Ellipse2D& got, const Ellipse2D& want, double tol_px, double tol_angle) {
  EXPECT_NEAR(got.centre.x, want.centre.x, tol_px);
  EXPECT_NEAR(got.centre.y, want.centre.y, tol_px);
  EXPECT_NEAR(got.semi_major, want.semi_major, tol_px);
  EXPECT_NEAR(got.semi_minor, want.semi_minor, tol_px);
  if (want.semi_major - want.semi_minor > 1e-3 * want.semi_major) {
    EXPECT_LT(orientation_difference(got.angle, want.angle), tol_angle);
  }
}

const std::vector<Ellipse2D>& known_ellipses() {
  static const std::vector<Ellipse2D> e = {
      {{400, 300}, 60, 60, 0},          // a circle
      {{512.3, 384.7}, 80, 30, 0.3},    // eccentric
      {{120, 650}, 45, 40, 1.2},        // near-circle
      {{700, 200}, 100, 20, 2.6},       // very eccentric, angle past pi/2
      {{300, 500}, 50, 35, kPi / 2},    // vertical major axis
  };
  return e;
}

TEST(Conic, CentreAxesAndAngleRoundTrip) {
  for (const Ellipse2D& e : known_ellipses()) {
    const Conic q = conic_from_ellipse(e);
    // Points of the ellipse satisfy eq. (1); its centre is inside (negative).
    for (double t = 0; t < 2 * kPi; t += 0.4) EXPECT_NEAR(q.evaluate(ellipse_point(e, t)), 0, 1e-9);
    EXPECT_LT(q.evaluate(e.centre), 0);
    const cv::Point2d c = conic_centre(q);  // [B] §2.3's formula
    EXPECT_NEAR(c.x, e.centre.x, 1e-9);
    EXPECT_NEAR(c.y, e.centre.y, 1e-9);
    // Scale and sign of a conic are free.
    Conic scaled = q;
    for (double* v : {&scaled.a, &scaled.b, &scaled.c, &scaled.d, &scaled.f, &scaled.g}) *v *= -37.5;
    const auto back = ellipse_from_conic(scaled);
    ASSERT_TRUE(back.has_value());
    expect_same_ellipse(*back, e, 1e-6, 1e-6);
  }
  // A hyperbola and an empty conic are not ellipses.
  EXPECT_FALSE(ellipse_from_conic({1, 0, -1, 0, 0, -1}).has_value());
  EXPECT_FALSE(ellipse_from_conic({1, 0, 1, 0, 0, 1}).has_value());
}

TEST(Conic, RotatedRectConventionMatchesFitEllipse) {
  for (const Ellipse2D& e : known_ellipses()) {
    std::vector<cv::Point2f> pts;
    for (int k = 0; k < 60; ++k) {
      const cv::Point2d p = ellipse_point(e, 2 * kPi * k / 60);
      pts.emplace_back(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    expect_same_ellipse(ellipse_from_rotated_rect(cv::fitEllipseDirect(pts)), e, 0.1, 0.2 * kDeg);  // float arithmetic
    const auto via_conic = ellipse_from_conic(conic_from_rotated_rect(cv::fitEllipse(pts)));
    ASSERT_TRUE(via_conic.has_value());
    expect_same_ellipse(*via_conic, e, 0.1, 0.2 * kDeg);
  }
}

TEST(Conic, ThroughFivePoints) {
  for (const Ellipse2D& e : known_ellipses()) {
    std::array<cv::Point2d, 5> pts;
    for (int k = 0; k < 5; ++k) pts[static_cast<std::size_t>(k)] = ellipse_point(e, 80.0 * k * kDeg + 0.1);
    const auto got = ellipse_from_conic(conic_through_five_points(pts));
    ASSERT_TRUE(got.has_value());
    expect_same_ellipse(*got, e, 1e-6, 1e-6);
  }
}

TEST(Conic, ClosestPointTangentAndPerimeter) {
  for (const Ellipse2D& e : known_ellipses()) {
    for (double t = 0.05; t < 2 * kPi; t += 0.5) {
      // A point 3 px off the curve along its normal, outside and inside
      // (inside only where the curvature radius exceeds 3 px).
      const cv::Point2d on = ellipse_point(e, t);
      const double tan = ellipse_tangent(e, t);
      const cv::Point2d normal(-std::sin(tan), std::cos(tan));
      for (double off : {3.0, -3.0}) {
        const EllipsePoint q = closest_point_on_ellipse(e, on + off * normal);
        EXPECT_NEAR(q.distance, 3.0, 1e-6);
        EXPECT_NEAR(cv::norm(q.point - on), 0, 1e-5);
        EXPECT_LT(orientation_difference(q.tangent_orientation, tan), 1e-6);
      }
    }
    // The centre of a circle is equidistant from all of it.
    if (e.semi_major == e.semi_minor) {
      EXPECT_NEAR(closest_point_on_ellipse(e, e.centre).distance, e.semi_major, 1e-9);
    }
    // Perimeter against a fine polygon.
    double length = 0;
    for (int k = 0; k < 20000; ++k) length += cv::norm(ellipse_point(e, 2 * kPi * (k + 1) / 20000) - ellipse_point(e, 2 * kPi * k / 20000));
    EXPECT_NEAR(ellipse_perimeter(e), length, 1e-4 * length);
  }
}

// ---- Significance on synthetic primitives ----

// Primitives every `spacing` px of arc length along the ellipse from anomaly
// 0 until `fraction` of the perimeter is walked, at `offset` px along the
// normal and `turn` off the tangent.
std::vector<Primitive2D> arc_primitives(const Ellipse2D& e, double fraction, double offset = 0, double turn = 0,
                                        double spacing = 5) {
  std::vector<Primitive2D> out;
  const double perimeter = ellipse_perimeter(e);
  double walked = 0, next = 0;
  cv::Point2d prev = ellipse_point(e, 0);
  for (int k = 0; k <= 100000 && walked <= fraction * perimeter; ++k) {
    const double t = 2 * kPi * k / 100000;
    const cv::Point2d p = ellipse_point(e, t);
    walked += cv::norm(p - prev);
    prev = p;
    if (walked + 1e-9 < next || walked > fraction * perimeter - spacing / 2) continue;
    next += spacing;
    const double tan = ellipse_tangent(e, t);
    Primitive2D prim;
    prim.position = p + offset * cv::Point2d(-std::sin(tan), std::cos(tan));
    prim.orientation = std::fmod(tan + turn + kPi, kPi);
    prim.magnitude = 50;
    out.push_back(prim);
  }
  return out;
}

TEST(Significance, ArcCoverageAgainstAlpha3) {
  const Ellipse2D e{{500, 380}, 70, 45, 0.4};
  const SignificanceParams p;  // α1 = 1 px, α2 = 10°, patch 5 px
  const double s70 = ellipse_significance(e, arc_primitives(e, 0.70), p);
  const double s50 = ellipse_significance(e, arc_primitives(e, 0.50), p);
  EXPECT_NEAR(s70, 0.70, 0.03);
  EXPECT_NEAR(s50, 0.50, 0.03);
  EXPECT_GT(s70, 0.6);  // α3
  EXPECT_LT(s50, 0.6);
  // A full edge is covered once: at most 1.
  EXPECT_NEAR(ellipse_significance(e, arc_primitives(e, 1.0), p), 1.0, 0.03);
}

TEST(Significance, DoubleEdgeAndDenseSamplingDoNotInflate) {
  const Ellipse2D e{{400, 300}, 50, 50, 0};
  const SignificanceParams p;
  const double single = ellipse_significance(e, arc_primitives(e, 0.5), p);
  // A second edge 0.6 px outside the first (both within α1) over the same arc,
  // and the same arc sampled three times as densely.
  auto doubled = arc_primitives(e, 0.5, 0.0);
  for (const auto& q : arc_primitives(e, 0.5, 0.6)) doubled.push_back(q);
  const auto dense = arc_primitives(e, 0.5, 0.0, 0.0, 5.0 / 3.0);
  EXPECT_NEAR(ellipse_significance(e, doubled, p), single, 0.01);
  EXPECT_NEAR(ellipse_significance(e, dense, p), single, 0.02);
  EXPECT_LT(ellipse_significance(e, doubled, p), 0.55);
}

TEST(Significance, OffsetOrMisorientedPrimitivesDoNotSupport) {
  const Ellipse2D e{{600, 400}, 80, 55, 2.0};
  const SignificanceParams p;
  EXPECT_GT(ellipse_significance(e, arc_primitives(e, 1.0, 0.8), p), 0.95);          // within α1
  EXPECT_EQ(ellipse_significance(e, arc_primitives(e, 1.0, 2.0), p), 0.0);           // 2 px off (eq. 2)
  EXPECT_EQ(ellipse_significance(e, arc_primitives(e, 1.0, -2.0), p), 0.0);          // 2 px inside
  EXPECT_GT(ellipse_significance(e, arc_primitives(e, 1.0, 0, 8 * kDeg), p), 0.95);  // within α2
  EXPECT_EQ(ellipse_significance(e, arc_primitives(e, 1.0, 0, 20 * kDeg), p), 0.0);  // 20° off (eq. 3)
  EXPECT_EQ(ellipse_significance(e, arc_primitives(e, 1.0, 0, -20 * kDeg), p), 0.0);
}

// ---- The ellipse fit on a near-circle ----

TEST(FitEllipse, DirectFitOnAHeadOnCircleAndItsArcs) {
  // A circle seen head on: the ellipse-specific fit must neither blow up nor
  // pick a spurious orientation's axes, on the whole circle and on a 120° arc,
  // with 0.1 px noise.
  const Ellipse2D circle{{512, 384}, 40, 40, 0};
  for (double span : {2 * kPi, 2 * kPi / 3}) {
    std::vector<cv::Point2d> pts;
    for (int k = 0; k < 40; ++k) {
      const double t = span * k / 40;
      const double noise = 0.1 * std::sin(7.3 * k);
      pts.push_back(circle.centre + (40 + noise) * cv::Point2d(std::cos(t), std::sin(t)));
    }
    const auto e = fit_ellipse(pts);
    ASSERT_TRUE(e.has_value());
    EXPECT_NEAR(e->centre.x, 512, span > kPi ? 0.1 : 1.5);
    EXPECT_NEAR(e->centre.y, 384, span > kPi ? 0.1 : 1.5);
    EXPECT_NEAR(e->semi_major, 40, span > kPi ? 0.1 : 1.5);
    EXPECT_NEAR(e->semi_minor, 40, span > kPi ? 0.1 : 1.5);
  }
  // Degenerate: collinear points give no ellipse.
  std::vector<cv::Point2d> line;
  for (int k = 0; k < 10; ++k) line.push_back({100.0 + 5 * k, 200.0 + 2 * k});
  EXPECT_FALSE(fit_ellipse(line).has_value());
}

// ---- 3D pieces ----

TEST(Circle3D, ParametricFormAndProjection) {
  Circle3D c;
  c.centre = {0.5, 0.0, -0.15};
  c.normal = {0, 0, 1};
  c.u = {1, 0, 0};
  c.radius = 0.04;
  for (double t = 0; t < 2 * kPi; t += 0.7) {
    const cv::Vec3d X = c.point_at(t);
    EXPECT_NEAR(cv::norm(X - c.centre), 0.04, 1e-12);
    EXPECT_NEAR((X - c.centre).dot(c.normal), 0, 1e-12);
  }
  render::CameraModel cam;
  cam.K = render::mujoco_intrinsics(43, 1024, 768);
  const cv::Vec3d eye(1.05, -0.30, 0.45), at(0.45, 0, -0.22);
  const cv::Vec3d z = (at - eye) / cv::norm(at - eye);
  cv::Vec3d x = z.cross(cv::Vec3d(0, 0, 1));
  x /= cv::norm(x);
  const cv::Vec3d y = z.cross(x);
  cam.R_base_cam = cv::Matx33d(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]);
  cam.t_base_cam = eye;
  const auto q = project_circle(c, cam);
  ASSERT_TRUE(q.has_value());
  // Every projected point of the circle lies on the conic (a projected circle is exactly a conic).
  const auto e = ellipse_from_conic(*q);
  ASSERT_TRUE(e.has_value());
  for (double t = 0.3; t < 2 * kPi; t += 0.5)
    EXPECT_LT(closest_point_on_ellipse(*e, render::project(cam, c.point_at(t))).distance, 1e-6);
  // Back onto the plane: the circle is recovered from its own projection
  // (centre up to the small perspective shift of the ellipse centre).
  Plane3D plane{c.centre, c.normal, 0};
  std::vector<cv::Point2d> rim;
  for (int k = 0; k < 12; ++k) rim.push_back(render::project(cam, c.point_at(k * kPi / 6)));
  const auto back = circle_on_plane(*e, rim, plane, cam);
  ASSERT_TRUE(back.has_value());
  EXPECT_LT(cv::norm(back->centre - c.centre), 0.002);
  EXPECT_NEAR(back->radius, 0.04, 0.002);
}

TEST(Circle3D, PlaneFitDownweightsUncertainPoints) {
  // Points of a horizontal circle, precise (0.2 mm) except three placed 2 cm
  // off the plane whose covariance says they are poor along z: they must not tilt the plane.
  std::vector<Primitive3D> pts;
  for (int k = 0; k < 16; ++k) {
    Primitive3D p;
    const double t = 2 * kPi * k / 16;
    p.position = Eigen::Vector3d(0.5 + 0.05 * std::cos(t), 0.05 * std::sin(t), -0.2);
    p.position_covariance = Eigen::Matrix3d::Identity() * 4e-8;
    if (k % 5 == 0) {
      p.position.z() += 0.02;
      p.position_covariance(2, 2) = 4e-4;  // 2 cm sigma along z
    }
    pts.push_back(p);
  }
  std::vector<const Primitive3D*> ptrs;
  for (const auto& p : pts) ptrs.push_back(&p);
  const auto plane = fit_plane(ptrs, cv::Vec3d(1, 0, 1));
  ASSERT_TRUE(plane.has_value());
  EXPECT_GT(plane->normal[2], std::cos(0.5 * kDeg));  // up, towards the "camera" above
  EXPECT_NEAR(plane->point[2], -0.2, 0.001);
}

// ---- Rendered vessels ----

struct Vessel {
  std::string type;
  double radius, height;     // brim outer radius, height (the type's parameters)
  double wall;
  cv::Vec3d base;            // bottom centre when upright (z on the floor)
  double tilt_deg = 0;       // about the base frame's X axis through the base
  double yaw_deg = 0;
};

struct BrimTruth {
  cv::Vec3d centre, normal;
  double outer_radius, inner_radius;
};

std::array<double, 4> vessel_quat(const Vessel& v) {
  // yaw about Z, then tilt about X: q = q_tilt * q_yaw
  const double hy = v.yaw_deg * kDeg / 2, ht = v.tilt_deg * kDeg / 2;
  const double yw = std::cos(hy), yz = std::sin(hy), tw = std::cos(ht), tx = std::sin(ht);
  return {tw * yw, tx * yw, tx * yz, tw * yz};
}

cv::Vec3d rotate(const std::array<double, 4>& q, const cv::Vec3d& v) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const cv::Matx33d R(1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),
                      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
                      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y));
  return R * v;
}

struct RenderedVessel {
  Vessel vessel;
  BrimTruth truth;
  render::StereoFrame frame;
  render::StereoCalibration calib;
  SceneRepresentation scene;
};

std::unique_ptr<RenderedVessel> render_vessel(const Vessel& v) {
  auto out = std::make_unique<RenderedVessel>();
  out->vessel = v;
  sim::WorkcellSpec spec;
  spec.scene.storage_box = false;
  // The reflex scenarios' camera (scenarios/grasp_reflex/complex/*.yaml).
  spec.camera.lens = "43deg";
  spec.camera.position = {1.05, -0.30, 0.45};
  spec.camera.look_at = {0.45, 0.0, -0.22};
  sim::ObjectInstance o = sim::make_instance(*sim::find_object_type(v.type), "vessel");
  o.size["radius"] = v.radius;
  o.size["height"] = v.height;
  o.size["wall"] = v.wall;
  if (o.size.count("base_radius")) o.size["base_radius"] = std::min(o.size["base_radius"], v.radius);
  const auto q = vessel_quat(v);
  // A tilted vessel rests on the rim of its foot.
  const double foot = o.size.count("base_radius") ? o.size["base_radius"] : v.radius;
  cv::Vec3d base = v.base + cv::Vec3d(0, 0, foot * std::sin(std::abs(v.tilt_deg) * kDeg) + 0.0005);
  o.pose.pos = {base[0], base[1], base[2]};
  o.pose.quat = q;
  o.fixed = true;
  spec.scene.objects = {o};
  sim::Workcell wc = sim::make_workcell(spec, 0);
  sim::DataPtr data = sim::make_data(wc.model.get());
  mj_forward(wc.model.get(), data.get());
  render::StereoRenderer renderer(wc.model.get(), spec.camera.name, spec.camera.width, spec.camera.height);
  out->frame = renderer.render(data.get());
  out->calib = renderer.calibration(data.get());
  // The brim is the top of the wall (sim/objects_geometry.cpp add_wall): its outer
  // face's polygon has apothem `radius`, the inner face `radius - wall`.
  out->truth.centre = base + rotate(q, cv::Vec3d(0, 0, v.height));
  out->truth.normal = rotate(q, cv::Vec3d(0, 0, 1));
  out->truth.outer_radius = v.radius;
  out->truth.inner_radius = v.radius - v.wall;
  out->scene = perceive(out->frame, out->calib);
  return out;
}

struct BrimError {
  bool found = false;
  double centre = 0, radius = 0, normal_deg = 0;  // radius: against the nearer of the outer and inner face
  int false_circles = 0;
  int detections = 0;
};

// The detection nearest the brim (by centre); others count as false circles
// unless they are also on the brim (the inner and outer edge of the rim, or
// the lid of a can: same axis, within 2 cm).
BrimError score(const std::vector<DetectedCircle>& found, const BrimTruth& truth) {
  BrimError err;
  err.detections = static_cast<int>(found.size());
  double best = 1e9;
  for (const auto& d : found) {
    const double dc = cv::norm(d.circle.centre - truth.centre);
    if (dc < best) {
      best = dc;
      err.centre = dc;
      err.radius = std::min(std::abs(d.circle.radius - truth.outer_radius), std::abs(d.circle.radius - truth.inner_radius));
      err.normal_deg = std::acos(std::min(1.0, std::abs(d.circle.normal.dot(truth.normal)))) / kDeg;
    }
  }
  err.found = best < 0.02 && err.radius < 0.01 && err.normal_deg < 15;
  for (const auto& d : found) {
    const cv::Vec3d off = d.circle.centre - truth.centre;
    const double along = off.dot(truth.normal);
    const double across = cv::norm(off - along * truth.normal);
    if (!(across < 0.01 && std::abs(along) < 0.02)) ++err.false_circles;
  }
  return err;
}

void dump(const RenderedVessel& r, const std::vector<DetectedCircle>& found, const std::string& name) {
  const char* dir = std::getenv("CIRCLES_DEBUG");
  if (!dir) return;
  cv::Mat img = draw_primitives(r.frame.left, r.scene.left, &r.scene.left_links);
  const auto contours = contours_2d(r.scene.left, r.scene.left_links);
  for (std::size_t k = 0; k < contours.size(); ++k) {
    std::vector<cv::Point2d> pts;
    for (int i : contours[k].primitives) pts.push_back(r.scene.left[static_cast<std::size_t>(i)].position);
    const cv::Scalar colours[] = {{255, 80, 80}, {80, 255, 80}, {80, 80, 255}, {255, 0, 255}, {0, 200, 255}};
    draw_contour(img, pts, colours[k % 5]);
  }
  draw_circles(img, found, r.calib);
  cv::imwrite(std::string(dir) + "/" + name + ".png", img);
  cv::Mat plain = r.frame.left.clone();
  draw_circles(plain, found, r.calib);
  cv::imwrite(std::string(dir) + "/" + name + "_circles.png", plain);
}

TEST(DetectCircles, BrimOfARenderedCup) {
  // An upright cup (flared, radius 42 mm at the brim) about 0.95 m from the
  // left camera of the reflex rig.
  const Vessel cup{"cup", 0.042, 0.080, 0.003, {0.50, 0.02, sim::CellLayout::floor_z}};
  const auto r = render_vessel(cup);
  const double distance = cv::norm(r->truth.centre - r->calib.left.t_base_cam);
  EXPECT_GT(distance, 0.8);
  EXPECT_LT(distance, 1.2);
  CircleTimings t;
  const auto found = detect_circles(r->scene, r->calib, {}, &t);
  dump(*r, found, "cup");
  const BrimError err = score(found, r->truth);
  ASSERT_TRUE(err.found) << found.size() << " circles, nearest centre error " << err.centre << "; " << t.contours
                         << " contours, " << t.merged << " merged, " << t.fitted << " fitted, " << t.verified
                         << " verified, " << t.with_3d << " in 3D, " << t.groups << " groups";
  EXPECT_LT(err.centre, 0.005);
  EXPECT_LT(err.radius, 0.003);
  EXPECT_LT(err.normal_deg, 5.0);
  std::printf("cup brim: centre %.1f mm, radius %.1f mm (detected %.1f mm; outer face %.1f, inner %.1f), normal %.1f deg; "
              "%d circles, %d false; %.1f ms\n",
              1e3 * err.centre, 1e3 * err.radius, 1e3 * found.front().circle.radius, 1e3 * r->truth.outer_radius,
              1e3 * r->truth.inner_radius, err.normal_deg, err.detections, err.false_circles, t.total_ms);
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Variant {
  const char* name;
  CircleParams params;
};

std::vector<Variant> variants() {
  std::vector<Variant> v{{"paper (a1 1 px, a2 10 deg)", {}}};
  CircleParams loose;
  loose.significance.max_distance_px = 1.5;
  loose.significance.max_angle = 15 * kDeg;
  v.push_back({"a1 1.5 px, a2 15 deg", loose});
  CircleParams b_centre;
  b_centre.centre_iterations = 0;
  v.push_back({"paper, no centre correction", b_centre});
  return v;
}

void measure(const std::vector<Vessel>& poses, const char* label) {
  const auto vs = variants();
  struct Tally {
    int found = 0, false_circles = 0;
    std::vector<double> ce, re, ne, ms;
  };
  std::vector<Tally> tally(vs.size());
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const auto r = render_vessel(poses[k]);
    for (std::size_t v = 0; v < vs.size(); ++v) {
      CircleTimings t;
      const auto circles = detect_circles(r->scene, r->calib, vs[v].params, &t);
      const BrimError e = score(circles, r->truth);
      if (v == 0) dump(*r, circles, std::string(label) + "_" + std::to_string(k));
      std::printf("  [%zu] %-6s r=%.0fmm tilt=%3.0f d=%.2fm: %s centre %.1f mm radius %.1f mm normal %.1f deg, %d circles (%d false), "
                  "%d contours %d merged %d fitted %d verified %d 3D %d groups, %.1f ms\n",
                  v, poses[k].type.c_str(), 1e3 * poses[k].radius, poses[k].tilt_deg,
                  cv::norm(r->truth.centre - r->calib.left.t_base_cam), e.found ? "found" : "MISSED", 1e3 * e.centre,
                  1e3 * e.radius, e.normal_deg, e.detections, e.false_circles, t.contours, t.merged, t.fitted, t.verified,
                  t.with_3d, t.groups, t.total_ms);
      auto& y = tally[v];
      if (e.found) {
        ++y.found;
        y.ce.push_back(1e3 * e.centre);
        y.re.push_back(1e3 * e.radius);
        y.ne.push_back(e.normal_deg);
      }
      y.false_circles += e.false_circles;
      y.ms.push_back(t.total_ms);
    }
  }
  for (std::size_t v = 0; v < vs.size(); ++v) {
    const auto& y = tally[v];
    std::printf("%s, %s: recall %d/%zu, median centre %.1f mm, radius %.1f mm, normal %.1f deg, false circles %.2f/image, "
                "median %.1f ms\n",
                label, vs[v].name, y.found, poses.size(), median(y.ce), median(y.re), median(y.ne),
                static_cast<double>(y.false_circles) / static_cast<double>(poses.size()), median(y.ms));
  }
}

TEST(DetectCircles, DISABLED_MeasureRenderedPoses) {
  const double fz = sim::CellLayout::floor_z;
  const std::vector<Vessel> upright = {
      {"cup", 0.042, 0.080, 0.003, {0.50, 0.02, fz}},
      {"cup", 0.035, 0.070, 0.003, {0.38, -0.08, fz}, 0, 30},
      {"cup", 0.050, 0.090, 0.004, {0.58, 0.10, fz}, 0, 70},
      {"can", 0.033, 0.120, 0.002, {0.45, -0.15, fz}},
      {"can", 0.045, 0.100, 0.003, {0.62, -0.05, fz}, 0, 45},
      {"bowl", 0.060, 0.050, 0.004, {0.50, 0.10, fz}},
      {"bowl", 0.075, 0.060, 0.004, {0.40, 0.15, fz}},
      {"mug", 0.040, 0.095, 0.004, {0.55, -0.12, fz}, 0, 200},
      {"tin", 0.040, 0.060, 0.003, {0.35, 0.05, fz}},
      {"glass", 0.035, 0.110, 0.002, {0.65, 0.12, fz}},
  };
  const std::vector<Vessel> tilted = {
      {"cup", 0.042, 0.080, 0.003, {0.50, 0.02, fz}, 15},
      {"cup", 0.042, 0.080, 0.003, {0.50, 0.02, fz}, -25},
      {"can", 0.040, 0.110, 0.002, {0.45, -0.10, fz}, 20},
      {"can", 0.040, 0.110, 0.002, {0.55, 0.05, fz}, -30},
      {"bowl", 0.065, 0.055, 0.004, {0.45, 0.08, fz}, 30},
      {"mug", 0.040, 0.095, 0.004, {0.58, -0.08, fz}, 20, 200},
  };
  measure(upright, "upright");
  measure(tilted, "tilted");
}

}  // namespace
