#pragma once
// The statistics `compare` and `check` report: binomial intervals and the
// exact paired test on binary outcomes.
#include <cstdint>
#include <vector>

namespace oac::results {

struct Interval {
  double low = 0, high = 1;
};

// Wilson score interval of a binomial proportion k/n (Wilson 1927); z = 1.96
// gives the 95 % interval. Unlike the normal (Wald) interval it stays inside
// [0, 1] and is not empty at k = 0 or k = n, which the small trial counts of a
// benchmark hit all the time. n = 0 gives [0, 1].
Interval wilson_interval(std::int64_t successes, std::int64_t n, double z = 1.959963984540054);

// Exact McNemar test (McNemar 1947, the exact binomial form): b pairs where
// only the first arm succeeded, c where only the second did. Under H0 the
// discordant pairs split Binomial(b + c, 1/2); the two-sided p-value is
// min(1, 2 P[X <= min(b, c)]). No discordant pair gives p = 1.
double mcnemar_exact_p(std::int64_t b, std::int64_t c);

struct SampleStats {
  std::int64_t n = 0;
  double mean = 0;
  double std = 0;   // sample standard deviation (n - 1), 0 for n < 2
};
SampleStats sample_stats(const std::vector<double>& values);

}  // namespace oac::results
