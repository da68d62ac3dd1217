#include "scoring/object_truth.hpp"

#include <cmath>

namespace oac::scoring {

std::vector<double> object_heights(const sim::Workcell& wc, const mjData* d) {
  std::vector<double> z;
  for (int body : wc.object_body) z.push_back(d->xipos[3 * body + 2]);
  return z;
}

std::vector<std::string> lifted_objects(const sim::Workcell& wc, const std::vector<double>& before_z, const mjData* d,
                                        double rise) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < wc.objects.size(); ++i)
    if (d->xipos[3 * wc.object_body[i] + 2] - before_z[i] > rise) out.push_back(wc.objects[i].name);
  return out;
}

int objects_in_storage(const sim::Workcell& wc, const mjData* d) {
  int n = 0;
  const double cx = sim::CellLayout::storage_box_center[0], cy = sim::CellLayout::storage_box_center[1];
  for (int body : wc.object_body) {
    const double* p = d->xipos + 3 * body;
    if (std::abs(p[0] - cx) < 0.16 && std::abs(p[1] - cy) < 0.12 && p[2] < sim::CellLayout::floor_z + 0.15) ++n;
  }
  return n;
}

std::optional<NearestObject> nearest_object(const sim::Workcell& wc, const mjData* d, const Eigen::Vector3d& point) {
  std::optional<NearestObject> out;
  double nearest = 1e300;
  for (std::size_t i = 0; i < wc.objects.size(); ++i) {
    const Eigen::Vector3d origin(d->xpos[3 * wc.object_body[i]], d->xpos[3 * wc.object_body[i] + 1],
                                 d->xpos[3 * wc.object_body[i] + 2]);
    const double dist = (point - origin).norm();
    if (dist < nearest) {
      nearest = dist;
      out = NearestObject{wc.objects[i].name, point - origin};
    }
  }
  return out;
}

}  // namespace oac::scoring
