// Steps per second of the settled 10-object workcell on one core (issue 2,
// section 7, figure 1): a raw mj_step loop against the same scene stepped
// inside the harness (RobotSession: arm computed torque + gripper drive +
// the trial's sim::Stepper::step + F/T overload check). The variants in between split the
// harness overhead into its parts.
//
// Every iteration runs kBlockSteps steps from the same settled snapshot, so
// the contact set being timed does not drift with the benchmark's iteration
// count; restoring the snapshot is not timed. items_per_second = steps/s, per
// CPU second of the benchmark thread (MuJoCo 2.2.2 steps on one thread).
#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>
#include <memory>
#include <utility>

#include "bench_scene.hpp"
#include "robot/controller.hpp"
#include "robot/ft_sensor.hpp"

namespace {

using oac::bench::HarnessFixture;

constexpr int kBlockSteps = 1000;  // 1 s of simulated time at the 1 kHz step

struct SettledScene {
  std::unique_ptr<HarnessFixture> fixture;
  std::unique_ptr<oac::skills::RobotSession> session;
  oac::sim::DataPtr snapshot;
};

// Built once: settling takes 3 s of simulated time, which is longer than any
// single benchmark should spend on setup.
SettledScene& settled_scene() {
  static SettledScene scene = [] {
    SettledScene s;
    s.fixture = std::make_unique<HarnessFixture>(oac::bench::ten_object_spec());
    s.session = std::make_unique<oac::skills::RobotSession>(oac::bench::settle_scene(*s.fixture));
    const mjModel* m = s.fixture->workcell.model.get();
    s.snapshot = oac::sim::make_data(m);
    mj_copyData(s.snapshot.get(), m, s.fixture->data.get());
    return s;
  }();
  return scene;
}

template <typename StepFn>
void run_blocks(benchmark::State& state, StepFn step_once) {
  SettledScene& s = settled_scene();
  const mjModel* m = s.fixture->workcell.model.get();
  mjData* d = s.fixture->data.get();
  double solver_iterations = 0, contacts = 0;
  for (auto _ : state) {
    state.PauseTiming();
    mj_copyData(d, m, s.snapshot.get());
    state.ResumeTiming();
    for (int k = 0; k < kBlockSteps; ++k) {
      step_once(m, d, *s.session);
      // The work per step depends on these, so variants must agree on them.
      solver_iterations += oac::sim::solver_iterations(d);
      contacts += d->ncon;
    }
    benchmark::DoNotOptimize(d->qpos[0]);
  }
  const double steps = static_cast<double>(state.iterations()) * kBlockSteps;
  state.counters["mean_solver_iter"] = solver_iterations / steps;
  state.counters["mean_ncon"] = contacts / steps;
  state.SetItemsProcessed(state.iterations() * kBlockSteps);
  state.counters["nv"] = m->nv;
  state.counters["ngeom"] = m->ngeom;
  // Simulated seconds per CPU second.
  state.counters["realtime_factor"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kBlockSteps) * m->opt.timestep, benchmark::Counter::kIsRate);
}

// (a) MuJoCo alone; ctrl keeps the last torques of the settling controller,
// which hold the arm still over one block.
void BM_Step_RawMujoco(benchmark::State& state) {
  run_blocks(state, [](const mjModel* m, mjData* d, oac::skills::RobotSession&) { mj_step(m, d); });
}

// sim::step: mj_step plus the divergence checks (warning counters, finite state).
void BM_Step_DivergenceChecked(benchmark::State& state) {
  run_blocks(state, [](const mjModel* m, mjData* d, oac::skills::RobotSession&) { oac::sim::step(m, d); });
}

// A trial's stepping (TrialContext::step is sim::Stepper::step): sim::step
// plus the call of the step observers (none here; --frames adds one).
void BM_Step_TrialContext(benchmark::State& state) {
  run_blocks(state, [](const mjModel*, mjData*, oac::skills::RobotSession& session) { session.stepper().step(); });
}

// Control laws without the F/T check.
void BM_Step_ControlAndContext(benchmark::State& state) {
  run_blocks(state, [](const mjModel* m, mjData* d, oac::skills::RobotSession& session) {
    oac::robot::apply_arm_control(m, d, session.ids(), session.reference());
    session.gripper().apply(m, d, session.ids(), m->opt.timestep);
    session.stepper().step();
  });
}

// (b) The harness as an experiment runs it: RobotSession::step.
void BM_Step_RobotSession(benchmark::State& state) {
  run_blocks(state, [](const mjModel*, mjData*, oac::skills::RobotSession& session) { session.step(); });
}

// mj_step with MuJoCo's internal stage timers on (they cost a little, so this is
// not figure (a)): reports each stage's share of the step time, in %.
mjtNum wall_clock_us() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double, std::micro>(clock::now().time_since_epoch()).count();
}

void BM_Step_RawMujocoStageShares(benchmark::State& state) {
  mjData* d = settled_scene().fixture->data.get();
  mjcb_time = wall_clock_us;
  run_blocks(state, [](const mjModel* mm, mjData* dd, oac::skills::RobotSession&) { mj_step(mm, dd); });
  mjcb_time = nullptr;
  // mj_copyData of the snapshot overwrites the timers every block, so the
  // shares are those of the last block.
  const double total = d->timer[mjTIMER_STEP].duration;
  const std::pair<const char*, int> stages[] = {
      {"pct_kinematics", mjTIMER_POS_KINEMATICS}, {"pct_inertia", mjTIMER_POS_INERTIA},
      {"pct_collision", mjTIMER_POS_COLLISION}, {"pct_broad_phase", mjTIMER_COL_BROAD}, {"pct_narrow_phase", mjTIMER_COL_NARROW},   {"pct_make_constraints", mjTIMER_POS_MAKE},
      {"pct_project", mjTIMER_POS_PROJECT},       {"pct_velocity", mjTIMER_VELOCITY},
      {"pct_actuation", mjTIMER_ACTUATION},       {"pct_advance", mjTIMER_ADVANCE},
      {"pct_solver", mjTIMER_CONSTRAINT}};
  for (const auto& [name, timer] : stages) state.counters[name] = total > 0 ? 100.0 * d->timer[timer].duration / total : 0.0;
}

// RobotSession::step with the F/T collision detector armed (guarded moves):
// adds the noisy sensor model and the gravity prediction to every step.
void BM_Step_RobotSessionDetectorArmed(benchmark::State& state) {
  SettledScene& s = settled_scene();
  const mjModel* m = s.fixture->workcell.model.get();
  mjData* d = s.fixture->data.get();
  oac::skills::RobotSession guarded(s.fixture->physics, oac::robot::kHome);
  mj_copyData(d, m, s.snapshot.get());
  oac::skills::FtCollisionDetector detector;
  detector.dead_load = oac::robot::true_dead_load(m, d, guarded.ids());
  oac::Rng noise(oac::bench::kSceneSeed, "noise");
  guarded.arm_detector(detector, &noise);
  run_blocks(state, [&](const mjModel*, mjData*, oac::skills::RobotSession&) { guarded.step(); });
  state.counters["detector_fired"] = guarded.detector_trace().fired;
}

// Figures (a) and (b) measured in alternation (ABBA blocks within every
// iteration), so that load from other processes on a shared machine falls on
// both alike: the overhead counter is the paired estimate. Thread CPU time.
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void BM_HarnessOverhead_Paired(benchmark::State& state) {
  SettledScene& s = settled_scene();
  const mjModel* m = s.fixture->workcell.model.get();
  mjData* d = s.fixture->data.get();
  double raw_seconds = 0, harness_seconds = 0;
  auto timed_block = [&](bool harness) {
    mj_copyData(d, m, s.snapshot.get());
    const double t0 = thread_cpu_seconds();
    if (harness) {
      for (int k = 0; k < kBlockSteps; ++k) s.session->step();
    } else {
      for (int k = 0; k < kBlockSteps; ++k) mj_step(m, d);
    }
    benchmark::DoNotOptimize(d->qpos[0]);
    (harness ? harness_seconds : raw_seconds) += thread_cpu_seconds() - t0;
  };
  for (auto _ : state) {
    timed_block(false);
    timed_block(true);
    timed_block(true);
    timed_block(false);
  }
  const double steps = static_cast<double>(state.iterations()) * 2 * kBlockSteps;
  state.counters["raw_steps_per_s"] = steps / raw_seconds;
  state.counters["harness_steps_per_s"] = steps / harness_seconds;
  state.counters["overhead_pct"] = 100.0 * (harness_seconds / raw_seconds - 1.0);
}

BENCHMARK(BM_Step_RawMujoco)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Step_DivergenceChecked)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Step_TrialContext)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Step_ControlAndContext)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Step_RobotSession)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_Step_RobotSessionDetectorArmed)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_HarnessOverhead_Paired)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_Step_RawMujocoStageShares)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::AddCustomContext("scene", oac::bench::describe_scene(*settled_scene().fixture));
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
