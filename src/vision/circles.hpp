#pragma once
// The hierarchical 3D circle detector of Başeski et al. (paper [B], seed
// lines 408-565): ellipse hypotheses fitted to merged 2D contours (§2.1),
// verified by their significance over the left image's 2D primitives (§2.2,
// Lowe), lifted to 3D circles on the plane of the 3D contours they contain
// (§2.3), and a final selection among similar ellipses by the significance of
// the projected 3D circles (§2.4).
//
// Conventions: pixels are OpenCV's (primitives.hpp); 3D is the robot base
// frame (render/calibration.hpp). Angles are radians unless a name says deg.
#include <array>
#include <optional>
#include <vector>

#include <opencv2/core.hpp>

#include "render/calibration.hpp"
#include "vision/primitives.hpp"

namespace oac::vision {

// ---- Conics and ellipses ---------------------------------------------------

// [B] eq. (1): a x^2 + 2b xy + c y^2 + 2d x + 2f y + g = 0, x = u, y = v in pixels.
struct Conic {
  double a = 0, b = 0, c = 0, d = 0, f = 0, g = 0;
  double evaluate(const cv::Point2d& p) const {
    return a * p.x * p.x + 2 * b * p.x * p.y + c * p.y * p.y + 2 * d * p.x + 2 * f * p.y + g;
  }
};

struct Ellipse2D {
  cv::Point2d centre;
  double semi_major = 0, semi_minor = 0;  // px, semi_major >= semi_minor > 0
  double angle = 0;  // direction of the major axis, from +u towards +v (clockwise on screen), [0, pi)
};

// [B] §2.3: ((cd - bf) / (b^2 - ac), (af - bd) / (b^2 - ac)). Not finite for a parabola.
cv::Point2d conic_centre(const Conic& q);

// The conic of an ellipse, normalised so that it is negative inside.
Conic conic_from_ellipse(const Ellipse2D& e);
// The ellipse of a conic, nullopt when the conic is not a real ellipse
// (b^2 - ac >= 0, empty, or not finite). Overall scale and sign are free.
std::optional<Ellipse2D> ellipse_from_conic(const Conic& q);

// cv::fitEllipse* output: size = full axes, angle (deg) of the width axis
// from +u towards +v.
Ellipse2D ellipse_from_rotated_rect(const cv::RotatedRect& r);
Conic conic_from_rotated_rect(const cv::RotatedRect& r);

// [B] eq. (5): the conic through five points, the null vector of the 5x6
// matrix [x^2 xy y^2 x y 1] (SVD, on points centred and scaled for
// conditioning). Four collinear points give a degenerate conic.
Conic conic_through_five_points(const std::array<cv::Point2d, 5>& pts);

// The point of the ellipse closest to `p` (Eberly's robust bisection in the
// ellipse frame, "Distance from a point to an ellipse", 2013), its distance,
// the undirected tangent orientation there in [0, pi) (the primitives'
// convention) and its eccentric anomaly t (point = centre + R(angle) (A cos t, B sin t)).
struct EllipsePoint {
  cv::Point2d point;
  double distance = 0;
  double tangent_orientation = 0;
  double anomaly = 0;
};
EllipsePoint closest_point_on_ellipse(const Ellipse2D& e, const cv::Point2d& p);

// Ramanujan's second approximation (relative error below 1e-9 for B/A >= 0.5, 4e-5 at worst).
double ellipse_perimeter(const Ellipse2D& e);

// ---- Significance ([B] §2.2) -------------------------------------------------

struct SignificanceParams {
  double max_distance_px = 1.0;                 // α1, eq. (2)
  double max_angle = 10.0 * CV_PI / 180.0;      // α2, eq. (3)
  // The diameter of the patch a primitive covers. [B] adds "the diameter of
  // the patch covered by the primitive"; ours are sampled PrimitiveParams::
  // spacing_px (5 px) apart along an edge, so a fully seen edge is covered once.
  double patch_diameter_px = 5.0;
};

// A uniform grid over primitive positions, so a significance test only looks
// at the primitives near the ellipse.
class PrimitiveGrid {
 public:
  explicit PrimitiveGrid(const std::vector<Primitive2D>& prims, double cell_px = 8.0);
  // Calls visit(index) once for each primitive in a cell within `radius` of
  // some point of `pts` (a superset of the primitives within `radius`).
  template <class Visit>
  void for_each_near(const std::vector<cv::Point2d>& pts, double radius, Visit&& visit) const;
  const std::vector<Primitive2D>& primitives() const { return *prims_; }

 private:
  std::vector<int> cells_near(const std::vector<cv::Point2d>& pts, double radius) const;
  const std::vector<Primitive2D>* prims_;
  double cell_;
  cv::Point2d origin_;
  int cols_ = 0, rows_ = 0;
  std::vector<int> cell_start_, cell_items_;  // CSR: the primitives of cell k are items [start[k], start[k+1])
  mutable std::vector<int> stamp_;
  mutable int stamp_value_ = 0;
};

// The supporting primitives' arcs: the covered length of `e` over its
// perimeter, in [0, 1]. A primitive supports e when it lies within α1 of e
// (eq. 2) and its orientation is within α2 of e's tangent at the closest point
// (eq. 3); it covers an arc of patch_diameter_px centred there (measured along
// the ellipse). The covered length is that of the union of these arcs, not the
// sum of the diameters: a double edge (two primitives side by side) or denser
// primitives cover an arc once. Not thread-safe per grid (it keeps a visit stamp).
double ellipse_significance(const Ellipse2D& e, const PrimitiveGrid& grid, const SignificanceParams& p = {});
double ellipse_significance(const Ellipse2D& e, const std::vector<Primitive2D>& prims,
                            const SignificanceParams& p = {});

// ---- 2D contours and ellipse hypotheses ([B] §2.1, §2.5) --------------------

struct Contour2D {
  std::vector<int> primitives;  // indices into the left primitives, ordered along the contour
  int front() const { return primitives.front(); }
  int back() const { return primitives.back(); }
};

struct CircleParams {
  SignificanceParams significance;
  // 2D contours. A link whose two primitives differ in orientation by more
  // than max_link_turn, or a chain whose successive link directions turn by
  // more than max_link_turn, is cut ([B] §2.5: a circular part must not be
  // glued to a non-circular one). The 2D links already bound a turn to about
  // 2 x LinkParams::max_cocircular_angle (57 deg); a small ellipse seen
  // obliquely turns ~30 deg per 5 px at the ends of its major axis.
  double max_link_turn = 45.0 * CV_PI / 180.0;
  // Straight runs are cut out of the chains (the silhouette lines of a
  // cylinder continue the brim tangentially, so no turn separates them): at
  // least `straight_run_primitives` consecutive primitives within
  // `straight_tolerance_px` of their fitted line. 8 primitives span ~35 px,
  // whose sagitta on a circle of radius 150 px is 1 px.
  int straight_run_primitives = 8;
  double straight_tolerance_px = 0.5;
  int min_contour_primitives = 3;
  // Merging ([B] §2.1, Ji & Haralick): two contours whose closest end points
  // are at most merge_distance_px apart. The source gives no value; 3 primitive spacings.
  double merge_distance_px = 15.0;
  // Hypotheses are single contours and chains of up to max_merged contours,
  // each one adjacent to the next (a path in the merge graph), and at most
  // max_hypotheses of them (singles first, then pairs, then longer chains):
  // the number of chains grows with the merge graph's degree.
  int max_merged = 3;
  int max_hypotheses = 4000;
  // Degenerate fits (ours): semi-axes outside this range (px) are rejected.
  double min_semi_axis_px = 5.0;
  double max_semi_axis_px = 400.0;
  // ... and so are fits whose RMS geometric residual over the contour exceeds this (e.g. collinear points).
  double max_fit_rms_px = 2.0;
  double min_significance = 0.6;  // α3 of the 2D hypothesis
  // 3D. A 3D contour belongs to a merged 2D contour when at least this share
  // of its primitives project into it (their left_index is one of its primitives).
  double min_contour_containment = 0.5;
  int min_plane_points = 5;
  // Weighted total least squares plane: weights 1 / (n^T Σ n + plane_sigma_floor^2)
  // (Σ = Primitive3D::position_covariance, so edges along the epipolar line
  // count little), plane_fit_passes passes, dropping points whose residual
  // exceeds plane_outlier_sigmas standard deviations and plane_outlier_floor.
  double plane_sigma_floor = 0.0005;  // m
  int plane_fit_passes = 4;
  double plane_outlier_sigmas = 3.0;
  double plane_outlier_floor = 0.002;  // m
  // Points nearly collinear (the second principal extent below this share of
  // the first) do not define a plane.
  double min_plane_aspect = 0.1;
  // circle_on_plane's perspective correction of the centre (0: [B]'s ray through the ellipse centre).
  int centre_iterations = 3;
  // Final selection ([B] §2.4): two ellipses are similar when
  // (dc / centre_scale)^2 + (dP / (perimeter_scale P))^2 + (w dθ / angle_scale)^2 <= 1,
  // dc their centre distance, dP their perimeter difference (P the larger),
  // dθ their major axis directions' difference, w = min(1, (1 - B/A) / round_eccentricity)
  // for the rounder of the two (a near-circle has no orientation). Ours.
  double similar_centre_px = 6.0;
  double similar_perimeter = 0.15;
  double similar_angle = 20.0 * CV_PI / 180.0;
  double round_eccentricity = 0.2;
  // A group is dropped when its best projected circle's significance is below
  // this. [B] §2.4 keeps the most significant and gives no threshold. Ours:
  // the projected 3D circle carries the 3D error on top of the ellipse's (at
  // 1 m, 0.7 mm is 1 px = α1), so α3 = 0.6 dropped correct brims: over the 47
  // circle_grasp scenes 49/56 upright brims kept at 0.6, 53/56 at 0.45, and on
  // 5 complex and 15 single-object reflex scenes no more false circles at 0.45
  // (docs/circles.md).
  double min_projected_significance = 0.45;
};

// Chains of the left image's 2D primitives along `links`: at a junction
// (degree > 2) only the two links that continue each other best (most nearly
// opposite directions) are kept; chains are cut at sharp turns and straight
// runs are cut out (CircleParams); pieces with fewer than
// min_contour_primitives are dropped. Deterministic (index order).
std::vector<Contour2D> contours_2d(const std::vector<Primitive2D>& prims, const Links& links,
                                   const CircleParams& p = {});

// The merged contours ([B] §2.1): every contour on its own, then chains of
// 2..max_merged contours that are adjacent in turn (closest end points within
// merge_distance_px), as sets of indices into `contours`, at most
// max_hypotheses in all.
std::vector<std::vector<int>> merge_contours(const std::vector<Contour2D>& contours,
                                             const std::vector<Primitive2D>& prims, const CircleParams& p = {});

// cv::fitEllipseDirect on the primitives' positions (>= 5 points), nullopt for
// a degenerate fit (not finite, semi-axes outside the range, RMS residual above max_fit_rms_px).
std::optional<Ellipse2D> fit_ellipse(const std::vector<cv::Point2d>& pts, const CircleParams& p = {});

// ---- 3D circles ([B] §2.3) ----------------------------------------------------

// [B] eq. (4): R cos(t) u + R sin(t) (n x u) + c.
struct Circle3D {
  cv::Vec3d centre{0, 0, 0};
  cv::Vec3d normal{0, 0, 1};  // unit; points towards the left camera
  cv::Vec3d u{1, 0, 0};       // unit, in the plane
  double radius = 0;
  cv::Vec3d point_at(double t) const {
    return radius * std::cos(t) * u + radius * std::sin(t) * normal.cross(u) + centre;
  }
};

struct Plane3D {
  cv::Vec3d point{0, 0, 0};
  cv::Vec3d normal{0, 0, 1};  // unit
  int inliers = 0;
};

// The robust weighted plane through `points` (CircleParams' plane_*), the
// normal turned towards `towards`; nullopt with fewer than min_plane_points
// (after trimming) or collinear points.
std::optional<Plane3D> fit_plane(const std::vector<const Primitive3D*>& points, const cv::Vec3d& towards,
                                 const CircleParams& p = {});

// The base-frame point where the left camera's ray through `px` meets the
// plane (nullopt: parallel, or behind the camera).
std::optional<cv::Vec3d> intersect_ray_with_plane(const render::CameraModel& cam, const cv::Point2d& px,
                                                  const Plane3D& plane);

// [B] §2.3: centre = the plane's point on the ray through the ellipse centre,
// radius = the median (ours; [B] takes one random primitive) over the
// contour primitives of the distance from the centre to their rays' points on
// the plane. u is the in-plane direction nearest the base frame's +X (+Y when
// the plane is nearly perpendicular to X). With centre_iterations > 0 (ours)
// the centre is then corrected for the perspective shift between a circle's
// projected centre and its ellipse's centre: the ray's image point is moved
// by the offset between the current circle's projected ellipse centre and
// e's, up to centre_iterations times. 0 is [B] as written.
std::optional<Circle3D> circle_on_plane(const Ellipse2D& e, const std::vector<cv::Point2d>& contour_pts,
                                        const Plane3D& plane, const render::CameraModel& cam,
                                        int centre_iterations = 3);

// The ellipse of the circle's projection into `cam` ([B] §2.4): the conic
// through the projections of t = 0, 80, ..., 320 deg. nullopt when a point is
// behind the camera or the conic is not an ellipse.
std::optional<Conic> project_circle(const Circle3D& circle, const render::CameraModel& cam);

// ---- The detector -----------------------------------------------------------------

struct DetectedCircle {
  Circle3D circle;
  Ellipse2D ellipse;            // the 2D hypothesis it came from
  Conic projected;              // the projection of `circle` into the left image
  Ellipse2D projected_ellipse;
  double significance_2d = 0;         // of `ellipse`
  double significance_projected = 0;  // of `projected_ellipse`
  std::vector<int> contour_primitives;  // the merged contour (left primitive indices)
  int group_size = 0;                   // similar verified hypotheses it was chosen from
};

struct CircleTimings {
  double contours_ms = 0, hypotheses_ms = 0, verify_ms = 0, circles_3d_ms = 0, selection_ms = 0, total_ms = 0;
  int contours = 0, merged = 0, fitted = 0, verified = 0, with_3d = 0, groups = 0;
};

// The whole pipeline on one perception pass (the left image's 2D primitives
// and links, the 3D primitives and contours). Circles come most significant first.
std::vector<DetectedCircle> detect_circles(const SceneRepresentation& scene, const render::StereoCalibration& calib,
                                           const CircleParams& p = {}, CircleTimings* t = nullptr);

// The detections' projected 3D circles drawn into the left image (white, as [B] Fig. 6).
void draw_circles(cv::Mat& bgr, const std::vector<DetectedCircle>& detections,
                  const render::StereoCalibration& calib);

// ---- implementation of the template ----

template <class Visit>
void PrimitiveGrid::for_each_near(const std::vector<cv::Point2d>& pts, double radius, Visit&& visit) const {
  for (int cell : cells_near(pts, radius))
    for (int k = cell_start_[static_cast<std::size_t>(cell)]; k < cell_start_[static_cast<std::size_t>(cell) + 1]; ++k)
      visit(cell_items_[static_cast<std::size_t>(k)]);
}

}  // namespace oac::vision
