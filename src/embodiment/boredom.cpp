#include "embodiment/boredom.hpp"

namespace oac::embodiment {

BoredomStep Boredom::after_move(double unpredictability, bool observed) {
  BoredomStep s;
  s.unpredictability = unpredictability;
  s.observed = observed;
  if (!observed) {
    s.reason = "nothing observed";
  } else if (unpredictability < params_.success_threshold) {
    s.predicted = true;
    ++b_;
    s.reason = "predicted";
  } else {
    b_ = 0;
    s.reason = "surprise";
  }
  s.b = b_;
  s.bored = bored();
  return s;
}

}  // namespace oac::embodiment
