// Whole grasp attempts on the shipped grasping scenes (issue 3, performance:
// "a whole grasp attempt (plan + execute, 10-20 s of simulated time) at most
// 1 s wall on one core; report the real-time factor").
//
// For a random_grasp scenario the trial is run as the experiment runs it
// (scene settling, F/T calibration, then the exploration cycle with random
// hypotheses) and every attempt is reported: outcome, simulated seconds,
// wall and thread-CPU seconds of its execution, and the planning wall time
// the cycle spent per attempt (including the hypotheses it threw away). For
// any other grasping scenario (scripted_grasp, grasp_reflex, circle_grasp,
// box_grasp) the experiment's own trial is run twice on the same seed, once
// only up to the end of the set-up; the difference is the attempts (of an
// exploration, its time shared out by simulated seconds: run_whole_trial).
//
// Usage: bench_grasp_attempt [--attempts N] [--timers] [--pairs] [--opt KEY=VALUE]... SCENARIO.yaml...
// Prints one line per attempt and a median line per scenario, plus the
// machine, the load average and the CPU other processes took meanwhile.
// --pairs counts the geom pairs that reach the narrow phase, by kind (a
// diagnostic: it replaces MuJoCo's contact filter with an equal one that
// counts, so its times are not the figures). --timers reports MuJoCo's stage timers (mjcb_time) summed over the
// exploration, as shares of the step time. --opt changes an <option> of a
// copy of the compiled model (what-if): timestep, jacobian (0 dense, 1
// sparse, 2 auto), solver (0 PGS, 1 CG, 2 Newton), iterations, tolerance,
// cone (0 pyramidal, 1 elliptic), impratio, noslip_iterations,
// disableflags, enableflags; and object_condim (condim of every object geom).
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "experiments/experiments.hpp"
#include "skills/grasp_exploration.hpp"
#include "experiments/grasp_params.hpp"
#include "experiments/random_grasp.hpp"
#include "grasp/random_grasps.hpp"
#include "harness/experiment.hpp"
#include "harness/runner.hpp"
#include "harness/scenario.hpp"
#include "harness/trial_worker.hpp"
#include "sim/world.hpp"

namespace {

using namespace oac;

double wall_now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

double thread_cpu_now() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// Busy CPU seconds of the whole machine (all cores) from /proc/stat.
double machine_busy_seconds() {
  std::ifstream in("/proc/stat");
  std::string cpu;
  long long user = 0, nice = 0, system = 0, idle = 0, iowait = 0, irq = 0, softirq = 0, steal = 0;
  in >> cpu >> user >> nice >> system >> idle >> iowait >> irq >> softirq >> steal;
  return static_cast<double>(user + nice + system + irq + softirq) / static_cast<double>(sysconf(_SC_CLK_TCK));
}

double own_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

std::string first_line_with(const char* file, const std::string& key) {
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(key, 0) == 0) return line.substr(line.find(':') + 2);
  return "?";
}

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string a, b, c;
  in >> a >> b >> c;
  return a + " " + b + " " + c;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

void set_option(mjModel* m, const std::string& key, double v) {
  mjOption& o = m->opt;
  if (key == "timestep") o.timestep = v;
  else if (key == "jacobian") o.jacobian = static_cast<int>(v);
  else if (key == "solver") o.solver = static_cast<int>(v);
  else if (key == "iterations") o.iterations = static_cast<int>(v);
  else if (key == "tolerance") o.tolerance = v;
  else if (key == "cone") o.cone = static_cast<int>(v);
  else if (key == "impratio") o.impratio = v;
  else if (key == "noslip_iterations") o.noslip_iterations = static_cast<int>(v);
  else if (key == "disableflags") o.disableflags = static_cast<int>(v);
  else if (key == "enableflags") o.enableflags = static_cast<int>(v);
  else throw std::invalid_argument("unknown --opt key '" + key + "'");
}

// Mean contact and constraint counts over the exploration: mjcb_control
// runs inside every mj_step after collision detection (solver_iter is the
// previous step's).
bool count_pairs = false;

struct StepStats { double steps = 0, ncon = 0, nefc = 0, iter = 0; } step_stats;
void count_step(const mjModel*, mjData* d) {
  step_stats.steps += 1;
  step_stats.ncon += d->ncon;
  step_stats.nefc += d->nefc;
  step_stats.iter += sim::solver_iterations(d);
}

// --pairs: which geom pairs reach MuJoCo's narrow phase. mjcb_contactfilter
// replaces the built-in filter, so this one repeats it (contype/conaffinity,
// same weld body, welded parent) and counts, per kind of pair, those that
// pass it and those whose bounding spheres (planes: distance) also overlap.
struct PairStats {
  std::map<std::string, std::pair<double, double>> by_kind;  // passed filter, passed sphere test
  std::map<std::string, double> object_pairs;                 // object-object geom pairs by body pair
  std::vector<std::string> kind_of_body;
} pair_stats;

int counting_filter(const mjModel* m, mjData* d, int g1, int g2) {
  const int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
  const int w1 = m->body_weldid[b1], w2 = m->body_weldid[b2];
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1])) return 1;
  if (w1 == w2) return 1;
  const int p1 = m->body_weldid[m->body_parentid[w1]], p2 = m->body_weldid[m->body_parentid[w2]];
  if (!(m->opt.disableflags & mjDSBL_FILTERPARENT) && w1 && w2 && (w1 == p2 || w2 == p1)) return 1;
  std::string k1 = pair_stats.kind_of_body[static_cast<std::size_t>(b1)];
  std::string k2 = pair_stats.kind_of_body[static_cast<std::size_t>(b2)];
  if (k1 == "floor" || k2 == "floor") { /* keep */ }
  if (m->geom_type[g1] == mjGEOM_PLANE) k1 = "floor";
  if (m->geom_type[g2] == mjGEOM_PLANE) k2 = "floor";
  const std::string kind = k1 < k2 ? k1 + "-" + k2 : k2 + "-" + k1;
  if (kind == "object-object") {
    const char* n1 = mj_id2name(m, mjOBJ_BODY, b1);
    const char* n2 = mj_id2name(m, mjOBJ_BODY, b2);
    pair_stats.object_pairs[std::string(n1 ? n1 : "?") + "+" + (n2 ? n2 : "?")] += 1;
  }
  auto& counts = pair_stats.by_kind[kind];
  counts.first += 1;
  bool near = false;
  const double margin = std::max(m->geom_margin[g1], m->geom_margin[g2]);
  if (m->geom_rbound[g1] > 0 && m->geom_rbound[g2] > 0) {
    near = mju_dist3(d->geom_xpos + 3 * g1, d->geom_xpos + 3 * g2) <= m->geom_rbound[g1] + m->geom_rbound[g2] + margin;
  } else {
    const int plane = m->geom_type[g1] == mjGEOM_PLANE ? g1 : g2, other = plane == g1 ? g2 : g1;
    const mjtNum* mat = d->geom_xmat + 9 * plane;
    mjtNum dif[3];
    mju_sub3(dif, d->geom_xpos + 3 * other, d->geom_xpos + 3 * plane);
    near = dif[0] * mat[2] + dif[1] * mat[5] + dif[2] * mat[8] <= margin + m->geom_rbound[other];
  }
  if (near) counts.second += 1;
  return 0;
}

void classify_bodies(const mjModel* m, const sim::Workcell& wc) {
  pair_stats = {};
  pair_stats.kind_of_body.assign(static_cast<std::size_t>(m->nbody), "static");
  for (int b = 1; b < m->nbody; ++b) {
    const std::string name = mj_id2name(m, mjOBJ_BODY, b) ? mj_id2name(m, mjOBJ_BODY, b) : "";
    if (name.rfind("rx60", 0) == 0 && m->body_weldid[b] != 0) pair_stats.kind_of_body[b] = "arm";
    if (name.rfind("pg70", 0) == 0 || name.rfind("ftacl", 0) == 0 || name == "tool_mount" || name == "tool_payload")
      pair_stats.kind_of_body[b] = "gripper";
  }
  for (int body : wc.object_body) pair_stats.kind_of_body[static_cast<std::size_t>(body)] = "object";
}

void print_pair_stats(const std::string& name, double steps) {
  std::printf("%-28s geom pairs per step past the filter / past the bounding test:", name.c_str());
  for (const auto& [kind, counts] : pair_stats.by_kind)
    std::printf(" %s %.0f/%.0f", kind.c_str(), counts.first / steps, counts.second / steps);
  std::printf("\n%-28s object-object geom pairs per step by body pair:", name.c_str());
  for (const auto& [bodies, count] : pair_stats.object_pairs)
    if (count / steps >= 1) std::printf(" %s %.0f", bodies.c_str(), count / steps);
  std::printf("\n");
}

mjtNum timer_now_us() {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void print_stage_shares(const std::string& name, const mjData* d) {
  const double total = d->timer[mjTIMER_STEP].duration;
  if (total <= 0) return;
  const std::pair<const char*, int> stages[] = {
      {"kinematics", mjTIMER_POS_KINEMATICS}, {"inertia", mjTIMER_POS_INERTIA}, {"collision", mjTIMER_POS_COLLISION}, {"broad_phase", mjTIMER_COL_BROAD}, {"narrow_phase", mjTIMER_COL_NARROW},
      {"make_constraints", mjTIMER_POS_MAKE}, {"project", mjTIMER_POS_PROJECT}, {"velocity", mjTIMER_VELOCITY},
      {"actuation", mjTIMER_ACTUATION},       {"advance", mjTIMER_ADVANCE}, {"solver", mjTIMER_CONSTRAINT}};
  std::printf("%-28s stage shares of %d steps, %.1f us/step:", name.c_str(), d->timer[mjTIMER_STEP].number,
              total / std::max(1, d->timer[mjTIMER_STEP].number));
  for (const auto& [label, timer] : stages) std::printf(" %s %.1f%%", label, 100.0 * d->timer[timer].duration / total);
  std::printf("\n");
}

// Trial 0 of a scenario as the runner makes it (harness::run_workcell and a
// harness::TrialWorker, as in runner.cpp), without images.
struct Trial {
  harness::Scenario scenario;
  const harness::Experiment* experiment = nullptr;
  harness::Params params;
  sim::Workcell workcell;
  std::unique_ptr<harness::TrialWorker> worker;  // refers to the members above: a Trial stays where it is made

  Trial(const Trial&) = delete;
  Trial& operator=(const Trial&) = delete;
  Trial(const std::string& file, int attempts, const std::vector<std::pair<std::string, double>>& options) {
    scenario = harness::load_scenario(file);
    experiment = experiments::builtin_registry().find(scenario.experiment);
    if (!experiment) throw std::runtime_error(file + ": unknown experiment");
    if (attempts > 0 && scenario.experiment == "random_grasp") scenario.params["attempts"] = double(attempts);
    params = harness::validate_against(scenario, *experiment);
    workcell = harness::run_workcell(scenario, *experiment, params, scenario.seed);
    if (!options.empty()) {
      mjModel* copy = mj_copyModel(nullptr, workcell.model.get());
      for (const auto& [key, value] : options) {
        if (key == "object_condim") {
          for (int body : workcell.object_body)
            for (int g = copy->body_geomadr[body]; g < copy->body_geomadr[body] + copy->body_geomnum[body]; ++g)
              copy->geom_condim[g] = static_cast<int>(value);
        } else {
          set_option(copy, key, value);
        }
      }
      workcell.model = sim::ModelPtr(copy, [](const mjModel* m) { mj_deleteModel(const_cast<mjModel*>(m)); });
    }
    worker = std::make_unique<harness::TrialWorker>(scenario, params, workcell, scenario.seed);
  }
  // Trial 0 from its start (data reset, engine reseeded); valid until the next call.
  harness::TrialContext& context() { return worker->begin_trial(0); }
};

struct Row {
  std::string scene, outcome;
  double sim = 0, wall = 0, cpu = 0, plan_wall = 0;
  double detector_force = -1, detector_torque = -1;  // max |F_d|, |T_d| while armed
};

void print_row(const Row& r) {
  char cpu[32] = "     -";
  if (r.cpu >= 0) std::snprintf(cpu, sizeof cpu, "%6.3f", r.cpu);
  std::printf("%-28s %-13s sim %6.2f s  wall %6.3f s  cpu %s s  plan %6.3f s  RTF %5.1f  |F_d| %5.2f N  |T_d| %5.3f N m\n",
              r.scene.c_str(), r.outcome.c_str(), r.sim, r.wall + r.plan_wall, cpu, r.plan_wall,
              r.sim / (r.wall + r.plan_wall), r.detector_force, r.detector_torque);
}

std::vector<Row> run_random(Trial& t, const std::string& name, Row& setup) {
  auto& ctx = t.context();
  const auto p = harness::read_params<experiments::RandomGraspExperimentParams>(t.params);
  double w0 = wall_now(), c0 = thread_cpu_now();
  skills::RobotSession robot(ctx.stepper, robot::kHome);
  Rng sensor_noise(ctx.seed, "ft_noise");
  auto settings = p.exploring.exploration;
  experiments::prepare_grasping(ctx, robot, p.exploring.setup, settings.attempt.detector, sensor_noise);
  setup = {name, "set-up", ctx.data->time, wall_now() - w0, thread_cpu_now() - c0, 0};

  strategies::RandomStrategy strategy(p.strategy);
  const auto cell = experiments::cell_collision_world(ctx, p.exploring.setup);
  for (auto& t : ctx.data->timer) t = {};
  step_stats = {};
  mjcb_control = count_step;
  if (count_pairs) {
    classify_bodies(ctx.model(), ctx.workcell);
    mjcb_contactfilter = counting_filter;
  }
  w0 = wall_now();
  c0 = thread_cpu_now();
  const auto result = skills::explore(ctx, robot, strategy, settings, cell, sensor_noise);
  const double explore_wall = wall_now() - w0, explore_cpu = thread_cpu_now() - c0;
  mjcb_control = nullptr;
  if (mjcb_contactfilter) print_pair_stats(name, step_stats.steps);
  mjcb_contactfilter = nullptr;
  if (mjcb_time) print_stage_shares(name, ctx.data);
  std::printf("%-28s per step: %.1f contacts, %.1f constraint rows, %.2f solver iterations\n", name.c_str(),
              step_stats.ncon / step_stats.steps, step_stats.nefc / step_stats.steps, step_stats.iter / step_stats.steps);
  double execute_wall = 0;
  for (const auto& a : result.attempts) execute_wall += a.execute_wall_seconds;
  // What the cycles spent outside execution (planning every hypothesis drawn,
  // accepted or not), shared out evenly over the attempts.
  const double plan_per_attempt = (explore_wall - execute_wall) / std::max<std::size_t>(1, result.attempts.size());
  std::vector<Row> rows;
  for (const auto& a : result.attempts) {
    // Thread CPU of one attempt is not recorded inside execute_grasp (-1);
    // the summary line gives the whole cycle's.
    rows.push_back({name, a.outcome, a.sim_seconds, a.execute_wall_seconds, -1, plan_per_attempt, a.detector_max_force,
                    a.detector_max_torque});
    std::string phases;
    for (const auto& [phase, sec] : a.phase_sim_seconds) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " %s %.2f", phase.c_str(), sec);
      phases += buf;
    }
    print_row(rows.back());
    std::printf("    phases (sim s):%s\n", phases.c_str());
  }
  std::printf("%-28s exploration: %zu attempts, wall %.3f s, thread cpu %.3f s, sim %.2f s\n", name.c_str(),
              result.attempts.size(), explore_wall, explore_cpu, ctx.data->time - setup.sim);
  return rows;
}

// Any other grasping experiment: its own trial, run twice on the same seed,
// once only up to the end of the set-up (prepare_grasping, with which every
// grasping trial starts); the difference is the attempts. A scripted_grasp
// trial records its one attempt ("attempt"); an exploration (grasp_reflex,
// circle_grasp, box_grasp) records the list ("attempts") but no wall time per
// attempt, so the exploration's wall and CPU time (perception, planning and
// execution) are shared out over its attempts by their simulated seconds.
std::vector<Row> run_whole_trial(Trial& t, const std::string& name, Row& setup) {
  // Set-up only.
  {
    auto& ctx = t.context();
    const double w0 = wall_now(), c0 = thread_cpu_now();
    skills::RobotSession robot(ctx.stepper, robot::kHome);
    Rng sensor_noise(ctx.seed, "ft_noise");
    auto grasping = harness::read_params<experiments::AttemptParams>(t.params);
    experiments::prepare_grasping(ctx, robot, grasping.setup, grasping.attempt.detector, sensor_noise);
    setup = {name, "set-up", ctx.data->time, wall_now() - w0, thread_cpu_now() - c0, 0};
  }
  auto& ctx = t.context();
  step_stats = {};
  mjcb_control = count_step;
  const double w0 = wall_now(), c0 = thread_cpu_now();
  const auto result = t.experiment->run_trial(ctx);
  const double wall = wall_now() - w0, cpu = thread_cpu_now() - c0;
  mjcb_control = nullptr;
  if (result.status != harness::TrialStatus::ok)
    throw std::runtime_error(name + ": the trial ended " + std::string(harness::to_string(result.status)) + ": " +
                             result.message);
  std::printf("%-28s per step (set-up and attempts): %.1f contacts, %.1f constraint rows, %.2f solver iterations\n",
              name.c_str(), step_stats.ncon / step_stats.steps, step_stats.nefc / step_stats.steps,
              step_stats.iter / step_stats.steps);
  const auto row_of = [&](const nlohmann::json& a, double sim, double share) {
    return Row{name, a.value("outcome", std::string("?")), sim, share * (wall - setup.wall), share * (cpu - setup.cpu), 0,
               a.value("detector_max_force_n", -1.0), a.value("detector_max_torque_nm", -1.0)};
  };
  std::vector<Row> rows;
  if (result.details.contains("attempt")) {
    rows.push_back(row_of(result.details["attempt"], ctx.data->time - setup.sim, 1.0));
  } else if (result.details.contains("attempts")) {
    double attempts_sim = 0;
    for (const auto& a : result.details["attempts"]) attempts_sim += a.value("sim_seconds", 0.0);
    for (const auto& a : result.details["attempts"]) {
      const double sim = a.value("sim_seconds", 0.0);
      rows.push_back(row_of(a, sim, attempts_sim > 0 ? sim / attempts_sim : 0.0));
    }
  } else {
    throw std::runtime_error(name + ": experiment " + t.experiment->name + " records no grasp attempt");
  }
  for (const auto& r : rows) print_row(r);
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  int attempts = 0;
  std::vector<std::string> files;
  std::vector<std::pair<std::string, double>> options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--attempts" && i + 1 < argc) attempts = std::stoi(argv[++i]);
    else if (a == "--timers") mjcb_time = timer_now_us;
    else if (a == "--pairs") count_pairs = true;
    else if (a == "--opt" && i + 1 < argc) {
      const std::string kv = argv[++i];
      const auto eq = kv.find('=');
      if (eq == std::string::npos) throw std::invalid_argument("--opt KEY=VALUE");
      options.emplace_back(kv.substr(0, eq), std::stod(kv.substr(eq + 1)));
      std::printf("option %s\n", kv.c_str());
    }
    else if (a == "-h" || a == "--help") {
      std::puts("usage: bench_grasp_attempt [--attempts N] [--timers] [--pairs] [--opt KEY=VALUE]... SCENARIO.yaml...");
      return 0;
    } else files.push_back(a);
  }
  if (files.empty()) {
    std::fputs("usage: bench_grasp_attempt [--attempts N] SCENARIO.yaml...\n", stderr);
    return 2;
  }
  std::printf("machine: %s, %ld cores; MuJoCo %s\n", first_line_with("/proc/cpuinfo", "model name").c_str(),
              sysconf(_SC_NPROCESSORS_ONLN), mj_versionString());
  std::printf("load average before: %s\n", load_average().c_str());
  const double busy0 = machine_busy_seconds(), own0 = own_cpu_seconds(), wall0 = wall_now();

  std::vector<double> all_sim, all_wall, all_rtf;
  for (const auto& file : files) {
    const std::string name = std::filesystem::path(file).stem().string();
    Trial t(file, attempts, options);
    {
      const mjOption& o = t.workcell.model->opt;
      std::printf("%-28s model: %d geoms, %d dofs; timestep %g, jacobian %d, solver %d, iterations %d, tolerance %g, "
                  "cone %d, impratio %g, noslip %d\n",
                  name.c_str(), static_cast<int>(t.workcell.model->ngeom), static_cast<int>(t.workcell.model->nv), o.timestep, o.jacobian, o.solver,
                  o.iterations, o.tolerance, o.cone, o.impratio, o.noslip_iterations);
    }
    Row setup;
    const auto rows = t.scenario.experiment == "random_grasp" ? run_random(t, name, setup) : run_whole_trial(t, name, setup);
    if (rows.empty()) {
      std::printf("%-28s no grasp attempt was made (set-up: sim %.2f s, wall %.3f s)\n", name.c_str(), setup.sim, setup.wall);
      continue;
    }
    std::vector<double> sim, wall, rtf;
    for (const auto& r : rows) {
      sim.push_back(r.sim);
      wall.push_back(r.wall + r.plan_wall);
      rtf.push_back(r.sim / (r.wall + r.plan_wall));
    }
    all_sim.insert(all_sim.end(), sim.begin(), sim.end());
    all_wall.insert(all_wall.end(), wall.begin(), wall.end());
    all_rtf.insert(all_rtf.end(), rtf.begin(), rtf.end());
    std::printf("%-28s set-up: sim %.2f s, wall %.3f s (cpu %.3f s)\n", name.c_str(), setup.sim, setup.wall, setup.cpu);
    // The detector's margin on motions that met nothing (as the exploration
    // metrics report it): the arm's own acceleration peaks against the limits.
    const auto limits = harness::read_params<experiments::AttemptParams>(t.params).attempt.detector;
    double peak_force = 0, peak_torque = 0;
    for (const auto& r : rows)
      if (r.outcome != "collision") {
        peak_force = std::max(peak_force, r.detector_force);
        peak_torque = std::max(peak_torque, r.detector_torque);
      }
    std::printf("%-28s detector peaks without a collision: |F_d| %.2f N (margin %.2f N to L_force %.1f), |T_d| %.3f N m "
                "(margin %.3f to L_torque %.2f)\n",
                name.c_str(), peak_force, limits.limit_force - peak_force, limits.limit_force, peak_torque,
                limits.limit_torque - peak_torque, limits.limit_torque);
    std::printf("%-28s MEDIAN of %zu attempts: sim %.2f s  wall %.3f s  RTF %.1f  (max wall %.3f s)\n", name.c_str(),
                rows.size(), median(sim), median(wall), median(rtf), *std::max_element(wall.begin(), wall.end()));
    std::fflush(stdout);
  }
  const double elapsed = wall_now() - wall0;
  const double others = (machine_busy_seconds() - busy0) - (own_cpu_seconds() - own0);
  std::printf("ALL MEDIAN of %zu attempts: sim %.2f s  wall %.3f s  RTF %.1f\n", all_sim.size(), median(all_sim),
              median(all_wall), median(all_rtf));
  std::printf("load average after: %s; other processes used %.0f %% of one core meanwhile\n", load_average().c_str(),
              100.0 * std::max(0.0, others) / elapsed);
  return 0;
}
