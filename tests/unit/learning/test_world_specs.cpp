// The poking and clearing worlds' models, now built as specs
// (model_builder.hpp), against the MJCF text they were written as before
// (kept here only, verbatim but for names): the same compiled model.
#include <gtest/gtest.h>

#include <iostream>
#include <string>
#include <vector>

#include "learning/clearing_world.hpp"
#include "learning/poking_world.hpp"
#include "legacy_mjcf.hpp"
#include "model_compare.hpp"
#include "sim/model_builder.hpp"
#include "sim/world.hpp"

namespace oac::learning {
namespace {


TEST(WorldSpecs, PokingWorldCompilesToTheModelOfItsFormerText) {
  // Every shape on its grid; the square also on a tripod and with its centre
  // of mass off the centroid (as the scenarios use them).
  struct Case {
    std::string shape, support;
    Vec2 com_offset{0, 0};
  };
  std::vector<Case> cases;
  for (const std::string& shape_name : shape_names()) cases.push_back({shape_name, "grid"});
  cases.push_back({"square", "tripod"});
  cases.push_back({"square", "grid", Vec2(0.01, -0.005)});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.shape + ", " + c.support);
    PokingWorldSpec spec;
    spec.shape = c.shape;
    spec.support = c.support;
    spec.com_offset = c.com_offset;
    const Shape shape = make_shape(c.shape);
    const sim::ModelPtr from_text = sim::compile_mjcf(legacy::build_poking_mjcf(spec, shape));
    const sim::ModelPtr from_spec = sim::compile_spec(build_poking_spec(spec, shape).get(), "poking");
    test::expect_same_model(from_text.get(), from_spec.get());
  }
}

TEST(WorldSpecs, ClearingWorldCompilesToTheModelOfItsFormerText) {
  ClearingWorldSpec spec;
  const ClearingWorld world(spec);
  const double camera_x = 0.5 * (spec.rows - 1) * spec.cell_length;
  const sim::ModelPtr from_text = sim::compile_mjcf(legacy::build_clearing_mjcf(spec, 2 * spec.rows, camera_x, 0.0));
  test::expect_same_model(from_text.get(), world.model());
}

}  // namespace
}  // namespace oac::learning
