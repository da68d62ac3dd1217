#include "sim/stepper.hpp"

#include <cmath>

#include "sim/world.hpp"

namespace oac::sim {

void Stepper::step(int n) {
  for (int k = 0; k < n; ++k) {
    sim::step(model_, data_);
    for (const auto& observe : observers_) observe(model_, data_);
  }
}

void Stepper::advance(double seconds) { step(static_cast<int>(std::lround(seconds / model_->opt.timestep))); }

}  // namespace oac::sim
