// The Karlsruhe hand's grasp evaluation (src/grasp/hand_evaluator.hpp, issue 6:
// "the spherical evaluation of one model (22,104 grasps) in at most 2 minutes
// with --jobs 2", i.e. about 10 ms per grasp and core). Prints, per model, the
// time per spherical grasp, how much of it is the quality (force_closure_quality
// on the merged contacts, timed again separately), the share of grasps whose
// hull was built, the collision queries and the merged contacts per grasp, and
// the model's compile time.
//
//   build/bench_hand_grasp [step_deg=30] [models=duck,bunny00,homer,mug,can] [options]
//
// options (comma-separated): "pads" (the fingertip pads' rubber tips collide
// too, HandGraspParams::pads_collide); "reference" (the path before the
// speed-up: mj_collision on every step, the hull on every grasp that spans
// 6D, qhull's Qx option set first), to measure both on the same machine.
#include <chrono>
#include <ctime>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "grasp/grasp_target.hpp"
#include "grasp/hand_evaluator.hpp"
#include "grasp/hand_hypotheses.hpp"
#include "sim/objects.hpp"

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// This thread's CPU seconds: on the shared machine the wall time depends on
// the other sessions' load, the CPU time much less.
double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace oac::grasp;
  const double step = argc > 1 ? std::stod(argv[1]) : 30.0;
  std::vector<std::string> models = {"duck", "bunny00", "homer", "mug", "can"};
  if (argc > 2) {
    models.clear();
    std::stringstream in(argv[2]);
    for (std::string m; std::getline(in, m, ',');) models.push_back(m);
  }
  HandGraspParams params;
  const std::string options = argc > 3 ? argv[3] : "";
  params.pads_collide = options.find("pads") != std::string::npos;
  const bool reference = options.find("reference") != std::string::npos;
  if (reference) {
    params.direct_collision = false;
    params.skip_hull_without_closure = false;
    params.quality.qhull_attempts = {"Pp Qx FA", "Pp Qx C-0.0001 FA"};
  }
  std::printf("%s\n", reference ? "reference path (mj_collision, every hull, Qx)" : "fast path (direct collision, separation test, Q0)");
  std::printf("| model | patches | compile s | grasps | wall ms / grasp | CPU ms / grasp | of it quality CPU ms / grasp | hulls built | collision queries | merged contacts | force closure |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& name : models) {
    TriangleMesh mesh = reference_mesh(name);
    if (!oac::sim::find_object_type(name)) mesh = scaled_to_size(mesh, 0.15);
    const GraspTarget target = make_grasp_target(mesh);
    auto t0 = std::chrono::steady_clock::now();
    HandGraspEvaluator hand(target, params);
    const double compile = seconds_since(t0);
    int patches = 0;
    for (int g = 0; g < hand.model()->ngeom; ++g) patches += hand.model()->geom_type[g] == mjGEOM_MESH;
    const auto poses = spherical_grasps(target.centre_of_mass, step);
    double calls = 0, contacts = 0, quality = 0;
    int closure = 0, hulls = 0;
    t0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_seconds();
    std::vector<HandGraspResult> results;
    for (const auto& p : poses) results.push_back(hand.evaluate(p));
    const double total = seconds_since(t0), cpu = thread_cpu_seconds() - cpu0;
    for (const auto& r : results) {
      calls += r.collision_calls;
      contacts += static_cast<double>(r.contacts.size());
      closure += r.quality.force_closure;
      hulls += r.quality.qhull_runs > 0;
      if (r.contacts.empty()) continue;
      const double tq = thread_cpu_seconds();
      const auto q = reference ? grasp_quality(r.contacts, target.centre_of_mass, target.r_max, params.quality)
                               : force_closure_quality(r.contacts, target.centre_of_mass, target.r_max, params.quality);
      quality += thread_cpu_seconds() - tq;
      if (q.force_closure != r.quality.force_closure) std::fprintf(stderr, "force closure differs on re-evaluation\n");
    }
    const double n = static_cast<double>(poses.size());
    std::printf("| %s | %d | %.2f | %zu | %.1f | %.1f | %.1f | %.2f | %.1f | %.2f | %.3f |\n", name.c_str(), patches, compile,
                poses.size(), 1000 * total / n, 1000 * cpu / n, 1000 * quality / n, hulls / n, calls / n, contacts / n, closure / n);
    std::fflush(stdout);
  }
  return 0;
}
