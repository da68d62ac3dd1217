#include "sim/model_builder.hpp"

#include <vector>

#include "sim/world.hpp"  // ModelError, install_mujoco_handlers

namespace oac::sim {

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
    if (needed == 0) return std::string(buffer.data());
    buffer.resize(static_cast<std::size_t>(needed) + 1);
  }
}

void set_name(mjsElement* element, const std::string& name) {
  if (mjs_setName(element, name.c_str()) != 0) throw ModelError("MuJoCo refused the element name '" + name + "'");
}

void set_string(mjString* target, const std::string& text) { mjs_setString(target, text.c_str()); }

}  // namespace oac::sim
