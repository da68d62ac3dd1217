#pragma once
// GraspIt's auto-grasp, "which uniformly closes the fingers of the hand"
// (Huebner et al. [C] §IV-B), as the rules of one kinematic closing step of
// the Karlsruhe hand's five fingers. hand_evaluator.cpp places the hand at
// each step's joints and measures its links' distances to the object
// (hand_contacts.hpp); these rules say what a finger does with them:
//
//  * a finger starts Coupled: both joints turn together by its step (the
//    joint equality of the hand model);
//  * a step that would push one of its links into the object (distance < 0)
//    is undone and the step halved; once the step is below the minimum, the
//    link that went in stops: the proximal alone, and the finger goes on
//    DistalOnly; else the finger is Done;
//  * a step that holds is kept; then the distal link within the contact
//    margin stops the finger (Done), and the proximal link within it, or
//    the proximal joint at its limit, leaves the distal joint alone to turn
//    (DistalOnly, GraspIt's breakaway) until it touches or reaches its limit.
//
// docs/boxes.md ("Grasps and their quality", step 3) has the step sizes.
#include <array>
#include <cstddef>

namespace oac::grasp {

constexpr std::size_t kHandFingers = 5;
// j0, j1 of thumb, index, middle, ring, pinky (rad).
using HandJoints = std::array<double, 2 * kHandFingers>;

enum class FingerPhase { Coupled, DistalOnly, Done };
struct FingerClosing {
  FingerPhase phase = FingerPhase::Coupled;
  double step = 0;  // rad per closing step
};
using HandFingers = std::array<FingerClosing, kHandFingers>;

struct ClosingSteps {
  double close_step = 0;      // rad, a finger's step at the start and after the breakaway
  double min_close_step = 0;  // rad: a halved step below this stops the link that went in
  double contact_margin = 0;  // m: a link within this of the object touches
};

// The joints after one closing step of every finger not Done, each joint
// held at its upper limit `joint_max`.
HandJoints closing_step(const HandJoints& joints, const HandFingers& fingers, const HandJoints& joint_max);
// The hand links (hand_contacts.hpp: bits 2 + 2f and 3 + 2f, finger f's
// proximal and distal) of the fingers not Done: the ones a step must measure.
unsigned moving_links(const HandFingers& fingers);
bool all_fingers_done(const HandFingers& fingers);
// Finger `f` (not Done) after its trial step, given its links' smallest
// distances to the object there: its phase and step, and `joints` taking the
// trial's two joints when the step holds.
void advance_finger(std::size_t f, double proximal, double distal, const HandJoints& trial,
                    const HandJoints& joint_max, const ClosingSteps& steps, FingerClosing& finger, HandJoints& joints);

}  // namespace oac::grasp
