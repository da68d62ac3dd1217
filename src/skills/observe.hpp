#pragma once
// The observation a grasp strategy gets at the start of an exploration cycle
// (strategies/observation.hpp), made from what the robot senses in the
// trial: the stereo pair rendered from the rig, its calibration, the arm's
// joints and TCP, the finger distance and the F/T reading. The products
// a strategy asks for are computed from those pixels; ground truth goes in
// only when it asks for an oracle mode.
#include "core/rng.hpp"
#include "harness/experiment.hpp"
#include "render/stereo_renderer.hpp"
#include "skills/session.hpp"
#include "strategies/strategy.hpp"

namespace oac::skills {

// The observation of cycle `cycle` of the trial, its robot standing where it
// is. `ft_noise` draws the F/T reading's noise (a stream of its own, so that
// observing leaves the collision detector's noise as it was).
// `frame`, when given, gets the rendered pair with its depth buffers (for
// scoring; the observation has depth only in an oracle mode).
strategies::Observation observe(harness::TrialContext& ctx, const RobotSession& robot,
                                const strategies::StrategyNeeds& needs, int cycle, Rng& ft_noise,
                                render::StereoFrame* frame = nullptr);

// The robot's state as its sensors read it.
strategies::RobotState robot_state(const RobotSession& robot, Rng& ft_noise);

// The scene's objects as they truly are (oracle modes only).
std::vector<strategies::TrueObject> true_objects_of(const harness::TrialContext& ctx);

}  // namespace oac::skills
