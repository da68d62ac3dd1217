// The workcell built as an mjSpec compiles to the model its MJCF text used to
// compile to: every size and every array of mjModel (mjxmacro.h's
// MJMODEL_SIZES and MJMODEL_POINTERS), bit for bit, for the robot bundles and
// for cells with the storage box or none, both floors and noslip. The text
// path is kept here only, as the reference: build_mjcf_text below is the
// workcell's MJCF writer as it was before the workcell became a spec, but
// for the objects, whose text writer is gone: the objects of every type and
// of a randomiser are compared with their golden model instead
// (tests/data/objects/README.md), in the cell the text gives without them.
//
// One difference is by construction: a tool payload. The text put its body
// where the PG70 fragment marks it, before the jaws; a spec adds a body
// after its parent's other children, so the payload's body (and its geom)
// comes after the jaws' bodies. PayloadIsTheOneReorderedBody checks that this
// is the only difference.
#include <gtest/gtest.h>
#include <mujoco/mjxmacro.h>
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <unistd.h>
#include <sstream>
#include <string>
#include <vector>

#include "core/paths.hpp"
#include "object_golden.hpp"
#include "sim/model_builder.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"

namespace {

using namespace oac::sim;

// ---------------------------------------------------------------------------
// The reference: the workcell's MJCF text writer before the spec.

constexpr const char* kToolPlaceholder = "<!--@tool-->";

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string vec3(const std::array<double, 3>& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

std::string fragment_body(const std::filesystem::path& file) {
  const std::string text = oac::read_text_file(file);
  const auto open = text.find("<mujocoinclude>");
  const auto close = text.rfind("</mujocoinclude>");
  return text.substr(open + 15, close - open - 15);
}

std::string nested_chain(const std::vector<std::string>& chain) {
  std::string body = kToolPlaceholder;
  for (const auto& part : chain) {
    const auto at = body.find(kToolPlaceholder);
    body.replace(at, std::string(kToolPlaceholder).size(), fragment_body(oac::mjcf_dir() / (part + ".xml")));
  }
  return body;
}

std::array<double, 3> normalized(std::array<double, 3> v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::string camera_rig(const StereoCameraSpec& cam) {
  const auto& p = cam.position;
  const auto f = normalized({cam.look_at[0] - p[0], cam.look_at[1] - p[1], cam.look_at[2] - p[2]});
  const auto x = normalized(cross(f, {0, 0, 1}));
  const auto y = cross(x, f);
  const double fovy = fovy_deg(bumblebee2_hfov_deg(cam.lens), cam.width, cam.height);
  std::ostringstream o;
  o << "    <body name=\"" << cam.name << "\" pos=\"" << vec3(p) << "\" xyaxes=\"" << vec3(x) << " " << vec3(y)
    << "\">\n"
    << "      <geom name=\"" << cam.name << "_housing\" type=\"box\" size=\"0.079 0.024 0.020\" pos=\"0 0 0.03\""
    << " rgba=\"0.15 0.15 0.15 1\" contype=\"0\" conaffinity=\"0\" group=\"3\"/>\n"
    << "      <camera name=\"" << cam.name << "_left\" pos=\"" << num(-cam.baseline / 2) << " 0 0\" fovy=\"" << num(fovy)
    << "\"/>\n"
    << "      <camera name=\"" << cam.name << "_right\" pos=\"" << num(cam.baseline / 2) << " 0 0\" fovy=\"" << num(fovy)
    << "\"/>\n"
    << "    </body>\n";
  return o.str();
}

std::string floor_and_cell(const SceneSpec& scene) {
  std::ostringstream o;
  const double z = CellLayout::floor_z;
  const bool foam = scene.floor == "foam";
  o << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << num(z) << "\" size=\"6 6 0.1\" material=\""
    << (foam ? "foam" : "hard_floor") << "\" condim=\"3\" friction=\"" << (foam ? "1.0" : "0.6") << " 0.005 0.0001\""
    << (foam ? " solref=\"0.02 0.9\" solimp=\"0.7 0.95 0.01\"" : " solref=\"0.003 1\" solimp=\"0.95 0.99 0.001\"")
    << " group=\"0\"/>\n";
  o << "    <body name=\"pedestal\">\n"
    << "      <geom name=\"pedestal\" type=\"cylinder\" size=\"0.12 " << num(-z / 2) << "\" pos=\"0 0 " << num(z / 2)
    << "\" material=\"pedestal\" group=\"1\"/>\n"
    << "    </body>\n";
  if (scene.storage_box) {
    const double cx = CellLayout::storage_box_center[0], cy = CellLayout::storage_box_center[1];
    const double hx = 0.16, hy = 0.12, hz = 0.06, t = 0.006;
    o << "    <body name=\"storage_box\" pos=\"" << num(cx) << " " << num(cy) << " " << num(z) << "\">\n"
      << "      <geom name=\"storage_box_bottom\" type=\"box\" size=\"" << num(hx) << " " << num(hy) << " " << num(t / 2)
      << "\" pos=\"0 0 " << num(t / 2) << "\" material=\"storage_box\"/>\n"
      << "      <geom name=\"storage_box_wall_xp\" type=\"box\" size=\"" << num(t / 2) << " " << num(hy) << " " << num(hz)
      << "\" pos=\"" << num(hx) << " 0 " << num(hz) << "\" material=\"storage_box\"/>\n"
      << "      <geom name=\"storage_box_wall_xn\" type=\"box\" size=\"" << num(t / 2) << " " << num(hy) << " " << num(hz)
      << "\" pos=\"" << num(-hx) << " 0 " << num(hz) << "\" material=\"storage_box\"/>\n"
      << "      <geom name=\"storage_box_wall_yp\" type=\"box\" size=\"" << num(hx) << " " << num(t / 2) << " " << num(hz)
      << "\" pos=\"0 " << num(hy) << " " << num(hz) << "\" material=\"storage_box\"/>\n"
      << "      <geom name=\"storage_box_wall_yn\" type=\"box\" size=\"" << num(hx) << " " << num(t / 2) << " " << num(hz)
      << "\" pos=\"0 " << num(-hy) << " " << num(hz) << "\" material=\"storage_box\"/>\n"
      << "    </body>\n";
  }
  return o.str();
}

std::string build_mjcf_text(const WorkcellSpec& spec) {
  const RobotBundle* bundle = find_robot_bundle(spec.robot);
  const auto root = oac::mjcf_dir();
  std::ostringstream o;
  o << "<mujoco model=\"oacbench_" << spec.robot << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << num(spec.timestep) << "\" cone=\"elliptic\" impratio=\"2\" jacobian=\"sparse\"";
  if (spec.noslip_iterations > 0) o << " noslip_iterations=\"" << spec.noslip_iterations << "\"";
  o << ">\n"
    << "    <flag energy=\"enable\"/>\n"
    << "  </option>\n"
    << "  <size nconmax=\"300\" njmax=\"1200\"/>\n"
    << "  <statistic extent=\"2\" center=\"0.4 0 0\"/>\n"
    << "  <visual>\n"
    << "    <global offwidth=\"" << spec.camera.width << "\" offheight=\"" << spec.camera.height << "\"/>\n"
    << "    <map znear=\"" << num(spec.camera.znear / 2) << "\" zfar=\"" << num(spec.camera.zfar / 2) << "\"/>\n"
    << "    <quality shadowsize=\"2048\" offsamples=\"0\"/>\n"
    << "    <headlight ambient=\"0.25 0.25 0.25\" diffuse=\"0.35 0.35 0.35\" specular=\"0.1 0.1 0.1\"/>\n"
    << "  </visual>\n"
    << "  <include file=\"" << (root / "scenes/defaults.xml").string() << "\"/>\n"
    << "  <include file=\"" << (root / "scenes/assets.xml").string() << "\"/>\n"
    << "  <worldbody>\n"
    << "    <light name=\"ceiling\" pos=\"0.5 0.2 2.2\" dir=\"-0.1 -0.05 -1\" directional=\"false\" castshadow=\"true\""
       " diffuse=\"0.65 0.65 0.62\" specular=\"0.2 0.2 0.2\" attenuation=\"1 0 0\" cutoff=\"70\" exponent=\"2\"/>\n"
    << "    <light name=\"fill\" pos=\"1.6 -0.8 1.2\" dir=\"-0.6 0.4 -0.6\" directional=\"true\" castshadow=\"false\""
       " diffuse=\"0.25 0.25 0.25\" specular=\"0 0 0\"/>\n"
    << floor_and_cell(spec.scene) << nested_chain(bundle->chain) << "\n"
    << camera_rig(spec.camera);
  o << "  </worldbody>\n";
  for (const auto& part : bundle->chain) {
    const auto top = root / (part + ".top.xml");
    if (std::filesystem::exists(top)) o << "  <include file=\"" << top.string() << "\"/>\n";
  }
  o << "</mujoco>\n";
  std::string xml = o.str();
  const std::string payload_mark = "<!--@payload-->";
  if (const auto at = xml.find(payload_mark); at != std::string::npos) {
    std::string payload;
    if (spec.tool_payload_kg > 0)
      payload = "<body name=\"tool_payload\" pos=\"0 0 0.135\"><geom name=\"tool_payload\" type=\"box\" "
                "size=\"0.02 0.02 0.02\" mass=\"" + num(spec.tool_payload_kg) +
                "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.9 0.6 0.1 1\" group=\"2\"/></body>";
    xml.replace(at, payload_mark.size(), payload);
  }
  for (auto at = xml.find(kToolPlaceholder); at != std::string::npos; at = xml.find(kToolPlaceholder))
    xml.erase(at, std::string(kToolPlaceholder).size());
  return xml;
}

// ---------------------------------------------------------------------------
// The comparison.

// The names of the sizes and arrays in which two models differ (empty: the
// same to the bit), the first differing element of each array named.
std::vector<std::string> model_differences(const mjModel* a, const mjModel* b) {
  std::vector<std::string> out;
#define X(name) \
  if (a->name != b->name) out.push_back(#name " " + std::to_string(a->name) + " != " + std::to_string(b->name));
  MJMODEL_SIZES
#undef X
  if (!out.empty()) return out;  // the arrays' lengths differ: their contents say nothing more
  if (std::memcmp(&a->opt, &b->opt, sizeof a->opt) != 0) out.push_back("opt");
  if (std::memcmp(&a->vis, &b->vis, sizeof a->vis) != 0) out.push_back("vis");
  if (std::memcmp(&a->stat, &b->stat, sizeof a->stat) != 0) out.push_back("stat");
  {
    const mjModel* m = a;
    MJMODEL_POINTERS_PREAMBLE(m)
#define X(type, name, dim0, dim1)                                                                      \
  {                                                                                                    \
    const std::size_t n = static_cast<std::size_t>(m->dim0) * static_cast<std::size_t>(dim1);         \
    for (std::size_t k = 0; k < n; ++k)                                                                \
      if (std::memcmp(a->name + k, b->name + k, sizeof(type)) != 0) {                                  \
        out.push_back(std::string(#name "[") + std::to_string(k / (dim1)) + "][" +                      \
                      std::to_string(k % (dim1)) + "]");                                               \
        break;                                                                                         \
      }                                                                                                \
  }
    MJMODEL_POINTERS
#undef X
  }
  return out;
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += "  " + x + "\n";
  return s;
}

ModelPtr text_model(const WorkcellSpec& spec) { return compile_mjcf(build_mjcf_text(spec)); }
ModelPtr spec_model(const WorkcellSpec& spec) {
  const SpecPtr s = build_spec(spec);
  return compile_spec(s.get(), spec.robot);
}

void expect_same(const WorkcellSpec& spec, const std::string& what) {
  const ModelPtr text = text_model(spec);
  const ModelPtr built = spec_model(spec);
  const auto diff = model_differences(text.get(), built.get());
  EXPECT_TRUE(diff.empty()) << what << ": the spec's model differs from the text's in\n" << joined(diff);
}

TEST(WorkcellSpec, EveryRobotBundleCompilesAsItsTextDid) {
  for (const RobotBundle& bundle : robot_bundles()) {
    WorkcellSpec spec;
    spec.robot = bundle.name;
    expect_same(spec, bundle.name);
  }
}

// A scene's objects in the workcell built as a spec: each object is its
// golden model (tests/data/objects/README.md: the model its MJCF text
// compiled to), and the cell around them is the model the cell's text
// compiles to without them, its bodies and geoms first and in their order,
// the objects' after them. `staged`: the objects were drawn at the origin
// and the workcell put them where they are.
void expect_cell_and_golden_objects(const WorkcellSpec& spec, const mjModel* built,
                                    const std::vector<ObjectInstance>& objects, const std::string& what,
                                    bool staged = false) {
  SCOPED_TRACE(what);
  ASSERT_FALSE(objects.empty());
  WorkcellSpec empty = spec;
  empty.scene.objects.clear();
  empty.scene.randomiser.reset();
  expect_same(empty, what + ", without its objects");
  const ModelPtr cell = spec_model(empty);
  ASSERT_GT(built->nbody, cell->nbody);
  for (int b = 0; b < cell->nbody; ++b)
    EXPECT_STREQ(mj_id2name(cell.get(), mjOBJ_BODY, b), mj_id2name(built, mjOBJ_BODY, b)) << "body " << b;
  for (int g = 0; g < cell->ngeom; ++g)
    EXPECT_STREQ(mj_id2name(cell.get(), mjOBJ_GEOM, g), mj_id2name(built, mjOBJ_GEOM, g)) << "geom " << g;
  const auto golden = oac::test::golden_blocks();
  int object_bodies = 0;
  for (const ObjectInstance& obj : objects) {
    ASSERT_TRUE(golden.count(obj.name)) << obj.name << " is not in " << oac::test::kObjectGoldenFile;
    const std::string block = oac::test::object_block(built, obj.name);
    EXPECT_EQ(block, staged ? oac::test::golden_at(golden.at(obj.name), obj.pose.pos) : golden.at(obj.name));
    for (auto at = block.find("\nbody "); at != std::string::npos; at = block.find("\nbody ", at + 1)) ++object_bodies;
  }
  EXPECT_EQ(built->nbody, cell->nbody + object_bodies);
}

TEST(WorkcellSpec, ObjectsOfEveryTypeOnFoamWithTheStorageBox) {
  WorkcellSpec spec;
  spec.scene.objects = oac::test::one_of_every_type();
  spec.scene.floor = "foam";
  spec.scene.storage_box = true;
  expect_cell_and_golden_objects(spec, spec_model(spec).get(), spec.scene.objects, "every object type, foam");
}

TEST(WorkcellSpec, ObjectsOnTheHardFloorWithoutTheBoxWithTactileFingersAndNoslip) {
  WorkcellSpec spec;
  spec.robot = "rx60_pg70_tactile";
  spec.scene.objects = oac::test::one_of_every_type();
  spec.scene.floor = "hard";
  spec.scene.storage_box = false;
  spec.noslip_iterations = 5;
  spec.timestep = 0.002;
  spec.camera.lens = "43deg";
  spec.camera.position = {1.1, 0.3, 0.9};
  expect_cell_and_golden_objects(spec, spec_model(spec).get(), spec.scene.objects,
                                 "hard floor, no box, tactile fingers, noslip");
}

TEST(WorkcellSpec, ARandomisedSceneHasTheGoldenObjects) {
  WorkcellSpec spec;
  spec.scene.randomiser = oac::test::randomiser_of_every_type();
  const Workcell wc = make_workcell(spec, 42);
  ASSERT_EQ(wc.n_random_objects, 8);
  expect_cell_and_golden_objects(spec, wc.model.get(), wc.objects, "randomised scene", true);
}

TEST(WorkcellSpec, PayloadIsTheOneReorderedBody) {
  WorkcellSpec spec;
  spec.tool_payload_kg = 1.0;
  spec.scene.floor = "hard";
  const ModelPtr text = text_model(spec);
  const ModelPtr built = spec_model(spec);
  ASSERT_EQ(text->nbody, built->nbody);
  ASSERT_EQ(text->ngeom, built->ngeom);
  // The same bodies by name, with the same parent, pose, mass and inertia;
  // and the same geoms by name.
  for (int b = 0; b < text->nbody; ++b) {
    const char* name = mj_id2name(text.get(), mjOBJ_BODY, b);
    const int other = mj_name2id(built.get(), mjOBJ_BODY, name);
    ASSERT_GE(other, 0) << name;
    EXPECT_STREQ(mj_id2name(text.get(), mjOBJ_BODY, text->body_parentid[b]),
                 mj_id2name(built.get(), mjOBJ_BODY, built->body_parentid[other]))
        << name;
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(text->body_pos[3 * b + k], built->body_pos[3 * other + k]) << name;
      EXPECT_EQ(text->body_inertia[3 * b + k], built->body_inertia[3 * other + k]) << name;
      EXPECT_EQ(text->body_ipos[3 * b + k], built->body_ipos[3 * other + k]) << name;
    }
    EXPECT_EQ(text->body_mass[b], built->body_mass[other]) << name;
    EXPECT_EQ(text->body_subtreemass[b], built->body_subtreemass[other]) << name;
  }
  for (int g = 0; g < text->ngeom; ++g) {
    const char* name = mj_id2name(text.get(), mjOBJ_GEOM, g);
    const int other = mj_name2id(built.get(), mjOBJ_GEOM, name);
    ASSERT_GE(other, 0) << name;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(text->geom_size[3 * g + k], built->geom_size[3 * other + k]) << name;
  }
  // The payload follows the jaws in the spec, and came before them in the text.
  const int text_payload = mj_name2id(text.get(), mjOBJ_BODY, "tool_payload");
  const int spec_payload = mj_name2id(built.get(), mjOBJ_BODY, "tool_payload");
  EXPECT_EQ(text_payload + 2, spec_payload);
  EXPECT_EQ(mj_name2id(built.get(), mjOBJ_BODY, "pg70_finger_pos"), text_payload);
}

TEST(WorkcellSpec, SavedModelHasNoIncludesAndCompilesToTheSameSizes) {
  WorkcellSpec spec;
  spec.robot = "rx60_pg70_tactile";
  spec.scene.objects = oac::test::one_of_every_type();
  const std::string xml = build_mjcf(spec);
  EXPECT_EQ(xml.find("<include"), std::string::npos);
  const ModelPtr again = compile_mjcf(xml);
  const ModelPtr built = spec_model(spec);
  EXPECT_EQ(again->nbody, built->nbody);
  EXPECT_EQ(again->ngeom, built->ngeom);
  EXPECT_EQ(again->nmesh, built->nmesh);
  EXPECT_EQ(again->nq, built->nq);
}

}  // namespace

namespace {

// A saved model finds its asset files beside itself: a texture read through
// the compiler's texture folder is named FOLDER/NAME, and its file is listed
// to be copied there (the runner does, beside DIR/workcell.xml).
TEST(WorkcellSpec, AssetFilesAreNamedBesideTheSavedModel) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("oacbench_assets_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "images");
  std::ofstream(dir / "images" / "speckle.png") << "not read before compiling";
  std::ofstream(dir / "model.xml") << "<mujoco><compiler texturedir=\"images\"/><asset>"
                                      "<texture name=\"speckle\" type=\"2d\" file=\"speckle.png\"/></asset></mujoco>";
  const SpecPtr spec = parse_mjcf_file(dir / "model.xml");
  const std::vector<AssetFile> files = relocate_asset_files(spec.get(), "workcell_assets");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_TRUE(std::filesystem::equivalent(files[0].source, dir / "images" / "speckle.png")) << files[0].source;
  EXPECT_EQ(files[0].saved_as, "workcell_assets/speckle.png");
  mjsTexture* texture = mjs_asTexture(mjs_findElement(spec.get(), mjOBJ_TEXTURE, "speckle"));
  EXPECT_STREQ(mjs_getString(texture->file), "workcell_assets/speckle.png");
  EXPECT_STREQ(mjs_getString(spec->compiler.texturedir), "");
  std::filesystem::remove_all(dir);
}

}  // namespace
