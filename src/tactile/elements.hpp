#pragma once
// The tactile elements a model carries, found by name, and their readings
// from the contact list. An element is its rubber tip geom
// `tac_<array>_<k>_tip` and its element frame (micronav.hpp: origin at the
// sensing plane's centre, x toward N, y toward W, z out of the finger): a
// site `tac_<array>_<k>` (the probe), or a numeric `tac_<array>_<k>` of 7
// numbers, the frame's position and quaternion in the tip's body as a site's
// would be (the fingers: MuJoCo places every site in every step, and
// TactileSensors places these only when it reads; docs/tactile.md).
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "tactile/micronav.hpp"

namespace oac::tactile {

struct Element {
  std::string name;                 // "tac_<array>_<k>"
  std::string array;                // "<array>", e.g. "fpos_inner" or "probe"
  int site = -1;                    // the frame's site, or -1: the frame is `body`, `pos`, `quat`
  int tip_geom = -1;                // its own tip, or the geom of its module's pad
  bool shares_pad = false;          // tip_geom is (or has the face that is) the module's pad
  int body = -1;                    // the tip's body
  std::array<mjtNum, 3> pos{};      // the frame in the body (without a site)
  std::array<mjtNum, 4> quat{};
  ElementCalibration part;          // this element's own gains
};

// Every element of the model (those with sites, then those with numeric
// frames, each in model order); part-to-part spreads are drawn
// from `sensor_seed` and the element's name, so adding an element elsewhere
// does not change another's.
std::vector<Element> find_elements(const mjModel* m, const MicronavParams& p, std::uint64_t sensor_seed);

// The element frame now (world): origin and rotation (row-major, columns the
// frame's axes), as MuJoCo places a site.
void element_frame(const mjData* d, const Element& e, mjtNum origin[3], mjtNum rotation[9]);

// The contacts on one element's tip now, in its frame (mj_contactForce).
// An element under a shared pad has no contacts of its own: its share of the
// pad's comes from TactileSensors::contacts (std::logic_error here).
std::vector<TipContact> tip_contacts(const mjModel* m, const mjData* d, const Element& e);

// The lowest world z of an element's tip now (its mesh's vertices): where
// the tool stands, for placing the apparatus, not a reading.
double tip_lowest_z(const mjModel* m, const mjData* d, const Element& e);

// All elements' readings at once (one pass over the contact list).
class TactileSensors {
 public:
  TactileSensors(const mjModel* m, const MicronavParams& p, std::uint64_t sensor_seed,
                 CommonCalibration calibration);
  TactileSensors(const mjModel* m, const MicronavParams& p, std::uint64_t sensor_seed)
      : TactileSensors(m, p, sensor_seed, nominal_calibration(p)) {}

  const std::vector<Element>& elements() const { return elements_; }
  const MicronavParams& params() const { return params_; }
  const CommonCalibration& calibration() const { return calibration_; }
  // Index of an element by name, -1 if absent.
  int find(const std::string& name) const;
  // Indices of an array's elements.
  std::vector<int> array(const std::string& array_name) const;

  // A module's shared pad: its frame (origin at the centre of its elements'
  // sensing planes, their axes) in `frame`, and its elements' centres there.
  // The pad is a geom of its own (`tac_<array>_pad`), or one face of a
  // larger geom that carries several modules (a text `tac_<array>_pad`
  // naming it: the five-sided finger's shell); a contact on such a geom
  // belongs to the module whose outward axis its normal is nearest.
  struct Pad {
    Element frame;
    int geom = -1;
    bool geom_is_pad = false;       // the geom is this module's pad alone
    double half_size = 0;           // the module's half extent (m): loads beyond it are the housing's
    // On a box geom carrying several modules: how far the module's face lies
    // above its frame's origin, along its axis (m; fixed in the body).
    double face_height = 0;
    std::vector<int> elements;
    std::vector<Eigen::Vector2d> centres;
  };
  const std::vector<Pad>& pads() const { return pads_; }

  // Contacts per element now (element order).
  std::vector<std::vector<TipContact>> contacts(const mjData* d) const;
  // Readings of every element now; `noise` may be null.
  std::vector<ElementReading> read(const mjData* d, Rng* noise) const;

 private:
  const mjModel* model_;
  MicronavParams params_;
  CommonCalibration calibration_;
  std::vector<Element> elements_;
  std::vector<int> element_of_geom_;  // geom id -> element index or -1 (own tips)
  std::vector<std::vector<int>> pads_of_geom_;  // geom id -> the pads on it
  std::vector<Pad> pads_;
  // The pad a contact on `geom` loads, or -1 (a face without a module).
  int pad_of_contact(const mjData* d, int contact, int geom) const;
};

// The sum of an array's element forces f_m (N).
double array_force(const std::vector<ElementReading>& readings, const std::vector<int>& array);

}  // namespace oac::tactile
