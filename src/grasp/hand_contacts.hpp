#pragma once
// The Karlsruhe hand's contacts with the object in a grasp evaluation
// (hand_evaluator.hpp, after Huebner et al. [C] §IV-B, where GraspIt! finds
// them): per hand link the smallest hand-object distance of the hand as it
// is placed, which the approach and the auto-grasp step on, and the contact
// list of the closed hand, which ε and V are computed from.
//
// Two ways, the same contacts bit for bit (test_hand_grasp checks it over
// whole grasps):
//  * direct (HandGraspParams::direct_collision, the default): each hand geom
//    against each object patch through MuJoCo's own narrow-phase functions
//    (mjCOLLISIONFUNC) with what mj_collideGeoms of MuJoCo 2.2.2 does around
//    them, after two pre-tests that only drop pairs that cannot touch (the
//    squared centre distance; oriented boxes around the geoms apart on a
//    separating axis, Gottschalk et al. 1996, [C]'s reference [15]); only
//    the links asked for are collided, and the final contacts come in
//    mj_collision's order;
//  * mj_collision over the whole model (~5x the time with 200-500 patches).
// docs/boxes.md, "How the contacts are found", has the numbers.
#include <array>
#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

namespace oac::grasp {

// The hand bodies contacts are merged to: palm (the hand's base body and
// palm part 1), palm part 2, then proximal and distal of thumb, index,
// middle, ring, pinky.
constexpr int kHandLinks = 12;
const std::array<const char*, kHandLinks>& hand_link_names();

class HandContactFinder {
 public:
  // `link_of_body`: body id -> hand link or -1; `object_geom`: geom id ->
  // belongs to the object. `data` has the object's geoms where they stay
  // (the object is static: their poses are read once, here); the finder
  // reads the hand geoms' poses from it on every call, so it must outlive
  // the finder.
  HandContactFinder(const mjModel* model, mjData* data, std::vector<int> link_of_body, std::vector<bool> object_geom,
                    bool direct);

  // Per hand link the smallest hand-object distance now (1e9: no contact
  // within the margin), for the links in `links` (bit k: link k; the others
  // stay 1e9 when direct).
  std::array<double, kHandLinks> link_distances(unsigned links = ~0u);
  // The hand-object contacts now, in mj_collision's order (hand bodies in
  // id order; per body the patches in id order, then the body's geoms).
  const std::vector<mjContact>& hand_object_contacts();

  bool is_object_geom(int geom) const { return object_geom_[static_cast<std::size_t>(geom)]; }
  // The hand link of a body, -1 for the object's and the world's.
  int link_of_body(int body) const { return link_of_body_[static_cast<std::size_t>(body)]; }
  // The hand geoms that can touch the object (the ones direct collides), by
  // body in id order: the only hand geoms whose poses the finder reads.
  std::vector<int> touching_hand_geoms() const;

 private:
  void index_object_geoms();
  void index_hand_bodies();
  void bound_object_geoms_by_boxes();
  void bound_hand_geoms_by_boxes();
  // One geom pair as mj_collideGeoms collides it; returns the contacts in con.
  int collide_pair(int hand_geom, int object_geom, mjContact* con) const;
  // Whether the pair cannot touch by the squared distance of the centres or
  // by the oriented boxes around the geoms (boxes_apart).
  bool cannot_touch(int hand_geom, std::size_t object_index) const;
  bool boxes_apart(int hand_geom, std::size_t object_index) const;
  // Both ways (`direct_`) of link_distances and hand_object_contacts.
  std::array<double, kHandLinks> link_distances_by_mj_collision();
  std::array<double, kHandLinks> link_distances_direct(unsigned links);

  const mjModel* model_;
  mjData* data_;
  std::vector<int> link_of_body_;  // body id -> hand link or -1
  std::vector<bool> object_geom_;  // geom id -> belongs to the object
  bool direct_;
  // The hand bodies whose geoms can touch the object, in body id order.
  struct HandBody {
    int link = -1;
    std::vector<int> geoms;
  };
  std::vector<HandBody> hand_bodies_;
  // The object's geoms (static; their world poses are read once).
  std::vector<int> object_geoms_;      // in geom id order
  std::vector<double> object_centres_; // 3 per object geom, world
  std::vector<double> object_rbound_;
  double max_margin_ = 0;
  // Oriented boxes around the object's geoms (world, grown by the largest
  // margin and 0.1 mm) and the hand geoms' half extents in their own frames
  // (by geom id): a pair whose boxes are apart cannot have a contact within
  // the margin, so the narrow phase is skipped for it (~95 % of the pairs the
  // bounding spheres let through).
  std::vector<Eigen::Matrix3d> object_axes_;
  std::vector<Eigen::Vector3d> object_box_centre_, object_box_half_;
  std::vector<Eigen::Vector3d> hand_half_;
  std::vector<mjContact> contacts_;    // scratch of hand_object_contacts
};

}  // namespace oac::grasp
