#pragma once
// The tactile hardware built with mjSpec (docs/tactile.md, "The hardware"):
// the MicroNav element and its tip mesh, the five-sided tactile finger pair
// for the PG70 (deliverable Fig. 1(a)), the single-element probe of [D]'s
// calibration and surface experiments, and the Cartesian mount that carries
// a tool without the arm. This is the place to change a dimension; the
// Karlsruhe hand's fingertip elements (model_hand.hpp) are made here too.
//
// Every function adds to a spec which holds the shared default classes of
// mjcf/scenes/defaults.xml (tactile_tip, pg70_finger; ModelError without
// them) and the materials of mjcf/scenes/assets.xml (finger_dark, ft_grey,
// which the compiler asks for).
#include <mujoco/mujoco.h>

#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace oac::sim {

using Vec3 = std::array<double, 3>;

namespace micronav {
// [D] §II: the element is 10 x 10 x 1.4 mm; the rubber actuation tip sits on
// its sensing plane. The tip: a 1 mm slab under a spherical dome over the
// inscribed circle; the dome's radius puts the slope at its rim at 0.4 rad,
// beyond which a tilted surface meets the rim instead of the dome (the
// ambiguity [D] §III-A measured at about 0.4 rad; the dome is ours).
inline constexpr double kHalf = 0.005;
inline constexpr double kPackage = 0.0014;
inline constexpr double kSlab = 0.0010;
inline constexpr double kRimSlope = 0.4;
inline const double kDomeRadius = kHalf / std::sin(kRimSlope);
inline const double kDomeHeight = kDomeRadius - std::sqrt(kDomeRadius * kDomeRadius - kHalf * kHalf);
// How far the apex stands off the finger face.
inline const double kThickness = kPackage + kSlab + kDomeHeight;
inline constexpr int kTipSegments = 32, kTipRings = 10;
// The probe's element has the dome (a mesh): MuJoCo 2.2.2 collides a mesh or
// an ellipsoid by its general convex test at about 1 us a pair. On the
// five-sided fingers the inner face's elements have a sphere cap each,
// standing as high (2 mm), which hold a grasped cup as four contacts
// (add_pg70_tactile_fingers); the other modules are faces of the finger's
// shell, one box whose rubber stands as high over their sensing planes,
// since every geom cost about 1,000 instructions a step (docs/tactile.md,
// "The module pad"). The Karlsruhe hand's fingertip elements keep a sphere
// cap each (add_sphere_module).
inline constexpr double kFingerTipRadius = 0.006;
// The apex above the sensing plane.
inline const double kTipTop = kSlab + kDomeHeight;

// The tactile finger's inertia as MuJoCo 2.2.2 compiled it from its geoms
// when each element still had a package geom (0.3 g, 10 x 10 x 1.4 mm) on the
// finger: mass, centre of mass (x for the positive finger) and principal
// moments, with 17 digits so that the compiled model, and with it every
// tactile trajectory, is the same to the bit without those geoms.
struct FingerInertia {
  double mass;
  Vec3 centre;
  Vec3 principal;
};
inline constexpr FingerInertia kFingerInertia{
    0.066000000000000017,
    {0.013413592424242426, 1.9250748801234095e-20, 0.032257631515151534},
    {2.2772226688617088e-05, 1.997555007387497e-05, 7.804039104937882e-06}};
}  // namespace micronav

// A value as the tactile and hand models have always carried it: six
// significant digits (printf's %.6g), the precision of the MJCF these models
// were first written as. Every tactile trajectory and expectation was
// measured on those rounded numbers, so the builders keep them.
double six_digits(double v);
Vec3 six_digits(const Vec3& v);

// The materials of the element's package and rubber (fsr_package,
// tactile_rubber), unless the spec has them already.
void add_tactile_materials(mjSpec* spec);

// The MicroNav tip as a mesh (micronav_tip): the 1 mm slab under the dome,
// kTipSegments around and kTipRings rings, the apex last.
void add_micronav_tip_mesh(mjSpec* spec);

// A contact filter that replaces the tip class's (contype, conaffinity).
struct ContactBits {
  int contype;
  int conaffinity;
};

// A 2 x 2 module whose elements have a sphere-cap tip of their own, a drawn
// package and a site for the element frame (x toward N, y toward W, z out),
// named tac_<array>_<k> after `centres` (the package's base centres in the
// body frame); `out` is the face's outward normal, `north` the element's N.
// The Karlsruhe hand's fingertips.
void add_sphere_module(mjSpec* spec, mjsBody* body, const std::string& array, const std::vector<Vec3>& centres,
                       const Vec3& out, const Vec3& north, std::optional<ContactBits> tip_contact = std::nullopt);

// The single-element probe ([D] §II calibration, §III-A/B): one element with
// the dome tip at the end of a 10 x 10 mm rod along the mount's z (the tool
// axis), with its materials and the tip mesh. Returns the probe's body.
mjsBody* add_tactile_probe(mjSpec* spec, mjsBody* mount);

// The five-sided tactile fingers on the PG70's jaws (pg70_finger_pos and
// pg70_finger_neg with their joints) under the gripper body `pg70`, which
// must not have its plain fingers: the bodies, the custom numerics of the 40
// element frames and the texts that name each shared module's geom, the
// tactile materials and the tip mesh. The drive, the coupling, the jaw
// sensors and the contact excludes are the plain PG70's (pg70.top.xml).
void add_pg70_tactile_fingers(mjSpec* spec, mjsBody* pg70);

// The Cartesian mount: a mocap target (mount_target) and a free body (mount)
// welded to it (mount_weld), both under `parent` (the world). Returns the
// body that carries the tool.
mjsBody* add_cartesian_mount(mjSpec* spec, mjsBody* parent);

}  // namespace oac::sim
