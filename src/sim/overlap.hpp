#pragma once
// Objects that interpenetrate where a scene places them. Physics would push
// them apart in the first steps, so a scene written that way does not start
// where its author meant; the scenario loader warns about it.
#include <cstddef>
#include <vector>

#include "sim/model_builder.hpp"  // ModelPtr
#include "sim/objects.hpp"

namespace oac::sim {

struct ObjectOverlap {
  std::size_t first = 0;   // indices into the objects given, first < second
  std::size_t second = 0;
  double depth = 0;        // m: the deepest interpenetration of any of their geoms
};

// Every pair of `objects` whose collision geoms interpenetrate by more than
// `tolerance` (m) at their poses, ordered by (first, second). The geoms are the
// objects' own, tested by MuJoCo's collision detection in a model of the
// objects alone (no floor, robot or randomised objects), so an object standing
// inside a hollow one (a cup in a bowl) is apart, and so are two that touch.
std::vector<ObjectOverlap> overlapping_objects(const std::vector<ObjectInstance>& objects, double tolerance);

// That model of the objects alone, every one of them free (a fixed one too).
ModelPtr object_overlap_model(const std::vector<ObjectInstance>& objects);

}  // namespace oac::sim
