// The arm's poking cell, built as a spec (model_builder.hpp) with the robot
// chain attached part by part (sim::add_robot_chain, as in the workcell),
// against the model its former MJCF text compiled to: bit for bit, field by
// field, through golden fingerprints (tests/model_golden.hpp). The goldens
// tests/data/models/poking_arm_{square,l_shape}.golden were written once,
// with OACBENCH_WRITE_MODEL_GOLDEN=1, from the model of that text (the
// bundle's fragments spliced into each other at their tool marks, inside the
// cell's text), before the text was deleted.
#include <gtest/gtest.h>

#include <string>

#include "experiments/poking_arm.hpp"
#include "model_golden.hpp"

namespace oac::experiments {
namespace {

TEST(PokingArmSpec, CompilesToTheModelOfItsFormerText) {
  for (const std::string shape_name : {"square", "l_shape"}) {
    SCOPED_TRACE(shape_name);
    learning::PokingWorldSpec spec;
    spec.shape = shape_name;
    const ArmPokingWorld world(spec, learning::Measurement::Oracle);
    test::expect_model_matches_golden(world.model(),
                                      std::string(OACBENCH_TEST_DATA) + "/models/poking_arm_" + shape_name + ".golden");
  }
}

}  // namespace
}  // namespace oac::experiments
