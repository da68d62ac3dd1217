#pragma once
// The MicroNav four-quadrant FSR element under its rubber actuation tip
// ([D] §II), as a sensor model: contact forces on the tip (from MuJoCo's
// contact list) in, four conductances and their calibrated force readings
// S = (n, s, w, e) out. Every parameter and where it comes from:
// docs/tactile.md.
//
// The element frame: origin at the centre of the sensing plane, x toward the
// N sub-sensor, y toward W, z out of the finger (x_N × y_W = z_out, the
// compass seen from outside).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"

namespace oac::tactile {

enum Quadrant { N = 0, S = 1, W = 2, E = 3 };

struct MicronavParams {
  double break_force = 0.2;         // N: below it nothing reads ([D] §II, "about 0.2 N")
  // Per-quadrant load where the conductance stops being linear: [D] Fig. 3
  // is linear up to about 4 N on the element, 1 N per quadrant.
  double knee_force = 0.85;         // N per quadrant (4 N on a centred element, less the spread past its edge)
  double gain = 400.0;              // µS per N of quadrant load, nominal (estimate; [D] gives no units)
  // Production tolerance of FSRs, "15 % - 25 %" ([D] §II): each element's gain
  // is drawn uniformly within ± this fraction from its seed.
  double part_tolerance = 0.20;
  double quadrant_mismatch = 0.02;  // std of the per-quadrant gain within one element (estimate)
  double noise_std = 1.0;           // µS per sample (estimate)
  int adc_bits = 10;                // the module's microcontroller ADC (estimate)
  double adc_full_scale = 1000.0;   // µS at the top count (estimate: about 17 N on a centred element)
  // The rubber tip spreads a contact over the sensing plane ([D] §II: it
  // "distributes an applied force across the element"): the pressure under
  // a contact is a Gaussian of this width centred below the load line.
  double spread = 2.5e-3;           // m (estimate, about the tip's thickness)
  double half_width = 5.0e-3;       // m: the 10 x 10 mm element ([D] §II)
  // The fraction of the moment of a tangential force (acting at the contact's
  // height above the sensing plane) that the tip passes on ([D] §II footnote:
  // the W sub-sensor grew faster from a tangential force's torque). 1: rigid.
  double moment_coupling = 1.0;
};

// One contact on an element's tip, in the element frame.
struct TipContact {
  Eigen::Vector3d position;         // m, where the force acts
  Eigen::Vector3d force;            // N, the force on the tip (pressing in: force.z() < 0)
};

// What an element is made of: its own gain factors, drawn once from its seed.
struct ElementCalibration {
  std::array<double, 4> gain{};     // µS per N, per quadrant
};

// Draws one element's part-to-part spread: the same seed gives the same element.
ElementCalibration draw_element(const MicronavParams& p, std::uint64_t element_seed);

// The load each quadrant carries (N), before the FSR's response: the normal
// load less the break force (the tip must be compressed before it touches the
// sensing plane), spread over the element around each contact's centre of
// pressure, integrated over the four triangular sectors. Load spread beyond
// the element's edge goes into the housing.
std::array<double, 4> quadrant_loads(const MicronavParams& p, const std::vector<TipContact>& contacts);

// The FSR's conductance for a quadrant load (µS): linear up to the knee, then
// logarithmic (C1 at the knee), times the quadrant's gain.
double conductance(const MicronavParams& p, double gain, double load);

struct ElementReading {
  std::array<double, 4> conductance{};  // µS after noise and the ADC, per quadrant (N, S, W, E)
  // The calibrated readings S = (n, s, w, e), N: each sub-sensor's conductance
  // through the common line of conductance over the force on the element, so
  // under a centred load each reads the element's force.
  std::array<double, 4> force{};
  // f_m of the [D] appendix: the mean of the four, the element's force.
  double element_force() const { return (force[N] + force[S] + force[W] + force[E]) / 4.0; }
  // [D] §III: P = (n - s, w - e) / |S|; zero when nothing reads.
  Eigen::Vector2d contact_vector() const;
};

// The common force-conductance line of [D] §II (one for all elements): a
// sub-sensor's conductance = slope * (force on the element) + offset,
// inverted for readings.
struct CommonCalibration {
  double slope = 0;                 // µS per N
  double offset = 0;                // µS
};

// The line a nominal element (gain factor 1) follows under a centred load
// below the knee: what a tactile_calibration run measures, without its noise.
CommonCalibration nominal_calibration(const MicronavParams& p);

// One reading of an element: quadrant loads -> conductance -> noise -> ADC
// counts -> calibrated force. `noise` may be null (no noise, for tests).
ElementReading read_element(const MicronavParams& p, const ElementCalibration& element,
                            const CommonCalibration& calibration, const std::vector<TipContact>& contacts,
                            Rng* noise);

// Least squares line y = slope x + offset and its RMS residual.
struct LineFit {
  double slope = 0, offset = 0, residual = 0;
  int n = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace oac::tactile
