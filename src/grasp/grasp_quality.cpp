#include "grasp/grasp_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/QR>
#include <Eigen/SVD>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace oac::grasp {

namespace {

// The cone frame. Without a given tangent this is GraspIt's Contact
// constructor: tangentX = n × x̂ (n × ẑ when n is along x̂), tangentY = n × tangentX.
void tangent_frame(const Contact& contact, const Eigen::Vector3d& n, Eigen::Vector3d& t1, Eigen::Vector3d& t2) {
  const Eigen::Vector3d given = contact.tangent - n * n.dot(contact.tangent);
  if (given.norm() > 1e-9 * std::max(1.0, contact.tangent.norm())) {
    t1 = given.normalized();
  } else if (std::abs(n.dot(Eigen::Vector3d::UnitX())) > 1.0 - 1e-12) {
    t1 = n.cross(Eigen::Vector3d::UnitZ()).normalized();
  } else {
    t1 = n.cross(Eigen::Vector3d::UnitX()).normalized();
  }
  t2 = n.cross(t1).normalized();
}

// qhull's messages for degenerate input ("initial simplex is flat") are
// expected here, thousands of times per model: send them nowhere.
FILE* qhull_sink() {
  static FILE* sink = [] {
    FILE* f = std::fopen("/dev/null", "w");
    return f ? f : stderr;
  }();
  return sink;
}

// Fewer than 6 independent directions of spread: the hull is flat (or a
// point), so it has no 6D volume and the origin cannot be strictly inside.
// Checked before qhull because it is cheap and it is the common case of a
// bad grasp (two contacts, a single contact point, frictionless contacts
// through the centre of mass). qhull's own flat-simplex error remains the
// backstop for nearly-flat sets.
bool spans_six_dimensions(const std::vector<Wrench>& wrenches) {
  if (wrenches.size() < 7) return false;
  Wrench mean = Wrench::Zero();
  for (const auto& w : wrenches) mean += w;
  mean /= static_cast<double>(wrenches.size());
  Eigen::Matrix<double, 6, 6> scatter = Eigen::Matrix<double, 6, 6>::Zero();
  for (const auto& w : wrenches) scatter.noalias() += (w - mean) * (w - mean).transpose();
  // The scatter's singular values are the squared spreads (descending).
  const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 6>> svd(scatter);
  const auto& values = svd.singularValues();
  if (!(values(0) > 0.0)) return false;
  return values(5) > 1e-18 * values(0);  // spread ratio 1e-9
}

// One qhull run with the given options; false if qhull failed (quality
// untouched then). qhull reads the coordinates in place (ismalloc False).
bool hull_quality(std::vector<coordT>& coords, int count, const std::string& options, double closure_tolerance,
                  GraspQuality& quality) {
  std::string command = "qhull " + options;
  FILE* sink = qhull_sink();
  qhT qh_state;
  qhT* qh = &qh_state;
  qh_zero(qh, sink);
  const int exitcode = qh_new_qhull(qh, 6, count, coords.data(), False, command.data(), nullptr, sink);
  if (exitcode == 0) {
    // Facet hyperplanes: unit outward normal, normal·x + offset = 0, so the
    // origin's distance is -offset and the origin is inside iff every offset
    // is negative (GraspIt's GWS::computeHyperplaneMetrics).
    double nearest = std::numeric_limits<double>::infinity();
    int facets = 0;
    facetT* facet;
    FORALLfacets {
      ++facets;
      const double distance = -facet->offset;
      if (distance < nearest) {
        nearest = distance;
        for (int d = 0; d < 6; ++d) quality.weakest_direction(d) = facet->normal[d];
      }
    }
    quality.facets = facets;
    if (qh->hasAreaVolume && std::isfinite(qh->totvol)) quality.volume = std::max(0.0, qh->totvol);
    if (facets > 0 && nearest > closure_tolerance) {
      quality.force_closure = true;
      quality.epsilon = nearest;
    }
  }
  qh->NOerrexit = True;
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  return exitcode == 0;
}

}  // namespace

double max_radius(const std::vector<Eigen::Vector3d>& vertices, const Eigen::Vector3d& centre_of_mass) {
  double r2 = 0.0;
  for (const auto& v : vertices) r2 = std::max(r2, (v - centre_of_mass).squaredNorm());
  return std::sqrt(r2);
}

std::vector<Wrench> contact_wrenches(const Contact& contact, const Eigen::Vector3d& centre_of_mass, double r_max,
                                     int friction_edges) {
  std::vector<Wrench> out;
  if (friction_edges < 1 || !(r_max > 0.0) || !(contact.normal.norm() > 0.0)) return out;
  const Eigen::Vector3d n = contact.normal.normalized();
  Eigen::Vector3d t1, t2;
  tangent_frame(contact, n, t1, t2);
  const Eigen::Vector3d r = contact.position - centre_of_mass;
  const double mu = std::max(0.0, contact.friction);
  out.reserve(static_cast<std::size_t>(friction_edges));
  for (int j = 0; j < friction_edges; ++j) {
    const double theta = 2.0 * std::numbers::pi * j / friction_edges;
    const Eigen::Vector3d f = n + mu * (std::cos(theta) * t1 + std::sin(theta) * t2);
    Wrench w;
    w << f, r.cross(f) / r_max;
    out.push_back(w);
  }
  return out;
}

namespace {

// The edge wrenches of every contact, in contact order: the points of the grasp wrench space.
std::vector<Wrench> all_contact_wrenches(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass,
                                         double r_max, int friction_edges) {
  std::vector<Wrench> wrenches;
  wrenches.reserve(contacts.size() * static_cast<std::size_t>(std::max(0, friction_edges)));
  for (const auto& c : contacts) {
    const auto w = contact_wrenches(c, centre_of_mass, r_max, friction_edges);
    wrenches.insert(wrenches.end(), w.begin(), w.end());
  }
  return wrenches;
}

}  // namespace

GraspQuality wrench_space_quality(const std::vector<Wrench>& wrenches, const QualityParams& params) {
  GraspQuality quality;
  quality.wrenches = static_cast<int>(wrenches.size());
  if (!spans_six_dimensions(wrenches)) return quality;

  std::vector<coordT> coords(6 * wrenches.size());
  for (std::size_t i = 0; i < wrenches.size(); ++i)
    for (int d = 0; d < 6; ++d) coords[6 * i + static_cast<std::size_t>(d)] = wrenches[i](d);
  for (const auto& options : params.qhull_attempts) {
    ++quality.qhull_runs;
    if (hull_quality(coords, static_cast<int>(wrenches.size()), options, params.closure_tolerance, quality)) break;
  }
  return quality;
}

GraspQuality grasp_quality(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                           const QualityParams& params) {
  const std::vector<Wrench> wrenches = all_contact_wrenches(contacts, centre_of_mass, r_max, params.friction_edges);
  return wrench_space_quality(wrenches, params);
}

namespace {

// The affine minimum of the corral: argmin |sum a_i p_i| with sum a_i = 1,
// as p_0 + B b (B's columns p_i - p_0) by least squares. false if the corral
// is affinely dependent to working precision (Wolfe keeps it independent in
// exact arithmetic; rounding may not).
bool affine_minimum(const std::vector<Wrench>& points, const std::vector<int>& corral, std::vector<double>& alpha) {
  const int k = static_cast<int>(corral.size());
  alpha.assign(static_cast<std::size_t>(k), 0.0);
  if (k == 1) {
    alpha[0] = 1.0;
    return true;
  }
  const Wrench& p0 = points[static_cast<std::size_t>(corral[0])];
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, 6> B(6, k - 1);
  for (int i = 1; i < k; ++i) B.col(i - 1) = points[static_cast<std::size_t>(corral[static_cast<std::size_t>(i)])] - p0;
  const Eigen::ColPivHouseholderQR<decltype(B)> qr(B);
  if (qr.rank() < k - 1) return false;
  const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 6, 1> beta = qr.solve(-p0);
  double rest = 1.0;
  for (int i = 1; i < k; ++i) {
    alpha[static_cast<std::size_t>(i)] = beta(i - 1);
    rest -= beta(i - 1);
  }
  alpha[0] = rest;
  return true;
}

}  // namespace

NearestHullPoint nearest_hull_point(const std::vector<Wrench>& points) {
  NearestHullPoint out;
  if (points.empty()) return out;
  double scale = 0;
  std::size_t start = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    scale = std::max(scale, points[i].squaredNorm());
    if (points[i].squaredNorm() < points[start].squaredNorm()) start = i;
  }
  // Wolfe's tolerances, relative to the squared size of the set.
  const double optimality = 1e-12 * scale;  // x·x - x·p_j below this: x is the nearest point
  const double positive = 1e-12;            // an affine weight above this is inside the simplex
  std::vector<int> corral = {static_cast<int>(start)};
  std::vector<double> weight = {1.0}, alpha;
  Wrench x = points[start];
  for (int major = 0; major < 100; ++major) {
    out.iterations = major + 1;
    // The point most opposed to x; if none beats x, x is the nearest point.
    std::size_t j = 0;
    double lowest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double d = x.dot(points[i]);
      if (d < lowest) {
        lowest = d;
        j = i;
      }
    }
    if (x.squaredNorm() - lowest <= optimality) {
      out.converged = true;
      break;
    }
    if (corral.size() >= 7 || std::find(corral.begin(), corral.end(), static_cast<int>(j)) != corral.end()) break;  // rounding
    corral.push_back(static_cast<int>(j));
    weight.push_back(0.0);
    bool stalled = false;
    for (int minor = 0; minor < 20; ++minor) {
      if (!affine_minimum(points, corral, alpha)) {
        stalled = true;
        break;
      }
      if (*std::min_element(alpha.begin(), alpha.end()) > positive) {
        weight = alpha;
        break;
      }
      // Move from the current weights toward alpha until a weight reaches 0,
      // and drop the points whose weight did.
      double theta = 1.0;
      for (std::size_t i = 0; i < alpha.size(); ++i)
        if (alpha[i] <= positive && weight[i] > alpha[i]) theta = std::min(theta, weight[i] / (weight[i] - alpha[i]));
      std::vector<int> kept_corral;
      std::vector<double> kept_weight;
      for (std::size_t i = 0; i < alpha.size(); ++i) {
        const double w = theta * alpha[i] + (1.0 - theta) * weight[i];
        if (w > positive) {
          kept_corral.push_back(corral[i]);
          kept_weight.push_back(w);
        }
      }
      if (kept_corral.empty()) {
        stalled = true;
        break;
      }
      double sum = 0;
      for (double w : kept_weight) sum += w;
      for (double& w : kept_weight) w /= sum;
      corral = kept_corral;
      weight = kept_weight;
    }
    if (stalled) break;
    x.setZero();
    for (std::size_t i = 0; i < corral.size(); ++i) x += weight[i] * points[static_cast<std::size_t>(corral[i])];
  }
  out.point = x;
  out.corral = static_cast<int>(corral.size());
  return out;
}

bool origin_separated(const std::vector<Wrench>& wrenches, double margin, Wrench* direction) {
  if (wrenches.empty()) return false;
  const Wrench nearest = nearest_hull_point(wrenches).point;
  const double norm = nearest.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  const Wrench u = -nearest / norm;
  // The check that makes "separated" exact: every wrench beyond the plane.
  for (const auto& w : wrenches)
    if (!(u.dot(w) <= -margin)) return false;
  if (direction) *direction = u;
  return true;
}

GraspQuality force_closure_quality(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                                   const QualityParams& params) {
  const std::vector<Wrench> wrenches = all_contact_wrenches(contacts, centre_of_mass, r_max, params.friction_edges);
  if (origin_separated(wrenches, params.closure_tolerance)) {
    GraspQuality quality;
    quality.wrenches = static_cast<int>(wrenches.size());
    quality.hull_skipped = true;
    return quality;
  }
  return wrench_space_quality(wrenches, params);
}

namespace {

// Whether the origin lies strictly inside the convex hull of 3D points: if
// not, some plane through the origin has every point on one side, and such a
// plane can be turned about the origin until it holds two of the points, so
// the candidate normals ±(p_i × p_j) decide it.
bool origin_strictly_inside(const std::vector<Eigen::Vector3d>& pts) {
  if (pts.size() < 4) return false;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double scale = 0;
  for (const auto& p : pts) {
    scatter += p * p.transpose();
    scale = std::max(scale, p.squaredNorm());
  }
  if (Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvalues()(0) <= 1e-12 * scale * static_cast<double>(pts.size()))
    return false;  // flat or less: no interior
  const double tol = 1e-12 * scale;
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i + 1; j < pts.size(); ++j) {
      const Eigen::Vector3d u = pts[i].cross(pts[j]);
      if (u.squaredNorm() <= 1e-18 * scale * scale) continue;
      bool all_le = true, all_ge = true;
      for (const auto& p : pts) {
        const double d = u.dot(p);
        all_le = all_le && d <= tol;
        all_ge = all_ge && d >= -tol;
        if (!all_le && !all_ge) break;
      }
      if (all_le || all_ge) return false;
    }
  return true;
}

}  // namespace

bool may_be_force_closure(const std::vector<Contact>& contacts, const Eigen::Vector3d& centre_of_mass, double r_max,
                          int friction_edges) {
  // The origin inside the 6D hull implies it inside both 3D projections
  // (forces, torques) of it, which are the hulls of the projected wrenches.
  std::vector<Eigen::Vector3d> forces, torques;
  for (const auto& c : contacts)
    for (const auto& w : contact_wrenches(c, centre_of_mass, r_max, friction_edges)) {
      forces.push_back(w.head<3>());
      torques.push_back(w.tail<3>());
    }
  return origin_strictly_inside(forces) && origin_strictly_inside(torques);
}

}  // namespace oac::grasp
