#include "strategies/grasp_json.hpp"

#include <algorithm>
#include <array>

namespace oac::strategies {

using nlohmann::json;

GraspJsonError::GraspJsonError(Kind k, std::string f, std::string r)
    : std::invalid_argument(f.empty() ? r : f + ": " + r), kind(k), field(std::move(f)), reason(std::move(r)) {}

namespace {

constexpr std::array<const char*, 13> kGraspKeys{
    "position", "rotation",      "grasp_type",    "opening", "approach_distance",     "target_point",        "target_radius",
    "target_object", "score",    "label",         "pinch",   "side_contact_expected", "approach_until_touch"};

// The reading of one grasp object, every problem naming its key.
class GraspReader {
 public:
  explicit GraspReader(const json& g) : g_(g) {}

  ProposedGrasp read() const {
    using Kind = GraspJsonError::Kind;
    if (!g_.is_object())
      throw GraspJsonError(Kind::not_object, "", std::string("is not a JSON object (got ") + g_.type_name() + ")");
    for (const auto& [key, value] : g_.items()) {
      (void)value;
      if (std::find(kGraspKeys.begin(), kGraspKeys.end(), key) == kGraspKeys.end())
        throw GraspJsonError(Kind::unknown_key, key, "is not a key of a grasp (docs/strategies.md)");
    }
    ProposedGrasp out;
    out.tcp.translation() = point(required("position"), "position");
    out.tcp.linear() = rotation(required("rotation"));
    const json& type = required("grasp_type");
    if (type == "closing") out.type = grasp::GraspType::closing;
    else if (type == "opening") out.type = grasp::GraspType::opening;
    else throw malformed("grasp_type", "is " + first_chars(type.dump()) + "; expected \"closing\" or \"opening\"");
    out.opening = number(required("opening"), "opening");
    if (const json* v = optional("approach_distance")) out.approach_distance = number(*v, "approach_distance");
    if (const json* v = optional("target_point")) out.target_point = point(*v, "target_point");
    if (const json* v = optional("target_radius")) out.target_radius = number(*v, "target_radius");
    if (const json* v = optional("target_object")) {
      if (!v->is_number_integer()) throw malformed("target_object", "is not an integer");
      out.target_object = v->get<int>();
    }
    if (const json* v = optional("score")) out.score = number(*v, "score");
    if (const json* v = optional("label")) {
      if (!v->is_string()) throw malformed("label", "is not a string");
      out.label = v->get<std::string>();
    }
    out.pinch = flag("pinch");
    out.side_contact_expected = flag("side_contact_expected");
    out.approach_until_touch = flag("approach_until_touch");
    return out;
  }

 private:
  static std::string first_chars(const std::string& text, std::size_t n = 80) {
    return text.size() <= n ? text : text.substr(0, n) + "...";
  }
  static GraspJsonError malformed(const char* field, std::string reason) {
    return GraspJsonError(GraspJsonError::Kind::malformed, field, std::move(reason));
  }
  const json& required(const char* key) const {
    const auto it = g_.find(key);
    if (it == g_.end()) throw GraspJsonError(GraspJsonError::Kind::missing, key, "is missing");
    return *it;
  }
  // An optional key left out; a key given as null is a value of the wrong
  // type, as any other.
  const json* optional(const char* key) const {
    const auto it = g_.find(key);
    return it == g_.end() ? nullptr : &*it;
  }
  double number(const json& v, const char* field) const {
    if (!v.is_number()) throw malformed(field, "is not a number");
    return v.get<double>();
  }
  Eigen::Vector3d point(const json& v, const char* field) const {
    if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
      throw malformed(field, "is not three numbers [x, y, z]");
    return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
  }
  Eigen::Matrix3d rotation(const json& v) const {
    Eigen::Matrix3d R;
    bool ok = v.is_array() && v.size() == 3;
    for (int r = 0; ok && r < 3; ++r) {
      const json& row = v[static_cast<std::size_t>(r)];
      ok = row.is_array() && row.size() == 3;
      for (int c = 0; ok && c < 3; ++c) {
        ok = row[static_cast<std::size_t>(c)].is_number();
        if (ok) R(r, c) = row[static_cast<std::size_t>(c)].get<double>();
      }
    }
    if (!ok) throw malformed("rotation", "is not three rows of three numbers");
    return R;
  }
  bool flag(const char* key) const {
    const json* v = optional(key);
    if (!v) return false;
    if (!v->is_boolean()) throw malformed(key, "is not true or false");
    return v->get<bool>();
  }

  const json& g_;
};

}  // namespace

ProposedGrasp read_grasp_json(const json& j) { return GraspReader(j).read(); }

std::string grasp_from_json(const json& j, const std::string& where, ProposedGrasp& out) {
  try {
    out = read_grasp_json(j);
    return "";
  } catch (const GraspJsonError& e) {
    return (e.field.empty() ? where : where + "." + e.field) + ": " + e.reason;
  }
}

json grasp_to_json(const ProposedGrasp& g) {
  const Eigen::Matrix3d R = g.tcp.linear();
  const Eigen::Vector3d p = g.tcp.translation();
  json j{{"position", {p[0], p[1], p[2]}},
         {"rotation", {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}}},
         {"grasp_type", g.type == grasp::GraspType::closing ? "closing" : "opening"},
         {"opening", g.opening}};
  if (g.approach_distance) j["approach_distance"] = *g.approach_distance;
  if (g.target_point) j["target_point"] = {(*g.target_point)[0], (*g.target_point)[1], (*g.target_point)[2]};
  if (g.target_point || g.target_radius != ProposedGrasp{}.target_radius) j["target_radius"] = g.target_radius;
  if (g.target_object >= 0) j["target_object"] = g.target_object;
  j["score"] = g.score;
  if (!g.label.empty()) j["label"] = g.label;
  if (g.pinch) j["pinch"] = true;
  if (g.side_contact_expected) j["side_contact_expected"] = true;
  if (g.approach_until_touch) j["approach_until_touch"] = true;
  return j;
}

}  // namespace oac::strategies
