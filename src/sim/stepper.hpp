#pragma once
// Steps one mjData of a model, divergence-checked (sim::step), and lets the
// layers above watch every step without this code knowing them: the frame
// recorder of `run --frames` and `render` (skills/trial_rendering.hpp)
// adds itself as an observer, a robot session drives physics through it.
#include <mujoco/mujoco.h>

#include <functional>
#include <vector>

namespace oac::sim {

// Called after every physics step with the state it reached. The data is not
// const because MuJoCo's visualiser (mjv_updateScene) takes it so; an
// observer reads the state, it does not change it.
using StepObserver = std::function<void(const mjModel* m, mjData* d)>;

class Stepper {
 public:
  Stepper(const mjModel* model, mjData* data) : model_(model), data_(data) {}

  const mjModel* model() const { return model_; }
  mjData* data() const { return data_; }

  // Steps physics n times (each divergence-checked, sim::step), calling the
  // observers after each step in the order they were added.
  void step(int n = 1);
  // Steps until `seconds` of simulated time have passed (rounded to whole steps).
  void advance(double seconds);

  void add_observer(StepObserver observer) { observers_.push_back(std::move(observer)); }

 private:
  const mjModel* model_;
  mjData* data_;
  std::vector<StepObserver> observers_;
};

}  // namespace oac::sim
