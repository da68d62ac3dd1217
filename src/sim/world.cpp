#include "sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

#include "sim/contact_filter.hpp"

namespace oac::sim {

namespace {

thread_local std::string t_last_warning;

void on_warning(const char* msg) { t_last_warning = msg ? msg : ""; }

[[noreturn]] void on_error(const char* msg) {
  throw std::runtime_error(std::string("MuJoCo error: ") + (msg ? msg : ""));
}

// Warnings that mean the state can no longer be trusted.
constexpr int kDivergenceWarnings[] = {mjWARN_BADQACC, mjWARN_BADQVEL, mjWARN_BADQPOS, mjWARN_BADCTRL};

bool finite_state(const mjModel* m, const mjData* d) {
  for (int i = 0; i < m->nq; ++i)
    if (!std::isfinite(d->qpos[i])) return false;
  for (int i = 0; i < m->nv; ++i)
    if (!std::isfinite(d->qvel[i])) return false;
  return true;
}

void quat_from_axis_angle(double out[4], const double axis[3], double angle) {
  const double s = std::sin(angle / 2);
  out[0] = std::cos(angle / 2);
  out[1] = axis[0] * s;
  out[2] = axis[1] * s;
  out[3] = axis[2] * s;
}

}  // namespace

void install_mujoco_handlers() {
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_warning = on_warning;
    mju_user_error = on_error;
  });
  install_contact_filter();
  use_convex_collider_for_boxes();
}

void use_convex_collider_for_boxes() {
  static std::once_flag once;
  // The box-mesh entry is the general convex collider (mjc_Convex): the
  // support functions of both geoms, with multi-contact when multiccd is on
  // (the default), which it is in every model here.
  std::call_once(once, [] { mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_BOX] = mjCOLLISIONFUNC[mjGEOM_BOX][mjGEOM_MESH]; });
}

ModelPtr compile_mjcf(const std::string& xml) {
  install_mujoco_handlers();
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "oacbench_workcell.xml";
  if (mj_addBufferVFS(&vfs, name, xml.data(), static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw ModelError("cannot put the model text in MuJoCo's VFS");
  }
  char error[2048] = "";
  mjModel* m = mj_loadXML(name, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (!m) throw ModelError(std::string("MuJoCo could not compile the workcell: ") + error);
  return ModelPtr(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
}

int require_id(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw ModelError("the model has no " + std::string(mju_type2Str(type)) + " named '" + name + "'");
  return id;
}

int contact_body(const mjModel* m, const mjContact& c, int side) {
  if (c.geom[side] >= 0) return m->geom_bodyid[c.geom[side]];
  const int f = c.flex[side];
  if (f < 0) return -1;
  int vertex = c.vert[side];
  if (vertex < 0 && c.elem[side] >= 0)
    vertex = m->flex_elem[m->flex_elemdataadr[f] + c.elem[side] * (m->flex_dim[f] + 1)];
  return vertex < 0 ? -1 : m->flex_vertbodyid[m->flex_vertadr[f] + vertex];
}

DataPtr make_data(const mjModel* m) {
  mjData* d = mj_makeData(m);
  if (!d) throw ModelError("mj_makeData failed");
  return DataPtr(d);
}

int solver_iterations(const mjData* d) {
  const int islands = std::clamp(d->nisland, 1, static_cast<int>(mjNISLAND));
  int sum = 0;
  for (int i = 0; i < islands; ++i) sum += d->solver_niter[i];
  return sum;
}

void step(const mjModel* m, mjData* d, int n) {
  for (int k = 0; k < n; ++k) {
    int before[std::size(kDivergenceWarnings)];
    for (std::size_t i = 0; i < std::size(kDivergenceWarnings); ++i) before[i] = d->warning[kDivergenceWarnings[i]].number;
    mj_step(m, d);
    for (std::size_t i = 0; i < std::size(kDivergenceWarnings); ++i) {
      if (d->warning[kDivergenceWarnings[i]].number != before[i]) {
        throw SimDivergence("simulation diverged at t=" + std::to_string(d->time) + " s: " +
                            (t_last_warning.empty() ? "MuJoCo instability warning" : t_last_warning));
      }
    }
    if (!finite_state(m, d)) throw SimDivergence("non-finite state at t=" + std::to_string(d->time) + " s");
  }
}

void place_random_objects(const Workcell& wc, mjData* d, Rng& rng, double upright_probability) {
  if (!wc.spec.scene.randomiser) return;
  const auto& r = *wc.spec.scene.randomiser;
  if (upright_probability < 0) upright_probability = r.upright_probability;
  struct Placed { double x, y, z, radius; };
  std::vector<Placed> placed;
  const std::size_t first = wc.objects.size() - static_cast<std::size_t>(wc.n_random_objects);
  for (std::size_t i = first; i < wc.objects.size(); ++i) {
    const auto& obj = wc.objects[i];
    const ObjectType* type = find_object_type(obj.type);
    const double radius = type->bounding_radius(obj);
    const double x = rng.uniform(r.region_min[0], r.region_max[0]);
    const double y = rng.uniform(r.region_min[1], r.region_max[1]);
    // Stack drops vertically where bounding spheres would overlap.
    double z = CellLayout::floor_z + r.drop_height + radius;
    for (bool moved = true; moved;) {
      moved = false;
      for (const auto& p : placed) {
        const double dx = x - p.x, dy = y - p.y, dz = z - p.z;
        if (dx * dx + dy * dy + dz * dz < (radius + p.radius) * (radius + p.radius)) {
          z = p.z + p.radius + radius + 0.005;
          moved = true;
        }
      }
    }
    placed.push_back({x, y, z, radius});
    double quat[4];
    const double yaw_axis[3] = {0, 0, 1};
    quat_from_axis_angle(quat, yaw_axis, rng.uniform(-M_PI, M_PI));
    if (rng.uniform() >= upright_probability) {
      double tilt[4], axis[3];
      const double a = rng.uniform(0, 2 * M_PI);
      axis[0] = std::cos(a);
      axis[1] = std::sin(a);
      axis[2] = 0;
      quat_from_axis_angle(tilt, axis, rng.uniform(0.3, M_PI));
      double q[4];
      mju_mulQuat(q, tilt, quat);
      std::memcpy(quat, q, sizeof q);
    }
    // The body origin is at the bottom of the footprint: lift it so the bounding
    // sphere (centred near the middle of the object) clears the floor.
    const int adr = wc.object_qpos[i];
    if (adr < 0) continue;
    d->qpos[adr + 0] = x;
    d->qpos[adr + 1] = y;
    d->qpos[adr + 2] = z;
    for (int k = 0; k < 4; ++k) d->qpos[adr + 3 + k] = quat[k];
    const int dof = wc.object_dof[i];
    for (int k = 0; k < 6; ++k) d->qvel[dof + k] = 0;
  }
}

ObjectMotion object_motion(const Workcell& wc, const mjData* d) {
  ObjectMotion out;
  const mjModel* m = wc.model.get();
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    const int dof = wc.object_dof[i];
    if (dof < 0) continue;
    const double* v = d->qvel + dof;
    const double lin = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double ang = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
    out.max_linear_speed = std::max(out.max_linear_speed, lin);
    out.max_angular_speed = std::max(out.max_angular_speed, ang);
    const int body = wc.object_body[i];
    const double mass = m->body_mass[body];
    const double* inertia = m->body_inertia + 3 * body;
    // Free-joint angular velocity is in the body frame; the principal inertia is
    // in the body's inertial frame, which is close enough for a rest criterion.
    out.kinetic_energy += 0.5 * mass * lin * lin +
                          0.5 * (inertia[0] * v[3] * v[3] + inertia[1] * v[4] * v[4] + inertia[2] * v[5] * v[5]);
  }
  return out;
}

}  // namespace oac::sim
