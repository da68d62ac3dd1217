#include "strategies/grasp_json.hpp"

#include <algorithm>
#include <array>

namespace oac::strategies {

namespace {

constexpr std::array<const char*, 9> kGraspKeys{"position",      "rotation",      "grasp_type", "opening", "approach_distance",
                                                "target_point",  "target_radius", "score",      "label"};

bool read_vector3(const nlohmann::json& v, Eigen::Vector3d& out) {
  if (!v.is_array() || v.size() != 3) return false;
  for (int k = 0; k < 3; ++k) {
    if (!v[k].is_number()) return false;
    out[k] = v[k].get<double>();
  }
  return true;
}

}  // namespace

std::string grasp_from_json(const nlohmann::json& j, const std::string& where, ProposedGrasp& out) {
  if (!j.is_object()) return where + ": a grasp must be a JSON object, got " + std::string(j.type_name());
  for (const auto& [key, value] : j.items())
    if (std::find(kGraspKeys.begin(), kGraspKeys.end(), key) == kGraspKeys.end())
      return where + "." + key + ": a grasp has no key '" + key +
             "' (keys: position, rotation, grasp_type, opening, approach_distance, target_point, target_radius, "
             "score, label)";
  ProposedGrasp g;
  auto field = [&](const char* key) { return where + "." + key; };

  if (!j.contains("position")) return field("position") + ": missing (the TCP position [x, y, z] in m, base frame)";
  Eigen::Vector3d position;
  if (!read_vector3(j["position"], position)) return field("position") + ": must be three numbers [x, y, z] (m)";

  if (!j.contains("rotation")) return field("rotation") + ": missing (the TCP rotation, three rows of three numbers)";
  const auto& rotation = j["rotation"];
  Eigen::Matrix3d R;
  bool rotation_ok = rotation.is_array() && rotation.size() == 3;
  for (int r = 0; rotation_ok && r < 3; ++r) {
    Eigen::Vector3d row;
    rotation_ok = read_vector3(rotation[r], row);
    if (rotation_ok) R.row(r) = row.transpose();
  }
  if (!rotation_ok) return field("rotation") + ": must be three rows of three numbers [[r00,r01,r02],[r10,...],[...]]";
  g.tcp = Eigen::Isometry3d::Identity();
  g.tcp.linear() = R;
  g.tcp.translation() = position;

  if (!j.contains("grasp_type")) return field("grasp_type") + ": missing (\"closing\" or \"opening\")";
  const auto& type = j["grasp_type"];
  if (type == "closing") g.type = grasp::GraspType::closing;
  else if (type == "opening") g.type = grasp::GraspType::opening;
  else return field("grasp_type") + ": must be \"closing\" or \"opening\", got " + type.dump();

  if (!j.contains("opening")) return field("opening") + ": missing (the finger distance before the grasp, m)";
  if (!j["opening"].is_number()) return field("opening") + ": must be a number (m)";
  g.opening = j["opening"].get<double>();

  if (j.contains("approach_distance")) {
    if (!j["approach_distance"].is_number()) return field("approach_distance") + ": must be a number (m)";
    g.approach_distance = j["approach_distance"].get<double>();
  }
  if (j.contains("target_point")) {
    Eigen::Vector3d p;
    if (!read_vector3(j["target_point"], p)) return field("target_point") + ": must be three numbers [x, y, z] (m)";
    g.target_point = p;
  }
  if (j.contains("target_radius")) {
    if (!j["target_radius"].is_number()) return field("target_radius") + ": must be a number (m)";
    g.target_radius = j["target_radius"].get<double>();
  }
  if (j.contains("score")) {
    if (!j["score"].is_number()) return field("score") + ": must be a number";
    g.score = j["score"].get<double>();
  }
  if (j.contains("label")) {
    if (!j["label"].is_string()) return field("label") + ": must be a string";
    g.label = j["label"].get<std::string>();
  }
  out = std::move(g);
  return "";
}

nlohmann::json grasp_to_json(const ProposedGrasp& g) {
  const Eigen::Matrix3d R = g.tcp.linear();
  const Eigen::Vector3d p = g.tcp.translation();
  nlohmann::json j{{"position", {p[0], p[1], p[2]}},
                   {"rotation", {{R(0, 0), R(0, 1), R(0, 2)}, {R(1, 0), R(1, 1), R(1, 2)}, {R(2, 0), R(2, 1), R(2, 2)}}},
                   {"grasp_type", g.type == grasp::GraspType::closing ? "closing" : "opening"},
                   {"opening", g.opening}};
  if (g.approach_distance) j["approach_distance"] = *g.approach_distance;
  if (g.target_point) j["target_point"] = {(*g.target_point)[0], (*g.target_point)[1], (*g.target_point)[2]};
  if (g.target_point || g.target_radius != ProposedGrasp{}.target_radius) j["target_radius"] = g.target_radius;
  j["score"] = g.score;
  if (!g.label.empty()) j["label"] = g.label;
  return j;
}

}  // namespace oac::strategies
