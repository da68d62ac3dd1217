// Every metric of every registered experiment says what it is: a unit from the
// one list of known units and a meaning a reader can act on, so that a metric
// added without them fails here rather than reaching `list` and the docs bare.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "experiments/experiments.hpp"
#include "harness/experiment.hpp"

namespace oac::harness {
namespace {

bool known_unit(const std::string& unit) {
  const auto& units = known_metric_units();
  return std::find(units.begin(), units.end(), unit) != units.end();
}

TEST(MetricDecls, KnownUnitsAreDistinctAndIncludeThePureNumber) {
  const auto& units = known_metric_units();
  const std::set<std::string> distinct(units.begin(), units.end());
  EXPECT_EQ(distinct.size(), units.size());
  EXPECT_TRUE(distinct.count(""));
}

TEST(MetricDecls, EveryRegisteredExperimentDeclaresMetrics) {
  const auto& all = experiments::builtin_registry().all();
  ASSERT_FALSE(all.empty());
  for (const auto& e : all) EXPECT_FALSE(e.metrics.empty()) << e.name;
}

TEST(MetricDecls, EveryMetricHasAMeaningAndAKnownUnit) {
  for (const auto& e : experiments::builtin_registry().all())
    for (const auto& m : e.metrics) {
      EXPECT_FALSE(m.name.empty()) << e.name;
      EXPECT_FALSE(m.meaning.empty()) << e.name << "." << m.name << " has no meaning";
      // One line: it is a table cell in the docs and a line of `list`.
      EXPECT_EQ(m.meaning.find('\n'), std::string::npos) << e.name << "." << m.name;
      EXPECT_TRUE(known_unit(m.unit)) << e.name << "." << m.name << ": unit '" << m.unit
                                      << "' is not among known_metric_units()";
    }
}

TEST(MetricDecls, NoMetricIsDeclaredTwice) {
  for (const auto& e : experiments::builtin_registry().all()) {
    std::set<std::string> seen;
    for (const auto& m : e.metrics) EXPECT_TRUE(seen.insert(m.name).second) << e.name << "." << m.name << " twice";
  }
}

}  // namespace
}  // namespace oac::harness
