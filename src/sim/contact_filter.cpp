#include "sim/contact_filter.hpp"

#include <cmath>
#include <mutex>

namespace oac::sim {

namespace {

// Pairs closer than margin + this go on to MuJoCo's own test, so that no
// rounding in the test below can drop a contact MuJoCo would make.
constexpr mjtNum kSlack = 1e-6;  // m

// At least the distance within which MuJoCo makes a contact of the pair:
// since 4.0 its margin (the geoms' inflation) plus its gap (inactive
// contacts beyond it), each the sum of the two geoms' (the larger of the two
// margins in 2.2.2, where the gap was inside the margin; whichever is more if
// one is negative).
inline mjtNum summed_or_larger(mjtNum a, mjtNum b) {
  const mjtNum larger = a > b ? a : b;
  return a + b > larger ? a + b : larger;
}

inline mjtNum geoms_gap(const mjModel* m, int g1, int g2) {
  return std::fmax(0.0, summed_or_larger(m->geom_gap[g1], m->geom_gap[g2]));
}

inline mjtNum geoms_detection_distance(const mjModel* m, int g1, int g2) {
  return summed_or_larger(m->geom_margin[g1], m->geom_margin[g2]) + geoms_gap(m, g1, g2);
}

// The same, or with the override's margin when that is on (it replaces the
// geoms' margins, their gaps stay; the larger distance is kept, to stay on
// the safe side).
inline mjtNum pair_margin(const mjModel* m, int g1, int g2) {
  const mjtNum own = geoms_detection_distance(m, g1, g2);
  if (m->opt.enableflags & mjENBL_OVERRIDE) return std::fmax(own, m->opt.o_margin + geoms_gap(m, g1, g2));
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

// 1 when a sphere geom is apart from a box geom by more than the pair's
// detection distance plus the slack.
int sphere_beyond_box(const mjModel* m, const mjData* d, int sphere, int box) {
  const mjtNum limit = pair_margin(m, sphere, box) + kSlack;
  return point_beyond_box(d, m, box, d->geom_xpos + 3 * sphere, m->geom_size[3 * sphere] + limit);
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
  // MuJoCo 4 calls this after its broad phase (which drops same-body, weld
  // and parent pairs per body pair) and, for two bodies of several geoms,
  // after its mid-phase (bounding spheres and oriented boxes); right after
  // it, it tests the bounding spheres itself. So only what MuJoCo's own
  // tests miss is worth testing here: a sphere near a box, whose oriented
  // box overlaps the box where the sphere does not (each inner cap meets
  // about 10 of a mug's wall pieces so), and which MuJoCo's sphere-box test
  // would then take. Every other test of the 2.2.2 filter cost more than it
  // saved on MuJoCo 4 (docs/tactile.md, "MuJoCo 4.2.0").
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1]))
    return 1;
  const int t1 = m->geom_type[g1], t2 = m->geom_type[g2];
  if (t1 == mjGEOM_SPHERE && t2 == mjGEOM_BOX) return sphere_beyond_box(m, d, g1, g2);
  if (t2 == mjGEOM_SPHERE && t1 == mjGEOM_BOX) return sphere_beyond_box(m, d, g2, g1);
  return 0;
}

void install_contact_filter() {
  static std::once_flag once;
  std::call_once(once, [] { mjcb_contactfilter = contact_filter; });
}

}  // namespace oac::sim
