#include "sim/model_builder.hpp"

#include <charconv>
#include <cstdlib>
#include <set>
#include <sstream>
#include <vector>

#include "core/paths.hpp"
#include "sim/world.hpp"  // ModelError, install_mujoco_handlers

namespace oac::sim {

namespace {

// Where an MJCF part's "<!--@tool-->" mark stands once parsed.
constexpr const char* kToolFrame = "oacbench_tool_mount";

// Every attached MJCF part brings its own copy of the scene's default classes
// (a part needs them to be parsed at all), and the saved MJCF would name a
// class more than once, which MuJoCo's parser refuses. The copies are the
// same classes (all come from mjcf/scenes/defaults.xml), and an element's
// values are saved relative to its class, so the saved model keeps the first
// class of a name and drops the later ones. (In MuJoCo 4.2.0 the spec itself
// cannot be cleaned: its classes cannot be listed, a class deleted with
// mjs_delete, or renamed after its elements were moved onto the first with
// mjs_setDefault, makes mj_saveXMLString crash.)
std::string without_repeated_classes(const std::string& xml) {
  std::istringstream in(xml);
  std::string out, line, skipping_until;
  std::set<std::string> seen;
  const std::string open_tag = "<default class=\"";
  while (std::getline(in, line)) {
    if (!skipping_until.empty()) {
      if (line == skipping_until) skipping_until.clear();
      continue;
    }
    const auto at = line.find(open_tag);
    if (at != std::string::npos && line.find_first_not_of(' ') == at) {
      const auto start = at + open_tag.size();
      const std::string name = line.substr(start, line.find('"', start) - start);
      if (!seen.insert(name).second) {
        // A class without elements is one line; else it ends at its </default>, as indented.
        if (line.find("/>") == std::string::npos) skipping_until = line.substr(0, at) + "</default>";
        continue;
      }
    }
    out += line;
    out += '\n';
  }
  return out;
}

void replace_all(std::string& text, const std::string& mark, const std::string& with) {
  for (auto at = text.find(mark); at != std::string::npos; at = text.find(mark, at + with.size()))
    text.replace(at, mark.size(), with);
}

// The body text of a <mujocoinclude> fragment (what lies between its tags).
std::string fragment_body(const std::filesystem::path& file) {
  const std::string text = read_text_file(file);
  const std::string open_tag = "<mujocoinclude>", close_tag = "</mujocoinclude>";
  const auto open = text.find(open_tag);
  const auto close = text.rfind(close_tag);
  if (open == std::string::npos || close == std::string::npos || close < open)
    throw ModelError(file.string() + ": not a <mujocoinclude> fragment");
  return text.substr(open + open_tag.size(), close - open - open_tag.size());
}

}  // namespace

SpecPtr new_spec(const std::string& model_name) {
  SpecPtr spec(mj_makeSpec());
  if (!spec) throw ModelError("MuJoCo could not make an empty model spec");
  set_string(spec->modelname, model_name);
  return spec;
}

SpecPtr parse_mjcf_file(const std::filesystem::path& file) {
  install_mujoco_handlers();
  char error[2048] = "";
  SpecPtr spec(mj_parseXML(file.string().c_str(), nullptr, error, sizeof error));
  if (!spec) throw ModelError(file.string() + ": MuJoCo could not parse the model: " + error);
  return spec;
}

SpecPtr parse_mjcf_text(const std::string& xml, const std::string& what) {
  install_mujoco_handlers();
  char error[2048] = "";
  SpecPtr spec(mj_parseXMLString(xml.c_str(), nullptr, error, sizeof error));
  if (!spec) throw ModelError(what + ": MuJoCo could not parse the model: " + error);
  return spec;
}

ModelPtr compile_spec(mjSpec* spec, const std::string& what) {
  install_mujoco_handlers();
  mjModel* m = mj_compile(spec, nullptr);
  if (!m) throw ModelError(what + ": MuJoCo could not compile the model: " + mjs_getError(spec));
  return ModelPtr(m, [](const mjModel* p) { mj_deleteModel(const_cast<mjModel*>(p)); });
}

std::string spec_xml(const mjSpec* spec) {
  char error[1024] = "";
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const int needed = mj_saveXMLString(spec, buffer.data(), static_cast<int>(buffer.size()), error, sizeof error);
    if (needed < 0) throw ModelError(std::string("MuJoCo could not write the model as MJCF: ") + error);
    if (needed == 0) return without_repeated_classes(buffer.data());
    buffer.resize(static_cast<std::size_t>(needed) + 1);
  }
}

void set_name(mjsElement* element, const std::string& name) {
  if (mjs_setName(element, name.c_str()) != 0) throw ModelError("MuJoCo refused the element name '" + name + "'");
}

void set_string(mjString* target, const std::string& text) { mjs_setString(target, text.c_str()); }

std::vector<AssetFile> relocate_asset_files(mjSpec* spec, const std::string& folder) {
  namespace fs = std::filesystem;
  const fs::path model_dir = mjs_getString(spec->modelfiledir);
  std::vector<AssetFile> files;
  auto relocate = [&](mjString* file, const std::string& asset_dir) {
    const std::string written = mjs_getString(file);
    if (written.empty()) return;
    fs::path source = written;
    if (source.is_relative()) source = model_dir / asset_dir / source;
    const std::string saved_as = folder.empty() ? source.string() : folder + "/" + source.filename().string();
    for (const AssetFile& other : files)
      if (other.saved_as == saved_as && other.source != source)
        throw ModelError("two asset files of the model have the name " + source.filename().string() + ": " +
                         other.source.string() + " and " + source.string());
    files.push_back({source, saved_as});
    set_string(file, saved_as);
  };
  const std::string texture_dir = mjs_getString(spec->compiler.texturedir);
  const std::string mesh_dir = mjs_getString(spec->compiler.meshdir);
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_TEXTURE); e; e = mjs_nextElement(spec, e))
    relocate(mjs_asTexture(e)->file, texture_dir);
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_MESH); e; e = mjs_nextElement(spec, e))
    relocate(mjs_asMesh(e)->file, mesh_dir);
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_HFIELD); e; e = mjs_nextElement(spec, e))
    relocate(mjs_asHField(e)->file, mesh_dir);
  for (mjsElement* e = mjs_firstElement(spec, mjOBJ_SKIN); e; e = mjs_nextElement(spec, e))
    relocate(mjs_asSkin(e)->file, mesh_dir);
  // The saved model finds them from its own folder, whatever the folders were.
  set_string(spec->compiler.texturedir, "");
  set_string(spec->compiler.meshdir, "");
  // Saved as written in the spec, not as compiled: the compiled model keeps
  // the files' old names (and MuJoCo's writer rounds compiled numbers to 6
  // digits, losing e.g. the fingers' 17-digit inertia), while every value of
  // the spec is exact and reads back as the same model.
  spec->compiler.savecompiled = 0;
  return files;
}

double as_written(double v, int digits) {
  char buf[40];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf - 1, v, std::chars_format::general, digits);
  if (ec != std::errc()) throw ModelError("a number MJCF cannot carry");
  *end = '\0';
  return std::strtod(buf, nullptr);
}

mjsDefault* require_default(const mjSpec* spec, const std::string& name) {
  mjsDefault* d = mjs_findDefault(spec, name.c_str());
  if (!d) throw ModelError("the model has no default class '" + name + "'");
  return d;
}

ChainPartBuilder end_part(std::function<void(mjSpec*, mjsBody*)> add) {
  return [add = std::move(add)](mjSpec* spec, mjsBody* mount) -> mjsBody* {
    add(spec, mount);
    return nullptr;
  };
}

mjsBody* body_at_frame(mjSpec* spec, const std::string& name, bool remove) {
  mjsFrame* frame = mjs_findFrame(spec, name.c_str());
  if (!frame) return nullptr;
  mjsBody* body = mjs_getParent(frame->element);
  if (remove && mjs_delete(spec, frame->element) != 0)
    throw ModelError("MuJoCo could not delete the frame '" + name + "': " + mjs_getError(spec));
  return body;
}

ChainPartBuilder mjcf_part(const std::string& part) {
  return [part](mjSpec* spec, mjsBody* mount) -> mjsBody* {
    const auto root = mjcf_dir();
    // The fragment's elements go in a frame at its mount (the frame adds no
    // pose: it only holds them together for mjs_attach), its marks become
    // named frames, and the top-level file and the scene defaults, which its
    // elements' classes come from, are included as they are.
    std::string frame_name = part;
    replace_all(frame_name, "/", "_");
    std::string body = fragment_body(root / (part + ".xml"));
    replace_all(body, "<!--@tool-->", "<frame name=\"" + std::string(kToolFrame) + "\"/>");
    replace_all(body, "<!--@payload-->", "<frame name=\"" + std::string(kPayloadFrame) + "\"/>");
    std::string xml = "<mujoco model=\"" + frame_name + "\">\n<compiler angle=\"radian\" autolimits=\"true\"/>\n" +
                      "<include file=\"" + (root / "scenes/defaults.xml").string() + "\"/>\n<worldbody>\n<frame name=\"" +
                      frame_name + "\">\n" + body + "\n</frame>\n</worldbody>\n";
    if (const auto top = root / (part + ".top.xml"); std::filesystem::exists(top))
      xml += "<include file=\"" + top.string() + "\"/>\n";
    xml += "</mujoco>\n";
    SpecPtr child = parse_mjcf_text(xml, "mjcf/" + part + ".xml");
    mjsFrame* frame = mjs_findFrame(child.get(), frame_name.c_str());
    if (!frame) throw ModelError("mjcf/" + part + ".xml: its frame went missing in parsing");
    // A copy, so that the part's own spec can go when this returns.
    mjs_setDeepCopy(spec, 1);
    mjsElement* attached = mjs_attach(mount->element, frame->element, "", "");
    mjs_setDeepCopy(spec, 0);
    if (!attached)
      throw ModelError("mjcf/" + part + ".xml: MuJoCo could not attach the part: " + mjs_getError(spec));
    return body_at_frame(spec, kToolFrame, true);
  };
}

}  // namespace oac::sim
