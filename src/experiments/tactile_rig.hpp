#pragma once
// The tool of the tactile experiments on the Cartesian mount (robot bundles
// tactile_probe and cartesian_pg70_tactile): an ideal arm that moves the
// tool's frame where the experiment commands, at a given speed, with the
// contact forces coming from physics. docs/tactile.md: where this differs
// from the RX60 that [D] used.
#include <Eigen/Geometry>

#include <functional>

#include "harness/experiment.hpp"
#include "robot/controller.hpp"
#include "tactile/elements.hpp"
#include "tactile/micronav.hpp"

namespace oac::experiments {

class MountRig {
 public:
  explicit MountRig(harness::TrialContext& ctx);

  // Puts the mount (and the tool) at a pose at rest, at once.
  void place(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation);
  // The commanded pose.
  Eigen::Vector3d position() const;
  Eigen::Quaterniond orientation() const;
  // One physics step (the gripper drive too, when there is one).
  void step();
  void hold(double seconds);
  // Moves the commanded position by `delta` at `speed` (m/s) and stops early
  // when `stop` says so (checked every step); returns whether it stopped early.
  bool move_by(const Eigen::Vector3d& delta, double speed, const std::function<bool()>& stop = {});
  bool has_gripper() const { return ids_.gripper_actuator >= 0; }
  // Sets both jaws (m per finger) at once, at rest, and the drive to hold them.
  void set_jaw(double jaw);
  double jaw() const;
  // Puts the open gripper, tool axis down, with its TCP (the site `tcp`) at
  // `tcp`, at rest.
  void place_open_gripper(const Eigen::Vector3d& tcp);
  // Opens the gripper fully and waits until it is open.
  void open_gripper();
  robot::GripperDrive& gripper() { return gripper_; }
  // Opening between the finger faces (m).
  double finger_distance() const;
  harness::TrialContext& context() { return ctx_; }

 private:
  harness::TrialContext& ctx_;
  int mocap_ = -1;
  int mount_qpos_ = -1, mount_dof_ = -1;
  robot::Rx60Ids ids_;  // only the gripper's entries
  robot::GripperDrive gripper_;
};

// A world-frame quaternion from the mount's home orientation (tool axis
// down) tilted so that, in the element frame of a tool-axis-aligned element,
// the direction toward a horizontal surface below is (sin a cos b, sin a sin b,
// cos a): [D] §III-A's tilt a toward N and roll b (b = pi/2: toward W).
Eigen::Quaterniond tilted_tool(double tilt, double roll);

// Moves along `direction` for at most `distance` (m): at `approach_speed`
// until `touching`, then at `press_speed` until `done`; returns whether
// `done` was reached. The tool is carried stiffly (the weld, the contact),
// so the force rises by several hundred N per mm: pressing is slow.
bool press(MountRig& rig, const Eigen::Vector3d& direction, double distance, double approach_speed, double press_speed,
           const std::function<bool()>& touching, const std::function<bool()>& done);

// Places the mount so that the lowest point of the element's tip is `gap`
// (m) above the floor, at rest.
void place_tip_above_floor(MountRig& rig, const tactile::Element& element, double gap, const Eigen::Quaterniond& q);

// The MicroNav parameters every tactile experiment declares, a group its
// params struct holds and visits first (defaults: tactile::MicronavParams's,
// [D]'s values and docs/tactile.md's estimates). The scenario gives the
// tip's spread in mm; the model's own `spread` is in m, so `model()` sets it
// from `spread_mm` and `sensor.spread` itself is never read.
struct MicronavParamGroup {
  tactile::MicronavParams sensor;
  double spread_mm = tactile::MicronavParams{}.spread * 1000;

  // The sensor model of a run.
  tactile::MicronavParams model() const {
    tactile::MicronavParams m = sensor;
    m.spread = spread_mm / 1000.0;
    return m;
  }

  template <class Visitor>
  void visit(Visitor& v) {
    v("break_force_n", sensor.break_force,
      {.unit = "N", .meaning = "force below which nothing reads", .source = "[D] §II", .min = 0.0, .max = 5.0});
    v("knee_force_n", sensor.knee_force,
      {.unit = "N", .meaning = "force per quadrant where the conductance bends",
       .source = "[D] Fig. 3: 4 N on the element", .min = 0.05, .max = 50.0});
    v("part_tolerance", sensor.part_tolerance,
      {.meaning = "+- fraction of an element's gain from part to part", .source = "[D] §II: 15-25 %", .min = 0.0,
       .max = 0.9});
    v("quadrant_mismatch", sensor.quadrant_mismatch,
      {.meaning = "std of the sub-sensors' gains within an element", .source = "estimate", .min = 0.0, .max = 0.5});
    v("noise_us", sensor.noise_std,
      {.unit = "µS", .meaning = "conductance noise per sample", .source = "estimate", .min = 0.0, .max = 100.0});
    v("adc_bits", sensor.adc_bits,
      {.meaning = "ADC resolution", .source = "estimate", .min = 4.0, .max = 24.0});
    v("spread_mm", spread_mm,
      {.unit = "mm", .meaning = "width of the tip's load spread over the sensing plane", .source = "estimate",
       .min = 0.1, .max = 20.0});
    v("moment_coupling", sensor.moment_coupling,
      {.meaning = "share of a tangential force's moment the tip passes on", .source = "[D] §II footnote",
       .min = 0.0, .max = 1.0});
  }
};

// The mean readings of `samples` consecutive steps.
std::vector<tactile::ElementReading> average_readings(MountRig& rig, const tactile::TactileSensors& sensors,
                                                      int samples, Rng& noise);

}  // namespace oac::experiments
