#include "sim/contact_filter.hpp"

#include <cmath>
#include <mutex>

namespace oac::sim {

namespace {

// Pairs closer than margin + this go on to MuJoCo's own test, so that no
// rounding in the test below can drop a contact MuJoCo would make.
constexpr mjtNum kSlack = 1e-6;  // m

// At least the margin MuJoCo gives the pair from its geoms' (the larger of
// the two in 2.2.2, the sum in later versions, whichever is more if one is
// negative).
inline mjtNum geoms_margin(const mjModel* m, int g1, int g2) {
  const mjtNum m1 = m->geom_margin[g1], m2 = m->geom_margin[g2];
  const mjtNum larger = m1 > m2 ? m1 : m2;
  return m1 + m2 > larger ? m1 + m2 : larger;
}

// The same, or the override's when that is on.
mjtNum pair_margin(const mjModel* m, int g1, int g2) {
  const mjtNum own = geoms_margin(m, g1, g2);
  if (m->opt.enableflags & mjENBL_OVERRIDE) return std::fmax(own, m->opt.o_margin);
  return own;
}

// 1 when a point (world) is farther than `reach` from a box geom. Any one
// axis of the box that puts it that far out decides it; otherwise the
// distance over the three.
[[gnu::always_inline]] inline int point_beyond_box(const mjData* d, const mjModel* m, int box, const mjtNum* p,
                                                  mjtNum reach) {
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
// than `limit`; 0 when they may be closer, or the other type has no test here
// (another sphere: the bounding-sphere test in contact_filter is exact).
[[gnu::always_inline]] inline int sphere_apart(const mjModel* m, const mjData* d, int g_sphere, int g_other,
                                              mjtNum limit) {
  const mjtNum* s = d->geom_xpos + 3 * g_sphere;
  const mjtNum radius = m->geom_size[3 * g_sphere];
  switch (m->geom_type[g_other]) {
    case mjGEOM_PLANE: {
      const mjtNum* c = d->geom_xpos + 3 * g_other;
      const mjtNum* r = d->geom_xmat + 9 * g_other;
      const mjtNum height = (s[0] - c[0]) * r[2] + (s[1] - c[1]) * r[5] + (s[2] - c[2]) * r[8];
      return height - radius > limit;
    }
    case mjGEOM_CAPSULE:
      return point_segment_distance(d, m, g_other, s) - m->geom_size[3 * g_other] - radius > limit;
    case mjGEOM_BOX:
      return point_beyond_box(d, m, g_other, s, radius + limit);
    default:
      return 0;
  }
}

// Half the extent of a box geom along a world direction `a`.
mjtNum box_reach(const mjModel* m, const mjData* d, int box, const mjtNum* a) {
  const mjtNum* r = d->geom_xmat + 9 * box;
  const mjtNum* size = m->geom_size + 3 * box;
  mjtNum reach = 0;
  for (int j = 0; j < 3; ++j) reach += size[j] * std::fabs(r[j] * a[0] + r[3 + j] * a[1] + r[6 + j] * a[2]);
  return reach;
}

// Half the extent of a capsule or cylinder along a world direction `a`.
mjtNum other_reach(const mjModel* m, const mjData* d, int g, const mjtNum* a) {
  const mjtNum* r = d->geom_xmat + 9 * g;
  const mjtNum* size = m->geom_size + 3 * g;
  const mjtNum along = std::fabs(r[2] * a[0] + r[5] * a[1] + r[8] * a[2]);  // |a . the geom's z axis|
  switch (m->geom_type[g]) {
    case mjGEOM_CAPSULE:
      return size[1] * along + size[0];
    case mjGEOM_CYLINDER:
      return size[1] * along + size[0] * std::sqrt(std::fmax(0.0, 1.0 - along * along));
    default:
      return 0;
  }
}

// Two boxes' face axes as separating axes (v: from box a's centre to box
// b's, world). Each axis is tested as soon as its rotations are known: most
// pairs that are apart end at the first or second.
int boxes_apart(const mjModel* m, const mjData* d, int ga, int gb, const mjtNum* v, mjtNum limit) {
  const mjtNum* ra = d->geom_xmat + 9 * ga;  // row-major: column j is the j-th axis
  const mjtNum* rb = d->geom_xmat + 9 * gb;
  const mjtNum* ha = m->geom_size + 3 * ga;
  const mjtNum* hb = m->geom_size + 3 * gb;
  mjtNum c[3][3];  // |a_i . b_j|
  for (int i = 0; i < 3; ++i) {
    mjtNum reach = ha[i];
    for (int j = 0; j < 3; ++j) {
      c[i][j] = std::fabs(ra[i] * rb[j] + ra[3 + i] * rb[3 + j] + ra[6 + i] * rb[6 + j]);
      reach += hb[j] * c[i][j];
    }
    if (std::fabs(ra[i] * v[0] + ra[3 + i] * v[1] + ra[6 + i] * v[2]) - reach > limit) return 1;
  }
  for (int j = 0; j < 3; ++j) {
    const mjtNum tb = rb[j] * v[0] + rb[3 + j] * v[1] + rb[6 + j] * v[2];
    if (std::fabs(tb) - hb[j] - (ha[0] * c[0][j] + ha[1] * c[1][j] + ha[2] * c[2][j]) > limit) return 1;
  }
  return 0;
}

// 1 when a box and the other geom are certainly apart by more than `limit`:
// a plane, or a box, capsule or cylinder that one of the box's face axes (or,
// for two boxes, either's) separates from it by more; 0 otherwise. Only
// separating axes are tested, so a 0 may still be apart: MuJoCo decides.
int box_apart(const mjModel* m, const mjData* d, int box, int other, mjtNum limit) {
  const mjtNum* cb = d->geom_xpos + 3 * box;
  const mjtNum* co = d->geom_xpos + 3 * other;
  const mjtNum v[3] = {co[0] - cb[0], co[1] - cb[1], co[2] - cb[2]};
  if (m->geom_type[other] == mjGEOM_PLANE) {
    const mjtNum* r = d->geom_xmat + 9 * other;
    const mjtNum normal[3] = {r[2], r[5], r[8]};
    const mjtNum height = -(v[0] * normal[0] + v[1] * normal[1] + v[2] * normal[2]);
    return height - box_reach(m, d, box, normal) > limit;
  }
  if (m->geom_type[other] != mjGEOM_BOX && m->geom_type[other] != mjGEOM_CAPSULE &&
      m->geom_type[other] != mjGEOM_CYLINDER)
    return 0;
  if (m->geom_type[other] == mjGEOM_BOX) {
    // The smaller box's bounding sphere against the other box first: most
    // of a pad's pairs with a mug's wall pieces end there, at a third of the
    // face-axis test's work.
    const bool box_smaller = m->geom_rbound[box] <= m->geom_rbound[other];
    const int small = box_smaller ? box : other, large = box_smaller ? other : box;
    if (point_beyond_box(d, m, large, d->geom_xpos + 3 * small, m->geom_rbound[small] + limit)) return 1;
    return boxes_apart(m, d, box, other, v, limit);
  }
  // The box's bounding sphere against the capsule (or the capsule around the
  // cylinder) first.
  if (point_segment_distance(d, m, other, cb) - m->geom_size[3 * other] - m->geom_rbound[box] > limit) return 1;
  const mjtNum* r = d->geom_xmat + 9 * box;
  for (int j = 0; j < 3; ++j) {
    const mjtNum a[3] = {r[j], r[3 + j], r[6 + j]};
    const mjtNum gap = std::fabs(a[0] * v[0] + a[1] * v[1] + a[2] * v[2]) - m->geom_size[3 * box + j] -
                       other_reach(m, d, other, a);
    if (gap > limit) return 1;
  }
  return 0;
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

namespace {

// The bounding spheres (MuJoCo's own test, which MuJoCo 2.2.2 makes only
// after this filter; a plane has none).
inline bool bounding_spheres_apart(const mjModel* m, const mjData* d, int g1, int g2, mjtNum limit) {
  const mjtNum r1 = m->geom_rbound[g1], r2 = m->geom_rbound[g2];
  if (!(r1 > 0 && r2 > 0)) return false;
  const mjtNum* p1 = d->geom_xpos + 3 * g1;
  const mjtNum* p2 = d->geom_xpos + 3 * g2;
  const mjtNum v[3] = {p2[0] - p1[0], p2[1] - p1[1], p2[2] - p1[2]};
  const mjtNum reach = r1 + r2 + limit;
  return v[0] * v[0] + v[1] * v[1] + v[2] * v[2] > reach * reach;
}

// Everything after the bounding spheres: the type tests, then the built-in
// rules. Out of line, so that contact_filter's path for a pair whose
// spheres are apart saves and restores no registers.
[[gnu::noinline]] int filter_near_pair(const mjModel* m, const mjData* d, int g1, int g2, mjtNum limit) {
  const int t1 = m->geom_type[g1], t2 = m->geom_type[g2];
  if (t1 == mjGEOM_SPHERE || t2 == mjGEOM_SPHERE || t1 == mjGEOM_BOX || t2 == mjGEOM_BOX) {
    const bool apart = t1 == mjGEOM_SPHERE   ? sphere_apart(m, d, g1, g2, limit)
                       : t2 == mjGEOM_SPHERE ? sphere_apart(m, d, g2, g1, limit)
                       : t1 == mjGEOM_BOX    ? box_apart(m, d, g1, g2, limit)
                                             : box_apart(m, d, g2, g1, limit);
    if (apart) return 1;
  }
  return builtin_filter_rejects(m, g1, g2);
}

// The same with MuJoCo's margin override on (rare): out of line for its
// fmax call.
[[gnu::noinline]] int filter_with_override(const mjModel* m, const mjData* d, int g1, int g2) {
  const mjtNum limit = pair_margin(m, g1, g2) + kSlack;
  return bounding_spheres_apart(m, d, g1, g2, limit) ? 1 : filter_near_pair(m, d, g1, g2, limit);
}

}  // namespace

int contact_filter(const mjModel* m, mjData* d, int g1, int g2) {
  // The distance tests first: most pairs end there (each tactile geom near a
  // mug meets all 24 of its geoms every step, and a pair costs MuJoCo about
  // 100 instructions besides), and a pair they reject gives no contact
  // whatever the built-in rules would say. Even before a sphere and a box
  // the spheres save: most such pairs near a mug end there, more cheaply
  // than by the box's axes.
  if (m->opt.enableflags & mjENBL_OVERRIDE) return filter_with_override(m, d, g1, g2);
  const mjtNum limit = geoms_margin(m, g1, g2) + kSlack;
  if (bounding_spheres_apart(m, d, g1, g2, limit)) return 1;
  // A sphere near a box (a tip near a wall piece) is the commonest near
  // pair; its test here spares the call. The few it keeps (those touching)
  // are tested again in filter_near_pair: sending them to the built-in rules
  // directly made this path 4 instructions longer for every pair (measured
  // on the mug squeeze, 0.2 k a step more in all).
  const int t1 = m->geom_type[g1], t2 = m->geom_type[g2];
  if (t1 == mjGEOM_SPHERE && t2 == mjGEOM_BOX)
    return point_beyond_box(d, m, g2, d->geom_xpos + 3 * g1, m->geom_size[3 * g1] + limit)
               ? 1 : filter_near_pair(m, d, g1, g2, limit);
  if (t2 == mjGEOM_SPHERE && t1 == mjGEOM_BOX)
    return point_beyond_box(d, m, g1, d->geom_xpos + 3 * g2, m->geom_size[3 * g2] + limit)
               ? 1 : filter_near_pair(m, d, g1, g2, limit);
  return filter_near_pair(m, d, g1, g2, limit);
}

void install_contact_filter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = contact_filter; });
}

}  // namespace oac::sim
