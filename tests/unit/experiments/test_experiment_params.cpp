// Every registered experiment declares its parameters through one params
// struct (harness/typed_params.hpp): its declarations, its typed reading and
// its write-back agree, so the summary records what the trial read.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "experiments/experiments.hpp"
#include "harness/experiment.hpp"

namespace {

using oac::harness::ParamKind;
using oac::harness::Params;

// The effective parameters of a file that sets nothing: every default.
Params defaults_of(const oac::harness::Experiment& e) {
  Params p;
  for (const auto& d : e.params) p.values[d.name] = d.default_value;
  return p;
}

TEST(ExperimentParams, EveryExperimentReadsItsParametersThroughItsStruct) {
  for (const auto& e : oac::experiments::builtin_registry().all()) {
    EXPECT_TRUE(static_cast<bool>(e.typed_params)) << e.name << " declares its parameters without a params struct";
    if (!e.typed_params) continue;
    const Params defaults = defaults_of(e);
    EXPECT_EQ(e.typed_params(defaults).values, defaults.values) << e.name;
  }
}

// A value other than the default must come back as given: a visit that binds
// a name to a field another name also writes, or reads one name into another's
// field, shows here (the defaults alone could hide it when two are equal).
TEST(ExperimentParams, EachParameterComesBackAsGiven) {
  for (const auto& e : oac::experiments::builtin_registry().all()) {
    if (!e.typed_params) continue;
    for (const auto& d : e.params) {
      Params p = defaults_of(e);
      oac::harness::ParamValue other;
      switch (d.kind) {
        case ParamKind::Bool: other = !std::get<bool>(d.default_value); break;
        case ParamKind::String:
          if (d.choices.size() < 2) continue;  // free text (object names, lists): any value reads back
          other = d.choices[0] == std::get<std::string>(d.default_value) ? d.choices[1] : d.choices[0];
          break;
        case ParamKind::Integer:
        case ParamKind::Number: {
          const double v = std::get<double>(d.default_value);
          double o = v + 1.0;
          if (d.max && o > *d.max) o = v - 1.0;
          if (d.min && o < *d.min) continue;  // a range of one value
          other = o;
          break;
        }
      }
      p.values[d.name] = other;
      const Params back = e.typed_params(p);
      ASSERT_TRUE(back.values.count(d.name)) << e.name << "." << d.name;
      EXPECT_EQ(back.values.at(d.name), other) << e.name << "." << d.name << " does not come back as given";
      for (const auto& [name, value] : back.values)
        if (name != d.name) {
          EXPECT_EQ(value, p.values.at(name)) << e.name << ": setting " << d.name << " changed " << name;
        }
    }
  }
}

}  // namespace
