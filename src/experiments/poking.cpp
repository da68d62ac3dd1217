// `poking` ([E] Omrčen and Ude, seed lines 981-1019; deliverable §4.1): a
// free cylindrical finger pokes a planar polygon; three networks learn the
// motion (dx, dy, dθ) from (contact point, angle); their inverse (NLopt)
// pushes the object along a path with and without feedback and online
// updating. The outcomes come from the rendered top view (`measurement:
// image`) or the truth (`oracle`); the truth always scores.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "experiments/experiments.hpp"
#include "experiments/poking_arm.hpp"
#include "harness/typed_params.hpp"
#include "learning/control.hpp"
#include "learning/poke_exploration.hpp"
#include "learning/quasi_static.hpp"

namespace oac::experiments {

namespace {

using namespace oac::learning;

// Who executes the control pokes (`pusher:`).
enum class Pusher { free_finger, arm };
constexpr std::array<Choice<Pusher>, 2> kPusherNames{{{"free", Pusher::free_finger}, {"arm", Pusher::arm}}};

// `train_shape` may also be empty: the model is learned on `shape` itself.
std::vector<std::string> train_shape_choices() {
  std::vector<std::string> choices = shape_names();
  choices.insert(choices.begin(), "");
  return choices;
}

// The parameters of a poking run. The world, the networks' training and the
// path follower are the learning library's own settings, bound by name; their
// defaults are the declared ones.
struct PokingParams {
  PokingWorldSpec world;  // shape, support, mass, friction, finger_friction, com_offset_*, push_length, push_speed
  std::string train_shape;
  std::string path = "line";
  Measurement measurement = Measurement::Image;
  PokeExploration exploration = PokeExploration::random;
  Pusher pusher = Pusher::free_finger;
  double angle_max_deg = 57.3;
  int test_pokes = 150;
  int arm_test_pokes = 30;
  int train_pokes = 200;
  std::string curve_pokes = "10,25,50,100,200";
  bool learning_curves = true;
  bool analytic = true;
  bool track = true;
  // hidden and epochs (follow.train: every fit of the trial trains so),
  // online_epochs, max_pokes, step and the inverse's weights.
  FollowOptions follow;
  int online_initial_pokes = 10;
  int response_points = 40;
  double response_angle_deg = 0.0;

  template <class Visitor>
  void visit(Visitor& v) {
    v("shape", world.shape, {.meaning = "the poked polygon (docs/poking.md)", .source = "ours"}, shape_names());
    v("train_shape", train_shape,
      {.meaning = "shape the control model is learned on (empty: the same; another: generalisation)",
       .source = "ours ([E] left it open)"},
      train_shape_choices());
    v("path", path, {.meaning = "desired path: 30 cm line, quarter arc r = 0.2 m, S-curve", .source = "ours"},
      path_names());
    v("measurement", measurement,
      {.meaning = "outcomes from the rendered top view, or `oracle` (the truth)", .source = "ours"}, kMeasurementNames);
    v("exploration", exploration,
      {.meaning = "pokes the control model learns from: random, systematic or demonstration", .source = "[E]"},
      kPokeExplorationNames);
    v("pusher", pusher,
      {.meaning = "who executes the control pokes: the free finger, or the RX60 with the finger tool (the free "
                  "finger's model transferred)",
       .source = "ours"},
      kPusherNames);
    v("support", world.support,
      {.meaning = "support points: grid (even pressure) or tripod (uneven)", .source = "ours"}, {"grid", "tripod"});
    v("mass", world.mass, {.unit = "kg", .meaning = "object mass", .source = "ours", .min = 0.01, .max = 10});
    v("friction", world.friction,
      {.meaning = "object-table friction coefficient", .source = "ours", .min = 0.05, .max = 1.5});
    v("finger_friction", world.finger_friction,
      {.meaning = "finger-object friction coefficient", .source = "ours", .min = 0.0, .max = 1.5});
    v("com_offset_x", world.com_offset.x(),
      {.unit = "m", .meaning = "centre of mass offset from the area centroid (uneven pressure)", .source = "ours",
       .min = -0.03, .max = 0.03});
    v("com_offset_y", world.com_offset.y(),
      {.unit = "m", .meaning = "centre of mass offset from the area centroid", .source = "ours", .min = -0.03,
       .max = 0.03});
    v("push_length", world.push_length,
      {.unit = "m", .meaning = "finger travel after nominal contact (a poke is a short push)", .source = "ours",
       .min = 0.005, .max = 0.1});
    v("push_speed", world.push_speed,
      {.unit = "m/s", .meaning = "finger speed", .source = "ours", .min = 0.01, .max = 0.5});
    v("angle_max_deg", angle_max_deg,
      {.unit = "deg", .meaning = "push angles in ±this from the inward normal", .source = "ours", .min = 5, .max = 80});
    v("test_pokes", test_pokes, {.meaning = "held-out random pokes", .source = "ours", .min = 10, .max = 5000});
    v("arm_test_pokes", arm_test_pokes,
      {.meaning = "pusher arm: held-out pokes also made by the arm (transfer check; 0: none)", .source = "ours",
       .min = 0, .max = 5000});
    v("train_pokes", train_pokes,
      {.meaning = "exploration pokes of the control model", .source = "ours", .min = 5, .max = 5000});
    v("curve_pokes", curve_pokes, {.meaning = "learning curve sizes (comma separated)", .source = "ours"});
    v("learning_curves", learning_curves,
      {.meaning = "measure the learning curves (random vs systematic)", .source = "ours"});
    v("analytic", analytic, {.meaning = "score the quasi-static limit-surface reference", .source = "ours"});
    v("track", track, {.meaning = "run the path-following variants", .source = "ours"});
    v("hidden", follow.train.hidden,
      {.meaning = "units per hidden layer (two layers)", .source = "[E]: two hidden layers; size ours", .min = 2,
       .max = 256});
    v("epochs", follow.train.epochs,
      {.meaning = "Adam epochs of a fresh fit", .source = "ours", .min = 1, .max = 100000});
    v("online_epochs", follow.online_epochs,
      {.meaning = "epochs of each online update", .source = "ours", .min = 1, .max = 10000});
    v("online_initial_pokes", online_initial_pokes,
      {.meaning = "exploration pokes before online learning starts (0: skip that variant)", .source = "ours",
       .min = 0, .max = 1000});
    v("max_pokes", follow.max_pokes, {.meaning = "pokes allowed per path", .source = "ours", .min = 1, .max = 1000});
    v("step", follow.step,
      {.unit = "m", .meaning = "desired displacement per poke", .source = "ours", .min = 0.005, .max = 0.1});
    v("rotation_weight", follow.inverse.rotation_weight,
      {.unit = "m/rad",
       .meaning = "inverse: weight of the rotation error against the position error (0 ignores rotation)",
       .source = "[E]; value ours", .min = 0, .max = 1});
    v("stability_weight", follow.inverse.stability_weight,
      {.unit = "m", .meaning = "inverse: preference for perpendicular pokes",
       .source = "[E]: 'maximum stability'; value ours", .min = 0, .max = 1});
    v("response_points", response_points,
      {.meaning = "contact points of the response sweep (0: none)", .source = "[E] Fig. 2", .min = 0, .max = 1000});
    v("response_angle_deg", response_angle_deg,
      {.unit = "deg", .meaning = "push angle of the response sweep", .source = "[E] Fig. 2", .min = -80, .max = 80});
  }
};

std::vector<int> parse_counts(const std::string& text) {
  std::vector<int> counts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) counts.push_back(std::stoi(item));
  return counts;
}

// Normalised RMSE: per-output RMSE over the test outputs' spread, averaged.
double normalised(const std::array<double, 3>& rms, const std::array<double, 3>& spread) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += rms[k] / std::max(spread[k], 1e-12);
  return s / 3;
}

nlohmann::json xy_list(const std::vector<Vec2>& pts) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

// One poking trial, in the order of [E]: explore and learn (the learning
// curves and the control model), check the model (held-out pokes, the
// quasi-static reference, Fig. 2's response), then control the object along a
// path (Fig. 3) with and without feedback and with online updating. The
// stages share the world, the held-out pokes, the model and the result; they
// run in this order because the networks' stream (model_rng_) is drawn from
// in it.
class PokingTrial {
 public:
  PokingTrial(const PokingParams& p, std::uint64_t seed);
  void measure_learning_curves();
  void train_control_model();
  void score_quasi_static_reference();
  void sweep_response();
  void prepare_path_following();
  void check_arm_transfer();
  void follow_path_variants();
  void report_arm_diagnostics();
  harness::TrialResult finish();

 private:
  Outcome predict(const Poke& q) const { return model_->predict(q); }
  std::array<double, 3> rms_of_model(const Dataset& data) const {
    return rms_error(data, [&](const Poke& q) { return predict(q); });
  }
  FollowResult follow(const std::string& name, PokeModel& m, Dataset& data, bool feedback, bool online,
                      bool free_finger = false);
  void follow_with_few_pokes();

  const PokingParams& p_;
  const std::uint64_t seed_;
  const std::string train_shape_;  // `train_shape`, empty resolved to `shape`
  const double angle_max_;         // rad
  const bool on_arm_;
  PokingWorld world_;
  const Pose2 home_{};
  Rng model_rng_;
  int poke_count_ = 0;
  harness::TrialResult r_;
  // The held-out pokes on the object being controlled: their measured
  // outcomes (what the learner sees), the truth, and the measured outcomes'
  // spread every normalised error divides by.
  std::vector<Poke> test_pokes_;
  Dataset test_, test_truth_;
  std::array<double, 3> spread_{};
  // The control model and what it learned from, on the training shape.
  std::unique_ptr<PokingWorld> train_world_;
  PokingWorld* explorer_ = &world_;
  Dataset train_data_;
  std::optional<PokeModel> model_;
  // Path following.
  Path path_;
  FollowOptions follow_;
  Pose2 path_start_;
  nlohmann::json paths_ = nlohmann::json::object();
  std::unique_ptr<ArmPokingWorld> arm_;
  int arm_pokes_ = 0;
  double arm_wall_ms_ = 0;
};

// Set-up and the held-out pokes: random, on the object being controlled;
// every model is scored against their measured outcome, and the truth is kept
// too.
PokingTrial::PokingTrial(const PokingParams& p, std::uint64_t seed)
    : p_(p),
      seed_(seed),
      train_shape_(p.train_shape.empty() ? p.world.shape : p.train_shape),
      angle_max_(p.angle_max_deg * M_PI / 180.0),
      on_arm_(p.pusher == Pusher::arm),
      world_(p.world, p.measurement),
      model_rng_(seed, "networks") {
  Rng test_rng(seed_, "test");
  test_pokes_ = random_pokes(world_, p_.test_pokes, angle_max_, test_rng);
  test_ = collect(world_, test_pokes_, home_, &test_truth_);
  poke_count_ += static_cast<int>(test_pokes_.size());
  const Outcome m = mean_outcome(test_);
  spread_ = rms_error(test_, [&](const Poke&) { return m; });
}

// Learning curves ([E]: random or systematic exploration): random (prefixes
// of one random sequence) and systematic (a fresh grid per size), error on the
// held-out pokes against pokes used.
void PokingTrial::measure_learning_curves() {
  const auto counts = parse_counts(p_.curve_pokes);
  if (!p_.learning_curves || counts.empty()) return;
  nlohmann::json curves = nlohmann::json::array();
  Rng explore_rng(seed_, "curve_random");
  const int most = *std::max_element(counts.begin(), counts.end());
  const Dataset random_all = collect(world_, random_pokes(world_, most, angle_max_, explore_rng), home_);
  poke_count_ += most;
  for (int n : counts) {
    for (const std::string strategy : {"random", "systematic"}) {
      Dataset data;
      if (strategy == "random") {
        data.assign(random_all.begin(), random_all.begin() + n);
      } else {
        data = collect(world_, systematic_pokes(world_, n, angle_max_), home_);
        poke_count_ += static_cast<int>(data.size());
      }
      PokeModel model(world_.perimeter(), angle_max_);
      model.fit(data, p_.follow.train, model_rng_);
      const auto e = rms_error(test_, [&](const Poke& q) { return model.predict(q); });
      const Outcome mean = mean_outcome(data);
      const auto c = rms_error(test_, [&](const Poke&) { return mean; });
      curves.push_back({{"strategy", strategy}, {"pokes", data.size()}, {"prediction_error", normalised(e, spread_)},
                        {"constant_mean_error", normalised(c, spread_)}, {"rms", e}});
      if (n == counts.back()) r_.metrics["curve_error_" + strategy + "_last"] = normalised(e, spread_);
      if (n == counts.front()) r_.metrics["curve_error_" + strategy + "_first"] = normalised(e, spread_);
    }
  }
  r_.details["learning_curves"] = curves;
}

// The model used for control ([E]: three networks learned from the
// exploration): `exploration` pokes on the training shape (another shape: the
// generalisation study), scored on the held-out pokes against the constant
// mean, and the image measurement's own error.
void PokingTrial::train_control_model() {
  if (train_shape_ != p_.world.shape) {
    PokingWorldSpec spec = p_.world;
    spec.shape = train_shape_;
    train_world_ = std::make_unique<PokingWorld>(spec, p_.measurement);
    explorer_ = train_world_.get();
  }
  Rng explore_rng(seed_, "exploration");
  const auto train_pokes = exploration_pokes(p_.exploration, *explorer_, p_.train_pokes, angle_max_, explore_rng);
  train_data_ = collect(*explorer_, train_pokes, home_);
  poke_count_ += static_cast<int>(train_pokes.size());
  // The networks see arc length as a fraction of the perimeter, so a model of
  // another shape maps its boundary onto this one's by that fraction.
  model_.emplace(explorer_->perimeter(), angle_max_);
  const auto t0 = std::chrono::steady_clock::now();
  model_->fit(train_data_, p_.follow.train, model_rng_);
  r_.metrics["wall_train_ms"] = elapsed_ms(t0);
  model_->set_perimeter(world_.perimeter());
  const auto e = rms_of_model(test_);
  const Outcome mean = mean_outcome(train_data_);
  const auto c = rms_error(test_, [&](const Poke&) { return mean; });
  const auto et = rms_of_model(test_truth_);
  r_.metrics["prediction_error"] = normalised(e, spread_);
  r_.metrics["prediction_error_dx"] = e[0];
  r_.metrics["prediction_error_dy"] = e[1];
  r_.metrics["prediction_error_dtheta"] = e[2];
  r_.metrics["prediction_error_truth"] = normalised(et, spread_);
  r_.metrics["constant_mean_error"] = normalised(c, spread_);
  r_.metrics["constant_mean_error_dx"] = c[0];
  r_.metrics["constant_mean_error_dy"] = c[1];
  r_.metrics["constant_mean_error_dtheta"] = c[2];
  double se = 0;
  for (std::size_t i = 0; i < test_.size(); ++i)
    se += std::pow(test_[i].outcome.dx - test_truth_[i].outcome.dx, 2) +
          std::pow(test_[i].outcome.dy - test_truth_[i].outcome.dy, 2);
  r_.metrics["measurement_error_m"] = std::sqrt(se / std::max<std::size_t>(1, test_.size()));
}

// The quasi-static reference (docs/poking.md: a limit surface from the
// supports' loads at rest; not in [E]), against the true outcomes.
void PokingTrial::score_quasi_static_reference() {
  if (!p_.analytic) return;
  world_.reset(home_);
  QuasiStaticSetup qs;
  qs.shape = &world_.shape();
  qs.supports = world_.support_loads();
  qs.finger_friction = p_.world.finger_friction;
  qs.finger_radius = world_.spec().finger_radius;
  qs.approach = world_.spec().approach;
  qs.push_length = world_.spec().push_length;
  const auto a = rms_error(test_truth_, [&](const Poke& q) { return quasi_static_poke(qs, q); });
  r_.metrics["analytic_error"] = normalised(a, spread_);
  r_.metrics["analytic_error_dx"] = a[0];
  r_.metrics["analytic_error_dy"] = a[1];
  r_.metrics["analytic_error_dtheta"] = a[2];
}

// [E] Fig. 2: actual and learned response over the contact point.
void PokingTrial::sweep_response() {
  const int n = p_.response_points;
  if (n <= 0) return;
  nlohmann::json fig2 = nlohmann::json::array();
  for (int i = 0; i < n; ++i) {
    const Poke q{(i + 0.5) * world_.perimeter() / n, p_.response_angle_deg * M_PI / 180.0};
    if (!world_.feasible(q)) continue;
    world_.reset(home_);
    const PokeRecord rec = world_.poke(q, world_.measure());
    ++poke_count_;
    const Outcome l = predict(q);
    fig2.push_back({{"s", q.s}, {"angle", q.angle}, {"actual", {rec.measured.dx, rec.measured.dy, rec.measured.dtheta}},
                    {"truth", {rec.truth.dx, rec.truth.dy, rec.truth.dtheta}}, {"learned", {l.dx, l.dy, l.dtheta}}});
  }
  r_.details["response"] = fig2;
}

// Control along the path ([E] Fig. 3). `pusher: arm`: the same model, inverse
// and controller drive the RX60 with the finger tool
// (experiments/poking_arm.hpp); the model learned with the free finger is
// transferred ([E]'s free finger learns, the robot executes).
void PokingTrial::prepare_path_following() {
  path_ = make_path(p_.path);
  follow_ = p_.follow;
  follow_.angle_max = angle_max_;
  path_start_ = Pose2{path_.points.front().x(), path_.points.front().y(), 0.0};
  paths_["desired"] = xy_list(path_.points);
  if (on_arm_) arm_ = std::make_unique<ArmPokingWorld>(p_.world, p_.measurement);
}

// One run along the path from its start, by the arm under `pusher: arm`
// unless `free_finger`; recorded in details "paths" under `name`, which also
// names its random stream.
FollowResult PokingTrial::follow(const std::string& name, PokeModel& m, Dataset& data, bool feedback, bool online,
                                 bool free_finger) {
  FollowOptions o = follow_;
  o.feedback = feedback;
  o.online = online;
  Rng rng(seed_, name.c_str());
  PokeScene* scene = &world_;
  if (on_arm_ && !free_finger) {
    arm_->reset(path_start_);
    scene = arm_.get();
  } else {
    world_.reset(path_start_);
  }
  const auto t0 = std::chrono::steady_clock::now();
  const FollowResult fr = follow_path(*scene, m, data, path_, o, rng);
  if (scene == arm_.get()) {
    arm_pokes_ += static_cast<int>(fr.pokes.size());
    arm_wall_ms_ += elapsed_ms(t0);
  }
  poke_count_ += static_cast<int>(fr.pokes.size());
  paths_[name] = {{"object", xy_list(fr.object_path)}, {"finger", xy_list(fr.finger_path)},
                  {"pokes", fr.pokes.size()},          {"tracking_error_mean_m", fr.tracking_error_mean},
                  {"final_error_m", fr.final_error},   {"lost", fr.lost}};
  return fr;
}

// Transfer (`pusher: arm`, docs/poking.md "Execution on the RX60"): held-out
// pokes made by the arm, against the free finger's outcome of the same poke
// and against the transferred model.
void PokingTrial::check_arm_transfer() {
  if (!on_arm_ || p_.arm_test_pokes <= 0) return;
  const std::size_t n = std::min<std::size_t>(test_pokes_.size(), p_.arm_test_pokes);
  Dataset arm_test, arm_truth, free_truth(test_truth_.begin(), test_truth_.begin() + n);
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < n; ++i) {
    arm_->reset(home_);
    const PokeRecord rec = arm_->execute(test_pokes_[i], arm_->measure(), true);
    arm_test.push_back({test_pokes_[i], rec.measured});
    arm_truth.push_back({test_pokes_[i], rec.truth});
  }
  arm_pokes_ += static_cast<int>(n);
  arm_wall_ms_ += elapsed_ms(t0);
  poke_count_ += static_cast<int>(n);
  const auto ea = rms_of_model(arm_test);
  r_.metrics["arm_prediction_error"] = normalised(ea, spread_);
  r_.metrics["arm_prediction_error_dx"] = ea[0];
  r_.metrics["arm_prediction_error_dy"] = ea[1];
  r_.metrics["arm_prediction_error_dtheta"] = ea[2];
  // The same pokes by the free finger, for the same subset.
  const Dataset free_measured(test_.begin(), test_.begin() + n);
  r_.metrics["free_finger_prediction_error_subset"] = normalised(rms_of_model(free_measured), spread_);
  double se[3] = {0, 0, 0}, angle = 0;
  int moved = 0;
  nlohmann::json pairs = nlohmann::json::array();
  for (std::size_t i = 0; i < n; ++i) {
    const Outcome& a = arm_truth[i].outcome;
    const Outcome& f = free_truth[i].outcome;
    se[0] += std::pow(a.dx - f.dx, 2);
    se[1] += std::pow(a.dy - f.dy, 2);
    se[2] += std::pow(a.dtheta - f.dtheta, 2);
    if (std::hypot(f.dx, f.dy) > 0.005) {
      angle += std::abs(std::remainder(std::atan2(a.dy, a.dx) - std::atan2(f.dy, f.dx), 2 * M_PI));
      ++moved;
    }
    pairs.push_back({{"s", test_pokes_[i].s}, {"angle", test_pokes_[i].angle}, {"arm", {a.dx, a.dy, a.dtheta}},
                     {"free", {f.dx, f.dy, f.dtheta}}});
  }
  r_.metrics["arm_vs_free_dx_m"] = std::sqrt(se[0] / n);
  r_.metrics["arm_vs_free_dy_m"] = std::sqrt(se[1] / n);
  r_.metrics["arm_vs_free_dtheta"] = std::sqrt(se[2] / n);
  r_.metrics["arm_vs_free_direction_deg"] = moved ? angle / moved * 180.0 / M_PI : 0.0;
  r_.details["arm_vs_free"] = pairs;
}

// The path with visual feedback and blind ([E]: "not accurate enough to be
// useful without the feedback loop"), under `pusher: arm` the free finger on
// the same path too, then a model of only a few pokes, fixed or updated online.
void PokingTrial::follow_path_variants() {
  if (!p_.track) return;
  Dataset data = train_data_;
  const FollowResult fb = follow("feedback", *model_, data, true, false);
  r_.metrics["tracking_error_mean_m"] = fb.tracking_error_mean;
  r_.metrics["tracking_error_max_m"] = fb.tracking_error_max;
  r_.metrics["final_error_m"] = fb.final_error;
  r_.metrics["pokes"] = static_cast<double>(fb.pokes.size());
  r_.metrics["object_lost"] = fb.lost ? 1.0 : 0.0;
  Dataset blind_data = train_data_;
  const FollowResult ol = follow("open_loop", *model_, blind_data, false, false);
  r_.metrics["open_loop_tracking_error_mean_m"] = ol.tracking_error_mean;
  r_.metrics["open_loop_tracking_error_max_m"] = ol.tracking_error_max;
  r_.metrics["open_loop_final_error_m"] = ol.final_error;
  r_.metrics["open_loop_blocked_pokes"] = ol.blocked;
  if (on_arm_) {
    // The free finger on the same path in the same trial, for comparison.
    Dataset free_data = train_data_, free_blind = train_data_;
    const FollowResult ffb = follow("free_finger_feedback", *model_, free_data, true, false, true);
    const FollowResult fol = follow("free_finger_open_loop", *model_, free_blind, false, false, true);
    r_.metrics["free_finger_tracking_error_mean_m"] = ffb.tracking_error_mean;
    r_.metrics["free_finger_final_error_m"] = ffb.final_error;
    r_.metrics["free_finger_pokes"] = static_cast<double>(ffb.pokes.size());
    r_.metrics["free_finger_open_loop_tracking_error_mean_m"] = fol.tracking_error_mean;
  }
  if (p_.online_initial_pokes > 0) follow_with_few_pokes();
  r_.details["paths"] = paths_;
}

// [E]: "already after a few explorative poking actions ... the robot can
// update its knowledge base" while controlling: a model of the first
// `online_initial_pokes` exploration pokes, kept fixed or updated after every
// poke.
void PokingTrial::follow_with_few_pokes() {
  Dataset few(train_data_.begin(),
              train_data_.begin() + std::min<std::size_t>(train_data_.size(), p_.online_initial_pokes));
  PokeModel rough(explorer_->perimeter(), angle_max_);
  rough.fit(few, p_.follow.train, model_rng_);
  rough.set_perimeter(world_.perimeter());
  Dataset few_fixed = few;
  PokeModel rough_fixed = rough;
  const FollowResult fixed = follow("few_pokes_fixed", rough_fixed, few_fixed, true, false);
  const FollowResult online = follow("few_pokes_online", rough, few, true, true);
  r_.metrics["few_pokes_tracking_error_mean_m"] = fixed.tracking_error_mean;
  r_.metrics["few_pokes_final_error_m"] = fixed.final_error;
  r_.metrics["online_tracking_error_mean_m"] = online.tracking_error_mean;
  r_.metrics["online_final_error_m"] = online.final_error;
  r_.metrics["online_pokes"] = static_cast<double>(online.pokes.size());
}

// What the arm did besides moving the object (docs/poking.md "Execution on
// the RX60").
void PokingTrial::report_arm_diagnostics() {
  if (!on_arm_) return;
  double force = 0, lag = 0, deviation = 0, speed = 0, cycle = 0;
  int executed = 0, unreachable = 0;
  for (const auto& st : arm_->all_stats()) {
    if (!st.reachable) ++unreachable;
    if (st.cycle_seconds <= 0) continue;
    ++executed;
    force = std::max(force, st.push_force_max);
    lag = std::max(lag, st.tcp_tracking_error_max);
    deviation = std::max(deviation, st.line_deviation_max);
    speed += st.push_speed_mean;
    cycle += st.cycle_seconds;
  }
  r_.metrics["arm_push_force_max_n"] = force;
  r_.metrics["arm_tcp_tracking_error_max_m"] = lag;
  r_.metrics["arm_line_deviation_max_m"] = deviation;
  r_.metrics["arm_push_speed_mean"] = executed ? speed / executed : 0.0;
  r_.metrics["arm_cycle_s"] = executed ? cycle / executed : 0.0;
  r_.metrics["arm_unreachable_pokes"] = unreachable;
  r_.metrics["arm_pokes"] = arm_pokes_;
  r_.metrics["wall_arm_poke_ms"] = arm_pokes_ ? arm_wall_ms_ / arm_pokes_ : 0.0;
  for (const auto& ev : arm_->events()) r_.events.push_back(ev);
}

harness::TrialResult PokingTrial::finish() {
  r_.metrics["total_pokes"] = poke_count_;
  r_.details["shape"] = p_.world.shape;
  r_.details["train_shape"] = train_shape_;
  r_.sim_time = world_.simulated_time() + (train_world_ ? train_world_->simulated_time() : 0.0) +
                (arm_ ? arm_->simulated_time() : 0.0);
  return std::move(r_);
}

harness::TrialResult run_poking(harness::TrialContext& ctx, const PokingParams& p) {
  PokingTrial trial(p, ctx.seed);
  trial.measure_learning_curves();
  trial.train_control_model();
  trial.score_quasi_static_reference();
  trial.sweep_response();
  trial.prepare_path_following();
  trial.check_arm_transfer();
  trial.follow_path_variants();
  trial.report_arm_diagnostics();
  return trial.finish();
}

}  // namespace

harness::Experiment poking_experiment() {
  harness::Experiment e;
  e.name = "poking";
  e.description = "Learning to poke by exploration: forward networks, their inverse, feedback control along a path ([E]).";
  e.source = "[E] Omrčen and Ude, seed lines 981-1019; deliverable §4.1";
  harness::set_params<PokingParams>(e);
  // Normalised errors: per output (dx, dy, dθ) the RMS error over the
  // held-out outcomes' spread about their mean, averaged: 1 is no better than
  // predicting that mean. dx and dy are in the object's frame before the poke.
  e.metrics = {
      {"prediction_error", "", "normalised error of the networks ([E]) on the held-out pokes, against the measured outcomes"},
      {"prediction_error_dx", "m", "RMS error of the predicted dx on the held-out pokes"},
      {"prediction_error_dy", "m", "RMS error of the predicted dy on the held-out pokes"},
      {"prediction_error_dtheta", "rad", "RMS error of the predicted dθ on the held-out pokes"},
      {"prediction_error_truth", "", "prediction_error against the true outcomes instead of the measured ones"},
      {"constant_mean_error", "", "normalised error of always predicting the training pokes' mean outcome: the baseline to beat"},
      {"constant_mean_error_dx", "m", "RMS error of that constant's dx"},
      {"constant_mean_error_dy", "m", "RMS error of that constant's dy"},
      {"constant_mean_error_dtheta", "rad", "RMS error of that constant's dθ"},
      {"measurement_error_m", "m", "RMS error of the measured (dx, dy) against the truth on the held-out pokes (0 under `measurement: oracle`)"},
      {"analytic_error", "", "normalised error of the quasi-static limit-surface prediction against the true outcomes (`analytic`)"},
      {"analytic_error_dx", "m", "RMS error of the quasi-static dx"},
      {"analytic_error_dy", "m", "RMS error of the quasi-static dy"},
      {"analytic_error_dtheta", "rad", "RMS error of the quasi-static dθ"},
      {"curve_error_random_first", "", "learning curve: prediction_error of a model of the fewest `curve_pokes` random pokes"},
      {"curve_error_random_last", "", "learning curve: prediction_error of a model of the most `curve_pokes` random pokes"},
      {"curve_error_systematic_first", "", "learning curve: prediction_error of a model of the fewest `curve_pokes` systematic (grid) pokes"},
      {"curve_error_systematic_last", "", "learning curve: prediction_error of a model of the most `curve_pokes` systematic (grid) pokes"},
      {"tracking_error_mean_m", "m", "mean distance of the object's centroid from the path, following it with visual feedback ([E] Fig. 3)"},
      {"tracking_error_max_m", "m", "largest distance of the centroid from the path, with feedback"},
      {"final_error_m", "m", "distance of the centroid from the path's end after the last poke, with feedback"},
      {"pokes", "", "pokes used on the path with feedback (at most `max_pokes`)"},
      {"open_loop_tracking_error_mean_m", "m", "mean distance from the path without feedback, the pose believed being the model's prediction ([E]: not accurate enough without it)"},
      {"open_loop_tracking_error_max_m", "m", "largest distance from the path without feedback"},
      {"open_loop_final_error_m", "m", "distance from the path's end without feedback"},
      {"open_loop_blocked_pokes", "", "pokes without feedback whose start lay on the object"},
      {"object_lost", "", "1 when the object left the view during the feedback run and control stopped"},
      {"few_pokes_tracking_error_mean_m", "m", "mean distance from the path with feedback and a model of only `online_initial_pokes` pokes, kept fixed"},
      {"few_pokes_final_error_m", "m", "distance from the path's end with that fixed model"},
      {"online_tracking_error_mean_m", "m", "mean distance from the path with that model updated after every poke ([E]: after a few explorative pokes)"},
      {"online_final_error_m", "m", "distance from the path's end with online updating"},
      {"online_pokes", "", "pokes used on the path with online updating"},
      {"wall_train_ms", "ms", "wall time to fit the control model (machine-dependent)"},
      {"total_pokes", "", "every poke of the trial, all variants and the held-out set"},
      {"arm_prediction_error", "", "`pusher: arm`: normalised error of the free finger's model on held-out pokes made by the arm (the transfer)"},
      {"arm_prediction_error_dx", "m", "`pusher: arm`: RMS error of the predicted dx on the arm's pokes"},
      {"arm_prediction_error_dy", "m", "`pusher: arm`: RMS error of the predicted dy on the arm's pokes"},
      {"arm_prediction_error_dtheta", "rad", "`pusher: arm`: RMS error of the predicted dθ on the arm's pokes"},
      {"free_finger_prediction_error_subset", "", "`pusher: arm`: the free finger's own normalised error on the same held-out pokes"},
      {"arm_vs_free_dx_m", "m", "`pusher: arm`: RMS difference of the true dx of the same poke by the arm and by the free finger"},
      {"arm_vs_free_dy_m", "m", "`pusher: arm`: RMS difference of the true dy, arm against free finger"},
      {"arm_vs_free_dtheta", "rad", "`pusher: arm`: RMS difference of the true dθ, arm against free finger"},
      {"arm_vs_free_direction_deg", "deg", "`pusher: arm`: mean angle between the arm's and the free finger's motion direction, pokes that moved it over 5 mm"},
      {"free_finger_tracking_error_mean_m", "m", "`pusher: arm`: the free finger's mean distance from the same path with feedback, same trial"},
      {"free_finger_final_error_m", "m", "`pusher: arm`: the free finger's distance from the path's end with feedback"},
      {"free_finger_pokes", "", "`pusher: arm`: the free finger's pokes on the path with feedback"},
      {"free_finger_open_loop_tracking_error_mean_m", "m", "`pusher: arm`: the free finger's mean distance from the path without feedback"},
      {"arm_push_force_max_n", "N", "`pusher: arm`: largest horizontal force at the F/T sensor while pushing"},
      {"arm_tcp_tracking_error_max_m", "m", "`pusher: arm`: largest TCP distance from the reference's TCP while pushing (lag and compliance)"},
      {"arm_line_deviation_max_m", "m", "`pusher: arm`: largest horizontal TCP distance from the straight push line"},
      {"arm_push_speed_mean", "m/s", "`pusher: arm`: mean TCP speed while pushing, over the executed pokes"},
      {"arm_cycle_s", "s", "`pusher: arm`: mean simulated time per poke, park to park"},
      {"arm_unreachable_pokes", "", "`pusher: arm`: pokes with a tool line the arm could not follow without a branch jump"},
      {"arm_pokes", "", "`pusher: arm`: pokes the arm made"},
      {"wall_arm_poke_ms", "ms", "`pusher: arm`: wall time per arm poke (machine-dependent)"},
  };
  e.run_trial = harness::with_params<PokingParams>(run_poking);
  return e;
}

}  // namespace oac::experiments
