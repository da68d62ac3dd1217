#include "grasp/grasp_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <Eigen/Geometry>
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
  std::vector<Wrench> wrenches;
  wrenches.reserve(contacts.size() * static_cast<std::size_t>(std::max(0, params.friction_edges)));
  for (const auto& c : contacts) {
    const auto w = contact_wrenches(c, centre_of_mass, r_max, params.friction_edges);
    wrenches.insert(wrenches.end(), w.begin(), w.end());
  }
  return wrench_space_quality(wrenches, params);
}

}  // namespace oac::grasp
