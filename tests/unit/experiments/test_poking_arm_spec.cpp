// The arm's poking cell, now built as a spec (model_builder.hpp) with the
// robot attached, against the MJCF text it was written as before (kept here
// only, verbatim but for names): the same compiled model.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "core/paths.hpp"
#include "experiments/poking_arm.hpp"
#include "legacy_mjcf.hpp"
#include "model_compare.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"

namespace oac::experiments {
namespace {

namespace legacy {

constexpr const char* kBundle = "rx60_poking_finger";
// The table block: its near edge 1 cm in front of the pedestal (r 0.12 m), in
// the robot base frame; it fills the rest of the camera's view.
constexpr double kTableNearX = 0.13, kTableFarReach = 0.42, kTableHalfY = 0.45;

// The arm's cell around the poking world's object and camera: the RX60 on its
// pedestal with the finger tool, a hard floor, a table block under the
// object. Lighting, colours and the depth range are the free-finger world's,
// so the top view sees the same image of the object; the contact options
// too (pyramidal cones), at the arm controller's 1 ms step.
std::string build_arm_poking_mjcf(const learning::PokingWorldSpec& spec, const learning::Shape& shape, const ArmPokingSpec& arm) {
  const sim::RobotBundle* bundle = sim::find_robot_bundle(kBundle);
  if (!bundle) throw std::logic_error("robot bundle rx60_poking_finger missing");
  const auto root = mjcf_dir();
  const Eigen::Vector3d origin(arm.table_origin.x(), arm.table_origin.y(), arm.table_z);
  const double floor_z = sim::CellLayout::floor_z;
  const double x_near = kTableNearX, x_far = arm.table_origin.x() + kTableFarReach, half_y = kTableHalfY;
  const double half_h = 0.5 * (arm.table_z - floor_z);
  std::ostringstream o;
  o << "<mujoco model=\"poking_arm\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"0.001\" gravity=\"0 0 -9.81\" cone=\"pyramidal\"/>\n"
    << "  <size nconmax=\"300\" njmax=\"1200\"/>\n"
    << "  <statistic extent=\"2\" center=\"0 0 0\"/>\n"
    << "  <visual><global offwidth=\"" << spec.image_size << "\" offheight=\"" << spec.image_size << "\"/>"
    << "<map znear=\"0.01\" zfar=\"5\"/><headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.5 0.5 0.5\"/></visual>\n"
    << "  <include file=\"" << (root / "scenes/defaults.xml").string() << "\"/>\n"
    << "  <include file=\"" << (root / "scenes/assets.xml").string() << "\"/>\n"
    << "  <asset>\n" << learning::legacy::poking_object_assets(spec, shape) << "  </asset>\n"
    << "  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"0 0 -1\" castshadow=\"false\" diffuse=\"0.4 0.4 0.4\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << learning::legacy::mjcf_number(floor_z) << "\" size=\"3 3 0.1\" material=\"hard_floor\""
    << " contype=\"1\" conaffinity=\"1\"/>\n"
    << "    <body name=\"pedestal\">\n"
    << "      <geom name=\"pedestal\" type=\"cylinder\" size=\"0.12 " << learning::legacy::mjcf_number(-floor_z / 2) << "\" pos=\"0 0 " << learning::legacy::mjcf_number(floor_z / 2)
    << "\" material=\"pedestal\" group=\"1\"/>\n"
    << "    </body>\n"
    << "    <body name=\"poking_table\" pos=\"" << learning::legacy::mjcf_number(0.5 * (x_near + x_far)) << " 0 " << learning::legacy::mjcf_number(floor_z + half_h) << "\">\n"
    << "      <geom name=\"table\" type=\"box\" size=\"" << learning::legacy::mjcf_number(0.5 * (x_far - x_near)) << " " << learning::legacy::mjcf_number(half_y) << " " << learning::legacy::mjcf_number(half_h)
    << "\" rgba=\"0.55 0.55 0.55 1\" contype=\"1\" conaffinity=\"1\" friction=\"" << learning::legacy::mjcf_number(spec.friction) << " 0.005 0.0001\"/>\n"
    << "    </body>\n"
    << sim::robot_chain_mjcf(*bundle) << "\n"
    << learning::legacy::poking_camera_body(spec, origin, arm.table_yaw) << learning::legacy::poking_object_body(spec, shape, origin)
    << "  </worldbody>\n"
    << sim::robot_top_includes(*bundle) << "</mujoco>\n";
  return o.str();
}

}  // namespace legacy

TEST(PokingArmSpec, CompilesToTheModelOfItsFormerText) {
  for (const std::string shape_name : {"square", "l_shape"}) {
    SCOPED_TRACE(shape_name);
    learning::PokingWorldSpec spec;
    spec.shape = shape_name;
    const ArmPokingWorld world(spec, learning::Measurement::Oracle);
    const sim::ModelPtr from_text =
        sim::compile_mjcf(legacy::build_arm_poking_mjcf(world.spec(), world.shape(), world.arm()));
    test::expect_same_model(from_text.get(), world.model());
  }
}

}  // namespace
}  // namespace oac::experiments
