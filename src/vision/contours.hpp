#pragma once
// Contour similarity of thesis §4.4: the association of two ordered 3D
// contours ([Kal08] via the thesis) and the share of associated primitive
// pairs that are both co-planar and co-colour. Similar contour pairs are what
// the thesis's grasping reflex builds its hypotheses from (thesis §5.2): one
// representative (parent) primitive per contour, its middle one.
#include <utility>
#include <vector>

#include "vision/primitives.hpp"

namespace oac::vision {

struct ContourSimilarityParams {
  // The thesis gives no values ("standard parameters"); ours:
  // cop = 1 - sin(angle between the planes) >= 0.85 allows about 9 deg of
  // reconstruction error; coc >= 0.85 allows an RGB distance of 0.26 in [0,1]
  // units (relations.hpp scales d_c by 1/sqrt(3)).
  double min_coplanarity = 0.85;
  double min_cocolority = 0.85;
  double min_similar_share = 0.6;  // N_s / N_t above which two contours are similar
};

// Associates the elements of two ordered contours (thesis §4.4, steps 1-3):
// 1. `b` is reversed when that brings the beginnings and the ends closer
//    together (sum of the two begin-begin and end-end 3D distances), so the
//    direction of ascent agrees;
// 2. equal lengths: one to one;
// 3. otherwise the k-th of the N_s elements of the shorter contour is paired
//    with the elements [floor(k N_l / N_s), floor((k+1) N_l / N_s)) of the
//    longer one (about N_l/N_s each, in order, every element of the longer
//    contour used once).
// Returns pairs of Primitive3D indices (first from `a`, second from `b`);
// N_t = max(N_a, N_b) pairs. Empty if either contour is empty.
std::vector<std::pair<int, int>> associate_contours(const Contour3D& a, const Contour3D& b,
                                                    const std::vector<Primitive3D>& primitives);

// An associated pair is similar when cop(Π_a, Π_b) >= min_coplanarity and
// coc(π_a, π_b) >= min_cocolority, coc on the left image's 2D primitives
// (Primitive3D::left_index into scene.left). A primitive without a left 2D
// primitive (left_index < 0, e.g. oracle_edges) has no facing-side colour: the
// pair is then judged on cop alone.
bool similar_primitives(const SceneRepresentation& scene, int i, int j, const ContourSimilarityParams& p = {});

// N_s / N_t of two contours (0 when either is empty).
double contour_similarity(const SceneRepresentation& scene, const Contour3D& a, const Contour3D& b,
                          const ContourSimilarityParams& p = {});

// The representative (parent) primitive of a contour: its middle element,
// primitives[size / 2] (thesis §5.2, Fig. 4.4's green dot). -1 if empty.
int parent_primitive(const Contour3D& c);

struct SimilarContourPair {
  int contour_a = -1, contour_b = -1;  // indices into scene.contours, contour_a < contour_b
  double similarity = 0;               // N_s / N_t
};

// Every unordered pair of distinct contours of the scene whose similarity
// exceeds min_similar_share (strictly), in (contour_a, contour_b) order.
std::vector<SimilarContourPair> similar_contour_pairs(const SceneRepresentation& scene,
                                                      const ContourSimilarityParams& p = {});

}  // namespace oac::vision
