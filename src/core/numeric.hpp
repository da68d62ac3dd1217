#pragma once
// Numbers every library needs, defined once so that copies cannot drift apart.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace oac {

// π as a double. The same double as the literal 3.14159265358979323846 and
// OpenCV's CV_PI, which the per-file copies it replaces spelt out.
inline constexpr double kPi = std::numbers::pi;

// The median of `v`: of an even count, the mean of the two middle values; of
// none, NaN (a metric that was not measured, not a zero).
inline double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace oac
