#pragma once
// Every built-in experiment, one file each; registry.cpp lists them.
#include "harness/experiment.hpp"

namespace oac::experiments {

harness::Experiment settle_experiment();
harness::Experiment ft_calibration_experiment();
harness::Experiment arm_tracking_experiment();
harness::Experiment scripted_grasp_experiment();
harness::Experiment random_grasp_experiment();
harness::Experiment grasp_experiment();
harness::Experiment grasp_reflex_experiment();
harness::Experiment circle_grasp_experiment();
harness::Experiment mvbb_decomposition_experiment();
harness::Experiment box_grasp_quality_experiment();
harness::Experiment tactile_calibration_experiment();
harness::Experiment surface_normals_experiment();
harness::Experiment haptic_weight_experiment();
harness::Experiment elasticity_experiment();
harness::Experiment surface_exploration_experiment();
harness::Experiment ft_haptics_experiment();
harness::Experiment poking_experiment();
harness::Experiment discovery_by_doing_experiment();
harness::Experiment temporary_embodiment_experiment();
harness::Experiment box_grasp_experiment();

// The registry of built-in experiments.
const harness::Registry& builtin_registry();

}  // namespace oac::experiments
