// The box decomposition of Huebner et al. [C] (issue 6, "Performance"): per
// published model the approximate MVBB against CGAL's optimal oriented
// bounding box (time and volume), and the fit-and-split decomposition at
// t in {0.90, 0.94, 0.98}: points, boxes, milliseconds, the analogue of
// [C] Table I. One core. Before the benchmarks proper, main() prints the
// table (best of 5 runs per cell).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <sstream>

#include "grasp/box_decomposition.hpp"
#include "grasp/mvbb.hpp"
#include "grasp/point_cloud.hpp"

#ifdef OACBENCH_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/optimal_bounding_box.h>
#endif

namespace {

using Model = oac::grasp::NamedCloud;

const std::vector<Model>& models() {
  static const std::vector<Model> loaded = oac::grasp::reference_models();
  return loaded;
}

#ifdef OACBENCH_HAVE_CGAL
double cgal_obb_volume(const oac::grasp::PointCloud& points) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_3> cgal_points;
  cgal_points.reserve(points.size());
  for (const auto& p : points) cgal_points.emplace_back(p.x(), p.y(), p.z());
  K::Aff_transformation_3 rotation;
  CGAL::oriented_bounding_box(cgal_points, rotation, CGAL::parameters::random_seed(0));
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = rotation.m(i, j);
  std::vector<int> all(points.size());
  std::iota(all.begin(), all.end(), 0);
  return oac::grasp::box_in_frame(points, all, r.transpose()).volume();
}
#endif

template <class F>
double best_ms(F&& f, int runs = 5) {
  double best = 1e300;
  for (int r = 0; r < runs; ++r) {
    const auto start = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}

void print_table() {
  std::printf("MVBB: approximate (grid 3, sample 200, polish 3) and [14] alone (polish 0) against CGAL\n");
  std::printf("%-10s %7s %10s %9s %10s %9s %9s %9s\n", "model", "points", "mvbb_ms", "vol/CGAL", "nopol_ms", "vol/CGAL", "cgal_ms",
              "cgal_vol");
  for (const auto& m : models()) {
    double ours = 0, plain = 0, cgal = 0;
    oac::grasp::MvbbParams no_polish;
    no_polish.polish_rounds = 0;
    const double ours_ms = best_ms([&] { ours = oac::grasp::approximate_mvbb(m.points).volume(); });
    const double plain_ms = best_ms([&] { plain = oac::grasp::approximate_mvbb(m.points, no_polish).volume(); });
    double cgal_ms = 0;
#ifdef OACBENCH_HAVE_CGAL
    cgal_ms = best_ms([&] { cgal = cgal_obb_volume(m.points); }, 1);
#endif
    std::printf("%-10s %7zu %10.2f %9.4f %10.2f %9.4f %9.1f %9.3g\n", m.name.c_str(), m.points.size(), ours_ms, ours / cgal, plain_ms,
                plain / cgal, cgal_ms, cgal);
  }
  std::printf("\nDecomposition ([C] Table I analogue): boxes (leaves) | ms, and sum of leaf volumes over the root box\n");
  std::printf("%-10s %7s %22s %22s %22s\n", "model", "points", "t=0.90", "t=0.94", "t=0.98");
  for (const auto& m : models()) {
    std::printf("%-10s %7zu", m.name.c_str(), m.points.size());
    for (double t : {0.90, 0.94, 0.98}) {
      oac::grasp::DecompositionParams params;
      params.gain_threshold = t;
      oac::grasp::BoxTree tree;
      const double ms = best_ms([&] { tree = oac::grasp::decompose(m.points, params); });
      std::printf("   %3zu | %7.1f | %5.3f", tree.leaves().size(), ms, tree.leaf_volume() / tree.nodes[0].box.volume());
    }
    std::printf("\n");
  }
  std::printf("\n");
  std::fflush(stdout);
}

void BM_ApproximateMvbb(benchmark::State& state, const Model* m) {
  double volume = 0;
  for (auto _ : state) {
    volume = oac::grasp::approximate_mvbb(m->points).volume();
    benchmark::DoNotOptimize(volume);
  }
  state.counters["points"] = static_cast<double>(m->points.size());
  state.counters["volume"] = volume;
}

#ifdef OACBENCH_HAVE_CGAL
void BM_CgalObb(benchmark::State& state, const Model* m) {
  double volume = 0;
  for (auto _ : state) {
    volume = cgal_obb_volume(m->points);
    benchmark::DoNotOptimize(volume);
  }
  state.counters["points"] = static_cast<double>(m->points.size());
  state.counters["volume"] = volume;
}
#endif

void BM_Decompose(benchmark::State& state, const Model* m, double t) {
  oac::grasp::DecompositionParams params;
  params.gain_threshold = t;
  std::size_t boxes = 0;
  for (auto _ : state) {
    const auto tree = oac::grasp::decompose(m->points, params);
    boxes = tree.leaves().size();
    benchmark::DoNotOptimize(tree.nodes.data());
  }
  state.counters["points"] = static_cast<double>(m->points.size());
  state.counters["boxes"] = static_cast<double>(boxes);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  print_table();
  for (const auto& m : models()) {
    benchmark::RegisterBenchmark(("BM_ApproximateMvbb/" + m.name).c_str(), BM_ApproximateMvbb, &m)->Unit(benchmark::kMillisecond);
#ifdef OACBENCH_HAVE_CGAL
    benchmark::RegisterBenchmark(("BM_CgalObb/" + m.name).c_str(), BM_CgalObb, &m)->Unit(benchmark::kMillisecond)->Iterations(1);
#endif
    for (double t : {0.90, 0.94, 0.98})
      benchmark::RegisterBenchmark(("BM_Decompose/" + m.name + "/t" + std::to_string(t).substr(0, 4)).c_str(), BM_Decompose, &m, t)
          ->Unit(benchmark::kMillisecond);
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
