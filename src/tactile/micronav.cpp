#include "tactile/micronav.hpp"

#include <algorithm>
#include <cmath>

namespace oac::tactile {

namespace {

// Cells per side of the grid the spread pressure is integrated on: 0.4 mm on
// the 10 mm element, well below the spread's 2.5 mm.
constexpr int kCells = 24;

// Adds a cell's load to the sector it lies in: the four triangles the
// diagonals cut the square into, named by the compass direction they face.
// A cell centred on a diagonal (the grid has them) is split between the two.
void add_to_sector(std::array<double, 4>& loads, double x_north, double y_west, double load) {
  const double ax = std::abs(x_north), ay = std::abs(y_west);
  const Quadrant along_n = x_north >= 0 ? N : S, along_w = y_west >= 0 ? W : E;
  if (std::abs(ax - ay) < 1e-12) {
    loads[along_n] += 0.5 * load;
    loads[along_w] += 0.5 * load;
  } else {
    loads[ax > ay ? along_n : along_w] += load;
  }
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
    for (int i = 0; i < kCells; ++i) {
      const double x = -h + (i + 0.5) * cell;
      for (int j = 0; j < kCells; ++j) {
        const double y = -h + (j + 0.5) * cell;
        add_to_sector(loads, x, y, scale * gx[i] * gy[j]);
      }
    }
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
