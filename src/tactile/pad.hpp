#pragma once
// One rubber pad over a 2 x 2 module's four elements (the five-sided
// fingers; docs/tactile.md, "The module pad"). MuJoCo reports a flat pad's
// contact as a few points at the corners of the overlap, so a point's position
// says little about where the pressure is. The pad's load is therefore shared
// out as the pressure field under a flat pad: the linear pressure over the
// contact patch that is statically equivalent to MuJoCo's contact forces (the
// same resultant and the same moment about the pad's plane), with no tension
// (a pad does not pull), integrated over each element's square.
#include <Eigen/Core>

#include <limits>
#include <vector>

#include "tactile/micronav.hpp"

namespace oac::tactile {

// A convex polygon in the pad's plane (counter-clockwise).
using Polygon = std::vector<Eigen::Vector2d>;

// The counter-clockwise convex hull of points (collinear points dropped).
Polygon convex_hull(std::vector<Eigen::Vector2d> points);

// The part of a convex polygon where n·x >= offset.
Polygon clip_half_plane(const Polygon& polygon, const Eigen::Vector2d& n, double offset);

// Area moments of a polygon: ∫1, ∫u, ∫v, ∫u², ∫uv, ∫v² over it.
struct AreaMoments {
  double a = 0, u = 0, v = 0, uu = 0, uv = 0, vv = 0;
};
AreaMoments area_moments(const Polygon& polygon);

// The pressure p(u, v) = c0 + cu u + cv v (N/m²).
struct LinearPressure {
  double c0 = 0, cu = 0, cv = 0;
  double at(const Eigen::Vector2d& x) const { return c0 + cu * x.x() + cv * x.y(); }
};

// The pad's pressure: the patch it acts on, and the field. `ok` is false if
// the patch is a strip or less (points on one line, or a patch the cuts left
// thinner than 0.2 mm); `patch` is then what is left of it, and the load is
// laid along it as a line (share_pad_load).
struct PadPressure {
  bool ok = false;
  Polygon patch;
  LinearPressure pressure;
};

// The linear pressure over the hull of `points` with resultant `force` and
// centre of pressure `centre`, cut back (at most `max_cuts` times) to where it
// does not pull.
PadPressure statically_equivalent_pressure(const std::vector<Eigen::Vector2d>& points, double force,
                                           const Eigen::Vector2d& centre, int max_cuts = 16);

// The pad's contacts (in the module frame: origin at the centre of the four
// elements' sensing plane, the elements' axes) shared out to its elements
// with the same normal and tangential resultant and the same moment (an edge
// or strip as a line load through the centre of pressure along it, a point
// where MuJoCo puts it; tension that 16 cuts leave is dropped, the rest
// scaled to the resultant, of which the housing takes what lies beyond
// `module_half`),
// whose centres (u, v) in that frame are `element_centres`: for each element
// one contact in its own frame, at its centre of pressure and the pad's mean
// contact height, carrying its share of the normal load and the same share of
// the tangential (or none if it carries nothing). An element's square is the
// quadrant of the module on its side of the centre lines, out to
// `module_half` from them: a pad that is one face of a larger geom (the
// finger's shell) may take loads beyond its module, and those go to the
// housing (infinite: the pad is the module, and every load is its elements').
std::vector<std::vector<TipContact>> share_pad_load(const std::vector<TipContact>& pad_contacts,
                                                    const std::vector<Eigen::Vector2d>& element_centres,
                                                    double module_half = std::numeric_limits<double>::infinity());

}  // namespace oac::tactile
