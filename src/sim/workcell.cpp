#include "sim/workcell.hpp"
#include "sim/world.hpp"  // compile_mjcf, require_id

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/paths.hpp"
#include "core/rng.hpp"

namespace oac::sim {

namespace {

constexpr const char* kToolPlaceholder = "<!--@tool-->";

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

std::string vec3(const std::array<double, 3>& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

// The body text of a <mujocoinclude> fragment (what lies between its tags).
std::string fragment_body(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
  const auto open = text.find("<mujocoinclude>");
  const auto close = text.rfind("</mujocoinclude>");
  if (open == std::string::npos || close == std::string::npos || close < open)
    throw std::runtime_error(file.string() + ": not a <mujocoinclude> fragment");
  return text.substr(open + 15, close - open - 15);
}

// Nests the chain's fragments: each one replaces the tool placeholder of the previous.
std::string nested_chain(const std::vector<std::string>& chain) {
  std::string body = kToolPlaceholder;
  for (const auto& part : chain) {
    const auto at = body.find(kToolPlaceholder);
    if (at == std::string::npos) throw std::runtime_error("fragment before " + part + " has no tool mount");
    body.replace(at, std::string(kToolPlaceholder).size(), fragment_body(mjcf_dir() / (part + ".xml")));
  }
  return body;
}

std::array<double, 3> normalized(std::array<double, 3> v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (n < 1e-12) throw std::invalid_argument("zero-length direction");
  return {v[0] / n, v[1] / n, v[2] / n};
}

std::array<double, 3> cross(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

std::string camera_rig(const StereoCameraSpec& cam) {
  const auto& p = cam.position;
  const auto f = normalized({cam.look_at[0] - p[0], cam.look_at[1] - p[1], cam.look_at[2] - p[2]});
  // MuJoCo cameras look along -Z with Y up; keep the image X axis horizontal.
  const auto x = normalized(cross(f, {0, 0, 1}));
  const auto y = cross(x, f);  // image up = (-forward) x right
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
  // The foam layer is soft: a slow, compliant contact that lets objects sink a
  // few millimetres and pushes them back (thesis 7.1). The hard floor is stiff.
  const bool foam = scene.floor == "foam";
  o << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << num(z) << "\" size=\"6 6 0.1\" material=\""
    << (foam ? "foam" : "hard_floor") << "\" condim=\"3\" friction=\"" << (foam ? "1.0" : "0.6") << " 0.005 0.0001\""
    << (foam ? " solref=\"0.02 0.9\" solimp=\"0.7 0.95 0.01\"" : " solref=\"0.003 1\" solimp=\"0.95 0.99 0.001\"")
    << " group=\"0\"/>\n";
  // The robot stands on a pedestal: its base frame is 0.25 m above the floor
  // (an estimate that maps the thesis's robot-frame boxes onto the floor).
  // A body of its own, fixed like the world: MuJoCo 2.2.2 pairs the world
  // body with every body and then tests each of their geom pairs, so a
  // pedestal geom in the world body would be tested against every object
  // part in every step; in a body it goes through the sweep-and-prune broad
  // phase with the rest and meets only what comes near it.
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

}  // namespace

double bumblebee2_hfov_deg(const std::string& lens) {
  if (lens == "65deg") return 65.0;
  if (lens == "43deg") return 43.0;
  throw std::invalid_argument("unknown Bumblebee2 lens '" + lens + "' (65deg or 43deg)");
}

double fovy_deg(double hfov_deg, int width, int height) {
  const double half = hfov_deg * M_PI / 360.0;
  return 2.0 * std::atan(std::tan(half) * height / width) * 180.0 / M_PI;
}

const std::vector<RobotBundle>& robot_bundles() {
  static const std::vector<RobotBundle> bundles = {
      {"rx60_pg70", "Staubli RX60 + Schunk FTACL 50-80 F/T sensor + PowerCube PG70 parallel gripper (the SDU cell)",
       {"robots/rx60", "sensors/ftacl50-80", "grippers/pg70"}},
      {"rx60_pg70_tactile", "the SDU cell with the five-sided tactile fingers on the PG70 (deliverable Fig. 1(a))",
       {"robots/rx60", "sensors/ftacl50-80", "grippers/pg70_tactile"}},
      {"tactile_probe", "one MicroNav element on a rod, carried by an ideal Cartesian mount without the arm ([D] §II, §III-A/B)",
       {"robots/cartesian_mount", "grippers/tactile_probe"}},
      {"rx60_poking_finger", "Staubli RX60 + FTACL 50-80 + a 20 mm cylindrical poking finger ([E], docs/poking.md)",
       {"robots/rx60", "sensors/ftacl50-80", "grippers/poking_finger"}},
      {"cartesian_pg70", "the plain PG70 on an ideal Cartesian mount without the arm (the tactile fingers' baseline)",
       {"robots/cartesian_mount", "grippers/pg70"}},
      {"cartesian_pg70_tactile", "the PG70 with the five-sided tactile fingers on an ideal Cartesian mount without the arm ([D] §III-C/D)",
       {"robots/cartesian_mount", "grippers/pg70_tactile"}},
      {"rx60_karlsruhe_hand", "the RX60 and F/T sensor with the Karlsruhe (ARMAR-III) five-finger hand on the flange ([C] §IV-B, docs/boxes.md)",
       {"robots/rx60", "sensors/ftacl50-80", "hands/karlsruhe_hand"}},
      {"cartesian_karlsruhe_hand", "the Karlsruhe five-finger hand on an ideal Cartesian mount: the free-floating wrist of GraspIt's evaluation ([C] §IV-B)",
       {"robots/cartesian_mount", "hands/karlsruhe_hand"}},
  };
  return bundles;
}

const RobotBundle* find_robot_bundle(const std::string& name) {
  for (const auto& b : robot_bundles())
    if (b.name == name) return &b;
  return nullptr;
}

std::string robot_chain_mjcf(const RobotBundle& bundle) {
  std::string body = nested_chain(bundle.chain);
  for (const std::string& mark : {std::string("<!--@payload-->"), std::string(kToolPlaceholder)})
    for (auto at = body.find(mark); at != std::string::npos; at = body.find(mark)) body.erase(at, mark.size());
  return body;
}

std::string robot_top_includes(const RobotBundle& bundle) {
  std::string out;
  for (const auto& part : bundle.chain) {
    const auto top = mjcf_dir() / (part + ".top.xml");
    if (std::filesystem::exists(top)) out += "  <include file=\"" + top.string() + "\"/>\n";
  }
  return out;
}

std::vector<ObjectInstance> randomiser_objects(const RandomiserSpec& r, std::uint64_t model_seed) {
  Rng rng(model_seed, "randomiser_objects");
  std::vector<ObjectInstance> out;
  for (int i = 0; i < r.count; ++i) {
    const std::string& type_name = r.pool[rng.below(r.pool.size())];
    const ObjectType* type = find_object_type(type_name);
    if (!type) throw std::invalid_argument("unknown object type '" + type_name + "' in randomiser pool");
    out.push_back(make_instance(*type, "rand" + std::to_string(i) + "_" + type_name));
  }
  return out;
}

std::string build_mjcf(const WorkcellSpec& spec) {
  const RobotBundle* bundle = find_robot_bundle(spec.robot);
  if (!bundle) throw std::invalid_argument("unknown robot bundle '" + spec.robot + "'");
  const auto root = mjcf_dir();
  std::ostringstream o;
  o << "<mujoco model=\"oacbench_" << spec.robot << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    // Sparse constraint Jacobians: "auto" picks dense below 60 dofs, and the
    // cell with 6-10 objects has 50-70; a contact touches at most two bodies'
    // dofs, and sparse halves the solver's time here (docs/performance.md).
    << "  <option timestep=\"" << num(spec.timestep) << "\" cone=\"elliptic\" impratio=\"2\" jacobian=\"sparse\"";
  if (spec.noslip_iterations > 0) o << " noslip_iterations=\"" << spec.noslip_iterations << "\"";
  o << ">\n"
    << "    <flag energy=\"enable\"/>\n"
    << "  </option>\n"
    << "  <size nconmax=\"300\" njmax=\"1200\"/>\n"
    // A fixed extent keeps the depth buffer's near/far planes independent of the scene content.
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
  for (const auto& obj : spec.scene.objects) {
    const ObjectType* type = find_object_type(obj.type);
    if (!type) throw std::invalid_argument("unknown object type '" + obj.type + "'");
    o << type->mjcf(obj);
  }
  o << "  </worldbody>\n";
  std::string assets;
  for (const auto& obj : spec.scene.objects) assets += find_object_type(obj.type)->assets(obj);
  if (!assets.empty()) o << "  <asset>\n" << assets << "  </asset>\n";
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
  if (xml.find(kToolPlaceholder) != std::string::npos) {
    // The last fragment of a chain may leave its tool mount empty; that is fine.
    for (auto at = xml.find(kToolPlaceholder); at != std::string::npos; at = xml.find(kToolPlaceholder))
      xml.erase(at, std::string(kToolPlaceholder).size());
  }
  return xml;
}

Workcell make_workcell(const WorkcellSpec& spec, std::uint64_t model_seed) {
  Workcell wc;
  wc.spec = spec;
  wc.objects = spec.scene.objects;
  if (spec.scene.randomiser) {
    auto extra = randomiser_objects(*spec.scene.randomiser, model_seed);
    wc.n_random_objects = static_cast<int>(extra.size());
    // Parked in a row high above the cell until place_random_objects drops them.
    for (std::size_t i = 0; i < extra.size(); ++i)
      extra[i].pose.pos = {0.2 + 0.25 * static_cast<double>(i % 6), -0.6 + 0.25 * static_cast<double>(i / 6), 1.5};
    wc.objects.insert(wc.objects.end(), extra.begin(), extra.end());
  }
  WorkcellSpec full = spec;
  full.scene.objects = wc.objects;
  full.scene.randomiser.reset();
  wc.xml = build_mjcf(full);
  wc.model = compile_mjcf(wc.xml);
  const mjModel* m = wc.model.get();
  for (const auto& obj : wc.objects) {
    const int body = require_id(m, mjOBJ_BODY, "obj_" + obj.name);
    wc.object_body.push_back(body);
    const int jnt = obj.fixed ? -1 : m->body_jntadr[body];
    wc.object_qpos.push_back(jnt >= 0 ? m->jnt_qposadr[jnt] : -1);
    wc.object_dof.push_back(jnt >= 0 ? m->jnt_dofadr[jnt] : -1);
  }
  return wc;
}

}  // namespace oac::sim
