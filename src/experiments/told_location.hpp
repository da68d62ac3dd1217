#pragma once
// Where an experiment tells the robot an object is, when the source placed
// it by hand rather than letting the robot find it ([D] §III-C: "the
// specified location of a cup on a table"): the object's true pose now, a
// mode named oracle, or the pose the scenario gives it. The trial records
// which (details.observation).
#include <array>

#include <Eigen/Core>

#include "core/choices.hpp"
#include "harness/experiment.hpp"

namespace oac::experiments {

enum class ObjectLocation {
  oracle,  // the object's true position and yaw now (it creeps as it is grasped and put back)
  scene,   // the position and yaw the scenario gives it, as an experimenter who put it there
};
inline constexpr std::array<Choice<ObjectLocation>, 2> kObjectLocationNames{
    {{"oracle", ObjectLocation::oracle}, {"scene", ObjectLocation::scene}}};

// Object i's body origin (robot base frame) and its yaw about +Z (rad), as `from` tells them.
Eigen::Vector3d told_position(const harness::TrialContext& ctx, int i, ObjectLocation from);
double told_yaw(const harness::TrialContext& ctx, int i, ObjectLocation from);

}  // namespace oac::experiments
