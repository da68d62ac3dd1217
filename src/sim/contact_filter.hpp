#pragma once
// MuJoCo's contact filter with an exact early-out for a sphere near a box
// (docs/tactile.md, "Performance", "MuJoCo 4.2.0").
//
// MuJoCo 4 calls it for each geom pair that its broad phase (body pairs,
// with same-body, weld, parent and excluded pairs dropped) and, for two
// bodies of several geoms, its mid-phase (bounding spheres and oriented
// boxes of the geoms) leave; right after it MuJoCo tests the two bounding
// spheres, then the narrow phase. This filter does what MuJoCo's built-in one
// does (contype/conaffinity) and rejects a sphere and a box that are apart
// by more than the pair's margin plus 1 µm: an inner cap near a mug's wall
// piece, whose oriented boxes overlap where the cap does not reach it. Such
// a pair gives no contact in MuJoCo's own test either, so the contacts, and
// with them every trajectory, are the same to the bit.
//
// Written for MuJoCo 2.2.2 (no mid-phase, bounding spheres only after the
// filter), it tested much more (bounding spheres, a box against a plane, a
// box, a capsule or a cylinder, the weld rules); on MuJoCo 4 those tests cost
// more than they saved and are gone.
#include <mujoco/mujoco.h>

namespace oac::sim {

// 1: the pair is rejected (no contact possible), 0: MuJoCo goes on.
int contact_filter(const mjModel* m, mjData* d, int geom1, int geom2);

// MuJoCo 2.2.2's built-in filter (contype/conaffinity, same weld body, weld
// parent): the pairs MuJoCo 4 drops too, per body pair in its broad phase or
// per geom pair with the bitmask. The filter test picks its pairs with it.
bool builtin_filter_rejects(const mjModel* m, int geom1, int geom2);

// Sets mjcb_contactfilter to contact_filter (once; the callback is global
// in MuJoCo and the filter is pure, so every model and thread may use it).
void install_contact_filter();

}  // namespace oac::sim
