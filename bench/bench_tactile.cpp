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
// which callgrind_annotate --inclusive=yes lists: kSettledSteps). The names
// end in /iterations:3000, hence the slashes around the case.
//
// Each case also comes as <case>_nomid (MuJoCo's mid-phase off,
// mjDSBL_MIDPHASE: every geom of one body against every geom of the other,
// what MuJoCo 2.2.2 did), <case>_mjfilter (MuJoCo 4's own geom filter, the
// contype/conaffinity test, instead of sim::contact_filter) and
// <case>_nomid_mjfilter; the five-sided ones also as _capbodies (each inner
// cap in a body of its own, a model edit tried here) and _nofloor (the
// fingers excluded from the floor, which they do not touch here: what the
// two finger-floor body pairs cost). After the timed steps, untimed steps
// from a copy of the state report what a step does: its median time without
// and with MuJoCo's stage timers and each stage's median (µs), the contacts,
// the geom pairs MuJoCo's narrow phase takes (the filter's calls) with and
// without the mid-phase, the body pairs the broad phase keeps, and the
// bounding-volume nodes the mid-phase tested. The timed steps run without
// MuJoCo's timer callback, so that callgrind counts the step alone (with it,
// every step costs about 1.1 k instructions more).
//
// Usage: bench_tactile [--list_pairs] [Google Benchmark flags]
//   --list_pairs: print each case's bodies, its geom pairs a step by body
//   pair, and the contacts of each tactile geom with 17 digits (stderr), so
//   that two cases can be compared to the bit.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "sim/contact_filter.hpp"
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
// The untimed steps the counters average over.
constexpr int kCountedSteps = 200;

bool list_pairs = false;

// The timed steps, in a function of their own that callgrind can count.
[[gnu::noinline]] void settled_steps(const mjModel* m, mjData* d, int n) {
  for (int i = 0; i < n; ++i) mj_step(m, d);
}

// How a case runs: MuJoCo's mid-phase on or off, and which contact filter.
struct Variant {
  std::string suffix;        // of the case's name
  bool midphase = true;
  // sim::contact_filter; or a callback with MuJoCo 4's own geom test alone
  // (mjfilter: what MuJoCo does without a callback; callgrind stops at an
  // instruction it cannot decode in MuJoCo's own path, so the figures use this)
  bool our_filter = true;
  bool caps_in_own_bodies = false;  // a bench-only model edit: each inner cap in a massless body of its own
  // A diagnostic, not a cut: the fingers excluded from the world body (the
  // floor), which they do not touch in these squeezes, so that the state is
  // the same and the difference is what the two finger-floor body pairs cost.
  bool fingers_without_floor = false;
};

// Each inner cap geom of the tactile fingers in a body of its own, welded to
// the finger at its origin (so its frame and the element frames are the
// finger's), with no mass (the finger's explicit <inertial> has the caps').
// Every body pair is then one geom against one, which MuJoCo collides
// without the mid-phase's tree traversal.
std::string exclude_fingers_from_floor(std::string xml) {
  const std::size_t end = xml.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("exclude_fingers_from_floor: no </mujoco>");
  xml.insert(end, "  <contact>\n    <exclude body1=\"world\" body2=\"pg70_finger_pos\"/>\n"
                  "    <exclude body1=\"world\" body2=\"pg70_finger_neg\"/>\n  </contact>\n");
  return xml;
}

std::string caps_in_own_bodies(std::string xml) {
  std::size_t at = 0;
  int edited = 0;
  while ((at = xml.find("<geom name=\"tac_f", at)) != std::string::npos) {
    const std::size_t end = xml.find("/>", at) + 2;
    std::string geom = xml.substr(at, end - at);
    if (geom.find("_inner_") == std::string::npos) { at = end; continue; }
    const std::size_t name_end = geom.find('"', 12);
    const std::string name = geom.substr(12, name_end - 12);
    geom.insert(geom.size() - 2, " mass=\"0\"");
    const std::string body = "<body name=\"" + name + "_body\">" + geom + "</body>";
    xml.replace(at, end - at, body);
    at += body.size();
    ++edited;
  }
  if (edited != 8) throw std::runtime_error("caps_in_own_bodies: found " + std::to_string(edited) + " inner caps, not 8");
  return xml;
}

using ModelOwner = std::unique_ptr<mjModel, decltype(&mj_deleteModel)>;

struct Grasp {
  sim::Workcell cell;
  ModelOwner model{nullptr, mj_deleteModel};  // the cell's, with the variant's options
  sim::DataPtr data;
};

// MuJoCo 4's built-in geom filter: the bitmask (same-body, weld and parent
// pairs it drops per body pair, in its broad phase).
int mujoco_geom_filter(const mjModel* m, mjData*, int g1, int g2) {
  return !(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1]);
}

// The contact filter a case runs with, set for its whole life (the squeeze
// too, so that the settled state is the one that filter gives).
class FilterScope {
 public:
  explicit FilterScope(bool ours) : installed_(mjcb_contactfilter) {
    mjcb_contactfilter = ours ? sim::contact_filter : mujoco_geom_filter;
  }
  ~FilterScope() { mjcb_contactfilter = installed_; }
  FilterScope(const FilterScope&) = delete;
  FilterScope& operator=(const FilterScope&) = delete;

 private:
  mjfConFilt installed_;
};

// The gripper 13.5 cm above the TCP, tool down, closed on `object` with a
// constant drive force, settled: the box at 50 mm, the mug at 65 mm, the
// bottle at 185 mm (its neck; the jaws stop on its wider cap).
Grasp squeeze(const std::string& robot, const std::string& object, const Variant& variant) {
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
  Grasp g{sim::make_workcell(spec, 1), ModelOwner(nullptr, mj_deleteModel), nullptr};
  if (variant.caps_in_own_bodies) g.cell.model = sim::compile_mjcf(caps_in_own_bodies(g.cell.xml));
  if (variant.fingers_without_floor) g.cell.model = sim::compile_mjcf(exclude_fingers_from_floor(g.cell.xml));
  g.model.reset(mj_copyModel(nullptr, g.cell.model.get()));
  if (!variant.midphase) g.model->opt.disableflags |= mjDSBL_MIDPHASE;
  const mjModel* m = g.model.get();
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

// The geom pairs MuJoCo hands its narrow phase: the contact filter is called
// for each one that has a collision function (mj_collideGeoms), whichever
// filter decides. Counted by a filter that passes the decision on.
struct PairCount {
  mjfConFilt decide = nullptr;  // the case's filter; nullptr: MuJoCo's own bitmask test
  long long geom_pairs = 0;
  std::map<std::pair<int, int>, long long> by_body_pair;
};
PairCount* counting = nullptr;

int counting_filter(const mjModel* m, mjData* d, int g1, int g2) {
  ++counting->geom_pairs;
  const int b1 = m->geom_bodyid[g1], b2 = m->geom_bodyid[g2];
  ++counting->by_body_pair[{std::min(b1, b2), std::max(b1, b2)}];
  return counting->decide ? counting->decide(m, d, g1, g2) : mujoco_geom_filter(m, d, g1, g2);
}

struct StepCounts {
  PairCount pairs;
  double contacts = 0, rows = 0, bvh_nodes_tested = 0;
  // Each stage's median time over the steps (µs): on a shared machine a step
  // now and then waits for the CPU, which would dominate a mean.
  double median_us[mjNTIMER] = {};
};

// kCountedSteps untimed steps from a copy of `d`, with or without the
// mid-phase: the pairs, contacts, tested nodes and stage timers per step.
StepCounts count_steps(mjModel* m, const mjData* d, bool midphase, mjfConFilt filter) {
  StepCounts out;
  out.pairs.decide = filter;
  sim::DataPtr copy(mj_copyData(nullptr, m, d));
  mjData* c = copy.get();
  const int disable = m->opt.disableflags;
  const mjtByte bvactive = m->vis.global.bvactive;
  m->opt.disableflags = midphase ? disable & ~mjDSBL_MIDPHASE : disable | mjDSBL_MIDPHASE;
  m->vis.global.bvactive = 1;  // MuJoCo marks each node the mid-phase tests
  for (int t = 0; t < mjNTIMER; ++t) c->timer[t] = {0, 0};
  const mjfConFilt installed = mjcb_contactfilter;
  counting = &out.pairs;
  mjcb_contactfilter = counting_filter;
  mjcb_time = now_us;
  long long nodes = 0, contacts = 0, rows = 0;
  std::vector<double> stage_us[mjNTIMER];
  for (int i = 0; i < kCountedSteps; ++i) {
    mjtNum before[mjNTIMER];
    for (int t = 0; t < mjNTIMER; ++t) before[t] = c->timer[t].duration;
    mj_step(m, c);
    for (int t = 0; t < mjNTIMER; ++t) stage_us[t].push_back(c->timer[t].duration - before[t]);
    for (int b = 0; b < m->nbvh; ++b) nodes += c->bvh_active[b];
    contacts += c->ncon, rows += c->nefc;
  }
  mjcb_time = nullptr;
  mjcb_contactfilter = installed;
  counting = nullptr;
  m->opt.disableflags = disable;
  m->vis.global.bvactive = bvactive;
  out.contacts = static_cast<double>(contacts) / kCountedSteps;
  out.rows = static_cast<double>(rows) / kCountedSteps;
  out.bvh_nodes_tested = static_cast<double>(nodes) / kCountedSteps;
  for (int t = 0; t < mjNTIMER; ++t) {
    auto mid = stage_us[t].begin() + kCountedSteps / 2;
    std::nth_element(stage_us[t].begin(), mid, stage_us[t].end());
    out.median_us[t] = *mid;
  }
  return out;
}

// The contacts of each tactile geom (what the readings are computed from):
// their number, and their summed positions and forces (world), printed with
// 17 digits so that two cases can be compared to the bit.
void print_tactile_contacts(const mjModel* m, const mjData* d, const tactile::TactileSensors& sensors) {
  std::set<int> tactile_geoms;  // the inner caps and the shells
  for (const auto& e : sensors.elements()) tactile_geoms.insert(e.tip_geom);
  for (int g : tactile_geoms) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    int n = 0;
    mjtNum pos[3] = {0, 0, 0}, force[3] = {0, 0, 0};
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& k = d->contact[c];
      if (k.geom[0] != g && k.geom[1] != g) continue;
      mjtNum local[6], world[3];
      mj_contactForce(m, d, c, local);
      mju_mulMatTVec3(world, k.frame, local);  // the force on geom[1], world
      const mjtNum sign = k.geom[1] == g ? 1 : -1;
      for (int j = 0; j < 3; ++j) pos[j] += k.pos[j], force[j] += sign * world[j];
      ++n;
    }
    if (n)
      std::fprintf(stderr, "  tactile geom %-22s %d contacts, at %.17g %.17g %.17g, force %.17g %.17g %.17g\n", name, n, pos[0], pos[1],
                   pos[2], force[0], force[1], force[2]);
  }
}

// The median time of one step (µs) over kCountedSteps untimed steps from a
// copy of `d`, without MuJoCo's timer callback (whose calls inside the step
// would add the same few tenths of a µs to every case).
double median_step_us(const mjModel* m, const mjData* d) {
  sim::DataPtr copy(mj_copyData(nullptr, m, d));
  std::vector<double> us;
  for (int i = 0; i < kCountedSteps; ++i) {
    const mjtNum start = now_us();
    mj_step(m, copy.get());
    us.push_back(now_us() - start);
  }
  auto mid = us.begin() + kCountedSteps / 2;
  std::nth_element(us.begin(), mid, us.end());
  return *mid;
}

std::string body_name(const mjModel* m, int b) {
  const char* name = mj_id2name(m, mjOBJ_BODY, b);
  return name ? name : "body " + std::to_string(b);
}

void BM_StepSqueezing(benchmark::State& state, const std::string& name, const std::string& robot,
                      const std::string& object, const Variant& variant) {
  sim::install_contact_filter();  // now, so that compiling the model does not set it again over the scope's
  FilterScope filter(variant.our_filter);
  Grasp g = squeeze(robot, object, variant);
  mjModel* m = g.model.get();
  mjData* d = g.data.get();
  for (auto _ : state) settled_steps(m, d, 1);

  // What a step does, from here on (untimed).
  const StepCounts as_run = count_steps(m, d, variant.midphase, mjcb_contactfilter);
  const StepCounts all_pairs = count_steps(m, d, false, mjcb_contactfilter);
  const StepCounts with_mid = count_steps(m, d, true, mjcb_contactfilter);
  // Where a step's time goes (MuJoCo's stage timers, median µs per step).
  auto per_step = [&](int t) { return as_run.median_us[t]; };
  state.counters["step_median_us"] = median_step_us(m, d);  // without the stage timers
  state.counters["step_us"] = per_step(mjTIMER_STEP);
  state.counters["kinematics_us"] = per_step(mjTIMER_POS_KINEMATICS);
  state.counters["collision_us"] = per_step(mjTIMER_POS_COLLISION);
  state.counters["broad_us"] = per_step(mjTIMER_COL_BROAD);
  state.counters["narrow_us"] = per_step(mjTIMER_COL_NARROW);  // the mid-phase's too
  state.counters["make_us"] = per_step(mjTIMER_POS_MAKE);
  state.counters["solver_us"] = per_step(mjTIMER_CONSTRAINT);
  state.counters["nbody"] = m->nbody;
  state.counters["ngeom"] = m->ngeom;
  state.counters["nbvh"] = static_cast<double>(m->nbvh);
  state.counters["contacts"] = as_run.contacts;
  state.counters["rows"] = as_run.rows;
  // Body pairs the broad phase keeps (after contype/conaffinity and the
  // excludes): with the mid-phase off, each gives all its geom pairs to the
  // narrow phase. Then the geom pairs with the mid-phase off and on, and the
  // nodes it tests.
  state.counters["body_pairs_broad"] = static_cast<double>(all_pairs.pairs.by_body_pair.size());
  state.counters["geom_pairs_all"] = static_cast<double>(all_pairs.pairs.geom_pairs) / kCountedSteps;
  state.counters["geom_pairs_mid"] = static_cast<double>(with_mid.pairs.geom_pairs) / kCountedSteps;
  state.counters["bvh_nodes_tested"] = with_mid.bvh_nodes_tested;
  tactile::TactileSensors sensors(m, tactile::MicronavParams{}, 1);
  int reading = 0;
  double force = 0;
  for (const auto& r : sensors.read(d, nullptr)) reading += r.element_force() > 0, force += r.element_force();
  state.counters["elements_reading"] = reading;
  if (list_pairs) {
    std::fprintf(stderr, "%s: geom pairs a step by body pair, mid-phase off / on; contacts %.1f; force read %.17g N\n",
                 name.c_str(), as_run.contacts, force);
    print_tactile_contacts(m, d, sensors);
    std::fprintf(stderr, "  bodies (geoms, bounding volumes); %lld static and %lld dynamic volumes, %d meshes:",
                 static_cast<long long>(m->nbvhstatic), static_cast<long long>(m->nbvhdynamic), static_cast<int>(m->nmesh));
    for (int b = 0; b < m->nbody; ++b)
      std::fprintf(stderr, " %s (%d, %d)", body_name(m, b).c_str(), m->body_geomnum[b], m->body_bvhnum[b]);
    std::fprintf(stderr, "\n");
    for (const auto& [bodies, n] : all_pairs.pairs.by_body_pair) {
      const auto on = with_mid.pairs.by_body_pair.find(bodies);
      std::fprintf(stderr, "  %-22s %-22s %6.1f %6.1f\n", body_name(m, bodies.first).c_str(),
                   body_name(m, bodies.second).c_str(), static_cast<double>(n) / kCountedSteps,
                   on == with_mid.pairs.by_body_pair.end() ? 0.0 : static_cast<double>(on->second) / kCountedSteps);
    }
  }
}

void BM_ReadAllElements(benchmark::State& state) {
  Grasp g = squeeze("cartesian_pg70_tactile", "mug", Variant{});
  tactile::TactileSensors sensors(g.model.get(), tactile::MicronavParams{}, 1);
  Rng noise(1, "bench");
  for (auto _ : state) benchmark::DoNotOptimize(sensors.read(g.data.get(), &noise));
  state.counters["elements"] = static_cast<double>(sensors.elements().size());
}

void register_cases() {
  const std::vector<Variant> variants = {
      {"", true, true},
      {"_nomid", false, true},
      {"_mjfilter", true, false},
      {"_nomid_mjfilter", false, false},
      {"_capbodies", true, true, true},
      {"_nofloor", true, true, false, true}};
  for (const auto& v : variants)
    for (const char* object : {"box", "mug", "bottle"})
      for (const auto& [fingers, robot] : {std::pair{"plain", "cartesian_pg70"}, {"tactile", "cartesian_pg70_tactile"}}) {
        if (v.caps_in_own_bodies && std::string(fingers) == "plain") continue;  // no caps
        const std::string name = std::string(fingers) + "_" + object + v.suffix;
        benchmark::RegisterBenchmark(("BM_StepSqueezing/" + name).c_str(), BM_StepSqueezing, name, std::string(robot),
                                     std::string(object), v)
            ->Iterations(kSettledSteps);
      }
  benchmark::RegisterBenchmark("BM_ReadAllElements", BM_ReadAllElements)->MinTime(0.5);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--list_pairs") == 0) list_pairs = true;
    else args.push_back(argv[i]);
  }
  int n = static_cast<int>(args.size());
  register_cases();
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
