// GraspIt's auto-grasp as the rules of one closing step (auto_grasp.hpp;
// Huebner et al. [C] §IV-B).
#include "grasp/auto_grasp.hpp"

#include <algorithm>

namespace oac::grasp {

HandJoints closing_step(const HandJoints& joints, const HandFingers& fingers, const HandJoints& joint_max) {
  HandJoints trial = joints;
  for (std::size_t f = 0; f < fingers.size(); ++f) {
    const std::size_t j0 = 2 * f, j1 = j0 + 1;
    if (fingers[f].phase == FingerPhase::Coupled) {
      const double ds = std::min(fingers[f].step, joint_max[j0] - joints[j0]);
      trial[j0] = joints[j0] + ds;
      trial[j1] = std::min(joint_max[j1], joints[j1] + ds);
    } else if (fingers[f].phase == FingerPhase::DistalOnly) {
      trial[j1] = std::min(joint_max[j1], joints[j1] + fingers[f].step);
    }
  }
  return trial;
}

bool all_fingers_done(const HandFingers& fingers) {
  for (const auto& finger : fingers)
    if (finger.phase != FingerPhase::Done) return false;
  return true;
}

unsigned moving_links(const HandFingers& fingers) {
  unsigned links = 0;
  for (std::size_t f = 0; f < fingers.size(); ++f)
    if (fingers[f].phase != FingerPhase::Done) links |= 3u << (2 + 2 * f);
  return links;
}

void advance_finger(std::size_t f, double proximal, double distal, const HandJoints& trial, const HandJoints& joint_max,
                    const ClosingSteps& steps, FingerClosing& finger, HandJoints& joints) {
  const std::size_t j0 = 2 * f, j1 = j0 + 1;
  if (std::min(proximal, distal) < 0) {
    finger.step *= 0.5;
    if (finger.step < steps.min_close_step) {
      // Touching to within a step: the link that went in stops.
      if (finger.phase == FingerPhase::Coupled && proximal < 0 && distal >= 0) {
        finger.phase = FingerPhase::DistalOnly;
        finger.step = steps.close_step;
      } else {
        finger.phase = FingerPhase::Done;
      }
    }
    return;
  }
  joints[j0] = trial[j0];
  joints[j1] = trial[j1];
  const bool coupled = finger.phase == FingerPhase::Coupled;
  if (distal < steps.contact_margin) {
    finger.phase = FingerPhase::Done;
  } else if (coupled && (proximal < steps.contact_margin || joints[j0] >= joint_max[j0])) {
    finger.phase = FingerPhase::DistalOnly;
    finger.step = steps.close_step;
  } else if (!coupled && joints[j1] >= joint_max[j1]) {
    finger.phase = FingerPhase::Done;
  } else if (coupled && joints[j1] >= joint_max[j1] && joints[j0] >= joint_max[j0]) {
    finger.phase = FingerPhase::Done;
  }
}

}  // namespace oac::grasp
