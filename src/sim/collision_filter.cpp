#include "sim/collision_filter.hpp"

#include <cmath>
#include <mutex>

namespace oac::sim {

namespace {

// Pairs closer than margin + this go on to MuJoCo's own test, so that no
// rounding in the test below can drop a contact MuJoCo would make.
constexpr mjtNum kSlack = 1e-6;  // m

// At least the margin MuJoCo gives the pair (the larger of the two in 2.2.2,
// the sum in later versions; the override's when that is on).
mjtNum pair_margin(const mjModel* m, int g1, int g2) {
  const mjtNum own = m->geom_margin[g1] + m->geom_margin[g2];
  if (m->opt.enableflags & mjENBL_OVERRIDE) return std::fmax(own, m->opt.o_margin);
  return own;
}

// 1 when a point (world) is farther than `reach` from a box geom. Any one
// axis of the box that puts it that far out decides it; otherwise the
// distance over the three.
int point_beyond_box(const mjData* d, const mjModel* m, int box, const mjtNum* p, mjtNum reach) {
  const mjtNum* c = d->geom_xpos + 3 * box;
  const mjtNum* r = d->geom_xmat + 9 * box;  // row-major: world = r * local
  const mjtNum* size = m->geom_size + 3 * box;
  const mjtNum v[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  mjtNum out2 = 0;
  for (int j = 0; j < 3; ++j) {
    const mjtNum excess = std::fabs(r[j] * v[0] + r[3 + j] * v[1] + r[6 + j] * v[2]) - size[j];
    if (excess > reach) return 1;
    if (excess > 0) out2 += excess * excess;
  }
  return out2 > reach * reach;
}

// The distance from a point to a capsule's axis segment.
mjtNum point_segment_distance(const mjData* d, const mjModel* m, int capsule, const mjtNum* p) {
  const mjtNum* c = d->geom_xpos + 3 * capsule;
  const mjtNum* r = d->geom_xmat + 9 * capsule;
  const mjtNum v[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  const mjtNum half = m->geom_size[3 * capsule + 1];
  mjtNum t = r[2] * v[0] + r[5] * v[1] + r[8] * v[2];
  t = t < -half ? -half : (t > half ? half : t);
  const mjtNum w[3] = {v[0] - t * r[2], v[1] - t * r[5], v[2] - t * r[8]};
  return std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
}

// 1 when a sphere (g_sphere) and the other geom are certainly apart by more
// than `limit`; 0 when they may be closer, or the other type has no test here.
int sphere_apart(const mjModel* m, const mjData* d, int g_sphere, int g_other, mjtNum limit) {
  const mjtNum* s = d->geom_xpos + 3 * g_sphere;
  const mjtNum radius = m->geom_size[3 * g_sphere];
  switch (m->geom_type[g_other]) {
    case mjGEOM_PLANE: {
      const mjtNum* c = d->geom_xpos + 3 * g_other;
      const mjtNum* r = d->geom_xmat + 9 * g_other;
      const mjtNum height = (s[0] - c[0]) * r[2] + (s[1] - c[1]) * r[5] + (s[2] - c[2]) * r[8];
      return height - radius > limit;
    }
    case mjGEOM_SPHERE: {
      const mjtNum* c = d->geom_xpos + 3 * g_other;
      const mjtNum v[3] = {s[0] - c[0], s[1] - c[1], s[2] - c[2]};
      const mjtNum reach = radius + m->geom_size[3 * g_other] + limit;
      return v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > reach * reach;
    }
    case mjGEOM_CAPSULE:
      return point_segment_distance(d, m, g_other, s) - m->geom_size[3 * g_other] - radius > limit;
    case mjGEOM_BOX:
      return point_beyond_box(d, m, g_other, s, radius + limit);
    default:
      return 0;
  }
}

}  // namespace

bool builtin_filter_rejects(const mjModel* m, int g1, int g2) {
  // mj_contactFilter of MuJoCo 2.2.2, with the arguments mj_collideGeoms gives it.
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1]))
    return true;
  const int weld1 = m->body_weldid[m->geom_bodyid[g1]];
  const int weld2 = m->body_weldid[m->geom_bodyid[g2]];
  if (weld1 == weld2) return true;
  const bool filterparent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && weld1 && weld2;
  const int parent1 = m->body_weldid[m->body_parentid[weld1]];
  const int parent2 = m->body_weldid[m->body_parentid[weld2]];
  return filterparent && (weld1 == parent2 || weld2 == parent1);
}

int contact_filter(const mjModel* m, mjData* d, int g1, int g2) {
  // The distance test first: most sphere pairs end there, and a pair it
  // rejects gives no contact whatever the built-in filter would say.
  const bool sphere1 = m->geom_type[g1] == mjGEOM_SPHERE, sphere2 = m->geom_type[g2] == mjGEOM_SPHERE;
  if (sphere1 || sphere2) {
    const mjtNum limit = pair_margin(m, g1, g2) + kSlack;
    if (sphere1 ? sphere_apart(m, d, g1, g2, limit) : sphere_apart(m, d, g2, g1, limit)) return 1;
  }
  return builtin_filter_rejects(m, g1, g2);
}

void install_contact_filter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = contact_filter; });
}

}  // namespace oac::sim
