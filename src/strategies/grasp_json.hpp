#pragma once
// A proposed grasp as a JSON object, the form of the external protocol's
// `propose` answer and of a grasp file's `grasps` (docs/strategies.md):
//   {"position": [x,y,z], "rotation": [[r00,r01,r02],[r10,r11,r12],[r20,r21,r22]],
//    "grasp_type": "closing" | "opening", "opening": 0.06,
//    "approach_distance": 0.1, "target_point": [x,y,z], "target_radius": 0.05,   (optional)
//    "score": 0.9, "label": "top"}                                              (optional)
// The TCP pose is in the robot base frame; the rotation is given by rows and
// its columns are X_TCP (the closing axis), Y_TCP and Z_TCP (the approach).
#include <nlohmann/json.hpp>

#include <string>

#include "strategies/proposal.hpp"

namespace oac::strategies {

// Reads `j` into `out`. Returns what is wrong (empty: nothing), naming the
// field as "<where>.<key>" (e.g. "grasps[3].rotation"): a missing required
// key, a value of the wrong type or shape, a key the form does not have.
// Values that are well-formed but impossible (a rotation that is not
// orthonormal, an opening out of range) are read as given: that is
// invalid_grasp_reason's to judge, grasp by grasp.
std::string grasp_from_json(const nlohmann::json& j, const std::string& where, ProposedGrasp& out);

// The JSON object of a grasp (the optional keys only when set).
nlohmann::json grasp_to_json(const ProposedGrasp& g);

}  // namespace oac::strategies
