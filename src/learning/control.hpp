#pragma once
// Feedback control by poking ([E] Fig. 3): follow a desired path by repeated
// pokes, each chosen by the inverse of the forward model from the measured
// pose; optionally updating the model online from every poke's measured
// outcome. Without feedback the pokes are planned from the model's own
// predictions (dead reckoning) and executed blind.
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "learning/forward_model.hpp"
#include "learning/inverse.hpp"
#include "learning/poking_world.hpp"

namespace oac::learning {

struct Path {
  std::string name;
  std::vector<Vec2> points;                 // dense polyline
  double length = 0;
  Vec2 at(double t) const;                  // the point at arc length t (clamped)
  double progress(const Vec2& p) const;     // arc length of the closest point
  double distance(const Vec2& p) const;     // distance to the polyline
};

// "line": 30 cm straight along x from (-0.15, 0); "arc": a quarter circle of
// radius 0.2 m from (-0.15, 0) turning right; "s_curve": 30 cm along x with a
// 4 cm sine swing. All start at (-0.15, 0), heading +x.
Path make_path(const std::string& name);
const std::vector<std::string>& path_names();

struct FollowOptions {
  bool feedback = true;
  bool online = false;                      // update the networks after every poke ([E])
  int online_epochs = 20;
  int max_pokes = 40;
  double goal_tolerance = 0.01;             // m: done when the pose is this near the path's end
  double step = 0.03;                       // m: desired displacement per poke (about one poke's reach)
  double angle_max = 1.0;                   // rad
  InverseOptions inverse;
  TrainConfig train;
};

struct FollowResult {
  std::vector<Vec2> object_path;            // true centroid, sampled during the pokes
  std::vector<Vec2> finger_path;
  std::vector<Pose2> poses_true, poses_believed;  // after each poke
  std::vector<Poke> pokes;
  double tracking_error_mean = 0, tracking_error_max = 0, final_error = 0;
  int blocked = 0;                          // pokes whose start was on the object (blind placement)
  bool lost = false;                        // the object left the view: control stopped
};

// The object must be at the path's start (PokingWorld::reset) when called;
// `world` is the free finger or the arm (PokeScene).
// `data` is the model's training set, extended by online updates.
FollowResult follow_path(PokeScene& world, PokeModel& model, Dataset& data, const Path& path, const FollowOptions& options, Rng& rng);

}  // namespace oac::learning
