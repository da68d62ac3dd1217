#include "tactile/micronav.hpp"

#include <algorithm>
#include <cmath>

namespace oac::tactile {

namespace {

// Cells per side of the grid the spread pressure is integrated on: 0.4 mm on
// the 10 mm element, well below the spread's 2.5 mm.
constexpr int kCells = 24;

// The sectors are the four triangles the diagonals cut the square into,
// named by the compass direction they face. Along a row of the grid (fixed
// x, toward N or S) the cells run E, then the row's N or S band between the
// diagonals, then W; the two cells centred on a diagonal are split between
// their two sectors. The rows are summed in that layout, without testing each
// cell, and each sector still takes its cells in the order cell by cell, so
// the sums are the same to the bit (tests/unit/tactile/test_tactile.cpp).
void add_row(std::array<double, 4>& loads, int i, double row, const std::array<double, kCells>& gy) {
  const int x2 = 2 * i + 1 - kCells;                        // twice the centre's x, in cells: exact
  const int ax = x2 < 0 ? -x2 : x2;
  const int lo = (kCells - 1 - ax) / 2, hi = (kCells - 1 + ax) / 2;  // the cells on the diagonals
  const Quadrant toward = x2 >= 0 ? N : S;
  double east = loads[E], band = loads[toward], west = loads[W];
  for (int j = 0; j < lo; ++j) east += row * gy[j];
  const double at_lo = row * gy[lo];
  band += 0.5 * at_lo;
  east += 0.5 * at_lo;
  for (int j = lo + 1; j < hi; ++j) band += row * gy[j];
  const double at_hi = row * gy[hi];
  band += 0.5 * at_hi;
  west += 0.5 * at_hi;
  for (int j = hi + 1; j < kCells; ++j) west += row * gy[j];
  loads[E] = east, loads[toward] = band, loads[W] = west;
}

}  // namespace

ElementCalibration draw_element(const MicronavParams& p, std::uint64_t element_seed) {
  Rng rng(element_seed, "micronav_part");
  const double part = rng.uniform(1.0 - p.part_tolerance, 1.0 + p.part_tolerance);
  ElementCalibration c;
  for (auto& g : c.gain) g = p.gain * part * std::max(0.1, 1.0 + p.quadrant_mismatch * rng.normal());
  return c;
}

std::array<double, 4> quadrant_loads(const MicronavParams& p, const std::vector<TipContact>& contacts) {
  std::array<double, 4> loads{};
  double normal_total = 0;
  for (const auto& c : contacts) normal_total += std::max(0.0, -c.force.z());
  if (normal_total <= p.break_force) return loads;
  // The break force is taken up by the tip before it reaches the sensing
  // plane, evenly from every contact.
  const double transmitted = (normal_total - p.break_force) / normal_total;

  const double h = p.half_width;
  const double cell = 2.0 * h / kCells;
  const double sigma = std::max(p.spread, 1e-5);
  const double norm = cell * cell / (2.0 * M_PI * sigma * sigma);
  std::array<double, kCells> gx{}, gy{};
  for (const auto& c : contacts) {
    const double fn = -c.force.z();
    if (fn <= 0) continue;  // a pulling contact does not load an FSR
    // The load line's crossing of the sensing plane: the contact's own
    // position, moved by the moment its tangential force has about the plane.
    const double lever = p.moment_coupling * c.position.z() / fn;
    const double cx = c.position.x() + lever * c.force.x();
    const double cy = c.position.y() + lever * c.force.y();
    for (int i = 0; i < kCells; ++i) {
      const double u = -h + (i + 0.5) * cell;
      gx[i] = std::exp(-0.5 * (u - cx) * (u - cx) / (sigma * sigma));
      gy[i] = std::exp(-0.5 * (u - cy) * (u - cy) / (sigma * sigma));
    }
    const double scale = fn * transmitted * norm;
    for (int i = 0; i < kCells; ++i) add_row(loads, i, scale * gx[i], gy);
  }
  return loads;
}

double conductance(const MicronavParams& p, double gain, double load) {
  if (load <= 0) return 0;
  const double k = p.knee_force;
  const double shaped = load <= k ? load : k * (1.0 + std::log(load / k));
  return gain * shaped;
}

Eigen::Vector2d ElementReading::contact_vector() const {
  const double norm = std::sqrt(force[N] * force[N] + force[S] * force[S] + force[W] * force[W] + force[E] * force[E]);
  if (norm <= 0) return Eigen::Vector2d::Zero();
  return Eigen::Vector2d(force[N] - force[S], force[W] - force[E]) / norm;
}

CommonCalibration nominal_calibration(const MicronavParams& p) {
  // Two centred loads below the knee span the line exactly (it is linear there).
  const double f1 = p.break_force + 0.5, f2 = p.break_force + 1.5;
  auto g = [&](double f) {
    const auto loads = quadrant_loads(p, {{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, -f)}});
    return conductance(p, p.gain, loads[N]);
  };
  CommonCalibration c;
  c.slope = (g(f2) - g(f1)) / (f2 - f1);
  c.offset = g(f1) - c.slope * f1;
  return c;
}

ElementReading read_element(const MicronavParams& p, const ElementCalibration& element,
                            const CommonCalibration& calibration, const std::vector<TipContact>& contacts,
                            Rng* noise) {
  const auto loads = quadrant_loads(p, contacts);
  const double levels = std::ldexp(1.0, p.adc_bits) - 1.0;
  const double lsb = p.adc_full_scale / levels;
  ElementReading r;
  for (int q = 0; q < 4; ++q) {
    double g = conductance(p, element.gain[q], loads[q]);
    // Below the break force the FSR is open: no current, so no noise either.
    if (g > 0 && noise) g += p.noise_std * noise->normal();
    const double counts = std::clamp(std::round(g / lsb), 0.0, levels);
    r.conductance[q] = counts * lsb;
    const double f = r.conductance[q] > 0 ? (r.conductance[q] - calibration.offset) / calibration.slope : 0.0;
    r.force[q] = std::max(0.0, f);
  }
  return r;
}

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  LineFit fit;
  fit.n = static_cast<int>(std::min(x.size(), y.size()));
  if (fit.n < 2) return fit;
  double mx = 0, my = 0;
  for (int i = 0; i < fit.n; ++i) mx += x[i], my += y[i];
  mx /= fit.n, my /= fit.n;
  double sxx = 0, sxy = 0;
  for (int i = 0; i < fit.n; ++i) sxx += (x[i] - mx) * (x[i] - mx), sxy += (x[i] - mx) * (y[i] - my);
  fit.slope = sxx > 0 ? sxy / sxx : 0;
  fit.offset = my - fit.slope * mx;
  double ss = 0;
  for (int i = 0; i < fit.n; ++i) {
    const double e = y[i] - (fit.slope * x[i] + fit.offset);
    ss += e * e;
  }
  fit.residual = std::sqrt(ss / fit.n);
  return fit;
}

}  // namespace oac::tactile
