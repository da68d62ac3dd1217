#pragma once
// A proposed grasp as a JSON object: the form of the external protocol's
// `propose` answer and of a grasp file's `grasps` (docs/strategies.md), one
// reader for both:
//   {"position": [x,y,z], "rotation": [[r00,r01,r02],[r10,r11,r12],[r20,r21,r22]],
//    "grasp_type": "closing" | "opening", "opening": 0.06,
//    "approach_distance": 0.1, "target_point": [x,y,z], "target_radius": 0.05,
//    "target_object": 0, "score": 0.9, "label": "top",
//    "pinch": false, "side_contact_expected": false, "approach_until_touch": false}   (all optional)
// The TCP pose is in the robot base frame; the rotation is given by rows and
// its columns are X_TCP (the closing axis), Y_TCP and Z_TCP (the approach).
#include <nlohmann/json.hpp>

#include <stdexcept>
#include <string>

#include "strategies/proposal.hpp"

namespace oac::strategies {

// What is wrong with a grasp object: it is not an object, it has a key the
// form does not have, a required key is missing, or a value has the wrong
// type or shape. `field` names the key (empty when the grasp is not an
// object); `reason` reads after it ("is not three numbers [x, y, z]").
struct GraspJsonError : std::invalid_argument {
  enum class Kind { not_object, unknown_key, missing, malformed };
  GraspJsonError(Kind kind, std::string field, std::string reason);
  Kind kind;
  std::string field;
  std::string reason;
};

// Reads one grasp; throws GraspJsonError. Values that are well-formed but
// impossible (a rotation that is not orthonormal, an opening out of range)
// are read as given: that is invalid_grasp_reason's to judge, grasp by grasp.
ProposedGrasp read_grasp_json(const nlohmann::json& j);

// The same, with what is wrong as "<where>.<field>: <reason>" (empty:
// nothing), e.g. "grasps[3].rotation: is not three rows of three numbers".
std::string grasp_from_json(const nlohmann::json& j, const std::string& where, ProposedGrasp& out);

// The JSON object of a grasp (the optional keys only when set).
nlohmann::json grasp_to_json(const ProposedGrasp& g);

}  // namespace oac::strategies
