#include "sim/mjcf_text.hpp"

#include <sstream>

namespace oac::sim {

std::string mjcf_number(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

}  // namespace oac::sim
