#include "experiments/experiments.hpp"

namespace oac::experiments {

const harness::Registry& builtin_registry() {
  static const harness::Registry registry = [] {
    harness::Registry r;
    r.add(settle_experiment());
    r.add(ft_calibration_experiment());
    r.add(arm_tracking_experiment());
    r.add(scripted_grasp_experiment());
    r.add(random_grasp_experiment());
    r.add(grasp_experiment());
    r.add(grasp_reflex_experiment());
    r.add(circle_grasp_experiment());
    r.add(mvbb_decomposition_experiment());
    r.add(box_grasp_quality_experiment());
    r.add(tactile_calibration_experiment());
    r.add(surface_normals_experiment());
    r.add(haptic_weight_experiment());
    r.add(elasticity_experiment());
    r.add(surface_exploration_experiment());
    r.add(ft_haptics_experiment());
    r.add(poking_experiment());
    r.add(discovery_by_doing_experiment());
    r.add(temporary_embodiment_experiment());
    r.add(box_grasp_experiment());
    return r;
  }();
  return registry;
}

}  // namespace oac::experiments
