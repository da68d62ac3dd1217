// Time per pose of the RX60 kinematics (issue 3: IK at most 5 us per pose).
// The poses are 1024 random configurations inside the joint limits, mapped
// through the FK, so every pose is reachable and the IK does its full work
// (about 6 of the 8 branches survive the limits on average). Each iteration
// handles one pose, cycling through the set; run with repetitions and read
// the `_median` rows: those are the figures docs/models.md quotes.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "core/rng.hpp"
#include "robot/kinematics.hpp"

namespace {

using oac::robot::Joints;

struct PoseSet {
  std::vector<Joints> configurations;
  std::vector<Eigen::Isometry3d> flange, tcp;
};

const PoseSet& poses() {
  static const PoseSet set = [] {
    PoseSet s;
    oac::Rng rng(2024, "bench_kinematics");
    for (int k = 0; k < 1024; ++k) {
      Joints q;
      for (std::size_t i = 0; i < 6; ++i) q[i] = rng.uniform(oac::robot::kJointMin[i], oac::robot::kJointMax[i]);
      s.configurations.push_back(q);
      s.flange.push_back(oac::robot::fk_flange(q));
      s.tcp.push_back(oac::robot::fk_tcp(q));
    }
    return s;
  }();
  return set;
}

void BM_IkFlange(benchmark::State& state) {
  const auto& set = poses();
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    const auto result = oac::robot::ik_flange(set.flange[k]);
    solutions += result.size();
    benchmark::DoNotOptimize(result.data());
    k = (k + 1) % set.flange.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["solutions_per_pose"] = static_cast<double>(solutions) / static_cast<double>(state.iterations());
}

void BM_IkTcpSymmetric(benchmark::State& state) {
  const auto& set = poses();
  const Eigen::Isometry3d tool = oac::robot::default_tool();
  std::size_t k = 0, solutions = 0;
  for (auto _ : state) {
    const auto result = oac::robot::ik_tcp_symmetric(set.tcp[k], tool);
    solutions += result.size();
    benchmark::DoNotOptimize(result.data());
    k = (k + 1) % set.tcp.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["solutions_per_pose"] = static_cast<double>(solutions) / static_cast<double>(state.iterations());
}

void BM_FkTcp(benchmark::State& state) {
  const auto& set = poses();
  const Eigen::Isometry3d tool = oac::robot::default_tool();
  std::size_t k = 0;
  for (auto _ : state) {
    const Eigen::Isometry3d T = oac::robot::fk_tcp(set.configurations[k], tool);
    benchmark::DoNotOptimize(T.matrix().data());
    k = (k + 1) % set.configurations.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

// The numeric reference solver from home, for scale.
void BM_IkNumericFromHome(benchmark::State& state) {
  const auto& set = poses();
  std::size_t k = 0, converged = 0;
  for (auto _ : state) {
    const auto result = oac::robot::ik_numeric(set.flange[k], oac::robot::kHome);
    converged += result ? 1 : 0;
    benchmark::DoNotOptimize(result);
    k = (k + 1) % set.flange.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
  state.counters["converged"] = static_cast<double>(converged) / static_cast<double>(state.iterations());
}

}  // namespace

BENCHMARK(BM_IkFlange)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_IkTcpSymmetric)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_FkTcp)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_IkNumericFromHome)->Repetitions(3)->ReportAggregatesOnly(true);

BENCHMARK_MAIN();
