#include "vision/contours.hpp"

#include <algorithm>

#include "vision/relations.hpp"

namespace oac::vision {

std::vector<std::pair<int, int>> associate_contours(const Contour3D& a, const Contour3D& b,
                                                    const std::vector<Primitive3D>& primitives) {
  std::vector<std::pair<int, int>> pairs;
  if (a.primitives.empty() || b.primitives.empty()) return pairs;
  const auto at = [&](int index) -> const Eigen::Vector3d& { return primitives[index].position; };
  const auto& pa = a.primitives;
  std::vector<int> pb = b.primitives;
  // Step 1: the orientation of b whose beginning and end lie nearer a's.
  const double straight = (at(pa.front()) - at(pb.front())).norm() + (at(pa.back()) - at(pb.back())).norm();
  const double crossed = (at(pa.front()) - at(pb.back())).norm() + (at(pa.back()) - at(pb.front())).norm();
  if (crossed < straight) std::reverse(pb.begin(), pb.end());

  const bool a_shorter = pa.size() <= pb.size();
  const std::vector<int>& shorter = a_shorter ? pa : pb;
  const std::vector<int>& longer = a_shorter ? pb : pa;
  const std::size_t ns = shorter.size(), nl = longer.size();
  pairs.reserve(nl);
  // Steps 2-3: element k of the shorter takes the run [k nl / ns, (k+1) nl / ns)
  // of the longer; one to one when ns == nl.
  for (std::size_t k = 0; k < ns; ++k) {
    const std::size_t begin = k * nl / ns, end = (k + 1) * nl / ns;
    for (std::size_t m = begin; m < end; ++m) {
      if (a_shorter)
        pairs.emplace_back(shorter[k], longer[m]);
      else
        pairs.emplace_back(longer[m], shorter[k]);
    }
  }
  return pairs;
}

bool similar_primitives(const SceneRepresentation& scene, int i, int j, const ContourSimilarityParams& p) {
  const Primitive3D& a = scene.primitives[i];
  const Primitive3D& b = scene.primitives[j];
  if (coplanarity(a, b) < p.min_coplanarity) return false;
  const int n_left = static_cast<int>(scene.left.size());
  if (a.left_index < 0 || b.left_index < 0 || a.left_index >= n_left || b.left_index >= n_left) return true;
  return cocolority(scene.left[a.left_index], scene.left[b.left_index]) >= p.min_cocolority;
}

double contour_similarity(const SceneRepresentation& scene, const Contour3D& a, const Contour3D& b,
                          const ContourSimilarityParams& p) {
  const auto pairs = associate_contours(a, b, scene.primitives);
  if (pairs.empty()) return 0;
  std::size_t similar = 0;
  for (const auto& [i, j] : pairs)
    if (similar_primitives(scene, i, j, p)) ++similar;
  return static_cast<double>(similar) / static_cast<double>(pairs.size());
}

int parent_primitive(const Contour3D& c) {
  return c.primitives.empty() ? -1 : c.primitives[c.primitives.size() / 2];
}

std::vector<SimilarContourPair> similar_contour_pairs(const SceneRepresentation& scene,
                                                      const ContourSimilarityParams& p) {
  std::vector<SimilarContourPair> result;
  const int n = static_cast<int>(scene.contours.size());
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      const double s = contour_similarity(scene, scene.contours[a], scene.contours[b], p);
      if (s > p.min_similar_share) result.push_back({a, b, s});
    }
  return result;
}

}  // namespace oac::vision
