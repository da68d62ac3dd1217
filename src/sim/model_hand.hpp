#pragma once
// The Karlsruhe (ARMAR-III) five-finger right hand built with mjSpec
// (docs/boxes.md, "The Karlsruhe five-finger hand"); this is the place to
// change it.
//
// Kinematics after Simox's ArmarIII-RightHand.xml (softbankrobotics-research/
// Simox, VirtualRobot/data/robots/ArmarIII): palm part 1 36 mm above the hand
// base; palm part 2 at (-8.7, -13.5, 29.25) mm from part 1 (Simox gives it a
// revolute joint about -y that its end effector lists as static: fixed
// here); finger bases at (0, y, 40.4) mm from palm part 2 with y = 0 (index,
// 40.2 in Simox), 27, 51, 73 mm; the thumb base at (-48.9, 0, 29.25) mm from
// palm part 1; 40.2 mm between a finger's two joints; finger joints about -y
// (they curl toward -x, the palm side), thumb joints about +y (it curls
// toward +z). The link shapes are ours (Simox's are Inventor meshes):
// capsules and boxes of a human hand's size. Fingertip pads: a 2 x 2 module
// of MicroNav elements, each with a sphere-cap tip, a drawn package and a
// site of its own (add_sphere_module, model_tactile.hpp), named
// tac_<finger>_tip_<k> so tactile::TactileSensors finds them.
//
// Hand base frame: z along the fingers, the palm facing -x, the fingers
// spread along +y. The grasp centre point (Simox's GCP R) is the site
// karlsruhe_gcp: its z is the approach direction.
#include <mujoco/mujoco.h>

namespace oac::sim {

// The hand under `mount` (its base at the mount's frame), with what it needs
// at the top level: the tactile materials, the distal joints' couplings, the
// five actuators and the ten joint sensors. The spec must read angles in
// radians (the workcell's <compiler angle="radian">; ModelError otherwise)
// and hold the shared defaults and materials (mjcf/scenes/defaults.xml,
// assets.xml). Returns the hand's base body, karlsruhe_hand.
//
// Unless `pads_collide`, the fingertip elements' rubber tips collide with
// nothing (contype and conaffinity 0) and the distal links' boxes, 3 mm
// further in, touch instead: the grasp evaluator's choice
// (HandGraspParams::pads_collide), 20 geoms fewer per collision call.
mjsBody* add_karlsruhe_hand(mjSpec* spec, mjsBody* mount, bool pads_collide = true);

}  // namespace oac::sim
