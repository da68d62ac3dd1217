#include "harness/experiment.hpp"

namespace oac::harness {

const std::vector<std::string>& known_metric_units() {
  static const std::vector<std::string> units = {
      "",                            // count, flag, share, ratio, normalised error, grasp quality
      "m", "mm", "m^3",              // lengths and volume
      "deg", "rad",                  // angles
      "s", "ms",                     // simulated time (s) and wall time (s, ms)
      "N", "N m", "g",               // force, torque, mass
      "m/s",                         // speed
      "N/mm", "N/mm/m",              // stiffness ([D] §III-D) and its change with height
      "µS", "µS/N",                  // MicroNav conductance and its slope over force ([D] §II)
  };
  return units;
}

}  // namespace oac::harness
