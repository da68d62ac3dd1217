#pragma once
// The elastic cup's wall as a MuJoCo flex: a 2D shell of triangles whose
// elasticity (Young's modulus, Poisson's ratio, thickness) is a thin plastic
// cup's, instead of rigid pieces on radial springs (objects_spec.cpp,
// add_elastic_cup_wall). [D] §III-D squeezes a plastic cup; the shell is stiffer
// near the bottom because the rigid base holds its lowest ring, not because
// a stiffness was written per row.
//
// Built with mjSpec (model_builder.hpp).
#include <mujoco/mujoco.h>

#include <string>

namespace oac::sim {

// The shell's geometry and material. The defaults are a thin-walled
// polypropylene cup; docs/tactile.md gives the sources.
struct FlexCupWall {
  double radius_top = 0.0295;     // m, outer radius at the rim ([D] footnote 2: 59 mm)
  double radius_bottom = 0.02875; // m, at the bottom ([D] footnote 2: 57.5 mm)
  double height = 0.070;          // m
  double base_height = 0.004;     // m, the rigid base the lowest ring is fixed to
  int rings = 12;                 // rows of triangles up the wall
  int segments = 16;              // vertices around a ring
  double young = 1.5e9;           // Pa
  double poisson = 0.42;
  double thickness = 0.35e-3;     // m
  double density = 905;           // kg/m^3
  double mass = 0;                // kg; > 0: the wall's mass instead of area x thickness x density
  double damping = 2e-3;          // s, Rayleigh damping (a plastic wall does not ring)
  double contact_radius = 0.001;  // m, the triangles' collision radius
  double friction = 0.8;
  float rgba[4] = {0.92f, 0.92f, 0.95f, 0.85f};
};

// The wall's mass: `mass` if given, else its area times thickness times density.
double flex_cup_wall_mass(const FlexCupWall& w);

// Adds the wall to `cup`, a body of `spec`: one body with three slide joints
// per free vertex (children of `cup`), the lowest ring fixed in `cup`, and
// the flex `<prefix>_wall`. Names start with `prefix`.
mjsFlex* add_flex_cup_wall(mjSpec* spec, mjsBody* cup, const std::string& prefix, const FlexCupWall& w);

// The option the shell needs: its elasticity is far too stiff for the
// explicit Euler step (it diverges within two 1 ms steps), and MuJoCo 4.2
// integrates flex elasticity implicitly only under the discrete integrator
// (with the Newton or CG solver).
void set_flex_cup_options(mjOption& opt);

}  // namespace oac::sim
