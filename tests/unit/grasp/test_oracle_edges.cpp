// oracle_edges (issue 4, the oracle modes): 3D primitives sampled from the
// true visible object edges. A rendered workcell with a box and a flared cup
// of known poses; the truth here is computed from the object parameters, not
// from the model's geoms the oracle reads.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <set>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "render/calibration.hpp"
#include "render/stereo_renderer.hpp"
#include "grasp/ega.hpp"
#include "sim/world.hpp"
#include "vision/draw.hpp"
#include "vision/oracle_edges.hpp"

namespace {

using namespace oac;
using namespace oac::vision;
using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// The box: 100 x 50 x 60 mm, turned 25 deg about Z. The cup: brim radius 42
// mm, foot 30 mm, height 70 mm, wall 3 mm, handle towards +X turned by kCupYaw.
const Vector3d kBoxBase(0.42, 0.14, sim::CellLayout::floor_z);
constexpr double kBoxYaw = 25.0 * kPi / 180.0;
const Vector3d kBoxSize(0.100, 0.050, 0.060);
const Vector3d kCupBase(0.50, -0.12, sim::CellLayout::floor_z);
constexpr double kCupYaw = 60.0 * kPi / 180.0;
constexpr double kCupRadius = 0.042, kCupBaseRadius = 0.030, kCupHeight = 0.070, kCupWall = 0.003;

std::array<double, 4> yaw_quat(double yaw) { return {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}; }

Vector3d rotate_z(const Vector3d& v, double yaw) {
  return Vector3d(std::cos(yaw) * v.x() - std::sin(yaw) * v.y(), std::sin(yaw) * v.x() + std::cos(yaw) * v.y(), v.z());
}

struct Scene {
  sim::Workcell wc;
  sim::DataPtr data;
  render::StereoFrame frame;
  render::StereoCalibration calib;
  int box_body = -1, cup_body = -1;

  Scene() {
    sim::WorkcellSpec spec;
    spec.scene.storage_box = false;
    sim::ObjectInstance box = sim::make_instance(*sim::find_object_type("box"), "box");
    box.size["length"] = kBoxSize.x();
    box.size["width"] = kBoxSize.y();
    box.size["height"] = kBoxSize.z();
    box.pose.pos = {kBoxBase.x(), kBoxBase.y(), kBoxBase.z()};
    box.pose.quat = yaw_quat(kBoxYaw);
    box.fixed = true;
    sim::ObjectInstance cup = sim::make_instance(*sim::find_object_type("cup"), "cup");
    cup.size["radius"] = kCupRadius;
    cup.size["base_radius"] = kCupBaseRadius;
    cup.size["height"] = kCupHeight;
    cup.size["wall"] = kCupWall;
    cup.pose.pos = {kCupBase.x(), kCupBase.y(), kCupBase.z()};
    cup.pose.quat = yaw_quat(kCupYaw);
    cup.fixed = true;
    spec.scene.objects = {box, cup};
    wc = sim::make_workcell(spec, 0);
    data = sim::make_data(wc.model.get());
    mj_forward(wc.model.get(), data.get());
    render::StereoRenderer renderer(wc.model.get(), spec.camera.name, spec.camera.width, spec.camera.height);
    frame = renderer.render(data.get());
    calib = renderer.calibration(data.get());
    box_body = wc.object_body[0];
    cup_body = wc.object_body[1];
    // The drawn wall is a mesh ring of n facets (sim/objects_spec.cpp; its
    // collision boxes are not drawn): its corners stand out of the circle by
    // 1/cos(pi/n). n: the distinct directions of its vertices.
    const int ring = mj_name2id(wc.model.get(), mjOBJ_GEOM, "obj_cup_wall_visual");
    if (ring >= 0) {
      const int mesh = wc.model->geom_dataid[ring];
      // The mesh frame is MuJoCo's (centred, principal axes): directions about the body's Z.
      const int body = wc.model->geom_bodyid[ring];
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Rg(data->geom_xmat + 9 * ring), Rb(data->xmat + 9 * body);
      std::set<long> directions;
      for (int k = 0; k < wc.model->mesh_vertnum[mesh]; ++k) {
        const float* f = wc.model->mesh_vert + 3 * (wc.model->mesh_vertadr[mesh] + k);
        const Vector3d w = Rg * Vector3d(f[0], f[1], f[2]) + Eigen::Map<const Vector3d>(data->geom_xpos + 3 * ring) -
                           Eigen::Map<const Vector3d>(data->xpos + 3 * body);
        const Vector3d b = Rb.transpose() * w;
        directions.insert(std::lround(1e3 * (std::atan2(b.y(), b.x()) + M_PI)) % 6283);
      }
      cup_segments = int(directions.size());
    }
  }
  int cup_segments = 0;

  SceneRepresentation represent(const std::vector<int>& bodies, OracleEdgeStats* stats = nullptr) const {
    return oracle_edge_representation(wc.model.get(), data.get(), bodies, frame, calib, {}, stats);
  }
  Vector3d eye() const {
    const auto& t = calib.left.t_base_cam;
    return Vector3d(t[0], t[1], t[2]);
  }
};

const Scene& scene() {
  static const Scene s;
  return s;
}

// Pictures for a look by eye: ORACLE_EDGES_DEBUG=<dir>.
void dump(const Scene& s, const SceneRepresentation& rep, const std::string& name) {
  const char* dir = std::getenv("ORACLE_EDGES_DEBUG");
  if (!dir) return;
  cv::Mat img = draw_primitives(s.frame.left, rep.left, &rep.left_links);
  cv::imwrite(std::string(dir) + "/" + name + ".png", img);
  if (rep.left.empty()) return;
  // And enlarged around the primitives.
  double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
  for (const auto& q : rep.left) {
    u0 = std::min(u0, q.position.x), u1 = std::max(u1, q.position.x);
    v0 = std::min(v0, q.position.y), v1 = std::max(v1, q.position.y);
  }
  const cv::Rect box = cv::Rect(int(u0) - 12, int(v0) - 12, int(u1 - u0) + 24, int(v1 - v0) + 24) &
                       cv::Rect(0, 0, img.cols, img.rows);
  for (const auto& [image, suffix] : {std::pair{img, "_zoom"}, std::pair{s.frame.left, "_left_zoom"}}) {
    cv::Mat zoom;
    cv::resize(image(box), zoom, cv::Size(), 6, 6, cv::INTER_NEAREST);
    cv::imwrite(std::string(dir) + "/" + name + suffix + ".png", zoom);
  }
}

// ---------------------------------------------------------------------------
// The box's truth

struct Segment {
  Vector3d a, b;
  Vector3d face_normal[2];  // outward normals of the two faces that meet there
};

std::vector<Segment> box_edges() {
  const Vector3d half = kBoxSize / 2;
  const Vector3d centre = kBoxBase + Vector3d(0, 0, half.z());
  std::vector<Segment> edges;
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int si : {-1, 1})
      for (int sj : {-1, 1}) {
        Vector3d a = Vector3d::Zero(), b = Vector3d::Zero();
        a[i] = b[i] = si * half[i];
        a[j] = b[j] = sj * half[j];
        a[k] = -half[k];
        b[k] = half[k];
        Segment s;
        s.a = centre + rotate_z(a, kBoxYaw);
        s.b = centre + rotate_z(b, kBoxYaw);
        s.face_normal[0] = rotate_z(si * Vector3d::Unit(i), kBoxYaw);
        s.face_normal[1] = rotate_z(sj * Vector3d::Unit(j), kBoxYaw);
        edges.push_back(s);
      }
  }
  return edges;
}

double distance_to(const Vector3d& p, const Segment& s, double* along = nullptr) {
  const Vector3d d = s.b - s.a;
  const double t = std::clamp((p - s.a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  if (along) *along = t * d.norm();
  return (p - (s.a + t * d)).norm();
}

double angle_deg(const Vector3d& a, const Vector3d& b) {
  return std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))) * 180 / kPi;
}

// A face is seen when its outward normal points to the eye's side of it.
bool face_seen(const Segment& s, int f, const Vector3d& eye) {
  const Vector3d mid = (s.a + s.b) / 2;
  return s.face_normal[f].dot(eye - mid) > 0;
}

int nearest_edge(const Vector3d& p, const std::vector<Segment>& edges, double* distance) {
  int best = -1;
  double bd = 1e9;
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const double dd = distance_to(p, edges[e]);
    if (dd < bd) {
      bd = dd;
      best = int(e);
    }
  }
  *distance = bd;
  return best;
}

// Structure any oracle representation must have.
void expect_well_formed(const SceneRepresentation& rep) {
  ASSERT_EQ(rep.primitives.size(), rep.left.size());
  ASSERT_EQ(rep.left_links.size(), rep.left.size());
  ASSERT_EQ(rep.links_3d.size(), rep.primitives.size());
  EXPECT_TRUE(rep.right.empty());
  std::vector<int> contour_of(rep.primitives.size(), -1), rank(rep.primitives.size(), -1);
  for (std::size_t c = 0; c < rep.contours.size(); ++c) {
    EXPECT_GE(rep.contours[c].primitives.size(), 3u);
    for (std::size_t k = 0; k < rep.contours[c].primitives.size(); ++k) {
      const int i = rep.contours[c].primitives[k];
      ASSERT_GE(i, 0);
      ASSERT_LT(i, int(rep.primitives.size()));
      EXPECT_EQ(contour_of[i], -1) << "primitive " << i << " in two contours";
      contour_of[i] = int(c);
      rank[i] = int(k);
    }
  }
  for (std::size_t i = 0; i < rep.primitives.size(); ++i) {
    const Primitive3D& P = rep.primitives[i];
    EXPECT_EQ(P.left_index, int(i));
    EXPECT_EQ(P.right_index, -1);
    EXPECT_NEAR(P.orientation.norm(), 1.0, 1e-9);
    const Primitive2D& q = rep.left[i];
    EXPECT_GE(q.orientation, 0.0);
    EXPECT_LT(q.orientation, kPi);
    EXPECT_NEAR(std::abs(q.phase), kPi / 2, 1e-12);
    for (int j : rep.left_links[i]) {
      // A link joins neighbours along one chain: adjacent in one contour
      // (or its two ends when it is closed), or a chain too short to be one.
      // About spacing_px apart in the image.
      EXPECT_LT(cv::norm(rep.left[j].position - rep.left[i].position), 8.0) << "link " << i << "-" << j;
      EXPECT_EQ(contour_of[i], contour_of[j]) << "link " << i << "-" << j << " across contours";
      if (contour_of[i] >= 0) {
        const int n = int(rep.contours[contour_of[i]].primitives.size());
        const int gap = std::abs(rank[i] - rank[j]);
        EXPECT_TRUE(gap == 1 || gap == n - 1) << "link " << i << "-" << j << " skips along its contour";
      } else {
        EXPECT_EQ(std::abs(int(i) - j), 1);
      }
      const auto& back = rep.left_links[j];
      EXPECT_TRUE(std::find(back.begin(), back.end(), int(i)) != back.end()) << "links not symmetric";
    }
    EXPECT_LE(rep.left_links[i].size(), 2u);
  }
  if (!rep.contours.empty()) {
    // Consecutive members of a contour are linked.
    for (const auto& c : rep.contours)
      for (std::size_t k = 1; k < c.primitives.size(); ++k) {
        const auto& l = rep.left_links[c.primitives[k - 1]];
        EXPECT_TRUE(std::find(l.begin(), l.end(), c.primitives[k]) != l.end());
      }
  }
}

}  // namespace

TEST(OracleEdges, BoxPrimitivesLieOnTheTrueEdges) {
  const Scene& s = scene();
  OracleEdgeStats stats;
  const SceneRepresentation rep = s.represent({s.box_body}, &stats);
  dump(s, rep, "box");
  std::printf("box: %zu primitives, %zu contours; %d object pixels, %d candidate pairs, %d snapped, %d runs, %d chains, %.1f ms\n",
              rep.primitives.size(), rep.contours.size(), stats.object_pixels, stats.candidate_pairs,
              stats.snapped_points, stats.runs, stats.chains, stats.ms);
  ASSERT_GT(rep.primitives.size(), 20u);
  expect_well_formed(rep);
  const auto edges = box_edges();
  double worst_mm = 0, worst_deg = 0;
  for (std::size_t i = 0; i < rep.primitives.size(); ++i) {
    const Primitive3D& P = rep.primitives[i];
    double dist = 0;
    const int e = nearest_edge(P.position, edges, &dist);
    worst_mm = std::max(worst_mm, dist * 1e3);
    const double a = angle_deg(P.orientation, edges[e].b - edges[e].a);
    worst_deg = std::max(worst_deg, a);
    EXPECT_LT(dist, 0.001) << "primitive " << i << " is " << dist * 1e3 << " mm off the box edges";
    EXPECT_LT(a, 2.0) << "primitive " << i << " turned " << a << " deg from its edge";
    // The 2D primitive is the projection of the 3D one.
    const cv::Point2d uv = render::project(s.calib.left, cv::Vec3d(P.position.x(), P.position.y(), P.position.z()));
    const Primitive2D& q = rep.left[i];
    EXPECT_LT(cv::norm(uv - q.position), 1e-6);
    // On a top edge, the side towards the top face's middle shows the yellow
    // box, and the phase says which side is brighter.
    if (std::min(edges[e].a.z(), edges[e].b.z()) > kBoxBase.z() + kBoxSize.z() - 1e-6) {
      const Vector3d top = kBoxBase + Vector3d(0, 0, kBoxSize.z());
      const cv::Point2d c = render::project(s.calib.left, cv::Vec3d(top.x(), top.y(), top.z()));
      const cv::Point2d n_left(std::sin(q.orientation), -std::cos(q.orientation));
      const Colour& inner = n_left.dot(c - q.position) > 0 ? q.colour_left : q.colour_right;
      EXPECT_GT(inner[0], 2 * inner[2]) << "primitive " << i << ": not the box's yellow on its inner side";
      EXPECT_GT(inner[1], 2 * inner[2]) << "primitive " << i;
      const double grey_left = q.colour_left[0] + q.colour_left[1] + q.colour_left[2];
      const double grey_right = q.colour_right[0] + q.colour_right[1] + q.colour_right[2];
      EXPECT_EQ(q.phase > 0, grey_left > grey_right) << "primitive " << i;
      EXPECT_EQ(P.phase, q.phase);
    }
  }
  RecordProperty("worst_distance_mm", std::to_string(worst_mm));
  RecordProperty("worst_angle_deg", std::to_string(worst_deg));
  std::printf("box: worst %.3f mm, %.3f deg\n", worst_mm, worst_deg);
}

TEST(OracleEdges, BoxVisibleEdgesAreCoveredAndHiddenOnesEmpty) {
  const Scene& s = scene();
  const SceneRepresentation rep = s.represent({s.box_body});
  const auto edges = box_edges();
  const Vector3d eye = s.eye();
  // Samples of each edge, 1 mm apart, covered when a primitive assigned to
  // that edge is within 6 mm (a bit over half the 5 px spacing at 1.4 m).
  std::vector<std::vector<double>> along(edges.size());
  for (const Primitive3D& P : rep.primitives) {
    double dist = 0;
    const int e = nearest_edge(P.position, edges, &dist);
    double t = 0;
    distance_to(P.position, edges[e], &t);
    along[e].push_back(t);
  }
  for (std::size_t e = 0; e < edges.size(); ++e) {
    const Segment& seg = edges[e];
    const double length = (seg.b - seg.a).norm();
    const bool seen0 = face_seen(seg, 0, eye), seen1 = face_seen(seg, 1, eye);
    const bool bottom = std::max(seg.a.z(), seg.b.z()) < kBoxBase.z() + 1e-6;
    const bool top = std::min(seg.a.z(), seg.b.z()) > kBoxBase.z() + kBoxSize.z() - 1e-6;
    int covered = 0, total = 0;
    for (double t = 0.0005; t < length; t += 0.001, ++total) {
      bool near = false;
      for (double a : along[e]) near = near || std::abs(a - t) < 0.006;
      covered += near;
    }
    const double share = double(covered) / total;
    std::printf("edge %zu (%s%s, faces seen %d %d): %zu primitives, %.0f %% covered\n", e,
                top ? "top" : bottom ? "bottom" : "side", "", seen0, seen1, along[e].size(), 100 * share);
    if (!seen0 && !seen1) {
      // Hidden behind the box: nothing but what belongs to a visible edge at
      // its ends (within 5 mm of a corner).
      for (double a : along[e]) EXPECT_TRUE(a < 0.005 || a > length - 0.005) << "hidden edge " << e << " at " << a;
    } else if (top) {
      EXPECT_GE(share, 0.8) << "top edge " << e;
    } else {
      // The side and floor edges of faces seen: most of them too.
      EXPECT_GE(share, 0.7) << "edge " << e;
    }
  }
}

TEST(OracleEdges, CupHasNoPrimitivesOnTheSeamsOfItsWall) {
  const Scene& s = scene();
  OracleEdgeStats stats;
  const SceneRepresentation rep = s.represent({s.cup_body}, &stats);
  dump(s, rep, "cup");
  std::printf("cup: %zu primitives, %zu contours; %d object pixels, %d candidate pairs, %d snapped, %d runs, %d chains, %.1f ms\n",
              rep.primitives.size(), rep.contours.size(), stats.object_pixels, stats.candidate_pairs,
              stats.snapped_points, stats.runs, stats.chains, stats.ms);
  ASSERT_GT(rep.primitives.size(), 30u);
  expect_well_formed(rep);
  const Vector3d eye = s.eye();
  const Vector3d axis_dir = Vector3d::UnitZ();
  ASSERT_GE(s.cup_segments, 8);
  std::printf("cup: drawn ring of %d facets\n", s.cup_segments);
  const double half_segment = kPi / s.cup_segments;
  int rim = 0, bottom = 0, silhouette_left = 0, silhouette_right = 0, handle = 0;
  for (std::size_t i = 0; i < rep.primitives.size(); ++i) {
    const Primitive3D& P = rep.primitives[i];
    const Vector3d local = rotate_z(P.position - kCupBase, -kCupYaw);  // handle along +X
    const double height = local.z(), radius = std::hypot(local.x(), local.y());
    // The wall's outer face at this height (a cone from the foot to the brim).
    const double outer = kCupBaseRadius + (kCupRadius - kCupBaseRadius) * height / kCupHeight;
    // The handle stands out of the wall on the +X side.
    if (local.x() > 0 && std::abs(local.y()) < 0.015 && radius > outer / std::cos(half_segment) + 0.0015) {
      ++handle;
      continue;
    }
    EXPECT_LT(radius, outer / std::cos(half_segment) + 0.001) << "primitive " << i << " outside the wall";
    EXPECT_GT(radius, outer - kCupWall - 0.001) << "primitive " << i << " inside the wall";
    if (height > kCupHeight - 0.004) {
      ++rim;
      EXPECT_LT(height, kCupHeight + 0.001);
      // Along the brim: horizontal and tangential (up to the polygon's half angle).
      const Vector3d radial = Vector3d(local.x(), local.y(), 0).normalized();
      const Vector3d dir = rotate_z(P.orientation, -kCupYaw);
      EXPECT_LT(std::abs(dir.z()), std::sin(10 * kPi / 180)) << "rim primitive " << i;
      EXPECT_LT(std::abs(dir.dot(radial)), std::sin(half_segment + 2 * kPi / 180)) << "rim primitive " << i;
    } else if (height < 0.003) {
      ++bottom;
    } else {
      // Between the brim and the foot only the silhouette lines are edges:
      // the view ray grazes the wall there, and the edge runs up the wall.
      const Vector3d radial_world = rotate_z(Vector3d(local.x(), local.y(), 0).normalized(), kCupYaw);
      const Vector3d ray = (P.position - eye).normalized();
      // On a flared polygonal wall the silhouette runs along a vertex where the
      // ray passes between a front and a back face: |ray . radial| is at most
      // sin(half a segment) plus the flare's share |ray_z| tan(beta), and a
      // sampling margin; a seam facing the camera has |ray . radial| near 1.
      const double flare = (kCupRadius - kCupBaseRadius) / kCupHeight;
      // The drawn ring is nearly round (64 facets), so the silhouette's pixel
      // quantisation moves it around the wall: a point one pixel footprint f
      // inside a silhouette of radius R lies sqrt(2 f / R) rad round from it.
      const double footprint = (P.position - eye).norm() / s.calib.left.K(0, 0);
      const double quantisation = std::sqrt(2 * footprint / outer);
      const double grazing = std::sin(half_segment) + std::abs(ray.z()) * flare + quantisation + 0.03;
      EXPECT_LT(std::abs(ray.dot(radial_world)), grazing) << "primitive " << i << " on the wall facing the camera (a seam?) at local "
                                                           << local.transpose() << " radius " << radius << " outer " << outer;
      EXPECT_LT(angle_deg(P.orientation, axis_dir), 15.0) << "primitive " << i << " not along the wall";
      ++(ray.cross(radial_world).z() > 0 ? silhouette_left : silhouette_right);
    }
  }
  std::printf("cup: rim %d, bottom %d, silhouettes %d + %d, handle %d\n", rim, bottom, silhouette_left,
              silhouette_right, handle);
  if (std::getenv("ORACLE_EDGES_DEBUG"))
    for (std::size_t i = 0; i < rep.primitives.size(); ++i) {
      const Primitive3D& P = rep.primitives[i];
      const Vector3d local = rotate_z(P.position - kCupBase, -kCupYaw);
      const Vector3d dir = rotate_z(P.orientation, -kCupYaw);
      const double phi = std::atan2(local.y(), local.x()) * 180 / kPi;
      const Vector3d radial = Vector3d(local.x(), local.y(), 0).normalized();
      std::printf("  %3zu uv(%.1f,%.1f) h=%.1f r=%.1f phi=%.1f dir(%.2f,%.2f,%.2f) dir.rad=%.2f links:", i, rep.left[i].position.x,
                  rep.left[i].position.y, local.z() * 1e3, std::hypot(local.x(), local.y()) * 1e3, phi, dir.x(), dir.y(),
                  dir.z(), dir.dot(radial));
      for (int j : rep.left_links[i]) std::printf(" %d(%.1fmm)", j, (rep.primitives[j].position - P.position).norm() * 1e3);
      std::printf("\n");
    }
  // The brim (outer and inner edge, 2 x 264 mm at ~9 mm per primitive) is there.
  EXPECT_GE(rim, 40);
  // Both silhouette lines (~75 mm, ~14 mm per primitive as they recede), the
  // right one partly behind the handle.
  // At least half of the left line (the count depends on the ring's segment
  // count, which moves the vertex the silhouette runs along).
  EXPECT_GE(silhouette_left, 3);
  EXPECT_GE(silhouette_right, 2);
  EXPECT_GE(handle, 5);
  // At least one long rim contour.
  std::size_t longest = 0;
  for (const auto& c : rep.contours) longest = std::max(longest, c.primitives.size());
  EXPECT_GE(longest, 15u);
}

TEST(OracleEdges, BothObjectsTogetherAreTheUnionOfEach) {
  const Scene& s = scene();
  const SceneRepresentation box = s.represent({s.box_body}), cup = s.represent({s.cup_body});
  const SceneRepresentation both = s.represent({s.box_body, s.cup_body});
  dump(s, both, "both");
  expect_well_formed(both);
  // The objects stand apart: listing both adds nothing and drops nothing.
  EXPECT_NEAR(double(both.primitives.size()), double(box.primitives.size() + cup.primitives.size()), 2.0);
  EXPECT_EQ(both.contours.size(), box.contours.size() + cup.contours.size());
  EXPECT_TRUE(s.represent({}).primitives.empty());
}

// What the oracle is for: the grasp reflex runs on it unchanged. The box's
// parallel top edges and the cup's brim give similar contour pairs (co-planar
// and co-colour), hence hypotheses.
TEST(OracleEdges, TheReflexMakesHypothesesFromIt) {
  const Scene& s = scene();
  const SceneRepresentation rep = s.represent({s.box_body, s.cup_body});
  grasp::EgaParams params;
  const auto popovic = grasp::generate_egas(rep, s.eye(), params);
  params.definition = grasp::EgaDefinition::aarno2007;
  const auto aarno = grasp::generate_egas(rep, s.eye(), params);
  std::printf("reflex on oracle_edges: %d similar contour pairs, %zu popovic2008 hypotheses, %zu aarno2007\n",
              popovic.popovic_stats.similar_contour_pairs, popovic.hypotheses.size(), aarno.hypotheses.size());
  EXPECT_GT(popovic.popovic_stats.similar_contour_pairs, 0);
  EXPECT_GT(popovic.hypotheses.size(), 0u);
  EXPECT_GT(aarno.hypotheses.size(), 0u);
}

// Every object type of the set: the outline against the floor is covered, and
// every primitive sits on a surface seen at its pixel.
TEST(OracleEdges, EveryObjectTypeGivesItsOutline) {
  sim::WorkcellSpec spec;
  spec.scene.storage_box = false;
  int k = 0;
  for (const auto& type : sim::object_types()) {
    // The elastic cup is the squeeze apparatus of [D] §III-D, not a scene
    // object: its wall pieces leave gaps that show the inside, so an edge of a
    // piece stands in front of the pixels seen through the gap.
    if (type.name == "elastic_cup") continue;
    // The open laptop (33 x 29 cm footprint with its lid) does not fit the
    // grid's 17 cm cells: it would stand in its neighbours. Not covered here.
    if (type.name == "laptop") continue;
    sim::ObjectInstance o = sim::make_instance(type, type.name);
    o.pose.pos = {0.20 + 0.17 * (k / 5), -0.40 + 0.2 * (k % 5), sim::CellLayout::floor_z};
    o.pose.quat = yaw_quat(0.4 * k);
    o.fixed = true;
    spec.scene.objects.push_back(o);
    ++k;
  }
  spec.camera.position = {1.0, 0.0, 0.75};
  spec.camera.look_at = {0.45, 0.0, -0.25};
  sim::Workcell wc = sim::make_workcell(spec, 0);
  auto data = sim::make_data(wc.model.get());
  mj_forward(wc.model.get(), data.get());
  render::StereoRenderer renderer(wc.model.get(), spec.camera.name, spec.camera.width, spec.camera.height);
  const auto frame = renderer.render(data.get());
  const auto calib = renderer.calibration(data.get());
  OracleEdgeStats st;
  const auto rep = oracle_edge_representation(wc.model.get(), data.get(), wc.object_body, frame, calib, {}, &st);
  std::printf("all types: %zu primitives, %zu contours, %.1f ms\n", rep.primitives.size(), rep.contours.size(), st.ms);
  expect_well_formed(rep);

  const auto& K = calib.left.K;
  const cv::Mat& depth = frame.left_depth;
  auto world_at = [&](int u, int v) {
    const double z = depth.at<float>(v, u);
    const cv::Vec3d c((u - K(0, 2)) / K(0, 0) * z, (v - K(1, 2)) / K(1, 1) * z, z);
    return cv::Vec3d(calib.left.R_base_cam * c + calib.left.t_base_cam);
  };
  auto height_at = [&](int u, int v) {
    if (!(depth.at<float>(v, u) > 0)) return -1.0;
    return world_at(u, v)[2] - sim::CellLayout::floor_z;
  };
  auto nearest_object = [&](const cv::Vec3d& w) {
    int best = -1;
    double bd = 0.13;  // every object's footprint is within 13 cm of its origin
    for (std::size_t o = 0; o < spec.scene.objects.size(); ++o) {
      const auto& pos = spec.scene.objects[o].pose.pos;
      const double dd = std::hypot(w[0] - pos[0], w[1] - pos[1]);
      if (dd < bd) bd = dd, best = int(o);
    }
    return best;
  };

  // Each primitive sits on what its pixel shows: not behind the nearest
  // surface around its projection, not in front of the farthest.
  std::vector<int> per_object(spec.scene.objects.size(), 0);
  for (std::size_t i = 0; i < rep.primitives.size(); ++i) {
    const cv::Vec3d c = render::to_camera(calib.left, cv::Vec3d(rep.primitives[i].position.data()));
    const cv::Point2d& uv = rep.left[i].position;
    double lo = 1e9, hi = 0;
    for (int v = int(std::floor(uv.y)) - 1; v <= int(std::floor(uv.y)) + 2; ++v)
      for (int u = int(std::floor(uv.x)) - 1; u <= int(std::floor(uv.x)) + 2; ++u) {
        const double z = depth.at<float>(v, u);
        lo = std::min(lo, z);
        hi = std::max(hi, z);
      }
    EXPECT_GT(c[2], lo - 0.003) << "primitive " << i << " floats in front of its pixels";
    // A silhouette on a polygonal ring runs along a vertex the adjacent front
    // face can hide by up to the wall thickness (3 mm) plus a pixel's footprint.
    EXPECT_LT(c[2], hi + 0.004) << "primitive " << i << " is hidden behind its pixels";
    const int o = nearest_object(cv::Vec3d(rep.primitives[i].position.data()));
    if (o >= 0) ++per_object[std::size_t(o)];
  }
  for (std::size_t o = 0; o < per_object.size(); ++o) {
    std::printf("  %-12s %3d primitives\n", spec.scene.objects[o].type.c_str(), per_object[o]);
    EXPECT_GE(per_object[o], 8) << spec.scene.objects[o].type;
  }

  // The outline: object pixels (above the floor) next to a floor pixel more
  // than 5 mm farther. Covered when a primitive lies within 3 px.
  cv::Mat near_primitive(depth.size(), CV_8U, cv::Scalar(0));
  for (const auto& q : rep.left)
    cv::circle(near_primitive, cv::Point(int(std::lround(q.position.x)), int(std::lround(q.position.y))), 3, 255, -1);
  int outline = 0, covered = 0;
  cv::Mat missed = frame.left.clone();
  for (int v = 1; v + 1 < depth.rows; ++v)
    for (int u = 1; u + 1 < depth.cols; ++u) {
      if (height_at(u, v) < 0.003 || nearest_object(world_at(u, v)) < 0) continue;
      bool edge = false;
      for (auto [du, dv] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
        const double hn = height_at(u + du, v + dv);
        edge = edge || (hn >= 0 && hn < 0.0005 && depth.at<float>(v + dv, u + du) > depth.at<float>(v, u) + 0.005);
      }
      if (!edge) continue;
      ++outline;
      if (near_primitive.at<uchar>(v, u)) ++covered;
      else cv::circle(missed, cv::Point(u, v), 1, cv::Scalar(255, 0, 255), -1);
    }
  const double share = double(covered) / std::max(outline, 1);
  std::printf("all types: outline pixels %d, %.1f %% covered\n", outline, 100 * share);
  RecordProperty("outline_covered_percent", std::to_string(100 * share));
  EXPECT_GT(outline, 500);
  EXPECT_GE(share, 0.85);
  if (const char* dir = std::getenv("ORACLE_EDGES_DEBUG")) {
    cv::imwrite(std::string(dir) + "/all_missed.png", missed);
    cv::imwrite(std::string(dir) + "/all.png", draw_primitives(frame.left, rep.left, &rep.left_links));
  }
}
