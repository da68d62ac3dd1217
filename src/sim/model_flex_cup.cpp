#include "sim/model_flex_cup.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/model_builder.hpp"

namespace oac::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The outer radius of the conical wall at height z, less half the shell so
// that the shell's outer face is the cup's.
double wall_radius(const FlexCupWall& w, double z) {
  return w.radius_bottom + (w.radius_top - w.radius_bottom) * z / w.height - w.thickness / 2;
}

double ring_height(const FlexCupWall& w, int ring) {
  return w.base_height + (w.height - w.base_height) * ring / w.rings;
}

void check(const FlexCupWall& w) {
  if (w.rings < 1 || w.segments < 6) throw std::invalid_argument("flex cup: at least 1 ring and 6 segments");
  if (!(w.young > 0 && w.thickness > 0 && w.density > 0 && w.poisson >= 0 && w.poisson < 0.5))
    throw std::invalid_argument("flex cup: Young's modulus, thickness and density > 0, Poisson's ratio in [0, 0.5)");
  if (!(w.height > w.base_height)) throw std::invalid_argument("flex cup: the wall must stand above its base");
}

// A free vertex's mass, to the 6 significant digits MuJoCo's MJCF writer
// keeps (measured: more digits left the saved cup 1.5e-9 kg off its mass).
double vertex_mass(const FlexCupWall& w) {
  double total = w.mass;
  if (!(total > 0)) {
    // The lateral area of the cone's frustum above the base.
    const double r0 = wall_radius(w, w.base_height), r1 = wall_radius(w, w.height);
    const double slant = std::hypot(w.height - w.base_height, r1 - r0);
    total = kPi * (r0 + r1) * slant * w.thickness * w.density;
  }
  const double each = total / (w.rings * w.segments);
  const double scale = std::pow(10.0, 5 - std::floor(std::log10(each)));
  return std::round(each * scale) / scale;
}

}  // namespace

double flex_cup_wall_mass(const FlexCupWall& w) { return vertex_mass(w) * (w.rings * w.segments); }

mjsFlex* add_flex_cup_wall(mjSpec* spec, mjsBody* cup, const std::string& prefix, const FlexCupWall& w) {
  check(w);
  const std::string cup_name = mjs_getString(mjs_getName(cup->element));
  const double each_mass = vertex_mass(w);
  // A point mass: the inertia of a 1 mm cube of its mass (slide joints only,
  // so it never turns; MuJoCo needs some).
  const double vertex_inertia = each_mass * 1e-6 / 6;

  std::vector<double> vertices;
  std::string bodies;
  auto vertex_body_name = [&](int ring, int j) {
    return prefix + "_wall_v" + std::to_string(ring) + "_" + std::to_string(j);
  };
  for (int ring = 0; ring <= w.rings; ++ring) {
    const double z = ring_height(w, ring), r = wall_radius(w, z);
    for (int j = 0; j < w.segments; ++j) {
      const double a = 2 * kPi * j / w.segments;
      const double p[3] = {r * std::cos(a), r * std::sin(a), z};
      if (ring == 0) {
        // The lowest ring is fixed in the base: its vertices are points of the cup's body.
        vertices.insert(vertices.end(), p, p + 3);
        bodies += cup_name + " ";
        continue;
      }
      mjsBody* b = mjs_addBody(cup, nullptr);
      const std::string name = vertex_body_name(ring, j);
      set_name(b->element, name);
      set3(b->pos, {p[0], p[1], p[2]});
      b->mass = each_mass;
      set3(b->inertia, {vertex_inertia, vertex_inertia, vertex_inertia});
      b->explicitinertial = 1;
      // MuJoCo 4.2's MJCF writer leaves out an <inertial> at the body's
      // origin (measured: the saved body then has no mass and the workcell
      // refuses it); a nanometre off the origin it writes it. The vertex is
      // a point mass on slides, so the offset changes nothing.
      set3(b->ipos, {0, 0, 1e-9});
      // Three slides along the cup's axes: the layout MuJoCo's flexcomp
      // makes, whose stiffness Newton assembles as 3x3 blocks.
      for (int k = 0; k < 3; ++k) {
        mjsJoint* j3 = mjs_addJoint(b, nullptr);
        j3->type = mjJNT_SLIDE;
        set3(j3->axis, {k == 0 ? 1.0 : 0.0, k == 1 ? 1.0 : 0.0, k == 2 ? 1.0 : 0.0});
        set_name(j3->element, name + "_" + "xyz"[k]);
      }
      vertices.insert(vertices.end(), {0.0, 0.0, 0.0});
      bodies += name + " ";
    }
  }
  // Two triangles per quad of the ring grid, counter-clockwise seen from outside.
  std::vector<int> elements;
  for (int ring = 0; ring < w.rings; ++ring)
    for (int j = 0; j < w.segments; ++j) {
      const int a = ring * w.segments + j, b = ring * w.segments + (j + 1) % w.segments;
      const int c = a + w.segments, d = b + w.segments;
      elements.insert(elements.end(), {a, b, d, a, d, c});
    }

  mjsFlex* flex = mjs_addFlex(spec);
  set_name(flex->element, prefix + "_wall");
  flex->dim = 2;
  flex->radius = w.contact_radius;
  flex->young = w.young;
  flex->poisson = w.poisson;
  flex->thickness = w.thickness;
  flex->damping = w.damping;
  flex->elastic2d = 3;  // bending and stretching
  // The wall touches what presses it (contype 2, conaffinity 1, as the
  // pieces cup's wall), never itself.
  flex->contype = 2;
  flex->conaffinity = 1;
  flex->condim = 3;
  flex->selfcollide = mjFLEXSELF_NONE;
  flex->friction[0] = w.friction;
  // A vertex weighs a fraction of a gram: with the default 20 ms time
  // constant its contacts are as soft as its mass is small, and a finger
  // sinks through the wall. Two time steps is the stiffest MuJoCo resolves.
  flex->solref[0] = 0.002;
  flex->solref[1] = 1;
  for (int k = 0; k < 4; ++k) flex->rgba[k] = w.rgba[k];
  mjs_setStringVec(flex->vertbody, bodies.c_str());
  mjs_setDouble(flex->vert, vertices.data(), static_cast<int>(vertices.size()));
  mjs_setInt(flex->elem, elements.data(), static_cast<int>(elements.size()));
  return flex;
}

void set_flex_cup_options(mjOption& opt) {
  opt.integrator = mjINT_DISCRETE;
  opt.solver = mjSOL_NEWTON;
}

}  // namespace oac::sim
