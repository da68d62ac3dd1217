// The box a task grasps, after Huebner et al. [C] §V (task_semantics.hpp).
#include "grasp/task_semantics.hpp"

namespace oac::grasp {

const char* grasp_task_name(GraspTask task) { return choice_name(kGraspTaskNames, task); }

int box_for_task(const std::vector<OrientedBox>& boxes, GraspTask task, const Eigen::Vector3d& object_centre) {
  int best = -1;
  double best_value = 0;
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    double value = 0;
    switch (task) {
      case GraspTask::MoveStably: value = boxes[i].volume(); break;
      case GraspTask::ShowToCamera: value = -boxes[i].volume(); break;
      case GraspTask::HandOver: value = (boxes[i].center - object_centre).norm(); break;
    }
    if (best < 0 || value > best_value) {
      best = static_cast<int>(i);
      best_value = value;
    }
  }
  return best;
}

}  // namespace oac::grasp
