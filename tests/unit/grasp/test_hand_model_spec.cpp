// The hand grasp evaluation model, now built as a spec (model_builder.hpp)
// with the hand of its C++ builder (sim/model_hand.hpp) attached, against the
// MJCF text it was written as before (kept here only, verbatim but for
// names, the hand inlined from its fragment files mjcf/hands/karlsruhe_hand*.xml):
// the same compiled model, with and without the pads colliding.
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>
#include <string>

#include <Eigen/Eigenvalues>

#include "core/paths.hpp"
#include "grasp/grasp_target.hpp"
#include "grasp/hand_evaluator.hpp"
#include "model_compare.hpp"
#include "sim/world.hpp"

namespace oac::grasp {
namespace {

namespace legacy {

std::string mjcf_number(double v) {
  std::ostringstream o;
  o.precision(9);
  o << v;
  return o.str();
}

// The evaluation model: the object's patch meshes (assets, geoms; empty for
// the hand-only kinematics model) in a static body, then the hand on a free
// joint. The hand's part of the text is the same with or without the object,
// so both models compute the same hand poses.
std::string evaluation_mjcf(const std::string& assets, const std::string& geoms, const HandGraspParams& params) {
  const auto root = mjcf_dir();
  // The hand fragment inline; unless `pads_collide`, the pads' rubber tips
  // are left out of the collisions (the distal links' boxes touch instead,
  // 3 mm further in): 20 geoms fewer per collision call.
  std::string hand = read_text_file(root / "hands/karlsruhe_hand.xml");
  for (const char* tag : {"<mujocoinclude>", "</mujocoinclude>"}) hand.erase(hand.find(tag), std::string(tag).size());
  if (!params.pads_collide) {
    const std::string from = "class=\"tactile_tip\" contype=\"2\" conaffinity=\"1\"", to = "class=\"tactile_tip\" contype=\"0\" conaffinity=\"0\"";
    for (auto at = hand.find(from); at != std::string::npos; at = hand.find(from, at)) hand.replace(at, from.size(), to);
  }
  std::ostringstream o;
  o << "<mujoco model=\"hand_grasp\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"0.001\" gravity=\"0 0 0\" cone=\"elliptic\"/>\n"
    << "  <size nconmax=\"2000\" njmax=\"4000\"/>\n"
    << "  <include file=\"" << (root / "scenes/defaults.xml").string() << "\"/>\n"
    << "  <include file=\"" << (root / "scenes/assets.xml").string() << "\"/>\n";
  if (!assets.empty()) o << "  <asset>\n" << assets << "  </asset>\n";
  o << "  <worldbody>\n";
  if (!geoms.empty()) o << "    <body name=\"grasp_object\">\n" << geoms << "    </body>\n";
  o << "    <body name=\"hand_root\">\n"
    << "      <freejoint name=\"hand_root\"/>\n"
    << hand << "\n"
    << "    </body>\n"
    << "  </worldbody>\n"
    << "  <include file=\"" << (root / "hands/karlsruhe_hand.top.xml").string() << "\"/>\n"
    << "</mujoco>\n";
  return o.str();
}

// Whether a patch spans 3D, as MuJoCo's hull needs: a degenerate one (all on
// one line, or zero-area triangles) has (1 µm)^2 spread or less in its
// thinnest direction.
bool spans_three_dimensions(const std::vector<Eigen::Vector3d>& pts) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : pts) mean += p;
  mean /= static_cast<double>(pts.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : pts) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov / static_cast<double>(pts.size()));
  return eig.eigenvalues()(0) > 1e-12;
}

std::string hand_grasp_mjcf(const GraspTarget& target, const HandGraspParams& params) {
  // Each patch is thickened inward (against its triangles' normals) by a
  // fraction of the cell, so that flat patches still have a volume MuJoCo
  // can compile and collide; the outer surface stays where it is.
  const double thickness = 0.25 * params.patch_cell;
  std::ostringstream assets, geoms;
  int n = 0;
  for (const auto& pts : surface_patches(target.mesh, params.patch_cell, thickness)) {
    if (!spans_three_dimensions(pts)) continue;
    assets << "    <mesh name=\"patch_" << n << "\" vertex=\"";
    for (const auto& p : pts)
      assets << mjcf_number(p.x()) << ' ' << mjcf_number(p.y()) << ' ' << mjcf_number(p.z()) << ' ';
    assets << "\"/>\n";
    // All patches in one static body. (One body per patch was slower,
    // 2.2.2's broadphase sorts the bodies on every call, and its body boxes
    // ignore the margin, so contacts within the margin went missing.)
    geoms << "      <geom name=\"patch_" << n << "\" type=\"mesh\" mesh=\"patch_" << n
          << "\" contype=\"1\" conaffinity=\"1\" condim=\"3\" margin=\"" << mjcf_number(params.contact_margin) << "\" friction=\""
          << mjcf_number(params.object_friction) << " 0.005 0.0001\" rgba=\"0.7 0.6 0.4 1\" group=\"2\"/>\n";
    ++n;
  }
  return evaluation_mjcf(assets.str(), geoms.str(), params);
}

}  // namespace legacy

TEST(HandModelSpec, CompilesToTheModelOfItsFormerText) {
  const GraspTarget target = make_grasp_target(scaled_to_size(reference_mesh("duck"), 0.15));
  for (const bool pads_collide : {false, true}) {
    SCOPED_TRACE(pads_collide ? "pads collide" : "pads left out");
    HandGraspParams params;
    params.pads_collide = pads_collide;
    const sim::ModelPtr from_text = sim::compile_mjcf(legacy::hand_grasp_mjcf(target, params));
    const sim::ModelPtr from_spec = HandGraspEvaluator::compile_model(target, params);
    test::expect_same_model(from_text.get(), from_spec.get());
  }
}

}  // namespace
}  // namespace oac::grasp
