// The shapes of the object set's parts: rotations, volumes and bounding
// radii, and the building blocks the builders compose (ring walls, discs,
// capsules, handles). objects_parts.hpp says how the files divide the set.
#include <algorithm>
#include <cmath>

#include "core/numeric.hpp"
#include "sim/objects_parts.hpp"

namespace oac::sim::object_parts {

Quat quat_mul(const Quat& a, const Quat& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Quat axis_angle(const Vec3& axis, double angle) {
  const double s = std::sin(angle / 2);
  return {std::cos(angle / 2), axis[0] * s, axis[1] * s, axis[2] * s};
}

// The rotation taking +Z onto the unit vector `dir`.
Quat z_onto(const Vec3& dir) {
  const double c = std::clamp(dir[2], -1.0, 1.0);
  const double sxy = std::hypot(dir[0], dir[1]);
  if (sxy < 1e-12) return c > 0 ? kIdentity : Quat{0, 1, 0, 0};
  return axis_angle({-dir[1] / sxy, dir[0] / sxy, 0}, std::atan2(sxy, c));
}

double norm(const Vec3& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

double volume(Shape shape, const Vec3& s) {
  switch (shape) {
    case Shape::box: return 8 * s[0] * s[1] * s[2];
    case Shape::cylinder: return kPi * s[0] * s[0] * 2 * s[1];
    case Shape::capsule: return kPi * s[0] * s[0] * 2 * s[1] + 4.0 / 3.0 * kPi * std::pow(s[0], 3);
    case Shape::sphere: return 4.0 / 3.0 * kPi * std::pow(s[0], 3);
    case Shape::ellipsoid: return 4.0 / 3.0 * kPi * s[0] * s[1] * s[2];
  }
  return 0;
}

// Radius of the sphere about the geom centre that MuJoCo itself uses (geom_rbound).
double part_rbound(const Part& p) {
  if (p.visual_ring) return 0;
  const Vec3& s = p.size;
  switch (p.shape) {
    case Shape::box: return norm(s);
    case Shape::cylinder: return std::hypot(s[0], s[1]);
    case Shape::capsule: return s[0] + s[1];
    case Shape::sphere: return s[0];
    case Shape::ellipsoid: return std::max({s[0], s[1], s[2]});
  }
  return 0;
}

Part make_part(std::string name, Shape shape, Vec3 size, Vec3 pos, Quat quat) {
  Part p;
  p.name = std::move(name);
  p.shape = shape;
  p.size = size;
  p.pos = pos;
  p.quat = quat;
  p.mass_weight = volume(shape, size);
  return p;
}

std::string two_digits(int i) {
  std::string s = std::to_string(i);
  return s.size() < 2 ? "0" + s : s;
}

double parts_bounding_radius(const std::vector<Part>& parts) {
  double r = 0;
  for (const auto& p : parts) r = std::max(r, norm(p.pos) + part_rbound(p));
  return r;
}

// ---------------------------------------------------------------------------
// Building blocks

// A ring wall taller than this many radii is split into stacked boxes (add_wall).
constexpr double kStackHeightPerRadius = 3.0;

// A conical (or cylindrical) wall from z0 to z1 whose outer face runs from
// radius r_bottom to r_top, as `segments` tilted boxes of thickness `wall`.
// The segments are sized for the wider end, so at the narrow end neighbours
// overlap a little instead of leaving slits.
//
// The boxes collide but are not drawn (group 3): a drawn polygon's corners
// stand out by 2.5 % of the radius and its edge direction jumps 26 deg at
// each, which a real cup's brim does not do and which breaks the circle
// detector's 1 px / 10 deg support test ([B] §2.2; docs/objects.md). What the
// cameras see is a smooth ring of the same outer radius and thickness, a
// mesh with no collisions and no mass.
void add_wall(std::vector<Part>& parts, const std::string& prefix, double r_bottom, double r_top,
              double z0, double z1, double wall, int segments) {
  const double height = z1 - z0;
  const double dr = r_top - r_bottom;
  // A box tilted by `tilt` reaches wall/2*|sin tilt| above and below the ends
  // of its centre line; choose the tilt so its corners span exactly z0..z1 and
  // its outer edges lie on the radii asked for (a fixed point, found in a few
  // iterations because the correction is small).
  double tilt = std::atan2(dr, height);
  for (int it = 0; it < 8; ++it) tilt = std::atan2(dr, height - wall * std::abs(std::sin(tilt)));
  const double slant = std::hypot(dr, height - wall * std::abs(std::sin(tilt)));
  const double inset = wall / 2 * std::cos(tilt);
  const double rm = (r_bottom + r_top) / 2 - inset;
  const double half_width = std::max(r_bottom, r_top) * std::tan(kPi / segments);
  // A wall much taller than wide (the bottle's body) is cut along its slant
  // into `stacks` boxes per segment, the same solid: MuJoCo bounds every geom
  // by a sphere, and boxes as tall as the wall make the vessel's broad-phase
  // box several times its width, so that it pairs with every neighbour
  // within 10 cm (each pair costing segments x segments tests per step).
  const int stacks = std::max(1, static_cast<int>(std::lround(height / (kStackHeightPerRadius * std::max(r_bottom, r_top)))));
  for (int i = 0; i < segments; ++i) {
    const double theta = 2 * kPi * i / segments;
    const Quat q = quat_mul(axis_angle({0, 0, 1}, theta), axis_angle({0, 1, 0}, tilt));
    const Vec3 along{std::sin(tilt) * std::cos(theta), std::sin(tilt) * std::sin(theta), std::cos(tilt)};
    const Vec3 centre{rm * std::cos(theta), rm * std::sin(theta), z0 + height / 2};
    for (int j = 0; j < stacks; ++j) {
      const double offset = (j + 0.5 - stacks / 2.0) * slant / stacks;
      // The lowest box keeps the ring's name (wall00 ...), stacked ones add _s1, _s2.
      parts.push_back(make_part(prefix + two_digits(i) + (j ? "_s" + std::to_string(j) : ""), Shape::box,
                                {wall / 2, half_width, slant / (2 * stacks)},
                                {centre[0] + offset * along[0], centre[1] + offset * along[1],
                                 centre[2] + offset * along[2]},
                                q));
      parts.back().group = 3;
    }
  }
  Part ring;
  ring.name = prefix + "_visual";
  ring.visual_ring = Part::Ring{r_bottom, r_top, z0, z1, wall / std::cos(tilt)};
  parts.push_back(std::move(ring));
}

// A flat disc (bottom or lid) of outer radius `radius` from z0 to z0 + thickness.
void add_disc(std::vector<Part>& parts, const std::string& name, double radius, double z0,
              double thickness) {
  parts.push_back(make_part(name, Shape::cylinder, {radius, thickness / 2, 0}, {0, 0, z0 + thickness / 2}));
}

// A capsule from a to b.
Part capsule_between(std::string name, const Vec3& a, const Vec3& b, double radius) {
  const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double len = norm(d);
  return make_part(std::move(name), Shape::capsule, {radius, len / 2, 0},
                   {(a[0] + b[0]) / 2, (a[1] + b[1]) / 2, (a[2] + b[2]) / 2},
                   z_onto({d[0] / len, d[1] / len, d[2] / len}));
}

// A D-shaped handle on the +X side of a wall, as an arc of capsules from height
// z_high down to z_low. The wall's outer radius there is r_high and r_low (a
// flared cup differs); the handle's outer surface stands `reach` out of it. The
// arc's ends sit in the wall without poking through its inner face.
void add_arc_handle(std::vector<Part>& parts, double r_low, double r_high, double wall, double z_low,
                    double z_high, double reach, double tube_radius, int pieces) {
  const double zc = (z_low + z_high) / 2;
  const double half = (z_high - z_low) / 2;
  const double amplitude = std::max(reach + wall - 2 * tube_radius, tube_radius);
  auto point = [&](int k) {
    const double phi = kPi * k / pieces;
    const double along = (1 - std::cos(phi)) / 2;  // 0 at the top end, 1 at the bottom end
    const double x_wall = r_high + (r_low - r_high) * along - wall + tube_radius;
    return Vec3{x_wall + amplitude * std::sin(phi), 0, zc + half * std::cos(phi)};
  };
  for (int k = 0; k < pieces; ++k)
    parts.push_back(capsule_between("handle" + std::to_string(k), point(k), point(k + 1), tube_radius));
}

}  // namespace oac::sim::object_parts
