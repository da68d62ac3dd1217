// `poking` ([E] Omrčen and Ude, seed lines 981-1019; deliverable §4.1): a
// free cylindrical finger pokes a planar polygon; three networks learn the
// motion (dx, dy, dθ) from (contact point, angle); their inverse (NLopt)
// pushes the object along a path with and without feedback and online
// updating. The outcomes come from the rendered top view (`measurement:
// image`) or the truth (`oracle`); the truth always scores.
#include <chrono>
#include <sstream>

#include "experiments/experiments.hpp"
#include "experiments/poking_arm.hpp"
#include "learning/control.hpp"
#include "learning/exploration.hpp"
#include "learning/quasi_static.hpp"

namespace oac::experiments {

namespace {

using harness::ParamKind;
using namespace oac::learning;

std::vector<int> parse_counts(const std::string& text) {
  std::vector<int> counts;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) counts.push_back(std::stoi(item));
  return counts;
}

PokingWorldSpec world_spec(const harness::Params& p, const std::string& shape) {
  PokingWorldSpec w;
  w.shape = shape;
  w.mass = p.num("mass");
  w.friction = p.num("friction");
  w.finger_friction = p.num("finger_friction");
  w.support = p.str("support");
  w.com_offset = Vec2(p.num("com_offset_x"), p.num("com_offset_y"));
  w.push_length = p.num("push_length");
  w.push_speed = p.num("push_speed");
  return w;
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

harness::TrialResult run_poking(harness::TrialContext& ctx) {
  const auto& p = ctx.params;
  harness::TrialResult r;
  const std::string shape = p.str("shape");
  const std::string train_shape = p.str("train_shape").empty() ? shape : p.str("train_shape");
  const Measurement measurement = measurement_from_name(p.str("measurement"));
  const double angle_max = p.num("angle_max_deg") * M_PI / 180.0;
  TrainConfig train;
  train.hidden = p.integer("hidden");
  train.epochs = p.integer("epochs");
  PokingWorld world(world_spec(p, shape), measurement);
  const Pose2 home{};
  auto poke_count = 0;

  // Held-out pokes: random, on the object being controlled; scored against the
  // measured outcome (what the learner sees), and the truth is kept too.
  Rng test_rng(ctx.seed, "test");
  Dataset test_truth;
  const auto test_pokes = random_pokes(world, p.integer("test_pokes"), angle_max, test_rng);
  const Dataset test = collect(world, test_pokes, home, &test_truth);
  poke_count += static_cast<int>(test_pokes.size());
  std::array<double, 3> spread{};
  {
    const Outcome m = mean_outcome(test);
    spread = rms_error(test, [&](const Poke&) { return m; });
  }

  // Learning curves: random (prefixes of one random sequence) and systematic
  // (a fresh grid per size), error on the held-out pokes against pokes used.
  Rng model_rng(ctx.seed, "networks");
  nlohmann::json curves = nlohmann::json::array();
  const auto counts = parse_counts(p.str("curve_pokes"));
  if (p.flag("learning_curves") && !counts.empty()) {
    Rng explore_rng(ctx.seed, "curve_random");
    const int most = *std::max_element(counts.begin(), counts.end());
    const Dataset random_all = collect(world, random_pokes(world, most, angle_max, explore_rng), home);
    poke_count += most;
    for (int n : counts) {
      for (const std::string strategy : {"random", "systematic"}) {
        Dataset data;
        if (strategy == "random") {
          data.assign(random_all.begin(), random_all.begin() + n);
        } else {
          data = collect(world, systematic_pokes(world, n, angle_max), home);
          poke_count += static_cast<int>(data.size());
        }
        PokeModel model(world.perimeter(), angle_max);
        model.fit(data, train, model_rng);
        const auto e = rms_error(test, [&](const Poke& q) { return model.predict(q); });
        const Outcome mean = mean_outcome(data);
        const auto c = rms_error(test, [&](const Poke&) { return mean; });
        curves.push_back({{"strategy", strategy}, {"pokes", data.size()}, {"prediction_error", normalised(e, spread)},
                          {"constant_mean_error", normalised(c, spread)}, {"rms", e}});
        if (n == counts.back()) r.metrics["curve_error_" + std::string(strategy) + "_last"] = normalised(e, spread);
        if (n == counts.front()) r.metrics["curve_error_" + std::string(strategy) + "_first"] = normalised(e, spread);
      }
    }
    r.details["learning_curves"] = curves;
  }

  // The model used for control: `exploration` pokes on the training shape
  // (another shape: the generalisation study).
  std::unique_ptr<PokingWorld> train_world;
  PokingWorld* explorer = &world;
  if (train_shape != shape) {
    train_world = std::make_unique<PokingWorld>(world_spec(p, train_shape), measurement);
    explorer = train_world.get();
  }
  Rng explore_rng(ctx.seed, "exploration");
  const auto train_pokes = exploration_pokes(p.str("exploration"), *explorer, p.integer("train_pokes"), angle_max, explore_rng);
  Dataset train_data = collect(*explorer, train_pokes, home);
  poke_count += static_cast<int>(train_pokes.size());
  // The networks see arc length as a fraction of the perimeter, so a model of
  // another shape maps its boundary onto this one's by that fraction.
  PokeModel model(explorer->perimeter(), angle_max);
  const auto t0 = std::chrono::steady_clock::now();
  model.fit(train_data, train, model_rng);
  r.metrics["wall_train_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  // Trained on another shape: map the boundaries by perimeter fraction.
  model.set_perimeter(world.perimeter());
  const auto predict = [&](const Poke& q) { return model.predict(q); };
  const auto e = rms_error(test, predict);
  const Outcome mean = mean_outcome(train_data);
  const auto c = rms_error(test, [&](const Poke&) { return mean; });
  const auto et = rms_error(test_truth, predict);
  r.metrics["prediction_error"] = normalised(e, spread);
  r.metrics["prediction_error_dx"] = e[0];
  r.metrics["prediction_error_dy"] = e[1];
  r.metrics["prediction_error_dtheta"] = e[2];
  r.metrics["prediction_error_truth"] = normalised(et, spread);
  r.metrics["constant_mean_error"] = normalised(c, spread);
  r.metrics["constant_mean_error_dx"] = c[0];
  r.metrics["constant_mean_error_dy"] = c[1];
  r.metrics["constant_mean_error_dtheta"] = c[2];
  {
    // The image measurement's error on the held-out pokes' outcomes.
    double se = 0;
    for (std::size_t i = 0; i < test.size(); ++i)
      se += std::pow(test[i].outcome.dx - test_truth[i].outcome.dx, 2) + std::pow(test[i].outcome.dy - test_truth[i].outcome.dy, 2);
    r.metrics["measurement_error_m"] = std::sqrt(se / std::max<std::size_t>(1, test.size()));
  }

  // The quasi-static reference, with the supports' loads at rest.
  if (p.flag("analytic")) {
    world.reset(home);
    QuasiStaticSetup qs;
    qs.shape = &world.shape();
    qs.supports = world.support_loads();
    qs.finger_friction = p.num("finger_friction");
    qs.finger_radius = world.spec().finger_radius;
    qs.approach = world.spec().approach;
    qs.push_length = world.spec().push_length;
    const auto a = rms_error(test_truth, [&](const Poke& q) { return quasi_static_poke(qs, q); });
    r.metrics["analytic_error"] = normalised(a, spread);
    r.metrics["analytic_error_dx"] = a[0];
    r.metrics["analytic_error_dy"] = a[1];
    r.metrics["analytic_error_dtheta"] = a[2];
  }

  // [E] Fig. 2: actual and learned response over the contact point.
  if (p.integer("response_points") > 0) {
    nlohmann::json fig2 = nlohmann::json::array();
    const int n = p.integer("response_points");
    for (int i = 0; i < n; ++i) {
      const Poke q{(i + 0.5) * world.perimeter() / n, p.num("response_angle_deg") * M_PI / 180.0};
      if (!world.feasible(q)) continue;
      world.reset(home);
      const PokeRecord rec = world.poke(q, world.measure());
      ++poke_count;
      const Outcome l = predict(q);
      fig2.push_back({{"s", q.s}, {"angle", q.angle}, {"actual", {rec.measured.dx, rec.measured.dy, rec.measured.dtheta}},
                      {"truth", {rec.truth.dx, rec.truth.dy, rec.truth.dtheta}}, {"learned", {l.dx, l.dy, l.dtheta}}});
    }
    r.details["response"] = fig2;
  }

  // Control along the path: with feedback, blind, and with online updating
  // from a model of only a few exploratory pokes.
  const Path path = make_path(p.str("path"));
  FollowOptions follow;
  follow.angle_max = angle_max;
  follow.max_pokes = p.integer("max_pokes");
  follow.step = p.num("step");
  follow.train = train;
  follow.online_epochs = p.integer("online_epochs");
  follow.inverse.rotation_weight = p.num("rotation_weight");
  follow.inverse.stability_weight = p.num("stability_weight");
  const Pose2 path_start{path.points.front().x(), path.points.front().y(), 0.0};
  nlohmann::json fig3 = nlohmann::json::object();
  fig3["desired"] = xy_list(path.points);
  // `pusher: arm`: the same model, inverse and controller drive the RX60
  // with the finger tool (experiments/poking_arm.hpp); the model learned with
  // the free finger is transferred ([E]'s free finger learns, the robot executes).
  const bool on_arm = p.str("pusher") == "arm";
  std::unique_ptr<ArmPokingWorld> arm;
  int arm_pokes = 0;
  double arm_wall_ms = 0;
  if (on_arm) arm = std::make_unique<ArmPokingWorld>(world_spec(p, shape), measurement);
  auto run_variant = [&](const std::string& name, PokeModel& m, Dataset& data, bool feedback, bool online, bool free_finger = false) {
    FollowOptions o = follow;
    o.feedback = feedback;
    o.online = online;
    Rng rng(ctx.seed, name.c_str());
    PokeScene* scene = &world;
    if (on_arm && !free_finger) {
      arm->reset(path_start);
      scene = arm.get();
    } else {
      world.reset(path_start);
    }
    const auto t0 = std::chrono::steady_clock::now();
    const FollowResult fr = follow_path(*scene, m, data, path, o, rng);
    if (scene == arm.get()) {
      arm_pokes += static_cast<int>(fr.pokes.size());
      arm_wall_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    poke_count += static_cast<int>(fr.pokes.size());
    fig3[name] = {{"object", xy_list(fr.object_path)}, {"finger", xy_list(fr.finger_path)}, {"pokes", fr.pokes.size()},
                  {"tracking_error_mean_m", fr.tracking_error_mean}, {"final_error_m", fr.final_error}, {"lost", fr.lost}};
    return fr;
  };
  if (on_arm && p.integer("arm_test_pokes") > 0) {
    // Transfer: held-out pokes made by the arm, against the free finger's
    // outcome of the same poke and against the transferred model.
    const std::size_t n = std::min<std::size_t>(test_pokes.size(), p.integer("arm_test_pokes"));
    Dataset arm_test, arm_truth, free_truth(test_truth.begin(), test_truth.begin() + n);
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) {
      arm->reset(home);
      const PokeRecord rec = arm->execute(test_pokes[i], arm->measure(), true);
      arm_test.push_back({test_pokes[i], rec.measured});
      arm_truth.push_back({test_pokes[i], rec.truth});
    }
    arm_pokes += static_cast<int>(n);
    arm_wall_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    poke_count += static_cast<int>(n);
    const auto ea = rms_error(arm_test, predict);
    r.metrics["arm_prediction_error"] = normalised(ea, spread);
    r.metrics["arm_prediction_error_dx"] = ea[0];
    r.metrics["arm_prediction_error_dy"] = ea[1];
    r.metrics["arm_prediction_error_dtheta"] = ea[2];
    // The same pokes by the free finger, for the same subset.
    Dataset free_measured(test.begin(), test.begin() + n);
    r.metrics["free_finger_prediction_error_subset"] = normalised(rms_error(free_measured, predict), spread);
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
      pairs.push_back({{"s", test_pokes[i].s}, {"angle", test_pokes[i].angle}, {"arm", {a.dx, a.dy, a.dtheta}}, {"free", {f.dx, f.dy, f.dtheta}}});
    }
    r.metrics["arm_vs_free_dx_m"] = std::sqrt(se[0] / n);
    r.metrics["arm_vs_free_dy_m"] = std::sqrt(se[1] / n);
    r.metrics["arm_vs_free_dtheta"] = std::sqrt(se[2] / n);
    r.metrics["arm_vs_free_direction_deg"] = moved ? angle / moved * 180.0 / M_PI : 0.0;
    r.details["arm_vs_free"] = pairs;
  }
  if (p.flag("track")) {
    Dataset data = train_data;
    const FollowResult fb = run_variant("feedback", model, data, true, false);
    r.metrics["tracking_error_mean_m"] = fb.tracking_error_mean;
    r.metrics["tracking_error_max_m"] = fb.tracking_error_max;
    r.metrics["final_error_m"] = fb.final_error;
    r.metrics["pokes"] = static_cast<double>(fb.pokes.size());
    r.metrics["object_lost"] = fb.lost ? 1.0 : 0.0;
    Dataset blind_data = train_data;
    const FollowResult ol = run_variant("open_loop", model, blind_data, false, false);
    r.metrics["open_loop_tracking_error_mean_m"] = ol.tracking_error_mean;
    r.metrics["open_loop_tracking_error_max_m"] = ol.tracking_error_max;
    r.metrics["open_loop_final_error_m"] = ol.final_error;
    r.metrics["open_loop_blocked_pokes"] = ol.blocked;
    if (on_arm) {
      // The free finger on the same path in the same trial, for comparison.
      Dataset free_data = train_data, free_blind = train_data;
      const FollowResult ffb = run_variant("free_finger_feedback", model, free_data, true, false, true);
      const FollowResult fol = run_variant("free_finger_open_loop", model, free_blind, false, false, true);
      r.metrics["free_finger_tracking_error_mean_m"] = ffb.tracking_error_mean;
      r.metrics["free_finger_final_error_m"] = ffb.final_error;
      r.metrics["free_finger_pokes"] = static_cast<double>(ffb.pokes.size());
      r.metrics["free_finger_open_loop_tracking_error_mean_m"] = fol.tracking_error_mean;
    }
    if (p.integer("online_initial_pokes") > 0) {
      // [E]: "already after a few explorative poking actions ... the robot can
      // update its knowledge base" while controlling.
      Dataset few(train_data.begin(), train_data.begin() + std::min<std::size_t>(train_data.size(), p.integer("online_initial_pokes")));
      PokeModel rough(explorer->perimeter(), angle_max);
      rough.fit(few, train, model_rng);
      rough.set_perimeter(world.perimeter());
      Dataset few_fixed = few;
      PokeModel rough_fixed = rough;
      const FollowResult fixed = run_variant("few_pokes_fixed", rough_fixed, few_fixed, true, false);
      const FollowResult online = run_variant("few_pokes_online", rough, few, true, true);
      r.metrics["few_pokes_tracking_error_mean_m"] = fixed.tracking_error_mean;
      r.metrics["few_pokes_final_error_m"] = fixed.final_error;
      r.metrics["online_tracking_error_mean_m"] = online.tracking_error_mean;
      r.metrics["online_final_error_m"] = online.final_error;
      r.metrics["online_pokes"] = static_cast<double>(online.pokes.size());
    }
    r.details["paths"] = fig3;
  }
  if (on_arm) {
    // What the arm did besides moving the object (docs/poking.md).
    double force = 0, lag = 0, deviation = 0, speed = 0, cycle = 0;
    int executed = 0, unreachable = 0;
    for (const auto& st : arm->all_stats()) {
      if (!st.reachable) ++unreachable;
      if (st.cycle_seconds <= 0) continue;
      ++executed;
      force = std::max(force, st.push_force_max);
      lag = std::max(lag, st.tcp_tracking_error_max);
      deviation = std::max(deviation, st.line_deviation_max);
      speed += st.push_speed_mean;
      cycle += st.cycle_seconds;
    }
    r.metrics["arm_push_force_max_n"] = force;
    r.metrics["arm_tcp_tracking_error_max_m"] = lag;
    r.metrics["arm_line_deviation_max_m"] = deviation;
    r.metrics["arm_push_speed_mean"] = executed ? speed / executed : 0.0;
    r.metrics["arm_cycle_s"] = executed ? cycle / executed : 0.0;
    r.metrics["arm_unreachable_pokes"] = unreachable;
    r.metrics["arm_pokes"] = arm_pokes;
    r.metrics["wall_arm_poke_ms"] = arm_pokes ? arm_wall_ms / arm_pokes : 0.0;
    for (const auto& ev : arm->events()) r.events.push_back(ev);
  }
  r.metrics["total_pokes"] = poke_count;
  r.details["shape"] = shape;
  r.details["train_shape"] = train_shape;
  r.sim_time = world.simulated_time() + (train_world ? train_world->simulated_time() : 0.0) + (arm ? arm->simulated_time() : 0.0);
  return r;
}

}  // namespace

harness::Experiment poking_experiment() {
  harness::Experiment e;
  e.name = "poking";
  e.description = "Learning to poke by exploration: forward networks, their inverse, feedback control along a path ([E]).";
  e.source = "[E] Omrčen and Ude, seed lines 981-1019; deliverable §4.1";
  auto num = [&](const char* n, double v, const char* unit, const char* meaning, const char* source, double lo, double hi) {
    e.params.push_back({n, ParamKind::Number, v, unit, meaning, source, lo, hi, {}});
  };
  auto integer = [&](const char* n, int v, const char* unit, const char* meaning, const char* source, int lo, int hi) {
    e.params.push_back({n, ParamKind::Integer, static_cast<double>(v), unit, meaning, source, lo, hi, {}});
  };
  std::vector<std::string> shapes = shape_names();
  e.params.push_back({"shape", ParamKind::String, std::string("square"),
                      "", "the poked polygon (docs/poking.md)",
                      "ours", std::nullopt, std::nullopt, shapes});
  std::vector<std::string> train_shapes = shapes;
  train_shapes.insert(train_shapes.begin(), "");
  e.params.push_back({"train_shape", ParamKind::String, std::string(""),
                      "", "shape the control model is learned on (empty: the same; another: generalisation)",
                      "ours ([E] left it open)",
                      std::nullopt, std::nullopt, train_shapes});
  e.params.push_back({"path", ParamKind::String, std::string("line"),
                      "", "desired path: 30 cm line, quarter arc r = 0.2 m, S-curve",
                      "ours",
                      std::nullopt, std::nullopt, path_names()});
  e.params.push_back({"measurement", ParamKind::String, std::string("image"),
                      "", "outcomes from the rendered top view, or `oracle` (the truth)",
                      "ours", std::nullopt, std::nullopt, {"image", "oracle"}});
  e.params.push_back({"exploration", ParamKind::String, std::string("random"),
                      "", "pokes the control model learns from: random, systematic or demonstration",
                      "[E]", std::nullopt, std::nullopt,
                      {"random", "systematic", "demonstration"}});
  e.params.push_back({"pusher", ParamKind::String, std::string("free"),
                      "", "who executes the control pokes: the free finger, or the RX60 with the finger tool (the free "
                      "finger's model transferred)",
                      "ours",
                      std::nullopt, std::nullopt, {"free", "arm"}});
  e.params.push_back({"support", ParamKind::String, std::string("grid"),
                      "", "support points: grid (even pressure) or tripod (uneven)",
                      "ours", std::nullopt, std::nullopt, {"grid", "tripod"}});
  num("mass", 0.2, "kg", "object mass", "ours", 0.01, 10);
  num("friction", 0.4, "", "object-table friction coefficient", "ours", 0.05, 1.5);
  num("finger_friction", 0.3, "", "finger-object friction coefficient", "ours", 0.0, 1.5);
  num("com_offset_x", 0.0, "m", "centre of mass offset from the area centroid (uneven pressure)", "ours", -0.03, 0.03);
  num("com_offset_y", 0.0, "m", "centre of mass offset from the area centroid", "ours", -0.03, 0.03);
  num("push_length", 0.03, "m", "finger travel after nominal contact (a poke is a short push)", "ours", 0.005, 0.1);
  num("push_speed", 0.1, "m/s", "finger speed", "ours", 0.01, 0.5);
  num("angle_max_deg", 57.3, "deg", "push angles in ±this from the inward normal", "ours", 5, 80);
  integer("test_pokes", 150, "", "held-out random pokes", "ours", 10, 5000);
  integer("arm_test_pokes", 30,
          "", "pusher arm: held-out pokes also made by the arm (transfer check; 0: none)",
          "ours", 0, 5000);
  integer("train_pokes", 200, "", "exploration pokes of the control model", "ours", 5, 5000);
  e.params.push_back({"curve_pokes", ParamKind::String, std::string("10,25,50,100,200"),
                      "", "learning curve sizes (comma separated)",
                      "ours",
                      std::nullopt, std::nullopt, {}});
  e.params.push_back({"learning_curves", ParamKind::Bool, true,
                      "", "measure the learning curves (random vs systematic)",
                      "ours", std::nullopt, std::nullopt, {}});
  e.params.push_back({"analytic", ParamKind::Bool, true,
                      "", "score the quasi-static limit-surface reference",
                      "ours", std::nullopt, std::nullopt, {}});
  e.params.push_back({"track", ParamKind::Bool, true,
                      "", "run the path-following variants",
                      "ours", std::nullopt, std::nullopt, {}});
  integer("hidden", 16, "", "units per hidden layer (two layers)", "[E]: two hidden layers; size ours", 2, 256);
  integer("epochs", 300, "", "Adam epochs of a fresh fit", "ours", 1, 100000);
  integer("online_epochs", 20, "", "epochs of each online update", "ours", 1, 10000);
  integer("online_initial_pokes", 10,
          "", "exploration pokes before online learning starts (0: skip that variant)",
          "ours", 0, 1000);
  integer("max_pokes", 40, "", "pokes allowed per path", "ours", 1, 1000);
  num("step", 0.03, "m", "desired displacement per poke", "ours", 0.005, 0.1);
  num("rotation_weight", 0.02,
      "m/rad", "inverse: weight of the rotation error against the position error (0 ignores rotation)",
      "[E]; value ours", 0, 1);
  num("stability_weight", 0.0,
      "m", "inverse: preference for perpendicular pokes",
      "[E]: 'maximum stability'; value ours", 0, 1);
  integer("response_points", 40, "", "contact points of the response sweep (0: none)", "[E] Fig. 2", 0, 1000);
  num("response_angle_deg", 0.0, "deg", "push angle of the response sweep", "[E] Fig. 2", -80, 80);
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
  e.run_trial = run_poking;
  return e;
}

}  // namespace oac::experiments
