#include "grasp/hypothesis.hpp"

namespace oac::grasp {

const char* to_string(GraspType t) { return choice_name(kGraspTypeNames, t); }

double verticality(const GraspHypothesis& g) { return g.tcp.linear().col(2).dot(Eigen::Vector3d(0, 0, -1)); }

}  // namespace oac::grasp
