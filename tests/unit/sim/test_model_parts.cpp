// The hands and the tactile hardware built with mjSpec (model_hand.hpp,
// model_tactile.hpp) compile to the same model as the MJCF fragments under
// mjcf/ that the workcell still includes: every size and every array of the
// compiled mjModel bit for bit (mjxmacro.h's MJMODEL_SIZES and
// MJMODEL_POINTERS), each part on a minimal world (the shared defaults and
// assets) once from the builders and once from the fragment.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>
#include <mujoco/mjxmacro.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "sim/model_builder.hpp"
#include "sim/model_hand.hpp"
#include "sim/model_tactile.hpp"

namespace {

using namespace oac::sim;

const std::filesystem::path kMjcf = std::filesystem::path(OACBENCH_SOURCE_DIR) / "mjcf";
constexpr const char* kToolMount = "<!--@tool-->";

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// What lies between a fragment's <mujocoinclude> tags.
std::string fragment_body(const std::string& part) {
  const std::string text = read_text(kMjcf / (part + ".xml"));
  const auto open = text.find("<mujocoinclude>"), close = text.rfind("</mujocoinclude>");
  if (open == std::string::npos || close == std::string::npos) throw std::runtime_error(part + ": not a fragment");
  return text.substr(open + 15, close - open - 15);
}

// The fragments of a chain nested at each one's tool mount, as the workcell does.
std::string chain_body(const std::vector<std::string>& parts) {
  std::string body = kToolMount;
  for (const auto& part : parts) body.replace(body.find(kToolMount), std::strlen(kToolMount), fragment_body(part));
  return body;
}

// The minimal world: the workcell's compiler settings, the shared default
// classes and materials, and the given bodies and top-level files.
std::string world_mjcf(const std::string& bodies, const std::vector<std::string>& top_parts) {
  std::string xml = "<mujoco model=\"parts\">\n  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
                    "  <include file=\"" + (kMjcf / "scenes/defaults.xml").string() + "\"/>\n"
                    "  <include file=\"" + (kMjcf / "scenes/assets.xml").string() + "\"/>\n"
                    "  <worldbody>\n" + bodies + "  </worldbody>\n";
  for (const auto& part : top_parts) xml += "  <include file=\"" + (kMjcf / (part + ".top.xml")).string() + "\"/>\n";
  return xml + "</mujoco>\n";
}

// The plain PG70 (the hand-written pg70.xml) without its two finger bodies:
// the housing the tactile fingers go on.
std::string pg70_housing() {
  const std::string plain = fragment_body("grippers/pg70");
  const auto fingers = plain.find("<body name=\"pg70_finger_pos\"");
  if (fingers == std::string::npos) throw std::runtime_error("pg70.xml: no finger body");
  return plain.substr(0, fingers) + "</body>\n";
}

// Which element row `row` of an array with `rows` rows is, by name, where
// the rows are named objects.
std::string row_label(const mjModel* m, const char* rows, std::size_t row) {
  static const std::vector<std::pair<std::string, mjtObj>> kNamed = {
      {"nbody", mjOBJ_BODY},   {"njnt", mjOBJ_JOINT},     {"ngeom", mjOBJ_GEOM},      {"nsite", mjOBJ_SITE},
      {"nmesh", mjOBJ_MESH},   {"nmat", mjOBJ_MATERIAL},  {"neq", mjOBJ_EQUALITY},    {"nu", mjOBJ_ACTUATOR},
      {"nsensor", mjOBJ_SENSOR}, {"nnumeric", mjOBJ_NUMERIC}, {"ntext", mjOBJ_TEXT}, {"nexclude", mjOBJ_EXCLUDE}};
  std::string label = std::to_string(row);
  for (const auto& [count, type] : kNamed)
    if (count == rows)
      if (const char* name = mj_id2name(m, type, static_cast<int>(row))) label.append(" ").append(name);
  return label;
}

// Every size of `a` and `b` that differs, then (when the sizes agree) every
// array, with its first differing entry.
std::vector<std::string> model_differences(const mjModel* a, const mjModel* b) {
  std::vector<std::string> out;
#define X(name)                                                                                         \
  if (a->name != b->name)                                                                               \
    out.push_back(std::string(#name) + ": " + std::to_string(a->name) + " vs " + std::to_string(b->name));
  MJMODEL_SIZES
#undef X
  if (!out.empty()) return out;
  MJMODEL_POINTERS_PREAMBLE(a)
#define X(type, name, rows, cols)                                                                                 \
  {                                                                                                               \
    const std::size_t count = static_cast<std::size_t>(a->rows) * static_cast<std::size_t>(cols);                 \
    for (std::size_t i = 0; i < count; ++i)                                                                       \
      if (std::memcmp(a->name + i, b->name + i, sizeof(type)) != 0) {                                             \
        std::ostringstream o;                                                                                     \
        o.precision(17);                                                                                          \
        o << #name << "[" << row_label(a, #rows, i / static_cast<std::size_t>(cols)) << "]["                    \
          << i % static_cast<std::size_t>(cols) << "]: "                                                          \
          << +a->name[i] << " vs " << +b->name[i];                                                                \
        out.push_back(o.str());                                                                                   \
        break;                                                                                                    \
      }                                                                                                           \
  }
#define XNV X
  MJMODEL_POINTERS
#undef XNV
#undef X
  if (std::memcmp(&a->stat, &b->stat, sizeof a->stat) != 0) out.push_back("stat (the model's mean inertia, extent, centre)");
  return out;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const auto& line : lines) text += "  " + line + "\n";
  return text;
}

// The compiled model of the fragments on the minimal world.
ModelPtr from_fragments(const std::vector<std::string>& chain, const std::vector<std::string>& top_parts) {
  return compile_spec(parse_mjcf_text(world_mjcf(chain_body(chain), top_parts), "fragments").get(), "fragments");
}

mjsBody* world_body(mjSpec* spec) { return mjs_findBody(spec, "world"); }

TEST(ModelParts, CartesianMountIsItsFragment) {
  auto built = parse_mjcf_text(world_mjcf("", {}), "world");
  mjsBody* mount = add_cartesian_mount(built.get(), world_body(built.get()));
  ASSERT_NE(mount, nullptr);
  EXPECT_STREQ(mjs_getString(mjs_getName(mount->element)), "mount");
  const auto expected = from_fragments({"robots/cartesian_mount"}, {"robots/cartesian_mount"});
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  EXPECT_TRUE(differences.empty()) << joined(differences);
}

TEST(ModelParts, TactileProbeOnTheCartesianMountIsItsFragments) {
  auto built = parse_mjcf_text(world_mjcf("", {}), "world");
  mjsBody* mount = add_cartesian_mount(built.get(), world_body(built.get()));
  add_tactile_probe(built.get(), mount);
  const auto expected = from_fragments({"robots/cartesian_mount", "grippers/tactile_probe"},
                                       {"robots/cartesian_mount", "grippers/tactile_probe"});
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  EXPECT_TRUE(differences.empty()) << joined(differences);
}

TEST(ModelParts, Pg70TactileFingersAreTheirFragment) {
  // The housing, the drive, the coupling, the jaw sensors and the excludes
  // are the plain PG70's hand-written MJCF on both sides.
  auto built = parse_mjcf_text(world_mjcf(pg70_housing(), {"grippers/pg70"}), "world");
  add_pg70_tactile_fingers(built.get(), mjs_findBody(built.get(), "pg70"));
  const auto expected = from_fragments({"grippers/pg70_tactile"}, {"grippers/pg70_tactile"});
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  EXPECT_TRUE(differences.empty()) << joined(differences);
  EXPECT_EQ(actual->nnumeric, 40);
  EXPECT_EQ(actual->ntext, 8);
}

TEST(ModelParts, KarlsruheHandIsItsFragment) {
  auto built = parse_mjcf_text(world_mjcf("", {}), "world");
  add_karlsruhe_hand(built.get(), world_body(built.get()));
  const auto expected = from_fragments({"hands/karlsruhe_hand"}, {"hands/karlsruhe_hand"});
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  EXPECT_TRUE(differences.empty()) << joined(differences);
}

// The grasp evaluator's hand without colliding pads is the fragment with the
// tips' contact bits zeroed, as hand_evaluator.cpp edits its text.
TEST(ModelParts, KarlsruheHandWithoutCollidingPadsIsItsEditedFragment) {
  auto built = parse_mjcf_text(world_mjcf("", {}), "world");
  add_karlsruhe_hand(built.get(), world_body(built.get()), false);
  std::string hand = fragment_body("hands/karlsruhe_hand");
  const std::string from = "class=\"tactile_tip\" contype=\"2\" conaffinity=\"1\"";
  const std::string to = "class=\"tactile_tip\" contype=\"0\" conaffinity=\"0\"";
  int edited = 0;
  for (auto at = hand.find(from); at != std::string::npos; at = hand.find(from, at), ++edited) hand.replace(at, from.size(), to);
  ASSERT_EQ(edited, 20);
  const auto expected =
      compile_spec(parse_mjcf_text(world_mjcf(hand, {"hands/karlsruhe_hand"}), "fragment").get(), "fragment");
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  EXPECT_TRUE(differences.empty()) << joined(differences);
}

TEST(ModelParts, KarlsruheHandOnTheCartesianMountIsItsFragments) {
  auto built = parse_mjcf_text(world_mjcf("", {}), "world");
  add_karlsruhe_hand(built.get(), add_cartesian_mount(built.get(), world_body(built.get())));
  const auto expected = from_fragments({"robots/cartesian_mount", "hands/karlsruhe_hand"},
                                       {"robots/cartesian_mount", "hands/karlsruhe_hand"});
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  EXPECT_TRUE(differences.empty()) << joined(differences);
}

// The comparison sees a dimension off by a micrometre: the fingertip pad's
// radius on one element, and the size it reports is the geom's.
TEST(ModelParts, TheComparisonSeesAChangedDimension) {
  auto built = parse_mjcf_text(world_mjcf("", {}), "world");
  add_karlsruhe_hand(built.get(), world_body(built.get()));
  mjsElement* tip = mjs_findElement(built.get(), mjOBJ_GEOM, "tac_index_tip_2_tip");
  ASSERT_NE(tip, nullptr);
  mjs_asGeom(tip)->size[0] += 1e-6;
  const auto expected = from_fragments({"hands/karlsruhe_hand"}, {"hands/karlsruhe_hand"});
  const auto actual = compile_spec(built.get(), "built");
  const auto differences = model_differences(expected.get(), actual.get());
  ASSERT_FALSE(differences.empty());
  EXPECT_NE(joined(differences).find("geom_size["), std::string::npos) << joined(differences);
}

// What a run writes is the spec saved as MJCF (spec_xml): the parts built
// here read back as the same model when the spec is saved as written
// (compiler savecompiled="false", every number exact). Saved as compiled
// (MuJoCo's default) the numbers lose digits: the finger's 17-digit inertia
// reads back as 0.066000000000000003 kg instead of 0.066000000000000017.
TEST(ModelParts, TheBuiltPartsSavedAsWrittenReadBackTheSame) {
  // The PG70 with the tactile fingers and the probe on the mount in one
  // model; the hand (its own tcp site) on the mount in another.
  auto grippers = parse_mjcf_text(world_mjcf(pg70_housing(), {"grippers/pg70"}), "world");
  add_pg70_tactile_fingers(grippers.get(), mjs_findBody(grippers.get(), "pg70"));
  add_tactile_probe(grippers.get(), add_cartesian_mount(grippers.get(), world_body(grippers.get())));
  auto hand = parse_mjcf_text(world_mjcf("", {}), "world");
  add_karlsruhe_hand(hand.get(), add_cartesian_mount(hand.get(), world_body(hand.get())));
  for (mjSpec* built : {grippers.get(), hand.get()}) {
    built->compiler.savecompiled = 0;
    const auto compiled = compile_spec(built, "built");
    const auto reread = compile_spec(parse_mjcf_text(spec_xml(built), "saved").get(), "saved");
    const auto differences = model_differences(compiled.get(), reread.get());
    EXPECT_TRUE(differences.empty()) << joined(differences);
  }
}

TEST(ModelParts, TheHandRefusesASpecInDegrees) {
  auto built = new_spec("degrees");
  built->compiler.degree = 1;
  EXPECT_THROW(add_karlsruhe_hand(built.get(), world_body(built.get())), std::exception);
}

TEST(ModelParts, TheTactileFingersNeedTheSharedDefaults) {
  auto built = new_spec("no defaults");
  mjsBody* pg70 = mjs_addBody(world_body(built.get()), nullptr);
  EXPECT_THROW(add_pg70_tactile_fingers(built.get(), pg70), std::exception);
}

}  // namespace
