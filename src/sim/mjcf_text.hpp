#pragma once
// Numbers written into generated MJCF text.
#include <string>

namespace oac::sim {

// Nine significant digits: sub-micrometre at workcell scale, and the same text
// (hence the same compiled model) for the same value on every run.
std::string mjcf_number(double v);

}  // namespace oac::sim
