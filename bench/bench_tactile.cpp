// Issue 7, performance: "two five-sided fingers in contact add at most 10 %
// to the step time". The PG70 on the Cartesian mount squeezes a box (and a
// mug's wall at the weight experiment's height, and a bottle's cap: 24 and
// 64 geoms in one body, each of which the inner caps meet every step), once
// with the plain fingers and once with the tactile ones; the step time is measured after the
// grasp has settled, and the tactile readings of all 40 elements separately.
//
// CPU time on a shared machine varies by tens of per cent from run to run;
// the instructions per step do not. This VM has no hardware counters, so they
// are counted by callgrind, over the settled steps only:
//
//   valgrind --tool=callgrind --toggle-collect='*settled_steps*'
//     build/bench_tactile --benchmark_filter=/tactile_box/
//
// (instructions per step = the Ir total / the calls to settled_steps,
// which callgrind_annotate --inclusive=yes lists: kSettledSteps).
//
// Usage: bench_tactile [Google Benchmark flags]
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "sim/workcell.hpp"
#include "sim/world.hpp"
#include "tactile/elements.hpp"

namespace {

using namespace oac;

mjtNum now_us() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A fixed number of timed steps, the same in every run, so that callgrind's
// count of instructions per step is the same from run to run (with a
// minimum time, Google Benchmark picks the count, and the grasp still
// settles a little over the steps it happens to take: about 0.5 %).
constexpr int kSettledSteps = 3000;

// The timed steps, in a function of their own that callgrind can count.
[[gnu::noinline]] void settled_steps(const mjModel* m, mjData* d, int n) {
  for (int i = 0; i < n; ++i) mj_step(m, d);
}

struct Grasp {
  sim::Workcell cell;
  sim::DataPtr data;
};

// The gripper 13.5 cm above the TCP, tool down, closed on `object` with a
// constant drive force, settled: the box at 50 mm, the mug at 65 mm, the
// bottle at 185 mm (its neck; the jaws stop on its wider cap).
Grasp squeeze(const std::string& robot, const std::string& object) {
  sim::WorkcellSpec spec;
  spec.robot = robot;
  spec.scene.floor = "hard";
  spec.scene.storage_box = false;
  auto inst = sim::make_instance(*sim::find_object_type(object), "target");
  if (object == "box") inst.size = {{"length", 0.04}, {"width", 0.05}, {"height", 0.08}};
  if (object == "mug") inst.size["radius"] = 0.030;
  inst.pose.pos = {0.45, 0, sim::CellLayout::floor_z};
  // The mug's handle (on its +x side) turned away from the closing axis, and
  // the grasp at the weight experiment's 65 mm, where the housing clears the
  // 95 mm brim: until 2026-12-18 the housing sat in the mug and a finger on
  // its handle, so that case measured their 100-odd contacts.
  if (object == "mug") inst.pose.quat = {std::sqrt(0.5), 0, 0, std::sqrt(0.5)};
  inst.fixed = true;
  spec.scene.objects.push_back(inst);
  Grasp g{sim::make_workcell(spec, 1), nullptr};
  const mjModel* m = g.cell.model.get();
  g.data = sim::make_data(m);
  mjData* d = g.data.get();
  const int mocap = m->body_mocapid[mj_name2id(m, mjOBJ_BODY, "mount_target")];
  const int q = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "mount_free")];
  const double grasp_height = object == "mug" ? 0.065 : object == "bottle" ? 0.185 : 0.05;
  const double z = sim::CellLayout::floor_z + grasp_height + 0.135;
  d->mocap_pos[3 * mocap + 0] = 0.45;
  d->mocap_pos[3 * mocap + 2] = z;
  d->qpos[q] = 0.45;
  d->qpos[q + 1] = 0;
  d->qpos[q + 2] = z;
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_pos")]] = 0.034;
  d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, "pg70_finger_neg")]] = 0.034;
  mj_forward(m, d);
  d->ctrl[mj_name2id(m, mjOBJ_ACTUATOR, "pg70_drive")] = -20.0;  // closing, 20 N
  sim::step(m, d, 1500);
  return g;
}

void BM_StepSqueezing(benchmark::State& state, const std::string& robot, const std::string& object) {
  Grasp g = squeeze(robot, object);
  const mjModel* m = g.cell.model.get();
  mjData* d = g.data.get();
  mjcb_time = now_us;
  for (int t = 0; t < mjNTIMER; ++t) d->timer[t] = {0, 0};
  long long contacts = 0, rows = 0, steps = 0;
  for (auto _ : state) {
    settled_steps(m, d, 1);
    contacts += d->ncon, rows += d->nefc, ++steps;
  }
  mjcb_time = nullptr;
  // Where a step's time goes (MuJoCo's stage timers, µs per step).
  auto per_step = [&](int t) { return d->timer[t].number ? d->timer[t].duration / d->timer[mjTIMER_STEP].number : 0.0; };
  state.counters["kinematics_us"] = per_step(mjTIMER_POS_KINEMATICS);
  state.counters["inertia_us"] = per_step(mjTIMER_POS_INERTIA);
  state.counters["collision_us"] = per_step(mjTIMER_POS_COLLISION);
  state.counters["make_us"] = per_step(mjTIMER_POS_MAKE);
  state.counters["project_us"] = per_step(mjTIMER_POS_PROJECT);
  state.counters["solver_us"] = per_step(mjTIMER_CONSTRAINT);
  state.counters["contacts"] = steps ? static_cast<double>(contacts) / steps : 0.0;
  state.counters["rows"] = steps ? static_cast<double>(rows) / steps : 0.0;
  tactile::TactileSensors sensors(m, tactile::MicronavParams{}, 1);
  int reading = 0;
  for (const auto& r : sensors.read(d, nullptr)) reading += r.element_force() > 0;
  state.counters["elements_reading"] = reading;
}

void BM_ReadAllElements(benchmark::State& state) {
  Grasp g = squeeze("cartesian_pg70_tactile", "mug");
  tactile::TactileSensors sensors(g.cell.model.get(), tactile::MicronavParams{}, 1);
  Rng noise(1, "bench");
  for (auto _ : state) benchmark::DoNotOptimize(sensors.read(g.data.get(), &noise));
  state.counters["elements"] = static_cast<double>(sensors.elements().size());
}

BENCHMARK_CAPTURE(BM_StepSqueezing, plain_box, std::string("cartesian_pg70"), std::string("box"))->Iterations(kSettledSteps);
BENCHMARK_CAPTURE(BM_StepSqueezing, tactile_box, std::string("cartesian_pg70_tactile"), std::string("box"))->Iterations(kSettledSteps);
BENCHMARK_CAPTURE(BM_StepSqueezing, plain_mug, std::string("cartesian_pg70"), std::string("mug"))->Iterations(kSettledSteps);
BENCHMARK_CAPTURE(BM_StepSqueezing, tactile_mug, std::string("cartesian_pg70_tactile"), std::string("mug"))->Iterations(kSettledSteps);
BENCHMARK_CAPTURE(BM_StepSqueezing, plain_bottle, std::string("cartesian_pg70"), std::string("bottle"))->Iterations(kSettledSteps);
BENCHMARK_CAPTURE(BM_StepSqueezing, tactile_bottle, std::string("cartesian_pg70_tactile"), std::string("bottle"))->Iterations(kSettledSteps);
BENCHMARK(BM_ReadAllElements)->MinTime(0.5);

}  // namespace

BENCHMARK_MAIN();
