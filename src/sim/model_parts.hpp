#pragma once
// Small parts that several models put on their specs (the model builder,
// model_builder.hpp): the world body, named geoms and bodies, the friction
// triple every oacbench geom uses, meshes from vertex lists, the top view's
// visual settings. Each sets what the MJCF it replaces said and leaves every
// other field at MuJoCo's default, as the parser would.
#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace oac::sim {

mjsBody* world_body(mjSpec* spec);

// A body (mjs_addBody with the default class) named `name` at `pos`.
mjsBody* add_body(mjsBody* parent, const std::string& name, const std::array<double, 3>& pos = {0, 0, 0});

// A geom of `type` named `name` with `size` (unused entries 0).
mjsGeom* add_geom(mjsBody* body, const std::string& name, mjtGeom type, const std::array<double, 3>& size);

// A slide joint along `axis`.
mjsJoint* add_slide_joint(mjsBody* body, const std::string& name, const std::array<double, 3>& axis);

// A free joint named `name`.
mjsJoint* add_free_joint(mjsBody* body, const std::string& name);

// The sliding friction with oacbench's torsional and rolling coefficients
// (0.005, 0.0001), which every generated geom uses.
void set_friction(mjsGeom* geom, double sliding);

void set_rgba(float target[4], const std::array<float, 4>& rgba);
void set_rgb(float target[3], const std::array<float, 3>& rgb);

// A mesh asset named `name` from its vertices (x, y, z after each other);
// MuJoCo takes their convex hull.
mjsMesh* add_vertex_mesh(mjSpec* spec, const std::string& name, const std::vector<double>& xyz);

// `v` to the nine significant digits the MJCF text of a model gave it
// (%.9g), so that a model built as a spec stays bit-equal to the one
// its text compiled to, and so do the results measured on it. Measured where
// it matters: the poking prism's inertia 2.7e-9 (relative) off moved a
// tripod path's final error from 6.4 to 4.3 mm; the hand evaluation's
// patch vertices up to 2.3e-8 m off gave thin patches hulls of other faces.
double rounded_as_mjcf_text(double v);

// The offscreen buffer of `image_size` square pixels and the depth range of
// the top-view models (znear 0.01 m, zfar 5 m).
void set_top_view_visual(mjSpec* spec, int image_size);

// A directional light straight down from 3 m, casting no shadow, with the
// diffuse grey `diffuse` (and `specular`, when given).
mjsLight* add_top_light(mjsBody* world, float diffuse, const float* specular = nullptr);

}  // namespace oac::sim
