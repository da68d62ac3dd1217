// The MicroNav sensor model ([D] §II) and the tactile elements in MuJoCo.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <map>
#include <string>

#include "sim/contact_filter.hpp"
#include "sim/workcell.hpp"
#include "sim/world.hpp"
#include "tactile/elements.hpp"
#include "tactile/micronav.hpp"
#include "tactile/pad.hpp"

namespace oac::tactile {
namespace {

TipContact press(double force, double x = 0, double y = 0, double tx = 0, double ty = 0, double z = 0.002) {
  return {Eigen::Vector3d(x, y, z), Eigen::Vector3d(tx, ty, -force)};
}

ElementReading read(const MicronavParams& p, const std::vector<TipContact>& c, Rng* noise = nullptr) {
  return read_element(p, {{p.gain, p.gain, p.gain, p.gain}}, nominal_calibration(p), c, noise);
}

TEST(Micronav, NothingReadsBelowTheBreakForce) {
  MicronavParams p;
  Rng noise(1, "test");
  for (double f : {0.0, 0.05, 0.1, 0.15, 0.19}) {
    const auto r = read(p, {press(f)}, &noise);
    for (double g : r.conductance) EXPECT_EQ(g, 0.0) << f;
    EXPECT_EQ(r.element_force(), 0.0) << f;
  }
  EXPECT_GT(read(p, {press(0.3)}, &noise).element_force(), 0.0);
}

TEST(Micronav, LinearBelowFourNewtonAndBendsAbove) {
  MicronavParams p;
  Rng noise(2, "test");
  std::vector<double> f, g;
  for (double x = 0.3; x <= 4.0; x += 0.1) {
    f.push_back(x);
    g.push_back(read(p, {press(x)}, &noise).conductance[N]);
  }
  const LineFit fit = fit_line(f, g);
  // The stated residual: the noise and one ADC step, nothing systematic.
  const double lsb = p.adc_full_scale / 1023.0;
  EXPECT_LT(fit.residual, 1.5 * std::hypot(p.noise_std, lsb / std::sqrt(12.0)));
  EXPECT_GT(fit.slope, 0.0);
  // The break force is where the line crosses zero.
  EXPECT_NEAR(-fit.offset / fit.slope, p.break_force, 0.03);
  // Above 4 N the conductance falls below the line's extension.
  const double at8 = read(p, {press(8.0)}).conductance[N];
  EXPECT_LT(at8, 0.9 * (fit.slope * 8.0 + fit.offset));
  // Calibrated, a centred load reads its force on every sub-sensor.
  const auto r = read(p, {press(2.0)});
  for (double q : r.force) EXPECT_NEAR(q, 2.0, 0.02);
}

TEST(Micronav, PureNormalForceGivesNoContactVector) {
  MicronavParams p;
  Rng noise(3, "test");
  for (double f : {0.5, 1.0, 2.0, 3.5}) {
    const auto v = read(p, {press(f)}, &noise).contact_vector();
    EXPECT_LT(v.norm(), 0.05) << f;
  }
}

TEST(Micronav, LoadTowardNorthGivesPositiveFirstComponent) {
  MicronavParams p;
  // Off-centre toward N, and a tangential force toward N at the tip's height
  // (what a tilt toward N gives), each turn P_1 positive and leave P_2 alone.
  const auto off = read(p, {press(2.0, 0.002)}).contact_vector();
  EXPECT_GT(off.x(), 0.2);
  EXPECT_NEAR(off.y(), 0.0, 0.02);
  const auto shear = read(p, {press(2.0, 0, 0, 0.5)}).contact_vector();
  EXPECT_GT(shear.x(), 0.05);
  // The footnote of [D] §II: the tangential force acts through the tip's
  // torque, so with a rigid-free tip (no moment passed on) it reads nothing.
  MicronavParams soft = p;
  soft.moment_coupling = 0;
  EXPECT_NEAR(read(soft, {press(2.0, 0, 0, 0.5)}).contact_vector().x(), 0.0, 1e-9);
  // West is P_2 > 0, and the vector grows monotonically with the offset.
  EXPECT_GT(read(p, {press(2.0, 0, 0.002)}).contact_vector().y(), 0.2);
  double last = -1;
  for (double x = 0; x <= 0.005; x += 0.0005) {
    const double v = read(p, {press(2.0, x)}).contact_vector().x();
    EXPECT_GT(v, last);
    last = v;
  }
}

// [D] §II footnote: W "growing clearly faster than the remaining three
// sub-sensors" came from "a tangential force component acting upon the sensor
// tip, which in turn leads to a torque applied to the sensing area".
double we_imbalance(const ElementReading& r) {
  const double w = r.conductance[W], e = r.conductance[E];
  return w + e > 0 ? (w - e) / (w + e) : 0.0;
}

TEST(Micronav, TangentialForceUnbalancesWAndEThroughTheTipsTorque) {
  MicronavParams p;
  // A pure normal force: W and E alike.
  EXPECT_EQ(we_imbalance(read(p, {press(2.0)})), 0.0);
  // Toward W (+y) loads W, toward E loads E, by the same amount, and the
  // imbalance grows with the tangential force.
  double last = 0;
  for (double ft : {0.1, 0.2, 0.4, 0.8, 1.2}) {
    const double toward_w = we_imbalance(read(p, {press(2.0, 0, 0, 0, ft)}));
    const double toward_e = we_imbalance(read(p, {press(2.0, 0, 0, 0, -ft)}));
    EXPECT_GT(toward_w, last) << ft;
    EXPECT_NEAR(toward_e, -toward_w, 0.01) << ft;
    last = toward_w;
  }
  EXPECT_GT(last, 0.1);
  // It acts through the moment about the sensing plane: the higher the tip,
  // the larger ("reducing height ... of the actuation tip" removes it), and a
  // force at the plane itself, or a tip that passes no moment, reads none.
  EXPECT_LT(we_imbalance(read(p, {press(2.0, 0, 0, 0, 0.5, 0.001)})), we_imbalance(read(p, {press(2.0, 0, 0, 0, 0.5, 0.003)})));
  EXPECT_NEAR(we_imbalance(read(p, {press(2.0, 0, 0, 0, 0.5, 0.0)})), 0.0, 1e-12);
  MicronavParams no_moment = p;
  no_moment.moment_coupling = 0;
  EXPECT_NEAR(we_imbalance(read(no_moment, {press(2.0, 0, 0, 0, 0.5)})), 0.0, 1e-12);
  // Only the W-E pair parts; N and S stay equal.
  const auto r = read(p, {press(2.0, 0, 0, 0, 0.5)});
  EXPECT_NEAR(r.conductance[N], r.conductance[S], 1e-9);
}

TEST(Micronav, TangentialPushProportionalToTheForceSteepensTheWLine) {
  // Fig. 3 with the footnote's tangential component: a push toward W that
  // rises with the press (a fixed share k of the normal force) makes W's
  // line of conductance over force steeper than the other three, the more so
  // the larger k; with k = 0 all four lines are alike.
  MicronavParams p;
  auto slope_ratio = [&](double k) {
    std::array<std::vector<double>, 4> g;
    std::vector<double> f;
    for (double x = 0.4; x <= 3.0; x += 0.1) {
      f.push_back(x);
      const auto r = read(p, {press(x, 0, 0, 0, k * x)});
      for (int q = 0; q < 4; ++q) g[q].push_back(r.conductance[q]);
    }
    const double others = (fit_line(f, g[N]).slope + fit_line(f, g[S]).slope + fit_line(f, g[E]).slope) / 3;
    return fit_line(f, g[W]).slope / others;
  };
  EXPECT_NEAR(slope_ratio(0.0), 1.0, 0.005);  // one ADC count at most
  double last = 1.0;
  for (double k : {0.1, 0.3, 0.6}) {
    const double ratio = slope_ratio(k);
    EXPECT_GT(ratio, last + 0.02) << k;
    last = ratio;
  }
}

// quadrant_loads, written cell by cell as it was first: the sector of each
// cell from its centre's coordinates. The table-driven version must give the
// same sums to the bit (the readings, and so every tactile metric, rest on
// them).
std::array<double, 4> reference_quadrant_loads(const MicronavParams& p, const std::vector<TipContact>& contacts) {
  constexpr int kCells = 24;
  std::array<double, 4> loads{};
  double normal_total = 0;
  for (const auto& c : contacts) normal_total += std::max(0.0, -c.force.z());
  if (normal_total <= p.break_force) return loads;
  const double transmitted = (normal_total - p.break_force) / normal_total;
  const double h = p.half_width, cell = 2.0 * h / kCells, sigma = std::max(p.spread, 1e-5);
  const double norm = cell * cell / (2.0 * M_PI * sigma * sigma);
  for (const auto& c : contacts) {
    const double fn = -c.force.z();
    if (fn <= 0) continue;
    const double lever = p.moment_coupling * c.position.z() / fn;
    const double cx = c.position.x() + lever * c.force.x(), cy = c.position.y() + lever * c.force.y();
    std::array<double, kCells> gx{}, gy{};
    for (int i = 0; i < kCells; ++i) {
      const double u = -h + (i + 0.5) * cell;
      gx[i] = std::exp(-0.5 * (u - cx) * (u - cx) / (sigma * sigma));
      gy[i] = std::exp(-0.5 * (u - cy) * (u - cy) / (sigma * sigma));
    }
    const double scale = fn * transmitted * norm;
    for (int i = 0; i < kCells; ++i) {
      const double x = -h + (i + 0.5) * cell;
      for (int j = 0; j < kCells; ++j) {
        const double y = -h + (j + 0.5) * cell, load = scale * gx[i] * gy[j];
        const double ax = std::abs(x), ay = std::abs(y);
        const Quadrant along_n = x >= 0 ? N : S, along_w = y >= 0 ? W : E;
        if (std::abs(ax - ay) < 1e-12) {
          loads[along_n] += 0.5 * load;
          loads[along_w] += 0.5 * load;
        } else {
          loads[ax > ay ? along_n : along_w] += load;
        }
      }
    }
  }
  return loads;
}

TEST(Micronav, QuadrantLoadsAreTheCellByCellSumsToTheBit) {
  Rng rng(5, "test");
  for (int k = 0; k < 300; ++k) {
    MicronavParams p;
    p.spread = rng.uniform(0.5e-3, 5e-3);
    p.half_width = rng.uniform(3e-3, 8e-3);
    std::vector<TipContact> contacts;
    const int n = 1 + static_cast<int>(rng.below(3));
    for (int c = 0; c < n; ++c)
      contacts.push_back(press(rng.uniform(0.0, 6.0), rng.uniform(-0.006, 0.006), rng.uniform(-0.006, 0.006),
                               rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(0.0, 0.003)));
    const auto fast = quadrant_loads(p, contacts), slow = reference_quadrant_loads(p, contacts);
    for (int q = 0; q < 4; ++q) EXPECT_EQ(fast[q], slow[q]) << k << " " << q;
  }
}

TEST(Micronav, PartToPartSpreadIsSeededAndWithinTolerance) {
  MicronavParams p;
  double lo = 1e9, hi = 0;
  for (std::uint64_t s = 0; s < 200; ++s) {
    const auto a = draw_element(p, s), b = draw_element(p, s);
    EXPECT_EQ(a.gain, b.gain);
    for (double g : a.gain) {
      lo = std::min(lo, g / p.gain);
      hi = std::max(hi, g / p.gain);
    }
  }
  EXPECT_LT(lo, 0.85);
  EXPECT_GT(hi, 1.15);
  EXPECT_GT(lo, 0.70);
  EXPECT_LT(hi, 1.30);
  EXPECT_NE(draw_element(p, 1).gain, draw_element(p, 2).gain);
}

// One element on the probe pressed down onto the hard floor through the mount.
struct ProbeWorld {
  sim::Workcell cell;
  mjData* d;
  int mocap;
  ProbeWorld() : cell(make()), d(mj_makeData(cell.model.get())) {
    mj_forward(cell.model.get(), d);
    mocap = cell.model->body_mocapid[mj_name2id(cell.model.get(), mjOBJ_BODY, "mount_target")];
  }
  ~ProbeWorld() { mj_deleteData(d); }
  static sim::Workcell make() {
    sim::WorkcellSpec spec;
    spec.robot = "tactile_probe";
    spec.scene.floor = "hard";
    spec.scene.storage_box = false;
    return sim::make_workcell(spec, 1);
  }
};

TEST(TactileElements, ProbeReadsTheFloorsPushAndNothingInTheAir) {
  ProbeWorld w;
  const mjModel* m = w.cell.model.get();
  TactileSensors sensors(m, MicronavParams{}, 7);
  ASSERT_EQ(sensors.elements().size(), 1u);
  EXPECT_EQ(sensors.elements()[0].array, "probe");
  // In the air.
  for (int i = 0; i < 200; ++i) mj_step(m, w.d);
  EXPECT_EQ(sensors.read(w.d, nullptr)[0].element_force(), 0.0);
  // Bring the apex 2 mm above the floor, then lower the mount until it is
  // 0.3 mm into the floor.
  const int site = sensors.elements()[0].site;
  const double apex_above_site = 0.0020;
  const double floor_z = sim::CellLayout::floor_z;
  w.d->mocap_pos[3 * w.mocap + 2] -= w.d->site_xpos[3 * site + 2] - apex_above_site - floor_z - 0.002;
  for (int i = 0; i < 500; ++i) mj_step(m, w.d);
  EXPECT_EQ(sensors.read(w.d, nullptr)[0].element_force(), 0.0);
  // Lower the mount until the floor pushes with 2 N (the scale of [D] §II),
  // then hold.
  auto normal_force = [&] {
    double f = 0;
    const auto per_element = sensors.contacts(w.d);
    for (const auto& c : per_element[0]) f -= c.force.z();
    return f;
  };
  double depth_at_2n = 0;
  for (int i = 0; i < 20000 && normal_force() < 2.0; ++i) {
    w.d->mocap_pos[3 * w.mocap + 2] -= 0.000002;
    mj_step(m, w.d);
    depth_at_2n = floor_z - (w.d->site_xpos[3 * site + 2] - apex_above_site);
  }
  for (int i = 0; i < 300; ++i) mj_step(m, w.d);
  // The contact is stiff (docs/tactile.md): 2 N within a millimetre.
  EXPECT_LT(depth_at_2n, 0.001);
  const auto contacts = sensors.contacts(w.d)[0];
  ASSERT_FALSE(contacts.empty());
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  for (const auto& c : contacts) total += c.force;
  // The floor pushes the tip in, along the element's -z, near its centre.
  EXPECT_LT(total.z(), -0.3);
  EXPECT_LT(std::hypot(total.x(), total.y()), 0.1 * -total.z());
  const auto r = sensors.read(w.d, nullptr)[0];
  EXPECT_NEAR(r.element_force(), -total.z(), 0.25 * -total.z());
  EXPECT_LT(r.contact_vector().norm(), 0.1);
}


// The tip's contact with the floor is the tip's stiff contact, not a mix with
// the floor's softer one (docs/tactile.md, "The contact"): MuJoCo 4 averages
// the solref and solimp of two geoms of equal priority.
TEST(TactileElements, TheTipsContactTakesTheTipsSolverParameters) {
  ProbeWorld w;
  const mjModel* m = w.cell.model.get();
  TactileSensors sensors(m, MicronavParams{}, 7);
  const int tip = sensors.elements()[0].tip_geom;
  const double apex_above_floor = tip_lowest_z(m, w.d, sensors.elements()[0]) - sim::CellLayout::floor_z;
  w.d->mocap_pos[3 * w.mocap + 2] -= apex_above_floor + 0.0002;
  for (int i = 0; i < 300; ++i) mj_step(m, w.d);
  int touching = 0;
  for (int c = 0; c < w.d->ncon; ++c) {
    const mjContact& k = w.d->contact[c];
    if (k.geom[0] != tip && k.geom[1] != tip) continue;
    ++touching;
    for (int i = 0; i < mjNREF; ++i) EXPECT_EQ(k.solref[i], m->geom_solref[mjNREF * tip + i]) << i;
    for (int i = 0; i < mjNIMP; ++i) EXPECT_EQ(k.solimp[i], m->geom_solimp[mjNIMP * tip + i]) << i;
  }
  EXPECT_GT(touching, 0);
}

// An element frame kept as a numeric is placed as MuJoCo places a site: the
// probe's site, given to an element as body, pos and quat instead, lands on
// the same bits.
TEST(TactileElements, NumericFramePlacedAsMuJoCoPlacesTheSite) {
  ProbeWorld w;
  const mjModel* m = w.cell.model.get();
  TactileSensors sensors(m, MicronavParams{}, 7);
  Element e = sensors.elements()[0];
  const int site = e.site;
  ASSERT_GE(site, 0);
  e.site = -1;
  e.body = m->site_bodyid[site];
  std::copy(m->site_pos + 3 * site, m->site_pos + 3 * site + 3, e.pos.begin());
  std::copy(m->site_quat + 4 * site, m->site_quat + 4 * site + 4, e.quat.begin());
  w.d->mocap_pos[3 * w.mocap + 0] += 0.01;
  for (int i = 0; i < 50; ++i) mj_step(m, w.d);
  mj_forward(m, w.d);
  mjtNum origin[3], rotation[9];
  element_frame(w.d, e, origin, rotation);
  EXPECT_EQ(std::memcmp(origin, w.d->site_xpos + 3 * site, sizeof origin), 0);
  EXPECT_EQ(std::memcmp(rotation, w.d->site_xmat + 9 * site, sizeof rotation), 0);
}
}  // namespace
}  // namespace oac::tactile

namespace oac::tactile {
namespace {

// The PG70 with the five-sided fingers on the mount, closed with a constant
// drive force on a box standing between the fingers (free, so that it takes
// the same force from both: on a fixed box the split is indeterminate).
// ---- The module pad (pad.hpp) ----

const std::vector<Eigen::Vector2d> kModule = {{-0.005, -0.005}, {0.005, -0.005}, {-0.005, 0.005}, {0.005, 0.005}};

// The four corners of the 20 x 20 mm pad, as MuJoCo's box-box test reports
// a flat press, each with its own normal force.
std::vector<TipContact> corner_press(double f00, double f10, double f01, double f11, double tx = 0, double ty = 0) {
  const double h = 0.010;
  return {press(f00, -h, -h, tx / 4, ty / 4), press(f10, h, -h, tx / 4, ty / 4), press(f01, -h, h, tx / 4, ty / 4),
          press(f11, h, h, tx / 4, ty / 4)};
}

// The shares must be statically equivalent to the contacts: the same normal
// and tangential resultant, the same moment about the pad's plane.
void expect_equivalent(const std::vector<TipContact>& pad, const std::vector<std::vector<TipContact>>& shares) {
  double fn = 0, fn_shared = 0;
  Eigen::Vector2d moment = Eigen::Vector2d::Zero(), moment_shared = Eigen::Vector2d::Zero();
  Eigen::Vector2d t = Eigen::Vector2d::Zero(), t_shared = Eigen::Vector2d::Zero();
  for (const auto& c : pad) fn += -c.force.z(), moment += -c.force.z() * c.position.head<2>(), t += c.force.head<2>();
  ASSERT_EQ(shares.size(), kModule.size());
  for (std::size_t k = 0; k < shares.size(); ++k)
    for (const auto& c : shares[k]) {
      EXPECT_GE(-c.force.z(), 0.0);
      fn_shared += -c.force.z();
      moment_shared += -c.force.z() * (c.position.head<2>() + kModule[k]);
      t_shared += c.force.head<2>();
      // Each share acts on its own element's square.
      EXPECT_LE(std::abs(c.position.x()), 0.005 + 1e-12);
      EXPECT_LE(std::abs(c.position.y()), 0.005 + 1e-12);
    }
  EXPECT_NEAR(fn_shared, fn, 1e-9 * fn);
  EXPECT_NEAR((moment_shared - moment).norm(), 0.0, 1e-9 * fn);
  EXPECT_NEAR((t_shared - t).norm(), 0.0, 1e-9 * fn);
}

TEST(TactilePad, AreaMomentsOfARectangle) {
  const Polygon r = convex_hull({{0.0, 0.0}, {2.0, 0.0}, {2.0, 1.0}, {0.0, 1.0}, {1.0, 0.5}, {2.0, 0.5}});
  ASSERT_EQ(r.size(), 4u);  // the inner and the collinear point dropped
  const AreaMoments m = area_moments(r);
  EXPECT_NEAR(m.a, 2.0, 1e-12);
  EXPECT_NEAR(m.u, 2.0, 1e-12);         // ∫x = A x̄ = 2 * 1
  EXPECT_NEAR(m.v, 1.0, 1e-12);         // 2 * 0.5
  EXPECT_NEAR(m.uu, 8.0 / 3.0, 1e-12);  // ∫x² over [0,2]x[0,1]
  EXPECT_NEAR(m.vv, 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(m.uv, 1.0, 1e-12);
  const AreaMoments half = area_moments(clip_half_plane(r, {1.0, 0.0}, 1.5));
  EXPECT_NEAR(half.a, 0.5, 1e-12);
}

TEST(TactilePad, FlatPressOnTheCornersLoadsEveryElementAtItsCentre) {
  // Corner contacts said which element "felt" the load when each was a point
  // load (the pads of 2026-12-13): here a flat press is a uniform pressure,
  // so every element carries a quarter at its own centre and reads no tilt.
  const auto pad = corner_press(2.0, 2.0, 2.0, 2.0);
  const auto shares = share_pad_load(pad, kModule);
  expect_equivalent(pad, shares);
  MicronavParams p;
  for (std::size_t k = 0; k < shares.size(); ++k) {
    ASSERT_EQ(shares[k].size(), 1u);
    EXPECT_NEAR(-shares[k][0].force.z(), 2.0, 1e-9);
    EXPECT_NEAR(shares[k][0].position.head<2>().norm(), 0.0, 1e-9);
    EXPECT_NEAR(read(p, shares[k]).contact_vector().norm(), 0.0, 1e-9) << k;
  }
}

TEST(TactilePad, PressTiltedTowardNorthShiftsEveryElementNorth) {
  // More force on the +x (N) corners: a pressure rising toward N.
  const auto pad = corner_press(1.0, 3.0, 1.0, 3.0);
  const auto shares = share_pad_load(pad, kModule);
  expect_equivalent(pad, shares);
  MicronavParams p;
  const double south = -shares[0][0].force.z(), north = -shares[1][0].force.z();
  EXPECT_GT(north, south);
  for (const auto& s : shares) {
    ASSERT_EQ(s.size(), 1u);
    EXPECT_GT(s[0].position.x(), 0.0);                 // the centre of pressure moved toward N
    EXPECT_NEAR(s[0].position.y(), 0.0, 1e-12);        // and not sideways
    EXPECT_GT(read(p, s).contact_vector().x(), 0.0);   // P_1 > 0, as a tilt toward N gives
  }
}

TEST(TactilePad, PressAtOneEdgeLeavesTheFarElementsWithoutLoad) {
  // The centre of pressure 2 mm from the +x edge: a pad does not pull, so the
  // pressure ends before the -x elements.
  const auto pad = corner_press(0.05, 3.0, 0.05, 3.0);
  const auto shares = share_pad_load(pad, kModule);
  expect_equivalent(pad, shares);
  EXPECT_TRUE(shares[0].empty());
  EXPECT_TRUE(shares[2].empty());
  EXPECT_EQ(shares[1].size(), 1u);
  EXPECT_EQ(shares[3].size(), 1u);
  const PadPressure field = statically_equivalent_pressure(
      {{-0.01, -0.01}, {0.01, -0.01}, {-0.01, 0.01}, {0.01, 0.01}}, 6.1, {(6.0 * 0.01 - 0.1 * 0.01) / 6.1, 0.0});
  ASSERT_TRUE(field.ok);
  for (const auto& x : field.patch) EXPECT_GE(field.pressure.at(x), -1e-6) << x.transpose();
}

TEST(TactilePad, EdgeContactIsALineLoadAlongIt) {
  // An object's edge across the pad along y at x = 4 mm: two contacts where
  // the edge leaves the pad, the nearer (y < 0) carrying more.
  const std::vector<TipContact> pad = {press(3.0, 0.004, -0.01, 0.2, 0.0), press(1.0, 0.004, 0.01, 0.0, 0.0)};
  const auto shares = share_pad_load(pad, kModule);
  expect_equivalent(pad, shares);
  EXPECT_TRUE(shares[0].empty());  // the -x elements do not touch the edge
  EXPECT_TRUE(shares[2].empty());
  EXPECT_GT(-shares[1][0].force.z(), -shares[3][0].force.z());
  EXPECT_NEAR(shares[1][0].position.x(), -0.001, 1e-12);  // the edge at x = 4 mm is 1 mm inside the element's centre
  // An edge along a centre line (a flat pad on a cylinder, or on the ridge
  // between two of the mug's wall pieces) loads the squares on both sides,
  // half each.
  const std::vector<TipContact> ridge = {press(2.0, -0.008, 0.0), press(2.0, 0.008, 0.0)};
  const auto on_ridge = share_pad_load(ridge, kModule);
  expect_equivalent(ridge, on_ridge);
  for (const auto& share : on_ridge) {
    ASSERT_EQ(share.size(), 1u);
    EXPECT_NEAR(-share[0].force.z(), 1.0, 1e-12);
  }
  // A single contact stays where MuJoCo puts it.
  const auto one = share_pad_load({press(2.0, 0.007, -0.002)}, kModule);
  ASSERT_EQ(one[1].size(), 1u);
  EXPECT_NEAR(one[1][0].position.x(), 0.002, 1e-12);
  EXPECT_NEAR(one[1][0].position.y(), 0.003, 1e-12);
  EXPECT_TRUE(one[0].empty() && one[2].empty() && one[3].empty());
}

// A module on a face of the finger's shell: the face reaches past the
// module, and what the pressure puts beyond the module's edge is the
// housing's, not its elements'.
TEST(TactilePad, AFaceWiderThanTheModuleLeavesTheRestToTheHousing) {
  // A flat press over 40 x 20 mm, centred: the 20 x 20 mm module takes half.
  const double h = 0.010;
  const std::vector<TipContact> wide = {press(1.0, -2 * h, -h), press(1.0, 2 * h, -h), press(1.0, -2 * h, h),
                                        press(1.0, 2 * h, h)};
  const auto bounded = share_pad_load(wide, kModule, h);
  for (const auto& share : bounded) {
    ASSERT_EQ(share.size(), 1u);
    EXPECT_NEAR(-share[0].force.z(), 0.5, 1e-9);
    EXPECT_NEAR(share[0].position.x(), 0.0, 1e-9);  // at the element's centre: uniform pressure
    EXPECT_NEAR(share[0].position.y(), 0.0, 1e-9);
  }
  // Unbounded (a pad of its own), the four elements take all of it.
  const auto whole = share_pad_load(wide, kModule);
  expect_equivalent(wide, whole);
  // A line along x from -30 to +10 mm at y = 3 mm, uniform: the module
  // holds 20 of its 40 mm.
  const std::vector<TipContact> line = {press(1.0, -3 * h, 0.003), press(1.0, h, 0.003)};
  const auto on_line = share_pad_load(line, kModule, h);
  double carried = 0;
  for (const auto& share : on_line)
    for (const auto& c : share) carried -= c.force.z();
  EXPECT_NEAR(carried, 1.0, 1e-9);
  EXPECT_TRUE(on_line[0].empty() && on_line[1].empty());  // y = 3 mm: the +v elements
  EXPECT_NEAR(-on_line[2][0].force.z(), 0.5, 1e-9);
  EXPECT_NEAR(-on_line[3][0].force.z(), 0.5, 1e-9);
  // A point beyond the module loads nothing.
  const auto beyond = share_pad_load({press(2.0, 0.015, 0.002)}, kModule, h);
  for (const auto& share : beyond) EXPECT_TRUE(share.empty());
}

TEST(TactilePad, AreaMomentsOfATurnedTriangle) {
  // A triangle off the axes, against the moments integrated on a fine grid.
  const Polygon t = convex_hull({{0.001, -0.002}, {0.009, 0.001}, {-0.003, 0.007}});
  const AreaMoments m = area_moments(t);
  AreaMoments grid;
  const int n = 2000;
  const double lo = -0.004, hi = 0.010, h = (hi - lo) / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d x(lo + (i + 0.5) * h, lo + (j + 0.5) * h);
      bool inside = true;
      for (std::size_t k = 0; k < t.size(); ++k) {
        const Eigen::Vector2d e = t[(k + 1) % t.size()] - t[k], r = x - t[k];
        inside &= e.x() * r.y() - e.y() * r.x() >= 0;
      }
      if (!inside) continue;
      const double da = h * h;
      grid.a += da, grid.u += da * x.x(), grid.v += da * x.y();
      grid.uu += da * x.x() * x.x(), grid.uv += da * x.x() * x.y(), grid.vv += da * x.y() * x.y();
    }
  EXPECT_NEAR(m.a, grid.a, 1e-3 * grid.a);
  EXPECT_NEAR(m.u, grid.u, 1e-3 * std::abs(grid.u));
  EXPECT_NEAR(m.v, grid.v, 1e-3 * std::abs(grid.v));
  EXPECT_NEAR(m.uu, grid.uu, 1e-3 * grid.uu);
  EXPECT_NEAR(m.uv, grid.uv, 1e-3 * std::abs(grid.uv));
  EXPECT_NEAR(m.vv, grid.vv, 1e-3 * grid.vv);
}

TEST(TactilePad, EverySharingIsStaticallyEquivalent) {
  // Random presses: 1-8 points anywhere on the pad, forces over six orders
  // of magnitude (a corner that barely touches), on lines, near the edges and
  // corners, and on the centre lines.
  Rng rng(7, "pad_sweep");
  int patches = 0, lines = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<TipContact> pad;
    const int kind = trial % 4;
    const int count = 1 + static_cast<int>(rng.uniform(0.0, 8.0));
    const Eigen::Vector2d a(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01));
    const Eigen::Vector2d b(rng.uniform(-0.01, 0.01), kind == 3 ? 0.0 : rng.uniform(-0.01, 0.01));
    for (int i = 0; i < count; ++i) {
      Eigen::Vector2d x = Eigen::Vector2d::Zero();
      if (kind == 0) x = {rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01)};
      if (kind == 1) x = {rng.uniform(0, 1) < 0.5 ? -0.01 : 0.01, rng.uniform(0, 1) < 0.5 ? -0.01 : 0.01};
      if (kind >= 2) x = a + rng.uniform(0.0, 1.0) * (b - a);  // on a line (kind 3: ending on y = 0)
      const double f = std::pow(10.0, rng.uniform(-6.0, 1.0));
      pad.push_back(press(f, x.x(), x.y(), rng.uniform(-0.3, 0.3) * f, rng.uniform(-0.3, 0.3) * f));
    }
    const auto shares = share_pad_load(pad, kModule);
    SCOPED_TRACE(trial);
    expect_equivalent(pad, shares);
    std::vector<Eigen::Vector2d> points;
    for (const auto& c : pad) points.emplace_back(c.position.head<2>());
    (convex_hull(points).size() >= 3 ? patches : lines)++;
    if (HasFailure()) {
      for (const auto& c : pad)
        std::printf("  press(%.17g, %.17g, %.17g)\n", -c.force.z(), c.position.x(), c.position.y());
      break;
    }
  }
  EXPECT_GT(patches, 500);
  EXPECT_GT(lines, 500);
}

TEST(TactilePad, TangentialLoadIsSharedWithTheNormal) {
  const auto pad = corner_press(1.0, 3.0, 1.0, 3.0, 0.8, -0.4);
  const auto shares = share_pad_load(pad, kModule);
  expect_equivalent(pad, shares);
  for (const auto& s : shares) {
    ASSERT_EQ(s.size(), 1u);
    EXPECT_NEAR(s[0].force.x() / -s[0].force.z(), 0.8 / 8.0, 1e-12);
    EXPECT_NEAR(s[0].force.y() / -s[0].force.z(), -0.4 / 8.0, 1e-12);
    EXPECT_NEAR(s[0].position.z(), 0.002, 1e-12);  // at the pad's contact height, for the tip's torque
  }
}

struct SqueezedBox {
  sim::Workcell cell;
  sim::DataPtr data;
  explicit SqueezedBox(double drive_force) : cell(make()), data(sim::make_data(cell.model.get())) {
    const mjModel* m = cell.model.get();
    mjData* d = data.get();
    const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "mount_target")];
    const int q = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "mount_free")];
    const double z = sim::CellLayout::floor_z + 0.05 + 0.135;
    d->mocap_pos[3 * mocap] = d->qpos[q] = 0.45;
    d->mocap_pos[3 * mocap + 1] = d->qpos[q + 1] = 0;
    d->mocap_pos[3 * mocap + 2] = d->qpos[q + 2] = z;
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_pos")]] = 0.034;
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_neg")]] = 0.034;
    mj_forward(m, d);
    d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "pg70_drive")] = -drive_force;
    sim::step(m, d, 1500);
  }
  static sim::Workcell make() {
    sim::WorkcellSpec spec;
    spec.robot = "cartesian_pg70_tactile";
    spec.scene.floor = "hard";
    spec.scene.storage_box = false;
    auto box = sim::make_instance(*sim::find_object_type("box"), "target");
    box.size = {{"length", 0.04}, {"width", 0.05}, {"height", 0.08}};
    box.pose.pos = {0.45, 0, sim::CellLayout::floor_z};
    spec.scene.objects.push_back(box);
    return sim::make_workcell(spec, 1);
  }
};

TEST(TactileElements, FiveSidedFingersCarryFiveArraysOfFourAndReadTheGrip) {
  SqueezedBox g(8.0);
  const mjModel* m = g.cell.model.get();
  TactileSensors sensors(m, MicronavParams{}, 3);
  ASSERT_EQ(sensors.elements().size(), 40u);
  for (const char* array : {"fpos_inner", "fpos_outer", "fpos_flank_yp", "fpos_flank_yn", "fpos_tip", "fneg_inner",
                            "fneg_outer", "fneg_flank_yp", "fneg_flank_yn", "fneg_tip"})
    EXPECT_EQ(sensors.array(array).size(), 4u) << array;
  // The packages are not drawn, but their mass stays in the finger, as it
  // was compiled with a tip of its own (0.5 g) and a package (0.3 g) per
  // element on the core (50 g): micronav::kFingerInertia in sim/model_tactile.hpp.
  for (const char* finger : {"pg70_finger_pos", "pg70_finger_neg"})
    EXPECT_NEAR(m->body_mass[mj_name2id(m, mjOBJ_BODY, finger)], 0.050 + 20 * 0.0005 + 20 * 0.0003, 1e-12) << finger;
  const auto r = sensors.read(g.data.get(), nullptr);
  // Only the inner arrays touch the box.
  for (std::size_t k = 0; k < r.size(); ++k)
    if (sensors.elements()[k].array.find("inner") == std::string::npos) {
      EXPECT_EQ(r[k].element_force(), 0.0) << sensors.elements()[k].name;
    }
  // Each finger presses with half the drive force (the coupling shares it);
  // the arrays read that within the part-to-part spread.
  for (const char* array : {"fpos_inner", "fneg_inner"}) {
    double actual = 0;
    const auto contacts = sensors.contacts(g.data.get());
    for (int k : sensors.array(array))
      for (const auto& c : contacts[k]) actual -= c.force.z();
    EXPECT_NEAR(actual, 4.0, 0.6) << array;
    EXPECT_NEAR(array_force(r, sensors.array(array)), actual, 0.3 * actual) << array;
  }
}


TEST(TactileElements, ShellModulesOverTheOuterFlankAndTipFacesKnowWhereTheirElementsAre) {
  SqueezedBox g(8.0);
  const mjModel* m = g.cell.model.get();
  const mjData* d = g.data.get();
  TactileSensors sensors(m, MicronavParams{}, 3);
  // The inner faces keep a tip per element; the other eight modules are faces
  // of the two shells, four on each.
  ASSERT_EQ(sensors.pads().size(), 8u);
  for (const auto& pad : sensors.pads()) {
    EXPECT_FALSE(pad.geom_is_pad);
    EXPECT_NEAR(pad.half_size, 0.010, 2e-7);
    // The shell's face stands where the pads' tops did: the rubber's 2.0 mm
    // (slab and dome, micronav::kTipTop in sim/model_tactile.hpp) above the sensing plane.
    EXPECT_NEAR(pad.face_height, 0.0020136, 2e-6) << pad.frame.name;
    EXPECT_STREQ(mj_id2name(m, mjOBJ_GEOM, pad.geom), pad.frame.name.rfind("tac_fpos", 0) == 0 ? "pg70_finger_pos" : "pg70_finger_neg");
  }
  for (const auto& e : sensors.elements())
    EXPECT_EQ(e.shares_pad, e.array.find("inner") == std::string::npos) << e.name;
  for (const auto& pad : sensors.pads()) {
    ASSERT_EQ(pad.elements.size(), 4u);
    mjtNum origin[3], rotation[9];
    element_frame(d, pad.frame, origin, rotation);
    // Each element's centre in the pad's frame, back in the world, is the
    // element's own frame origin; and the pad's axes are the element's.
    for (std::size_t j = 0; j < pad.elements.size(); ++j) {
      const Element& e = sensors.elements()[pad.elements[j]];
      mjtNum eo[3], er[9];
      element_frame(d, e, eo, er);
      for (int i = 0; i < 3; ++i) {
        const double world = origin[i] + rotation[3 * i] * pad.centres[j].x() + rotation[3 * i + 1] * pad.centres[j].y();
        EXPECT_NEAR(world, eo[i], 1e-12) << e.name;
      }
      for (int i = 0; i < 9; ++i) EXPECT_NEAR(rotation[i], er[i], 1e-12) << e.name;
      // 5 mm from the centre lines, to the generator's 6 printed digits.
      EXPECT_NEAR(std::abs(pad.centres[j].x()), 0.005, 1e-7) << e.name;
      EXPECT_NEAR(std::abs(pad.centres[j].y()), 0.005, 1e-7) << e.name;
    }
  }
}

// The shell carries the outer, flank and tip modules on its faces: a
// contact there loads the module of the face its normal leaves, and nothing
// where the face has no module (the inner face behind the caps, the base).
TEST(TactileElements, AContactOnTheShellLoadsTheModuleOfItsFace) {
  SqueezedBox g(8.0);
  const mjModel* m = g.cell.model.get();
  sim::DataPtr copy = sim::make_data(m);
  mj_copyData(copy.get(), m, g.data.get());
  mjData* d = copy.get();
  TactileSensors sensors(m, MicronavParams{}, 3);
  for (const std::string finger : {"fpos", "fneg"}) {
    const int shell = mj_name2id(m, mjOBJ_GEOM, finger == "fpos" ? "pg70_finger_pos" : "pg70_finger_neg");
    const int tip = mj_name2id(m, mjOBJ_GEOM, ("tac_" + finger + "_inner_0_tip").c_str());
    int contact = -1;
    for (int c = 0; c < d->ncon && contact < 0; ++c)
      if (d->contact[c].geom[0] == tip || d->contact[c].geom[1] == tip) contact = c;
    ASSERT_GE(contact, 0) << finger;
    const mjContact original = d->contact[contact];
    const int object = original.geom[0] == tip ? original.geom[1] : original.geom[0];
    mjtNum f[6];
    mj_contactForce(m, d, contact, f);
    const double load = f[0];
    ASSERT_GT(load, 0.5);
    // Moves that contact onto the shell at `local` (the shell's frame), with
    // the normal `normal` (the shell's frame, out of the shell), the shell as
    // geom1 or as geom2 (MuJoCo's normal points from geom1 to geom2), and
    // returns each array's load.
    auto arrays_loaded = [&](const Eigen::Vector3d& local, const Eigen::Vector3d& normal, bool shell_first) {
      mjContact& k = d->contact[contact];
      k = original;
      k.geom[0] = shell_first ? shell : object, k.geom[1] = shell_first ? object : shell;
      const mjtNum* r = d->geom_xmat + 9 * shell;
      Eigen::Vector3d n, pos;
      for (int i = 0; i < 3; ++i) {
        n[i] = r[3 * i] * normal[0] + r[3 * i + 1] * normal[1] + r[3 * i + 2] * normal[2];
        pos[i] = d->geom_xpos[3 * shell + i] + r[3 * i] * local[0] + r[3 * i + 1] * local[1] + r[3 * i + 2] * local[2];
      }
      n = (shell_first ? 1.0 : -1.0) * n.normalized();
      const Eigen::Vector3d t1 = n.cross(std::abs(n.z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX()).normalized();
      const Eigen::Vector3d t2 = n.cross(t1);
      for (int i = 0; i < 3; ++i) k.pos[i] = pos[i], k.frame[i] = n[i], k.frame[3 + i] = t1[i], k.frame[6 + i] = t2[i];
      std::map<std::string, double> by_array;
      const auto contacts = sensors.contacts(d);
      for (std::size_t e = 0; e < contacts.size(); ++e)
        for (const auto& c : contacts[e]) by_array[sensors.elements()[e].array] -= c.force.z();
      return by_array;
    };
    const mjtNum* size = m->geom_size + 3 * shell;
    // The modules' centre height in the shell's frame (the body's z = 42 mm);
    // the outer face is the shell's +x face on fpos and its -x face on fneg.
    const double zc = 0.042 - m->geom_pos[3 * shell + 2];
    const double outward = finger == "fpos" ? 1.0 : -1.0;
    const Eigen::Vector3d x = outward * Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
    struct Case {
      std::string array;  // empty: no module
      Eigen::Vector3d local, normal;
      Eigen::Vector3d axis = Eigen::Vector3d::Zero();  // the module's outward axis (shell frame)
    };
    const std::vector<Case> cases = {
        {finger + "_outer", {outward * size[0], 0.003, zc + 0.003}, x, x},
        {finger + "_flank_yp", {0.002, size[1], zc - 0.004}, y, y},
        {finger + "_flank_yn", {-0.002, -size[1], zc + 0.004}, -y, -y},
        {finger + "_tip", {0.003, 0.004, size[2]}, z, z},
        // A normal leaning toward a flank, less than 45 degrees: the outer
        // module reads the normal part of the push.
        {finger + "_outer", {outward * size[0], 0.006, zc}, x + 0.8 * y, x},
        // The edge between the outer face and a flank, its normal nearer the
        // outer axis: the outer face's, but beyond its module (which is 20 mm
        // of the face's 36.8), so the housing's.
        {"", {outward * size[0], size[1], zc}, x + 0.5 * y},
        {"", {-outward * size[0], 0.0, zc}, -x},                            // the inner face
        // The inner face with a normal leaning more than 45 degrees toward a
        // flank or the tip, 0.2 mm deep (MuJoCo puts a contact midway into
        // the overlap): not in their face planes, so no module.
        {"", {-outward * (size[0] - 0.0002), 0.002, zc + 0.004}, -x + 1.2 * y},
        {"", {-outward * (size[0] - 0.0002), 0.0, zc + 0.006}, -x + 1.2 * z},
        {"", {outward * size[0], 0.0, zc - 0.025}, x},                      // the outer face, below its module
        {"", {0.0, 0.0, -size[2]}, -z},                                     // the base
    };
    const auto before = arrays_loaded(Eigen::Vector3d::Zero(), -z, true);
    for (const auto& c : cases)
      for (bool shell_first : {true, false}) {
        const auto now = arrays_loaded(c.local, c.normal, shell_first);
        // The module takes the contact's whole push along its axis: the
        // normal part and, where the moved frame's tangents lean toward the
        // axis, the friction's (the contact's frame points from geom1 to
        // geom2, and the force on geom2 is along it).
        const mjContact& moved = d->contact[contact];
        const mjtNum* r = d->geom_xmat + 9 * shell;
        double push = 0;
        for (int i = 0; i < 3; ++i) {
          const double axis = r[3 * i] * c.axis[0] + r[3 * i + 1] * c.axis[1] + r[3 * i + 2] * c.axis[2];
          push += (f[0] * moved.frame[i] + f[1] * moved.frame[3 + i] + f[2] * moved.frame[6 + i]) * axis;
        }
        if (!shell_first) push = -push;
        for (const std::string side : {"_outer", "_flank_yp", "_flank_yn", "_tip"}) {
          const std::string array = finger + side;
          const double expected = c.array == array ? push : 0.0;
          // (1e-7: the module frames are printed to 6 digits, the shell's axes are exact)
          EXPECT_NEAR(now.count(array) ? now.at(array) : 0.0, expected, 1e-7)
              << (c.array.empty() ? "no module" : c.array) << " " << array << (shell_first ? " geom1" : " geom2");
        }
        // The contact left the inner tip: its array lost that load, whatever the face.
        EXPECT_NEAR(now.at(finger + "_inner"), before.at(finger + "_inner"), 1e-9);
      }
    d->contact[contact] = original;
  }
}

// The closing on an object between the five-sided fingers, from the same
// start, stepped with MuJoCo's own contact filter and with
// sim::contact_filter: the contacts and the motion must be the same to the
// bit, since the filter only rejects sphere and box pairs that are apart.
// The pads are boxes: against a box, the mug's wall pieces (boxes) and
// handle (capsules), a ball (a sphere), and the floor (a plane).
// `override_margin` > 0 turns on MuJoCo's contact override with that margin
// (the filter's other path); `object_gap` > 0 gives the object's geoms that
// gap (MuJoCo 4: contacts found up to margin + gap, inactive beyond margin).
void expect_filter_changes_nothing(const std::string& object, double override_margin = 0, double object_gap = 0) {
  sim::WorkcellSpec spec;
  spec.robot = "cartesian_pg70_tactile";
  spec.scene.floor = "hard";
  spec.scene.storage_box = false;
  auto inst = sim::make_instance(*sim::find_object_type(object), "target");
  if (object == "box") inst.size = {{"length", 0.04}, {"width", 0.05}, {"height", 0.08}};
  if (object == "mug") inst.size["radius"] = 0.030;
  if (object == "ball") inst.size["radius"] = 0.025;
  inst.pose.pos = {0.45, 0, sim::CellLayout::floor_z};
  spec.scene.objects.push_back(inst);
  const sim::Workcell cell = sim::make_workcell(spec, 1);
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> overridden(nullptr, mj_deleteModel);
  const mjModel* m = cell.model.get();
  if (override_margin > 0 || object_gap > 0) overridden.reset(mj_copyModel(nullptr, m));
  if (object_gap > 0) {
    const int target = mj_name2id(m, mjOBJ_BODY, "obj_target");
    for (int g = m->body_geomadr[target]; g < m->body_geomadr[target] + m->body_geomnum[target]; ++g)
      overridden->geom_gap[g] = object_gap;
    m = overridden.get();
  }
  if (override_margin > 0) {
    overridden->opt.enableflags |= mjENBL_OVERRIDE;
    overridden->opt.o_margin = override_margin;
    overridden->opt.o_solref[0] = 0.004;  // the tips' stiff contact, so that the grip holds
    overridden->opt.o_solimp[0] = 0.99;
    overridden->opt.o_solimp[1] = 0.995;
    m = overridden.get();
  }
  auto start = [&] {
    sim::DataPtr data = sim::make_data(m);
    mjData* d = data.get();
    const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "mount_target")];
    const int q = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "mount_free")];
    const double z = sim::CellLayout::floor_z + 0.05 + 0.135;
    d->mocap_pos[3 * mocap] = d->qpos[q] = 0.45;
    d->mocap_pos[3 * mocap + 2] = d->qpos[q + 2] = z;
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_pos")]] = 0.034;
    d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_neg")]] = 0.034;
    mj_forward(m, d);
    d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "pg70_drive")] = -20.0;
    return data;
  };
  sim::DataPtr own = start(), ours = start();
  const mjfConFilt installed = mjcb_contactfilter;
  const int body = mj_name2id(m, mjOBJ_BODY, "obj_target");
  // Which tactile geoms touch the object: the box between the inner tips, the
  // ball (lower than the inner modules) on the shells' tip faces, the mug
  // (the housing sits on its rim) with its handle (capsules) on one finger.
  TactileSensors sensors(m, MicronavParams{}, 1);
  std::vector<int> tactile_geoms;  // the inner tips and the shells
  for (const auto& e : sensors.elements())
    if (std::find(tactile_geoms.begin(), tactile_geoms.end(), e.tip_geom) == tactile_geoms.end())
      tactile_geoms.push_back(e.tip_geom);
  EXPECT_EQ(tactile_geoms.size(), 10u);  // 8 inner tips and 2 shells
  auto is_tactile = [&](int g) { return std::find(tactile_geoms.begin(), tactile_geoms.end(), g) != tactile_geoms.end(); };
  auto pad_touches = [&](const mjData* d) {
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      if ((is_tactile(k.geom[0]) && m->geom_bodyid[k.geom[1]] == body) || (is_tactile(k.geom[1]) && m->geom_bodyid[k.geom[0]] == body))
        return true;
    }
    return false;
  };
  int gripped_steps = 0;
  for (int step = 0; step < 600; ++step) {
    mjcb_contactfilter = nullptr;
    mj_step(m, own.get());
    mjcb_contactfilter = sim::contact_filter;
    mj_step(m, ours.get());
    ASSERT_EQ(own->ncon, ours->ncon) << object << " step " << step;
    for (int c = 0; c < own->ncon; ++c) {
      const mjContact &a = own->contact[c], &b = ours->contact[c];
      ASSERT_TRUE(a.geom[0] == b.geom[0] && a.geom[1] == b.geom[1] && a.dist == b.dist &&
                  std::memcmp(a.pos, b.pos, sizeof a.pos) == 0 && std::memcmp(a.frame, b.frame, sizeof a.frame) == 0)
          << object << " step " << step << " contact " << c;
    }
    ASSERT_EQ(std::memcmp(own->efc_force, ours->efc_force, sizeof(mjtNum) * own->nefc), 0) << object << " step " << step;
    ASSERT_EQ(std::memcmp(own->qpos, ours->qpos, sizeof(mjtNum) * m->nq), 0) << object << " step " << step;
    ASSERT_EQ(std::memcmp(own->qvel, ours->qvel, sizeof(mjtNum) * m->nv), 0) << object << " step " << step;
    gripped_steps += pad_touches(own.get());
  }
  mjcb_contactfilter = installed;
  EXPECT_GT(gripped_steps, 100) << object;  // the pads did close on it
  // And it does reject what it tests: on MuJoCo 4 a sphere near a box alone
  // (MuJoCo's broad phase, mid-phase and bounding spheres drop the rest
  // before or right after the filter). On the mug the inner caps against the
  // wall pieces whose oriented boxes overlap theirs: most of them are apart.
  // On the box all eight caps touch it, and the ball is a sphere.
  if (object == "mug") {
    int passed = 0, dropped = 0;
    for (int g1 : tactile_geoms) {
      if (m->geom_type[g1] != mjGEOM_SPHERE) continue;
      for (int g = m->body_geomadr[body]; g < m->body_geomadr[body] + m->body_geomnum[body]; ++g) {
        if (m->geom_type[g] != mjGEOM_BOX || sim::builtin_filter_rejects(m, g1, g)) continue;
        ++passed;
        dropped += sim::contact_filter(m, ours.get(), g1, g);
      }
    }
    EXPECT_GT(passed, 0) << object;
    EXPECT_GE(dropped, override_margin > 0 || object_gap > 0 ? 1 : passed / 2) << object;
  }
}

TEST(TactileElements, ContactFilterLeavesEveryContactAsMuJoCoMakesIt) {
  for (const char* object : {"box", "mug", "ball"}) expect_filter_changes_nothing(object);
}

TEST(TactileElements, ContactFilterWithMuJoCosMarginOverrideLeavesEveryContactToo) {
  // A 3 mm margin: pairs within it are contacts (in the margin, not yet
  // active) that the filter must not drop.
  for (const char* object : {"mug", "ball"}) expect_filter_changes_nothing(object, 0.003);
}

TEST(TactileElements, ContactFilterLeavesTheContactsInAGapToo) {
  // A 3 mm gap on the object: MuJoCo 4 finds its contacts up to margin + gap
  // (inactive beyond the margin), and the filter must not drop those.
  for (const char* object : {"mug", "ball"}) expect_filter_changes_nothing(object, 0, 0.003);
}

}  // namespace
}  // namespace oac::tactile
