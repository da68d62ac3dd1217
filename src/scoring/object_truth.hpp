#pragma once
// Where the scene's objects truly are, for scoring an attempt or a trial:
// which objects left the floor, which lie in the storage box, which object
// a grasp was nearest. Ground truth only scores here: nothing in this file
// feeds a strategy or decides an outcome (the outcome comes from the finger
// distance and the F/T sensor, skills/grasp_attempt.hpp).
#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include <optional>
#include <string>
#include <vector>

#include "sim/workcell.hpp"

namespace oac::scoring {

// Each object's centre-of-mass height (m), in the order of wc.objects.
std::vector<double> object_heights(const sim::Workcell& wc, const mjData* d);

// Objects whose centre of mass is more than `rise` above where it was in `before_z`.
std::vector<std::string> lifted_objects(const sim::Workcell& wc, const std::vector<double>& before_z, const mjData* d,
                                        double rise = 0.03);

// Objects lying inside the storage box.
int objects_in_storage(const sim::Workcell& wc, const mjData* d);

// The object whose body origin is nearest `point` (base frame), with the
// point's offset from that origin; none in a scene without objects.
struct NearestObject {
  std::string name;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
};
std::optional<NearestObject> nearest_object(const sim::Workcell& wc, const mjData* d, const Eigen::Vector3d& point);

}  // namespace oac::scoring
