#pragma once
// The MJCF text the poking and clearing worlds were written as before they
// were built as specs (model_builder.hpp), verbatim but for names: the tests
// compile it to check that the specs give the same models.
#include <cmath>
#include <sstream>
#include <string>

#include "learning/clearing_world.hpp"
#include "learning/poking_world.hpp"

namespace oac::learning::legacy {

inline std::string mjcf_number(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

constexpr double kSupportRadius = 0.003;
constexpr double kPrismBottom = 0.004;
constexpr double kMarkerRadius = 0.008;
constexpr double kMarkerThickness = 0.0005;
inline const char* kRig = "topview";

inline std::string poking_object_assets(const PokingWorldSpec& spec, const Shape& shape) {
  std::ostringstream o;
  for (std::size_t k = 0; k < shape.pieces.size(); ++k) {
    o << "    <mesh name=\"piece" << k << "\" vertex=\"";
    for (const auto& p : shape.pieces[k]) o << mjcf_number(p.x()) << " " << mjcf_number(p.y()) << " " << mjcf_number(kPrismBottom) << " ";
    for (const auto& p : shape.pieces[k]) o << mjcf_number(p.x()) << " " << mjcf_number(p.y()) << " " << mjcf_number(spec.height) << " ";
    o << "\"/>\n";
  }
  return o.str();
}

inline std::string poking_camera_body(const PokingWorldSpec& spec, const Eigen::Vector3d& origin, double yaw = 0.0) {
  std::ostringstream o;
  o << "    <body name=\"" << kRig << "\" pos=\"" << mjcf_number(origin.x()) << " " << mjcf_number(origin.y()) << " "
    << mjcf_number(origin.z() + spec.camera_height) << "\" quat=\"" << mjcf_number(std::cos(yaw / 2)) << " 0 0 " << mjcf_number(std::sin(yaw / 2)) << "\">\n"
    << "      <camera name=\"" << poking_camera_name() << "\" pos=\"0 0 0\" fovy=\"" << mjcf_number(spec.camera_fovy_deg) << "\"/>\n"
    << "    </body>\n";
  return o.str();
}

inline std::string poking_object_body(const PokingWorldSpec& spec, const Shape& shape, const Eigen::Vector3d& origin) {
  const double a = area(shape.outline);
  const double izz = spec.mass * polar_moment(shape.outline) / a;
  const double ixy = 0.5 * izz + spec.mass * spec.height * spec.height / 12.0;
  const auto supports = support_points(spec, shape);
  std::ostringstream o;
  o << "    <body name=\"object\" pos=\"" << mjcf_number(origin.x()) << " " << mjcf_number(origin.y()) << " " << mjcf_number(origin.z()) << "\">\n"
    << "      <freejoint name=\"object\"/>\n"
    << "      <inertial pos=\"" << mjcf_number(spec.com_offset.x()) << " " << mjcf_number(spec.com_offset.y()) << " " << mjcf_number(0.5 * spec.height)
    << "\" mass=\"" << mjcf_number(spec.mass) << "\" diaginertia=\"" << mjcf_number(ixy) << " " << mjcf_number(ixy) << " " << mjcf_number(izz) << "\"/>\n";
  for (std::size_t k = 0; k < shape.pieces.size(); ++k)
    o << "      <geom name=\"piece" << k << "\" type=\"mesh\" mesh=\"piece" << k << "\" rgba=\"0.8 0.12 0.1 1\" contype=\"2\""
      << " conaffinity=\"2\" friction=\"" << mjcf_number(spec.finger_friction) << " 0.005 0.0001\" mass=\"0\"/>\n";
  o << "      <geom name=\"marker\" type=\"cylinder\" size=\"" << mjcf_number(kMarkerRadius) << " " << mjcf_number(kMarkerThickness / 2)
    << "\" pos=\"" << mjcf_number(shape.marker.x()) << " " << mjcf_number(shape.marker.y()) << " " << mjcf_number(spec.height + kMarkerThickness / 2)
    << "\" rgba=\"0.1 0.15 0.85 1\" contype=\"0\" conaffinity=\"0\" mass=\"0\"/>\n";
  for (std::size_t k = 0; k < supports.size(); ++k)
    o << "      <geom name=\"support" << k << "\" type=\"sphere\" size=\"" << mjcf_number(kSupportRadius) << "\" pos=\""
      << mjcf_number(supports[k].x()) << " " << mjcf_number(supports[k].y()) << " " << mjcf_number(kSupportRadius) << "\" contype=\"1\" conaffinity=\"1\""
      << " friction=\"" << mjcf_number(spec.friction) << " 0.005 0.0001\" rgba=\"0.3 0.3 0.3 1\" mass=\"0\"/>\n";
  o << "    </body>\n";
  return o.str();
}

inline std::string build_poking_mjcf(const PokingWorldSpec& spec, const Shape& shape) {
  const Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  std::ostringstream o;
  o << "<mujoco model=\"poking\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << mjcf_number(spec.timestep) << "\" gravity=\"0 0 -9.81\" cone=\"pyramidal\"/>\n"
    << "  <statistic extent=\"2\" center=\"0 0 0\"/>\n"
    << "  <visual><global offwidth=\"" << spec.image_size << "\" offheight=\"" << spec.image_size << "\"/>"
    << "<map znear=\"0.01\" zfar=\"5\"/><headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.5 0.5 0.5\"/></visual>\n"
    << "  <asset>\n" << poking_object_assets(spec, shape) << "  </asset>\n  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"0 0 -1\" castshadow=\"false\" diffuse=\"0.4 0.4 0.4\"/>\n"
    // contype/conaffinity: table 1, supports 1, prism and finger 2: the prism
    // touches only the finger, the supports only the table.
    << "    <geom name=\"table\" type=\"plane\" size=\"2 2 0.1\" rgba=\"0.55 0.55 0.55 1\" contype=\"1\" conaffinity=\"1\""
    << " friction=\"" << mjcf_number(spec.friction) << " 0.005 0.0001\"/>\n"
    << poking_camera_body(spec, origin) << poking_object_body(spec, shape, origin)
    << "    <body name=\"finger\" pos=\"0 0 0\">\n"
    << "      <joint name=\"finger_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
    << "      <joint name=\"finger_y\" type=\"slide\" axis=\"0 1 0\"/>\n"
    // The finger's top stays below the object's top face, so it never hides the outline from the camera.
    << "      <geom name=\"finger\" type=\"cylinder\" size=\"" << mjcf_number(spec.finger_radius) << " " << mjcf_number(0.35 * spec.height) << "\" pos=\"0 0 "
    << mjcf_number(0.4 * spec.height + 0.002) << "\" rgba=\"0.1 0.7 0.2 1\" contype=\"2\" conaffinity=\"2\" friction=\""
    << mjcf_number(spec.finger_friction) << " 0.005 0.0001\" mass=\"1\"/>\n"
    << "    </body>\n  </worldbody>\n</mujoco>\n";
  return o.str();
}


constexpr const char* kCamera = "corridor_camera";
constexpr double kFloorGrey = 0.62;
constexpr double kPusherLift = 0.004;
constexpr double kPusherMass = 0.2;

inline std::string build_clearing_mjcf(const ClearingWorldSpec& s, int box_count, double cam_x, double cam_y) {
  std::ostringstream o;
  o << "<mujoco model=\"clearing\">\n"
    << "  <compiler angle=\"radian\"/>\n"
    << "  <option timestep=\"" << mjcf_number(s.timestep) << "\" gravity=\"0 0 -9.81\" cone=\"elliptic\" noslip_iterations=\"10\"/>\n"
    << "  <visual><global offwidth=\"" << s.image_size << "\" offheight=\"" << s.image_size << "\"/>"
    << "<map znear=\"0.01\" zfar=\"5\"/><headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/></visual>\n"
    << "  <worldbody>\n"
    << "    <light directional=\"true\" pos=\"0 0 3\" dir=\"0 0 -1\" castshadow=\"false\" diffuse=\"0.3 0.3 0.3\" specular=\"0 0 0\"/>\n"
    << "    <geom name=\"floor\" type=\"plane\" size=\"3 3 0.1\" rgba=\"" << kFloorGrey << " " << kFloorGrey << " "
    << kFloorGrey << " 1\" friction=\"" << mjcf_number(s.box_friction) << " 0.005 0.0001\"/>\n"
    << "    <body name=\"rig\" pos=\"" << mjcf_number(cam_x) << " " << mjcf_number(cam_y) << " " << mjcf_number(s.camera_height) << "\">\n"
    << "      <camera name=\"" << kCamera << "\" pos=\"0 0 0\" fovy=\"" << mjcf_number(s.camera_fovy_deg) << "\"/>\n"
    << "    </body>\n"
    << "    <body name=\"pusher\" pos=\"0 0 " << mjcf_number(kPusherLift) << "\">\n"
    << "      <joint name=\"pusher_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
    << "      <joint name=\"pusher_y\" type=\"slide\" axis=\"0 1 0\"/>\n"
    << "      <geom name=\"pusher\" type=\"cylinder\" size=\"" << mjcf_number(s.pusher_radius) << " 0.025\" pos=\"0 0 0.025\""
    << " rgba=\"0.1 0.3 0.85 1\" friction=\"0.2 0.005 0.0001\" mass=\"" << mjcf_number(kPusherMass) << "\"/>\n"
    << "    </body>\n";
  for (int k = 0; k < box_count; ++k) {
    o << "    <body name=\"box" << k << "\" pos=\"" << mjcf_number(-1.0 - 0.2 * k) << " 1.5 " << mjcf_number(s.box_height / 2) << "\">\n"
      << "      <freejoint name=\"box" << k << "\"/>\n"
      << "      <geom name=\"box" << k << "\" type=\"box\" size=\"" << mjcf_number(s.box_size / 2) << " " << mjcf_number(s.box_size / 2) << " "
      << mjcf_number(s.box_height / 2) << "\" rgba=\"0.45 0.22 0.08 1\" mass=\"" << mjcf_number(s.box_mass) << "\" friction=\""
      << mjcf_number(s.box_friction) << " 0.005 0.0001\" solref=\"0.004 1\" solimp=\"0.99 0.995 0.001\"/>\n"
      << "    </body>\n";
  }
  o << "  </worldbody>\n</mujoco>\n";
  return o.str();
}

}  // namespace oac::learning::legacy
