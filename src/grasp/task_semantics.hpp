#pragma once
// The task semantics Huebner et al. [C] §V propose for a box decomposition:
// which box of the set a grasp for a task should take ("grasp the biggest box
// for a good grasp to stably move the object", the smallest "to show a most
// unoccluded object to a viewer / a camera", the outermost "to hand over to
// another human / another robot"). The paper leaves it as future work; the
// box_grasp_quality experiment's `task` keeps only that box's faces.
#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/choices.hpp"
#include "grasp/box_decomposition.hpp"

namespace oac::grasp {

enum class GraspTask { MoveStably, ShowToCamera, HandOver };
inline constexpr std::array<Choice<GraspTask>, 3> kGraspTaskNames{{{"move_stably", GraspTask::MoveStably},
                                                                   {"show_to_camera", GraspTask::ShowToCamera},
                                                                   {"hand_over", GraspTask::HandOver}}};
const char* grasp_task_name(GraspTask task);
// The box a task grasps ([C] §V): the biggest (volume) to move the object
// stably, the smallest to show the object to a camera least occluded, the
// outermost (centre farthest from `object_centre`) to hand it over. Ties: the
// first. -1 for no boxes.
int box_for_task(const std::vector<OrientedBox>& boxes, GraspTask task, const Eigen::Vector3d& object_centre);

}  // namespace oac::grasp
