#include "sim/model_parts.hpp"

#include <stdexcept>

#include "sim/model_builder.hpp"

namespace oac::sim {

mjsBody* world_body(mjSpec* spec) {
  mjsBody* world = mjs_findBody(spec, "world");
  if (!world) throw std::logic_error("the spec has no world body");
  return world;
}

mjsBody* add_body(mjsBody* parent, const std::string& name, const std::array<double, 3>& pos) {
  mjsBody* body = mjs_addBody(parent, nullptr);
  set_name(body->element, name);
  set3(body->pos, pos);
  return body;
}

mjsGeom* add_geom(mjsBody* body, const std::string& name, mjtGeom type, const std::array<double, 3>& size) {
  mjsGeom* geom = mjs_addGeom(body, nullptr);
  set_name(geom->element, name);
  geom->type = type;
  set3(geom->size, size);
  return geom;
}

mjsJoint* add_slide_joint(mjsBody* body, const std::string& name, const std::array<double, 3>& axis) {
  mjsJoint* joint = mjs_addJoint(body, nullptr);
  set_name(joint->element, name);
  joint->type = mjJNT_SLIDE;
  set3(joint->axis, axis);
  return joint;
}

mjsJoint* add_free_joint(mjsBody* body, const std::string& name) {
  mjsJoint* joint = mjs_addFreeJoint(body);
  set_name(joint->element, name);
  return joint;
}

void set_friction(mjsGeom* geom, double sliding) { set3(geom->friction, {sliding, 0.005, 0.0001}); }

void set_rgba(float target[4], const std::array<float, 4>& rgba) {
  for (int i = 0; i < 4; ++i) target[i] = rgba[static_cast<std::size_t>(i)];
}

void set_rgb(float target[3], const std::array<float, 3>& rgb) {
  for (int i = 0; i < 3; ++i) target[i] = rgb[static_cast<std::size_t>(i)];
}

mjsMesh* add_vertex_mesh(mjSpec* spec, const std::string& name, const std::vector<double>& xyz) {
  mjsMesh* mesh = mjs_addMesh(spec, nullptr);
  set_name(mesh->element, name);
  // MuJoCo keeps mesh vertices in single precision.
  const std::vector<float> vertices(xyz.begin(), xyz.end());
  mjs_setFloat(mesh->uservert, vertices.data(), static_cast<int>(vertices.size()));
  return mesh;
}

// The 9 significant digits the MJCF text was written with.
double rounded_as_mjcf_text(double v) { return as_written(v, 9); }

void set_top_view_visual(mjSpec* spec, int image_size) {
  spec->visual.global.offwidth = image_size;
  spec->visual.global.offheight = image_size;
  spec->visual.map.znear = 0.01f;
  spec->visual.map.zfar = 5.0f;
}

mjsLight* add_top_light(mjsBody* world, float diffuse, const float* specular) {
  mjsLight* light = mjs_addLight(world, nullptr);
  light->type = mjLIGHT_DIRECTIONAL;
  set3(light->pos, {0, 0, 3});
  set3(light->dir, {0, 0, -1});
  light->castshadow = 0;
  set_rgb(light->diffuse, {diffuse, diffuse, diffuse});
  if (specular) set_rgb(light->specular, {specular[0], specular[1], specular[2]});
  return light;
}

}  // namespace oac::sim
