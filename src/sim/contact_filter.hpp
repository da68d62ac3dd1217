#pragma once
// MuJoCo 2.2.2's contact filter with an exact early-out for sphere and box
// pairs (docs/tactile.md, "Where the time goes", "The module pad"). MuJoCo
// tests every geom pair of two overlapping bodies: after its filter it works
// out the pair's margin, gap and condim, then a bounding-sphere test, then
// the narrow phase. A finger's five pads near an object each go that whole
// way with every geom of it, and most of them end with no contact: the
// bounding sphere of a box is its half-diagonal, so every pad near a box
// reaches the box-box test.
//
// This filter does what MuJoCo's built-in one does (contype/conaffinity,
// same weld body, weld parent) and rejects the pair when the two are apart by
// more than the pair's margin plus 1 µm: any two whose bounding spheres are
// (MuJoCo's own test, made here before the rest); a sphere against a plane, a
// sphere, a capsule or a box; a box against a plane, or against a box, a
// capsule or a cylinder that a bounding sphere or one of the boxes' face axes
// separates.
// Such a pair gives no contact in MuJoCo's own test either, so the contacts,
// and with them every trajectory, are the same to the bit; only the work to
// find that out is less.
#include <mujoco/mujoco.h>

namespace oac::sim {

// 1: the pair is rejected (no contact possible), 0: MuJoCo goes on.
int contact_filter(const mjModel* m, mjData* d, int geom1, int geom2);

// MuJoCo 2.2.2's built-in filter alone, which a callback replaces.
bool builtin_filter_rejects(const mjModel* m, int geom1, int geom2);

// Sets mjcb_contactfilter to contact_filter (once; the callback is global
// in MuJoCo and the filter is pure, so every model and thread may use it).
void install_contact_filter();

}  // namespace oac::sim
