// GraspIt's ε and V (src/grasp/grasp_quality.hpp, issue 6 "Quality"): one
// evaluation for 4, 8 and 16 point contacts with friction (8 cone edges,
// μ = 0.5) on the unit sphere, normals toward its centre, and the symmetric
// 6-contact cube grasp of the unit tests. The spherical baseline evaluates
// 22,104 grasps per model in at most 2 minutes with 2 jobs, so one
// evaluation has to stay well under 5 ms. Grasps are seeded and cycled so
// the time is an average over different hulls.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "grasp/grasp_quality.hpp"

namespace {

using oac::grasp::Contact;

std::vector<std::vector<Contact>> sphere_grasps(int contacts, int grasps) {
  std::mt19937_64 rng(6);
  std::normal_distribution<double> gauss;
  std::vector<std::vector<Contact>> out;
  for (int g = 0; g < grasps; ++g) {
    std::vector<Contact> grasp(static_cast<std::size_t>(contacts));
    for (auto& c : grasp) {
      const Eigen::Vector3d p = Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng)).normalized();
      c.position = p;
      c.normal = -p;
      c.friction = 0.5;
    }
    out.push_back(grasp);
  }
  return out;
}

void BM_GraspQualitySphere(benchmark::State& state) {
  const auto grasps = sphere_grasps(static_cast<int>(state.range(0)), 16);
  std::size_t i = 0;
  double closures = 0, facets = 0, evaluations = 0;
  for (auto _ : state) {
    const auto q = oac::grasp::grasp_quality(grasps[i++ % grasps.size()], Eigen::Vector3d::Zero(), 1.0);
    benchmark::DoNotOptimize(q.epsilon);
    closures += q.force_closure;
    facets += q.facets;
    evaluations += 1;
  }
  state.counters["force_closure_share"] = closures / evaluations;
  state.counters["facets"] = facets / evaluations;
  state.counters["wrenches"] = 8.0 * static_cast<double>(state.range(0));
}
BENCHMARK(BM_GraspQualitySphere)->Arg(4)->Arg(6)->Arg(8)->Arg(16)->Unit(benchmark::kMillisecond);

void BM_GraspQualityCube(benchmark::State& state) {
  std::vector<Contact> grasp;
  for (int k = 0; k < 3; ++k)
    for (int s = -1; s <= 1; s += 2) {
      Contact c;
      c.position = Eigen::Vector3d::Zero();
      c.position(k) = 0.5 * s;
      c.normal = -c.position.normalized();
      c.friction = 0.5;
      grasp.push_back(c);
    }
  double epsilon = 0;
  for (auto _ : state) {
    const auto q = oac::grasp::grasp_quality(grasp, Eigen::Vector3d::Zero(), std::sqrt(3.0) / 2.0);
    benchmark::DoNotOptimize(q.epsilon);
    epsilon = q.epsilon;
  }
  state.counters["epsilon"] = epsilon;
}
BENCHMARK(BM_GraspQualityCube)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
