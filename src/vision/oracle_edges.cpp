#include "vision/oracle_edges.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_map>

#include "core/numeric.hpp"

namespace oac::vision {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;

// ---------------------------------------------------------------------------
// Object geoms and their analytic surfaces

enum FeatureKind : int {
  kBoxEdge = 0,       // index = axis * 4 + sign bits of the other two axes; param: coordinate along the axis
  kCylinderRim = 1,   // index 0 bottom, 1 top; param: angle about the axis
  kCylinderSide = 2,  // silhouette generator 0 or 1; param: coordinate along the axis
  kCapsuleSide = 3,   // as kCylinderSide
  kCapsuleCap = 4,    // silhouette circle of cap 0 (-z) or 1 (+z); param: angle on the circle
  kEllipsoidRim = 5,  // silhouette of a sphere or ellipsoid; param: angle on the circle (scaled space)
};

// A circle in 3D: centre + radius (cos φ e1 + sin φ e2), axis u = e1 × e2.
struct Circle {
  Vector3d centre = Vector3d::Zero(), u = Vector3d::UnitZ(), e1 = Vector3d::UnitX(), e2 = Vector3d::UnitY();
  double radius = 0;
  bool valid = false;

  Vector3d point(double phi) const { return centre + radius * (std::cos(phi) * e1 + std::sin(phi) * e2); }
  Vector3d tangent(double phi) const { return -std::sin(phi) * e1 + std::cos(phi) * e2; }
  double param(const Vector3d& x) const {
    const Vector3d w = x - centre;
    return std::atan2(w.dot(e2), w.dot(e1));
  }
};

// The silhouette of a sphere seen from `eye`: the circle of points s with
// (s - c) · (s - eye) = 0, where the view ray touches the sphere.
Circle silhouette_circle(const Vector3d& c, double r, const Vector3d& eye) {
  Circle k;
  const Vector3d d = eye - c;
  const double dist = d.norm();
  if (!(dist > r * 1.0001)) return k;
  k.u = d / dist;
  k.centre = c + (r * r / dist) * k.u;
  k.radius = r * std::sqrt(1 - (r * r) / (dist * dist));
  const Vector3d ref = std::abs(k.u.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  k.e1 = k.u.cross(ref).normalized();
  k.e2 = k.u.cross(k.e1);
  k.valid = true;
  return k;
}

struct Geom {
  int id = -1;
  int body_slot = -1;
  int type = mjGEOM_BOX;
  Vector3d size = Vector3d::Zero();  // box: half sizes; cylinder, capsule: (r, half length, 0); ellipsoid: radii
  Vector3d centre = Vector3d::Zero();
  Matrix3d R = Matrix3d::Identity();  // local -> world
  double rbound = 0;
  double tessellation = 0;  // how far the renderer's facets stand off the analytic surface, m
  Vector3d eye = Vector3d::Zero();  // left camera centre, local
  // Silhouette features from the left camera, local.
  bool has_sides = false;
  double side_angle[2] = {0, 0};
  Circle cap[2];
  Circle scaled_rim;  // of the unit sphere in x / size coordinates (sphere, ellipsoid)
  // Box faces (bit 2k for -x_k, 2k + 1 for +x_k) whose middle lies inside a
  // congruent box of the same body: the side faces of the segments of a ring.
  unsigned seam_faces = 0;
  // The largest radius of curvature of a round geom's surface.
  double curvature_radius = 0;

  Vector3d to_local(const Vector3d& w) const { return R.transpose() * (w - centre); }
  Vector3d to_world(const Vector3d& l) const { return R * l + centre; }
};

double signed_distance(const Geom& g, const Vector3d& x) {
  const Vector3d& s = g.size;
  switch (g.type) {
    case mjGEOM_BOX: {
      const Vector3d q = x.cwiseAbs() - s;
      return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
    }
    case mjGEOM_CYLINDER: {
      const double dr = std::hypot(x.x(), x.y()) - s[0], dz = std::abs(x.z()) - s[1];
      return std::min(std::max(dr, dz), 0.0) + std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
    }
    case mjGEOM_CAPSULE: {
      const double zc = std::clamp(x.z(), -s[1], s[1]);
      return (x - Vector3d(0, 0, zc)).norm() - s[0];
    }
    case mjGEOM_SPHERE: return x.norm() - s[0];
    case mjGEOM_ELLIPSOID: {
      // A first-order estimate (exact on the surface, where it matters here).
      const double k0 = x.cwiseQuotient(s).norm(), k1 = x.cwiseQuotient(s.cwiseProduct(s)).norm();
      return k1 > 0 ? k0 * (k0 - 1) / k1 : -s.minCoeff();
    }
    default: return 1e9;
  }
}

// The outward normal of the face a surface point lies on (for a box the face
// it is most on, so points a hair outside an edge do not get a blend).
Vector3d surface_normal(const Geom& g, const Vector3d& x) {
  const Vector3d& s = g.size;
  switch (g.type) {
    case mjGEOM_BOX: {
      // A ring segment's side face stands for no surface of the round wall
      // the ring makes: where neighbours of a flared ring overlap, a strip of
      // it a pixel or two wide is left exposed (a fin), whose normal would
      // turn by 90 deg and back. It takes the normal of the segment's nearest
      // other face, so the fin is no crease.
      const Vector3d q = x.cwiseAbs() - s;
      int k = -1;
      for (int c = 0; c < 3; ++c) {
        const unsigned bit = 1u << (2 * c + (x[c] >= 0 ? 1 : 0));
        if (!(g.seam_faces & bit) && (k < 0 || q[c] > q[k])) k = c;
      }
      if (k < 0) q.maxCoeff(&k);
      Vector3d n = Vector3d::Zero();
      n[k] = x[k] >= 0 ? 1 : -1;
      return n;
    }
    case mjGEOM_CYLINDER: {
      const double rho = std::hypot(x.x(), x.y());
      if (rho - s[0] > std::abs(x.z()) - s[1] && rho > 0) return Vector3d(x.x() / rho, x.y() / rho, 0);
      return Vector3d(0, 0, x.z() >= 0 ? 1 : -1);
    }
    case mjGEOM_CAPSULE: {
      const Vector3d v = x - Vector3d(0, 0, std::clamp(x.z(), -s[1], s[1]));
      return v.norm() > 0 ? Vector3d(v.normalized()) : Vector3d::UnitZ();
    }
    case mjGEOM_SPHERE: return x.norm() > 0 ? Vector3d(x.normalized()) : Vector3d::UnitZ();
    case mjGEOM_ELLIPSOID: {
      const Vector3d v = x.cwiseQuotient(s.cwiseProduct(s));
      return v.norm() > 0 ? Vector3d(v.normalized()) : Vector3d::UnitZ();
    }
    default: return Vector3d::UnitZ();
  }
}

// The point and direction (of increasing param) of a feature, local. False
// when the feature does not exist from this eye or the point is not on the
// surface (the hidden half of a capsule cap's silhouette circle).
bool evaluate_feature(const Geom& g, int kind, int index, double param, Vector3d& pos, Vector3d& dir) {
  const Vector3d& s = g.size;
  switch (kind) {
    case kBoxEdge: {
      const int k = index / 4, i = (k + 1) % 3, j = (k + 2) % 3;
      pos[k] = param;
      pos[i] = (index & 2 ? 1 : -1) * s[i];
      pos[j] = (index & 1 ? 1 : -1) * s[j];
      dir = Vector3d::Unit(k);
      return true;
    }
    case kCylinderRim:
      pos = Vector3d(s[0] * std::cos(param), s[0] * std::sin(param), index ? s[1] : -s[1]);
      dir = Vector3d(-std::sin(param), std::cos(param), 0);
      return true;
    case kCylinderSide:
    case kCapsuleSide: {
      if (!g.has_sides) return false;
      const double phi = g.side_angle[index];
      pos = Vector3d(s[0] * std::cos(phi), s[0] * std::sin(phi), param);
      dir = Vector3d::UnitZ();
      return true;
    }
    case kCapsuleCap: {
      const Circle& c = g.cap[index];
      if (!c.valid) return false;
      pos = c.point(param);
      dir = c.tangent(param);
      const double sign = index ? 1 : -1;
      return (pos.z() - sign * s[1]) * sign >= -1e-9;
    }
    case kEllipsoidRim: {
      if (!g.scaled_rim.valid) return false;
      pos = g.scaled_rim.point(param).cwiseProduct(s);
      dir = g.scaled_rim.tangent(param).cwiseProduct(s).normalized();
      return true;
    }
    default: return false;
  }
}

struct FeatureCandidate {
  int kind = 0, index = 0;
  double param = 0;
  double distance = 0;
};

// Every feature of the geom with the parameter of its point nearest `x`
// (local), sorted by the distance to that point.
void feature_candidates(const Geom& g, const Vector3d& x, std::vector<FeatureCandidate>& out) {
  out.clear();
  const Vector3d& s = g.size;
  auto add = [&](int kind, int index, double param) {
    Vector3d pos, dir;
    if (!evaluate_feature(g, kind, index, param, pos, dir)) return;
    out.push_back({kind, index, param, (x - pos).norm()});
  };
  switch (g.type) {
    case mjGEOM_BOX:
      for (int k = 0; k < 3; ++k) {
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        add(kBoxEdge, k * 4 + (x[i] >= 0 ? 2 : 0) + (x[j] >= 0 ? 1 : 0), std::clamp(x[k], -s[k], s[k]));
      }
      break;
    case mjGEOM_CYLINDER: {
      const double phi = std::atan2(x.y(), x.x());
      add(kCylinderRim, 0, phi);
      add(kCylinderRim, 1, phi);
      add(kCylinderSide, 0, std::clamp(x.z(), -s[1], s[1]));
      add(kCylinderSide, 1, std::clamp(x.z(), -s[1], s[1]));
      break;
    }
    case mjGEOM_CAPSULE:
      add(kCapsuleSide, 0, std::clamp(x.z(), -s[1], s[1]));
      add(kCapsuleSide, 1, std::clamp(x.z(), -s[1], s[1]));
      for (int c = 0; c < 2; ++c)
        if (g.cap[c].valid) add(kCapsuleCap, c, g.cap[c].param(x));
      break;
    case mjGEOM_SPHERE:
    case mjGEOM_ELLIPSOID:
      if (g.scaled_rim.valid) add(kEllipsoidRim, 0, g.scaled_rim.param(x.cwiseQuotient(s)));
      break;
    default: break;
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.distance < b.distance; });
}

// Silhouettes of round surfaces, whose place on the surface depends on the eye.
bool is_silhouette(int kind) {
  return kind == kCylinderSide || kind == kCapsuleSide || kind == kCapsuleCap || kind == kEllipsoidRim;
}

bool supported(int type) {
  return type == mjGEOM_BOX || type == mjGEOM_CYLINDER || type == mjGEOM_CAPSULE || type == mjGEOM_SPHERE ||
         type == mjGEOM_ELLIPSOID;
}

Geom make_geom(const mjModel* m, const mjData* d, int id, int body_slot, const Vector3d& eye_world) {
  Geom g;
  g.id = id;
  g.body_slot = body_slot;
  g.type = m->geom_type[id];
  for (int k = 0; k < 3; ++k) g.size[k] = m->geom_size[3 * id + k];
  if (g.type == mjGEOM_SPHERE) g.size = Vector3d::Constant(g.size[0]);
  if (g.type == mjGEOM_CYLINDER || g.type == mjGEOM_CAPSULE) g.size[2] = 0;
  g.centre = Vector3d(d->geom_xpos[3 * id], d->geom_xpos[3 * id + 1], d->geom_xpos[3 * id + 2]);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) g.R(r, c) = d->geom_xmat[9 * id + 3 * r + c];
  g.rbound = m->geom_rbound[id];
  // MuJoCo draws round geoms with numslices facets around and numstacks along
  // a sphere's meridian; a facet's middle lies r (1 - cos(pi / n)) inside.
  const int slices = std::max(3, m->vis.quality.numslices), stacks = std::max(2, m->vis.quality.numstacks);
  const double facet = 1 - std::cos(kPi / std::min(slices, 2 * stacks));
  if (g.type != mjGEOM_BOX) g.tessellation = g.size.maxCoeff() * facet;
  if (g.type == mjGEOM_CYLINDER || g.type == mjGEOM_CAPSULE || g.type == mjGEOM_SPHERE) g.curvature_radius = g.size[0];
  if (g.type == mjGEOM_ELLIPSOID) g.curvature_radius = std::pow(g.size.maxCoeff(), 2) / g.size.minCoeff();
  g.eye = g.to_local(eye_world);

  if (g.type == mjGEOM_CYLINDER || g.type == mjGEOM_CAPSULE) {
    // The two generators whose tangent plane holds the eye.
    const double rho = std::hypot(g.eye.x(), g.eye.y());
    if (rho > g.size[0] * 1.0001) {
      const double beta = std::atan2(g.eye.y(), g.eye.x()), alpha = std::acos(g.size[0] / rho);
      g.has_sides = true;
      g.side_angle[0] = beta - alpha;
      g.side_angle[1] = beta + alpha;
    }
  }
  if (g.type == mjGEOM_CAPSULE)
    for (int c = 0; c < 2; ++c)
      g.cap[c] = silhouette_circle(Vector3d(0, 0, c ? g.size[1] : -g.size[1]), g.size[0], g.eye);
  // Tangency of a ray is kept by a linear map, so the silhouette of an
  // ellipsoid is the unit sphere's silhouette from the scaled eye, scaled back.
  if (g.type == mjGEOM_SPHERE || g.type == mjGEOM_ELLIPSOID)
    g.scaled_rim = silhouette_circle(Vector3d::Zero(), 1.0, g.eye.cwiseQuotient(g.size));
  return g;
}

// A drawn ring (sim/objects_geometry.cpp, add_wall, draws a vessel's wall as
// a closed mesh of kVisualRingSegments facets over its hidden collision
// segments) as the same number of thin boxes: one per facet, between the
// ring's outer and inner cone, found from the mesh's vertices in the body
// frame (the ring's axis is the body's Z). The boxes' seams are congruent-box
// seams, so they give no edges, as the mesh's facets do not. Empty when the
// mesh is not such a ring.
std::vector<Geom> ring_boxes(const mjModel* m, const mjData* d, int id, int body_slot, const Vector3d& eye_world) {
  const int mesh = m->geom_dataid[id];
  if (mesh < 0) return {};
  const int body = m->geom_bodyid[id];
  Matrix3d body_R, geom_R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      body_R(r, c) = d->xmat[9 * body + 3 * r + c];
      geom_R(r, c) = d->geom_xmat[9 * id + 3 * r + c];
    }
  const Vector3d body_p(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]);
  const Vector3d geom_p(d->geom_xpos[3 * id], d->geom_xpos[3 * id + 1], d->geom_xpos[3 * id + 2]);
  std::vector<Vector3d> v;
  for (int k = 0; k < m->mesh_vertnum[mesh]; ++k) {
    const float* f = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + k);
    v.push_back(body_R.transpose() * (geom_R * Vector3d(f[0], f[1], f[2]) + geom_p - body_p));
  }
  if (v.size() < 8) return {};
  double z0 = 1e9, z1 = -1e9;
  for (const auto& p : v) z0 = std::min(z0, p.z()), z1 = std::max(z1, p.z());
  double ob = 0, ot = 0, ib = 1e9, it = 1e9;  // outer / inner radius at the bottom and top
  std::vector<long> angles;  // the facets' corner directions, 1e-4 rad bins
  for (const auto& p : v) {
    const double r = std::hypot(p.x(), p.y());
    if (std::abs(p.z() - z0) < 1e-6) ob = std::max(ob, r), ib = std::min(ib, r);
    else if (std::abs(p.z() - z1) < 1e-6) ot = std::max(ot, r), it = std::min(it, r);
    else return {};  // not a ring: vertices between its two ends
    angles.push_back(std::lround(1e4 * (std::atan2(p.y(), p.x()) + kPi)) % std::lround(2e4 * kPi));
  }
  std::sort(angles.begin(), angles.end());
  const int segments = int(std::unique(angles.begin(), angles.end()) - angles.begin());
  if (segments < 8 || !(ib < ob) || !(it < ot)) return {};
  const double height = z1 - z0;
  const double tilt = std::atan2((ot + it) / 2 - (ob + ib) / 2, height);
  const double thickness = ((ob - ib) + (ot - it)) / 2 * std::cos(tilt);
  const double slant = height / std::cos(tilt);
  const double rm = (ob + ib + ot + it) / 4;
  const double half_width = std::max(ob, ot) * std::tan(kPi / segments);
  std::vector<Geom> out;
  for (int i = 0; i < segments; ++i) {
    const double theta = 2 * kPi * i / segments;
    Geom g;
    g.id = id;
    g.body_slot = body_slot;
    g.type = mjGEOM_BOX;
    g.size = Vector3d(thickness / 2, half_width, slant / 2);
    g.R = body_R * (Eigen::AngleAxisd(theta, Vector3d::UnitZ()) * Eigen::AngleAxisd(tilt, Vector3d::UnitY())).toRotationMatrix();
    g.centre = body_p + body_R * Vector3d(rm * std::cos(theta), rm * std::sin(theta), (z0 + z1) / 2);
    g.rbound = g.size.norm();
    g.eye = g.to_local(eye_world);
    out.push_back(g);
  }
  return out;
}

// ---------------------------------------------------------------------------
// The left camera

struct Camera {
  double fx = 1, fy = 1, cx = 0, cy = 0;
  Matrix3d R = Matrix3d::Identity();  // camera -> base
  Vector3d t = Vector3d::Zero();      // optical centre
  int width = 0, height = 0;

  Vector3d to_camera(const Vector3d& w) const { return R.transpose() * (w - t); }
  Vector3d back_project(double u, double v, double z) const {
    return R * Vector3d((u - cx) / fx * z, (v - cy) / fy * z, z) + t;
  }
  // False behind the camera.
  bool project(const Vector3d& w, Vector2d& uv, double* depth = nullptr) const {
    const Vector3d c = to_camera(w);
    if (!(c.z() > 1e-6)) return false;
    uv = Vector2d(fx * c.x() / c.z() + cx, fy * c.y() / c.z() + cy);
    if (depth) *depth = c.z();
    return true;
  }
  double footprint(double z) const { return z / fx; }
};

Camera left_camera(const render::StereoCalibration& calib) {
  Camera cam;
  const auto& K = calib.left.K;
  cam.fx = K(0, 0);
  cam.fy = K(1, 1);
  cam.cx = K(0, 2);
  cam.cy = K(1, 2);
  for (int r = 0; r < 3; ++r) {
    cam.t[r] = calib.left.t_base_cam[r];
    for (int c = 0; c < 3; ++c) cam.R(r, c) = calib.left.R_base_cam(r, c);
  }
  cam.width = calib.image_size.width;
  cam.height = calib.image_size.height;
  return cam;
}

// The parameter of the feature point whose projection is nearest `target`
// (the middle of a pixel pair the edge passes between), from `param` by a
// few Gauss-Newton steps along the feature. The point of a feature nearest a
// pixel's 3D point is not that: seen at a grazing angle, it lies pixels away
// along the edge's image. Angles stay in (-pi, pi].
bool refine_toward(const Geom& g, const Camera& cam, int kind, int index, const Vector2d& target, double& param) {
  const bool angular = kind == kCylinderRim || kind == kCapsuleCap || kind == kEllipsoidRim;
  double lo = -1e9, hi = 1e9;
  if (kind == kBoxEdge) hi = g.size[index / 4];
  if (kind == kCylinderSide || kind == kCapsuleSide) hi = g.size[1];
  if (!angular) lo = -hi;
  const double step = angular ? 1e-4 : 1e-5;
  auto project = [&](double t, Vector2d& uv) {
    Vector3d pos, dir;
    return evaluate_feature(g, kind, index, t, pos, dir) && cam.project(g.to_world(pos), uv);
  };
  for (int it = 0; it < 4; ++it) {
    Vector2d uv, uv_step;
    if (!project(param, uv) || !project(param + step, uv_step)) return false;
    const Vector2d J = (uv_step - uv) / step;
    if (J.squaredNorm() < 1e-18) break;
    const double delta = (target - uv).dot(J) / J.squaredNorm();
    param = std::clamp(param + delta, lo, hi);
    if (std::abs(delta) * J.norm() < 1e-3) break;
  }
  if (angular) param = std::remainder(param, 2 * kPi);
  Vector3d pos, dir;
  return evaluate_feature(g, kind, index, param, pos, dir);
}

// The pixel rectangle a sphere can cover: the projections of the corners of
// the cube around it (in camera axes), which contain the sphere's image.
// Everything when the sphere reaches the camera.
cv::Rect bounding_rect(const Camera& cam, const Vector3d& centre, double r) {
  const cv::Rect image(0, 0, cam.width, cam.height);
  const Vector3d c = cam.to_camera(centre);
  if (c.z() - r < 0.01) return image;
  double u0 = 1e18, v0 = 1e18, u1 = -1e18, v1 = -1e18;
  for (int corner = 0; corner < 8; ++corner) {
    const Vector3d q = c + r * Vector3d(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
    const double u = cam.fx * q.x() / q.z() + cam.cx, v = cam.fy * q.y() / q.z() + cam.cy;
    u0 = std::min(u0, u);
    u1 = std::max(u1, u);
    v0 = std::min(v0, v);
    v1 = std::max(v1, v);
  }
  const double lo_u = std::clamp(std::floor(u0) - 2, 0.0, double(cam.width));
  const double lo_v = std::clamp(std::floor(v0) - 2, 0.0, double(cam.height));
  const double hi_u = std::clamp(std::ceil(u1) + 3, 0.0, double(cam.width));
  const double hi_v = std::clamp(std::ceil(v1) + 3, 0.0, double(cam.height));
  return cv::Rect(int(lo_u), int(lo_v), int(hi_u - lo_u), int(hi_v - lo_v)) & image;
}

// ---------------------------------------------------------------------------
// Image sampling

Colour bilinear_rgb(const cv::Mat& bgr, double x, double y) {
  x = std::clamp(x, 0.0, bgr.cols - 1.0);
  y = std::clamp(y, 0.0, bgr.rows - 1.0);
  const int x0 = int(x), y0 = int(y);
  const int x1 = std::min(x0 + 1, bgr.cols - 1), y1 = std::min(y0 + 1, bgr.rows - 1);
  const double fx = x - x0, fy = y - y0;
  const auto& a = bgr.at<cv::Vec3b>(y0, x0);
  const auto& b = bgr.at<cv::Vec3b>(y0, x1);
  const auto& c = bgr.at<cv::Vec3b>(y1, x0);
  const auto& e = bgr.at<cv::Vec3b>(y1, x1);
  Colour rgb;
  for (int ch = 0; ch < 3; ++ch) {
    const double top = a[ch] * (1 - fx) + b[ch] * fx, bottom = c[ch] * (1 - fx) + e[ch] * fx;
    rgb[2 - ch] = float((top * (1 - fy) + bottom * fy) / 255.0);
  }
  return rgb;
}

double grey(const Colour& c) { return (c[0] + c[1] + c[2]) / 3.0; }

// ---------------------------------------------------------------------------
// Edge points, runs and chains

using FeatureKey = std::int64_t;
FeatureKey feature_key(int geom_slot, int kind, int index) {
  return (FeatureKey(geom_slot) << 8) | (FeatureKey(kind) << 4) | FeatureKey(index);
}
int key_geom(FeatureKey k) { return int(k >> 8); }
int key_kind(FeatureKey k) { return int((k >> 4) & 15); }
int key_index(FeatureKey k) { return int(k & 15); }

struct EdgePoint {
  FeatureKey key = 0;
  double param = 0;
  Vector3d pos = Vector3d::Zero(), dir = Vector3d::UnitX();  // world; dir along increasing param
  Vector2d uv = Vector2d::Zero(), dir_uv = Vector2d::UnitX();
  double depth = 0;
};

struct Run {
  FeatureKey key = 0;
  std::vector<int> points;  // in param order
};

// A hash grid of 3D points for the duplicate test.
class PointGrid {
 public:
  explicit PointGrid(double cell) : cell_(cell) {}
  void add(const Vector3d& p, int id) { cells_[key(cell_of(p))].push_back(id); }
  template <class F>
  bool any_near(const Vector3d& p, F&& predicate) const {
    const Eigen::Vector3i c = cell_of(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (int id : it->second)
            if (predicate(id)) return true;
        }
    return false;
  }

 private:
  Eigen::Vector3i cell_of(const Vector3d& p) const {
    return Eigen::Vector3i(int(std::floor(p.x() / cell_)), int(std::floor(p.y() / cell_)), int(std::floor(p.z() / cell_)));
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    const auto part = [](int v) { return std::int64_t(v + (1 << 20)) & 0x1FFFFF; };
    return (part(c.x()) << 42) | (part(c.y()) << 21) | part(c.z());
  }
  double cell_;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
};

double segment_distance(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d d = b - a;
  const double s = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + s * d)).norm();
}

void link(Links& links, int a, int b) {
  if (a == b) return;
  links[a].push_back(b);
  links[b].push_back(a);
}

// ---------------------------------------------------------------------------
// The stages of oracle_edge_representation, in the order the data flows
// (oracle_edges.hpp, steps 1-5): object geoms -> surface pixels -> edge pairs
// -> snapped edge points -> runs -> joined chains -> sampled primitives. Each
// takes what the one before it made and nothing else of the simulator.

// The analytic geoms of the listed bodies; body_geoms[slot] lists the geoms
// of object_bodies[slot] by index into `geoms`.
struct ObjectGeoms {
  std::vector<Geom> geoms;
  std::vector<std::vector<int>> body_geoms;
};

// Two geoms of the same shape and size (the segments of one ring).
bool congruent(const ObjectGeoms& og, int ga, int gb) {
  return ga != gb && og.geoms[ga].type == og.geoms[gb].type && (og.geoms[ga].size - og.geoms[gb].size).norm() < 1e-9;
}

// Stage 0. Geoms of the listed bodies the renderer draws (mjv_defaultOption
// shows groups 0-2) and whose shape is analytic here, a drawn ring as its
// boxes, with the seam faces of congruent boxes marked (the fins a flared
// ring leaves exposed are no surface of the wall it stands for).
ObjectGeoms collect_object_geoms(const mjModel* m, const mjData* d, const std::vector<int>& object_bodies,
                                 const Vector3d& eye_world) {
  ObjectGeoms og;
  std::vector<Geom>& geoms = og.geoms;
  og.body_geoms.resize(object_bodies.size());
  for (std::size_t slot = 0; slot < object_bodies.size(); ++slot)
    for (int g = 0; g < m->ngeom; ++g) {
      // An object may be several bodies (the elastic cup's wall pieces are
      // children of its base).
      int body = m->geom_bodyid[g];
      while (body > 0 && body != object_bodies[slot]) body = m->body_parentid[body];
      if (body != object_bodies[slot]) continue;
      if (m->geom_group[g] > 2 || m->geom_rgba[4 * g + 3] <= 0) continue;
      if (m->geom_type[g] == mjGEOM_MESH) {
        for (auto& box : ring_boxes(m, d, g, int(slot), eye_world)) {
          og.body_geoms[slot].push_back(int(geoms.size()));
          geoms.push_back(std::move(box));
        }
        continue;
      }
      if (!supported(m->geom_type[g])) continue;
      og.body_geoms[slot].push_back(int(geoms.size()));
      geoms.push_back(make_geom(m, d, g, int(slot), eye_world));
    }
  for (const auto& members : og.body_geoms)
    for (int gi : members) {
      Geom& g = geoms[gi];
      if (g.type != mjGEOM_BOX) continue;
      for (int face = 0; face < 6; ++face) {
        const Vector3d middle = g.to_world((face % 2 ? 1.0 : -1.0) * g.size[face / 2] * Vector3d::Unit(face / 2));
        for (int other : members)
          if (congruent(og, gi, other) && signed_distance(geoms[other], geoms[other].to_local(middle)) < -1e-6)
            g.seam_faces |= 1u << face;
      }
    }
  return og;
}

// How far from a geom's surface a pixel's point at depth z may lie and still
// be on it: the renderer's tessellation and a fraction of a pixel footprint
// on top of the depth buffer's own error.
double surface_tolerance(const Geom& g, double z, const Camera& cam, const OracleEdgeParams& p) {
  return p.surface_tolerance + p.surface_tolerance_px * cam.footprint(z) + g.tessellation;
}

// The pixels of the region of interest that lie on an object's surface. Only
// those keep a 3D point and normal (a frame's worth of them would be tens of
// MB touched per call); `index` maps a pixel of `roi` to its entry or -1.
struct SurfacePixels {
  cv::Rect roi;
  std::vector<int> index;
  std::vector<Vector3d> point, normal;  // world
  std::vector<int> owner;               // the geom the point is nearest to
  std::vector<double> distance;         // |signed distance| to that geom

  int at(int u, int v) const { return (v - roi.y) * roi.width + (u - roi.x); }
  bool inside(int u, int v) const {
    return u >= roi.x && v >= roi.y && u < roi.x + roi.width && v < roi.y + roi.height;
  }
  int owner_of(int i) const { return index[i] >= 0 ? owner[index[i]] : -1; }
  const Vector3d& point_of(int i) const { return point[index[i]]; }
  const Vector3d& normal_of(int i) const { return normal[index[i]]; }
};

// Stage 1. Pixels on the objects' surfaces, with the true normal of the geom
// they lie nearest to. Each body is visited over the image of a sphere
// around it, its geoms only where a pixel's point is within that sphere.
SurfacePixels label_surface_pixels(const ObjectGeoms& og, const Camera& cam, const cv::Mat& depth,
                                   const OracleEdgeParams& p) {
  const std::vector<Geom>& geoms = og.geoms;
  struct BodySphere {
    Vector3d centre = Vector3d::Zero();
    double radius = 0;
    cv::Rect rect;
  };
  std::vector<BodySphere> spheres(og.body_geoms.size());
  SurfacePixels px;
  cv::Rect& roi = px.roi;
  for (std::size_t slot = 0; slot < og.body_geoms.size(); ++slot) {
    if (og.body_geoms[slot].empty()) continue;
    BodySphere& b = spheres[slot];
    for (int gi : og.body_geoms[slot]) b.centre += geoms[gi].centre;
    b.centre /= double(og.body_geoms[slot].size());
    for (int gi : og.body_geoms[slot])
      b.radius = std::max(b.radius, (geoms[gi].centre - b.centre).norm() + geoms[gi].rbound + 0.01);
    b.rect = bounding_rect(cam, b.centre, b.radius);
    roi = roi.area() ? (roi | b.rect) : b.rect;
  }
  px.index.assign(std::size_t(roi.width) * roi.height, -1);
  for (std::size_t slot = 0; slot < og.body_geoms.size(); ++slot) {
    const BodySphere& b = spheres[slot];
    for (int v = b.rect.y; v < b.rect.y + b.rect.height; ++v)
      for (int u = b.rect.x; u < b.rect.x + b.rect.width; ++u) {
        const float z = depth.at<float>(v, u);
        if (!(z > 0)) continue;
        const Vector3d w = cam.back_project(u, v, z);
        if ((w - b.centre).squaredNorm() > b.radius * b.radius) continue;
        const int i = px.at(u, v);
        for (int gi : og.body_geoms[slot]) {
          const Geom& g = geoms[gi];
          const double tol = surface_tolerance(g, z, cam, p);
          if ((w - g.centre).squaredNorm() > (g.rbound + tol) * (g.rbound + tol)) continue;
          const Vector3d x = g.to_local(w);
          const double dist = std::abs(signed_distance(g, x));
          if (dist > tol) continue;
          int& k = px.index[i];
          if (k < 0) {
            k = int(px.owner.size());
            px.point.push_back(w);
            px.normal.push_back(Vector3d::Zero());
            px.owner.push_back(-1);
            px.distance.push_back(1e9);
          }
          if (dist < px.distance[k]) {
            px.distance[k] = dist;
            px.owner[k] = gi;
            px.normal[k] = g.R * surface_normal(g, x);
          }
        }
      }
  }
  return px;
}

// A candidate pixel (u, v) on the near side of an edge and its neighbour
// (nu, nv) across it.
struct Pair {
  int u, v, nu, nv;
};

// Stage 2. Pairs of neighbouring pixels across an edge: of two bodies (or a
// body and nothing), across a crease of the normal, or across a depth
// discontinuity of one body. The nearer side is a candidate.
std::vector<Pair> edge_pairs(const ObjectGeoms& og, const SurfacePixels& px, const Camera& cam, const cv::Mat& depth,
                             const OracleEdgeParams& p) {
  const std::vector<Geom>& geoms = og.geoms;
  const cv::Rect& roi = px.roi;
  std::vector<Pair> pairs;
  const double cos_crease = std::cos(p.crease_angle), cos_segment = std::cos(p.segment_crease_angle);
  const auto body_of = [&](int i) { return px.owner_of(i) >= 0 ? geoms[px.owner_of(i)].body_slot : -1; };
  // The signed distance to the union of a body's geoms (negative inside).
  const auto body_distance = [&](int slot, const Vector3d& w) {
    double best = 1e9;
    for (int gi : og.body_geoms[slot]) {
      const Geom& g = geoms[gi];
      const Vector3d x = g.to_local(w);
      if (x.norm() - g.rbound >= best) continue;  // the geom's distance is at least that
      best = std::min(best, signed_distance(g, x));
    }
    return best;
  };
  // Two pixels of one body across a depth discontinuity. A convex geom does
  // not hide itself, so only pixels of two geoms qualify. One off the other's
  // tangent plane is not enough: seen at a grazing angle, two faces meeting at
  // a crease put neighbouring pixels far off each other's planes too. Across a
  // crease the chord between the two points stays within ~0.35 of its length
  // of the surface (inside for a convex one, outside for a concave one);
  // across an occluding contour its middle is out in the air.
  const auto jump = [&](int a, int b) {
    if (px.owner_of(a) == px.owner_of(b)) return false;
    const double za = (cam.to_camera(px.point_of(a))).z(), zb = (cam.to_camera(px.point_of(b))).z();
    const double limit = std::max(p.depth_jump, p.depth_jump_px * cam.footprint(std::min(za, zb)));
    const Vector3d gap = px.point_of(b) - px.point_of(a);
    if (std::abs(px.normal_of(a).dot(gap)) <= limit && std::abs(px.normal_of(b).dot(gap)) <= limit) return false;
    return body_distance(geoms[px.owner_of(a)].body_slot, (px.point_of(a) + px.point_of(b)) / 2) >
           std::max(limit, 0.42 * gap.norm());
  };
  const auto normals_break = [&](int a, int b) {
    return px.normal_of(a).dot(px.normal_of(b)) <
           (congruent(og, px.owner_of(a), px.owner_of(b)) ? cos_segment : cos_crease);
  };
  for (int v = roi.y; v < roi.y + roi.height; ++v)
    for (int u = roi.x; u < roi.x + roi.width; ++u)
      for (const auto& [du, dv] : {std::pair{1, 0}, std::pair{0, 1}}) {
        const int nu = u + du, nv = v + dv;
        if (!px.inside(nu, nv)) continue;
        const int a = px.at(u, v), b = px.at(nu, nv);
        const int ga = px.owner_of(a), gb = px.owner_of(b);
        if (ga < 0 && gb < 0) continue;
        const double za = depth.at<float>(v, u), zb = depth.at<float>(nv, nu);
        const bool edge = body_of(a) != body_of(b) || jump(a, b) || normals_break(a, b);
        if (!edge) continue;
        // No depth (nothing rendered) is infinitely far.
        if (ga >= 0 && (!(zb > 0) || za <= zb + p.near_side_tolerance)) pairs.push_back({u, v, nu, nv});
        if (gb >= 0 && (!(za > 0) || zb <= za + p.near_side_tolerance)) pairs.push_back({nu, nv, u, v});
      }
  return pairs;
}

// Stage 3. Each candidate snapped to a visible, exposed feature of its body
// passing between the two pixels: the owner geom's features first, then
// those of any other geom of the body the point is on; the first feature in
// reach that projects between the pixels, is not buried in another geom of
// the body and is not hidden wins.
std::vector<EdgePoint> snap_to_features(const ObjectGeoms& og, const SurfacePixels& px, const std::vector<Pair>& pairs,
                                        const Camera& cam, const cv::Mat& depth, const OracleEdgeParams& p) {
  const std::vector<Geom>& geoms = og.geoms;
  std::vector<EdgePoint> points;
  std::vector<FeatureCandidate> candidates;
  auto buried = [&](const Vector3d& w, int slot, int except) {
    for (int gi : og.body_geoms[slot]) {
      if (gi == except) continue;
      const Geom& g = geoms[gi];
      const Vector3d x = g.to_local(w);
      if (x.squaredNorm() > g.rbound * g.rbound) continue;
      if (signed_distance(g, x) < -p.buried_tolerance) return true;
    }
    return false;
  };
  auto visible = [&](const Vector2d& uv, double z) {
    const int u0 = int(std::floor(uv.x())), v0 = int(std::floor(uv.y()));
    for (int v = v0; v <= v0 + 1; ++v)
      for (int u = u0; u <= u0 + 1; ++u) {
        if (u < 0 || v < 0 || u >= cam.width || v >= cam.height) continue;
        const float zd = depth.at<float>(v, u);
        if (!(zd > 0) || zd >= z - p.visibility_tolerance) return true;
      }
    return false;
  };
  std::vector<int> tried;
  for (const Pair& pr : pairs) {
    const int i = px.at(pr.u, pr.v);
    const Vector3d& w = px.point_of(i);
    const double z = depth.at<float>(pr.v, pr.u);
    // snap_reach_px of the image on the surface: a pixel covers
    // footprint / |n · ray| of a slanted one.
    const double slant = std::max(std::abs(px.normal_of(i).dot((w - cam.t).normalized())), p.min_slant);
    const double reach = p.snap_reach_px * cam.footprint(z) / slant;
    const Vector2d pa(pr.u, pr.v), pb(pr.nu, pr.nv);
    const int owner = px.owner_of(i), slot = geoms[owner].body_slot;
    // The owner first, then any other geom of the body the point is on.
    tried.assign(1, owner);
    for (int gi : og.body_geoms[slot])
      if (gi != owner &&
          std::abs(signed_distance(geoms[gi], geoms[gi].to_local(w))) <= surface_tolerance(geoms[gi], z, cam, p))
        tried.push_back(gi);
    bool found = false;
    for (int gi : tried) {
      const Geom& g = geoms[gi];
      feature_candidates(g, g.to_local(w), candidates);
      // Near a silhouette the view ray grazes the surface, so a pixel's point
      // lies up to sqrt(2 R reach) from it along a surface of radius R (a
      // pixel footprint's worth of reach there, on a surface that turns).
      const double silhouette_reach =
          std::max(reach, std::sqrt(2 * g.curvature_radius * p.snap_reach_px * cam.footprint(z)));
      for (const FeatureCandidate& c : candidates) {
        if (c.distance > (is_silhouette(c.kind) ? silhouette_reach : reach)) continue;
        double param = c.param;
        Vector3d pos, dir;
        if (!refine_toward(g, cam, c.kind, c.index, (pa + pb) / 2, param) ||
            !evaluate_feature(g, c.kind, c.index, param, pos, dir))
          continue;
        EdgePoint e;
        e.key = feature_key(gi, c.kind, c.index);
        e.param = param;
        e.pos = g.to_world(pos);
        e.dir = g.R * dir;
        if ((e.pos - w).norm() > (is_silhouette(c.kind) ? silhouette_reach : reach)) continue;
        if (buried(e.pos, slot, gi)) continue;
        Vector2d ahead;
        if (!cam.project(e.pos, e.uv, &e.depth) || !cam.project(e.pos + 1e-3 * e.dir, ahead)) continue;
        if (segment_distance(e.uv, pa, pb) > p.crossing_tolerance_px || !visible(e.uv, e.depth)) continue;
        e.dir_uv = ahead - e.uv;
        e.dir_uv = e.dir_uv.norm() > 1e-12 ? Vector2d(e.dir_uv.normalized()) : Vector2d::UnitX();
        points.push_back(e);
        found = true;
        break;
      }
      if (found) break;
    }
  }
  return points;
}

// The points `ordered` (of one feature, in param order) as runs, cut where
// consecutive points are more than max_gap_px apart in the image.
void split_at_gaps(const std::vector<EdgePoint>& points, FeatureKey key, const std::vector<int>& ordered,
                   double max_gap_px, std::vector<Run>& out) {
  Run run{key, {}};
  for (int id : ordered) {
    if (!run.points.empty() && (points[id].uv - points[run.points.back()].uv).norm() > max_gap_px) {
      out.push_back(std::move(run));
      run = Run{key, {}};
    }
    run.points.push_back(id);
  }
  if (!run.points.empty()) out.push_back(std::move(run));
}

// Stage 4a. Runs along each feature: its points in param order, cut at gaps.
std::vector<Run> runs_along_features(const std::vector<EdgePoint>& points, const OracleEdgeParams& p) {
  std::vector<int> order(points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return points[a].key != points[b].key ? points[a].key < points[b].key : points[a].param < points[b].param;
  });
  std::vector<Run> raw_runs;
  for (std::size_t b = 0; b < order.size();) {
    std::size_t e = b;
    while (e < order.size() && points[order[e]].key == points[order[b]].key) ++e;
    split_at_gaps(points, points[order[b]].key, std::vector<int>(order.begin() + long(b), order.begin() + long(e)),
                  p.max_gap_px, raw_runs);
    b = e;
  }
  return raw_runs;
}

// Stage 4b. One edge seen as two coincident features (two geoms sharing it,
// e.g. a carton's body and roof meeting on one line): the longer run keeps
// it, the other loses those points and may fall apart into pieces.
std::vector<Run> drop_duplicate_runs(const std::vector<EdgePoint>& points, std::vector<Run> raw_runs,
                                     const OracleEdgeParams& p) {
  std::stable_sort(raw_runs.begin(), raw_runs.end(),
                   [](const Run& a, const Run& b) { return a.points.size() > b.points.size(); });
  PointGrid grid(std::max(p.duplicate_distance, 1e-6));
  const double cos_duplicate = std::cos(p.duplicate_angle);
  std::vector<Run> runs;
  for (const Run& r : raw_runs) {
    std::vector<int> kept;
    std::vector<Run> pieces;
    for (int id : r.points) {
      const EdgePoint& e = points[id];
      const bool duplicate = grid.any_near(e.pos, [&](int other) {
        return (points[other].pos - e.pos).norm() <= p.duplicate_distance &&
               std::abs(points[other].dir.dot(e.dir)) >= cos_duplicate;
      });
      if (duplicate) {
        if (!kept.empty()) split_at_gaps(points, r.key, kept, p.max_gap_px, pieces);
        kept.clear();
      } else {
        kept.push_back(id);
      }
    }
    if (!kept.empty()) split_at_gaps(points, r.key, kept, p.max_gap_px, pieces);
    for (Run& piece : pieces) {
      for (int id : piece.points) grid.add(points[id].pos, id);
      runs.push_back(std::move(piece));
    }
  }
  return runs;
}

// Stage 4c. Run ends that continue each other (the straight top edges of a
// ring of wall boxes, a rim split at the angle wrap), paired greedily by
// cost. End 2r is run r's start (outward = -dir), 2r + 1 its end (outward =
// +dir); partner[end] is the end it joins, or -1.
std::vector<int> join_run_ends(const std::vector<EdgePoint>& points, const std::vector<Run>& runs, const Camera& cam,
                               const OracleEdgeParams& p) {
  const int n_ends = int(2 * runs.size());
  auto end_point = [&](int end) -> const EdgePoint& {
    const Run& r = runs[std::size_t(end / 2)];
    return points[std::size_t(end % 2 ? r.points.back() : r.points.front())];
  };
  auto run_length_px = [&](const Run& r) {
    double len = 0;
    for (std::size_t k = 1; k < r.points.size(); ++k) len += (points[r.points[k]].uv - points[r.points[k - 1]].uv).norm();
    return len;
  };
  struct Join {
    double cost;
    int a, b;
  };
  std::vector<Join> joins;
  const double cos_join = std::cos(p.join_angle);
  // Ends by image column, so each is compared with those within reach only.
  std::vector<int> by_column(static_cast<std::size_t>(n_ends));
  for (int e = 0; e < n_ends; ++e) by_column[std::size_t(e)] = e;
  std::sort(by_column.begin(), by_column.end(), [&](int x, int y) {
    return end_point(x).uv.x() != end_point(y).uv.x() ? end_point(x).uv.x() < end_point(y).uv.x() : x < y;
  });
  for (std::size_t ia = 0; ia < by_column.size(); ++ia)
    for (std::size_t ib = ia + 1; ib < by_column.size(); ++ib) {
      if (end_point(by_column[ib]).uv.x() > end_point(by_column[ia]).uv.x() + p.join_distance_px) break;
      const int a = std::min(by_column[ia], by_column[ib]), b = std::max(by_column[ia], by_column[ib]);
      const EdgePoint& ea = end_point(a);
      const EdgePoint& eb = end_point(b);
      const Vector2d gap = eb.uv - ea.uv;
      if (gap.norm() > p.join_distance_px) continue;
      if ((eb.pos - ea.pos).norm() > 3 * p.join_distance_px * cam.footprint(std::max(ea.depth, eb.depth))) continue;
      const Vector3d out_a = a % 2 ? ea.dir : Vector3d(-ea.dir), out_b = b % 2 ? eb.dir : Vector3d(-eb.dir);
      const double turn = -out_a.dot(out_b);
      if (turn < cos_join) continue;
      if (a / 2 == b / 2 && run_length_px(runs[std::size_t(a / 2)]) < 3 * p.join_distance_px) continue;
      // The gap must continue both directions, not step sideways to a parallel edge.
      const Vector2d da = a % 2 ? ea.dir_uv : Vector2d(-ea.dir_uv), db = b % 2 ? eb.dir_uv : Vector2d(-eb.dir_uv);
      const auto cross = [](const Vector2d& x, const Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
      if (std::abs(cross(da, gap)) > 1.5 || std::abs(cross(db, gap)) > 1.5) continue;
      if (gap.dot(da) < -1.5 || (-gap).dot(db) < -1.5) continue;
      joins.push_back({gap.norm() + 4 * (1 - turn), a, b});
    }
  std::sort(joins.begin(), joins.end(), [](const Join& x, const Join& y) {
    return x.cost != y.cost ? x.cost < y.cost : std::pair{x.a, x.b} < std::pair{y.a, y.b};
  });
  std::vector<int> partner(std::size_t(n_ends), -1);
  for (const Join& j : joins)
    if (partner[j.a] < 0 && partner[j.b] < 0) {
      partner[j.a] = j.b;
      partner[j.b] = j.a;
    }
  return partner;
}

struct ChainPoint {
  int point, run;
};

struct Chain {
  std::vector<ChainPoint> points;
  bool closed = false;
};

// Stage 4d. Chains: the joined runs walked end to end, from free ends first,
// then the remaining loops (closed chains, e.g. a whole rim).
std::vector<Chain> walk_chains(const std::vector<Run>& runs, const std::vector<int>& partner) {
  std::vector<Chain> chains;
  std::vector<bool> visited(runs.size(), false);
  auto walk = [&](int entry_end) {
    std::vector<ChainPoint> chain;
    const int first = entry_end;
    int end = entry_end;
    bool closed = false;
    while (true) {
      const int r = end / 2;
      visited[std::size_t(r)] = true;
      const auto& pts = runs[std::size_t(r)].points;
      if (end % 2 == 0)
        for (int id : pts) chain.push_back({id, r});
      else
        for (auto it = pts.rbegin(); it != pts.rend(); ++it) chain.push_back({*it, r});
      const int next = partner[std::size_t(end ^ 1)];
      if (next < 0) break;
      if (next == first) {
        closed = true;
        break;
      }
      if (visited[std::size_t(next / 2)]) break;
      end = next;
    }
    chains.push_back({std::move(chain), closed});
  };
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (visited[r]) continue;
    if (partner[2 * r] < 0) walk(int(2 * r));
    else if (partner[2 * r + 1] < 0) walk(int(2 * r + 1));
  }
  for (std::size_t r = 0; r < runs.size(); ++r)
    if (!visited[r]) walk(int(2 * r));
  return chains;
}

// Stage 5, one sample: the 2D primitive at the projection of (pos, dir), its
// direction reduced to [0, pi), side colours and a step phase from the left
// image as the extractor takes them, and the 3D primitive on the true edge
// with its direction signed to project onto the 2D one. False when the point
// is behind the camera.
bool sample_primitive(Vector3d pos, Vector3d dir, const Camera& cam, const cv::Mat& bgr, const OracleEdgeParams& p,
                      Primitive2D& q, Primitive3D& P) {
  Vector2d uv, ahead;
  if (!cam.project(pos, uv) || !cam.project(pos + 1e-3 * dir, ahead)) return false;
  Vector2d t2 = ahead - uv;
  if (t2.norm() < 1e-12) t2 = Vector2d::UnitX();
  double theta = std::atan2(t2.y(), t2.x());
  if (theta < 0) {
    theta += kPi;
    dir = -dir;
  }
  if (theta >= kPi) {
    theta = 0;
    dir = -dir;
  }
  const Vector2d t(std::cos(theta), std::sin(theta)), n_left(std::sin(theta), -std::cos(theta));
  Colour left{0, 0, 0}, middle{0, 0, 0}, right{0, 0, 0};
  constexpr int kAlong = 5;
  for (int a = 0; a < kAlong; ++a) {
    const Vector2d c = uv + (-1.0 + 2.0 * a / (kAlong - 1)) * p.colour_half_length_px * t;
    const Vector2d l = c + p.colour_offset_px * n_left, r = c - p.colour_offset_px * n_left;
    left += bilinear_rgb(bgr, l.x(), l.y());
    middle += bilinear_rgb(bgr, c.x(), c.y());
    right += bilinear_rgb(bgr, r.x(), r.y());
  }
  left *= 1.0f / kAlong;
  middle *= 1.0f / kAlong;
  right *= 1.0f / kAlong;

  q = Primitive2D{};
  q.position = cv::Point2d(uv.x(), uv.y());
  q.orientation = theta;
  q.phase = grey(left) >= grey(right) ? kPi / 2 : -kPi / 2;  // a step edge, brighter side on the left: +pi/2
  q.magnitude = 255.0 * std::abs(grey(left) - grey(right));
  q.colour_left = left;
  q.colour_middle = middle;
  q.colour_right = right;

  P = Primitive3D{};
  P.position = pos;
  P.orientation = dir.normalized();
  P.phase = q.phase;
  P.colour_left = left;
  P.colour_middle = middle;
  P.colour_right = right;
  return true;
}

// Stage 5. Each chain at least min_chain_length_px long sampled every
// spacing_px of its image length ([A] §4: primitives about 5 px apart),
// exactly on the features (a sample between two points of one run is
// evaluated on the run's feature at the interpolated param); consecutive
// samples linked, a closed chain's last to its first, and a chain of at
// least min_contour_size samples made a contour. Returns the chains sampled.
int sample_chains(const std::vector<Chain>& chains, const std::vector<EdgePoint>& points, const ObjectGeoms& og,
                  const Camera& cam, const cv::Mat& bgr, const OracleEdgeParams& p, SceneRepresentation& scene) {
  int sampled = 0;
  for (const auto& [chain, closed] : chains) {
    const std::size_t n_pts = chain.size();
    std::vector<double> cum(n_pts + 1, 0);
    for (std::size_t k = 1; k < n_pts; ++k)
      cum[k] = cum[k - 1] + (points[chain[k].point].uv - points[chain[k - 1].point].uv).norm();
    cum[n_pts] = cum[n_pts - 1] +
                 (closed ? (points[chain.front().point].uv - points[chain.back().point].uv).norm() : 0.0);
    const double length = closed ? cum[n_pts] : cum[n_pts - 1];
    if (length < p.min_chain_length_px) continue;
    ++sampled;
    const int n = closed ? std::max(3, int(std::lround(length / p.spacing_px)))
                         : std::max(1, int(std::lround(length / p.spacing_px)));
    const int first_sample = int(scene.primitives.size());
    for (int k = 0; k < n; ++k) {
      const double s = closed ? k * length / n : (k + 0.5) * length / n;
      std::size_t seg = std::size_t(std::upper_bound(cum.begin(), cum.begin() + long(closed ? n_pts + 1 : n_pts), s) -
                                    cum.begin());
      seg = std::clamp<std::size_t>(seg, 1, closed ? n_pts : std::max<std::size_t>(n_pts - 1, 1)) - 1;
      const ChainPoint& A = chain[seg];
      const ChainPoint& B = chain[(seg + 1) % n_pts];
      const double seg_len = cum[seg + 1] - cum[seg];
      const double f = seg_len > 0 ? std::clamp((s - cum[seg]) / seg_len, 0.0, 1.0) : 0.0;
      const EdgePoint& ea = points[A.point];
      const EdgePoint& eb = points[B.point];
      Vector3d pos = f < 0.5 ? ea.pos : eb.pos, dir = f < 0.5 ? ea.dir : eb.dir;
      if (A.run == B.run && seg + 1 < n_pts) {  // not across a closed chain's wrap
        const Geom& g = og.geoms[std::size_t(key_geom(ea.key))];
        Vector3d lp, ld;
        if (evaluate_feature(g, key_kind(ea.key), key_index(ea.key), ea.param + f * (eb.param - ea.param), lp, ld)) {
          pos = g.to_world(lp);
          dir = g.R * ld;
        }
      }
      Primitive2D q;
      Primitive3D P;
      if (!sample_primitive(pos, dir, cam, bgr, p, q, P)) continue;
      P.left_index = int(scene.left.size());
      P.right_index = -1;
      P.match_similarity = 1;
      scene.left.push_back(q);
      scene.primitives.push_back(P);
    }
    const int last_sample = int(scene.primitives.size());
    scene.left_links.resize(std::size_t(last_sample));
    for (int i = first_sample + 1; i < last_sample; ++i) link(scene.left_links, i - 1, i);
    if (closed && last_sample - first_sample >= 3) link(scene.left_links, last_sample - 1, first_sample);
    if (last_sample - first_sample >= p.min_contour_size) {
      Contour3D c;
      for (int i = first_sample; i < last_sample; ++i) c.primitives.push_back(i);
      scene.contours.push_back(std::move(c));
    }
  }
  for (auto& l : scene.left_links) {
    std::sort(l.begin(), l.end());
    l.erase(std::unique(l.begin(), l.end()), l.end());
  }
  scene.left_links.resize(scene.left.size());
  scene.links_3d = scene.left_links;
  return sampled;
}

}  // namespace

SceneRepresentation oracle_edge_representation(const mjModel* m, const mjData* d,
                                               const std::vector<int>& object_bodies,
                                               const render::StereoFrame& frame,
                                               const render::StereoCalibration& calib, const OracleEdgeParams& p,
                                               OracleEdgeStats* stats) {
  const auto start = std::chrono::steady_clock::now();
  const cv::Mat& depth = frame.left_depth;
  const cv::Mat& bgr = frame.left;
  if (depth.type() != CV_32FC1 || bgr.type() != CV_8UC3 || depth.size() != bgr.size() ||
      depth.size() != calib.image_size)
    throw std::invalid_argument("oracle_edge_representation: the frame's left image and depth must be CV_8UC3 and "
                                "CV_32FC1 of the calibration's image size");
  const Camera cam = left_camera(calib);
  OracleEdgeStats st;
  SceneRepresentation scene;

  const ObjectGeoms og = collect_object_geoms(m, d, object_bodies, cam.t);
  const SurfacePixels px = label_surface_pixels(og, cam, depth, p);
  st.object_pixels = int(px.owner.size());
  const std::vector<Pair> pairs = edge_pairs(og, px, cam, depth, p);
  st.candidate_pairs = int(pairs.size());
  const std::vector<EdgePoint> points = snap_to_features(og, px, pairs, cam, depth, p);
  st.snapped_points = int(points.size());
  const std::vector<Run> runs = drop_duplicate_runs(points, runs_along_features(points, p), p);
  st.runs = int(runs.size());
  const std::vector<Chain> chains = walk_chains(runs, join_run_ends(points, runs, cam, p));
  st.chains = sample_chains(chains, points, og, cam, bgr, p, scene);

  st.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (stats) *stats = st;
  return scene;
}

}  // namespace oac::vision
