#pragma once
// The learned forward model of poking ([E]): three networks, one per output
// (dx, dy, dθ), each with two hidden layers, inputs (contact point, angle).
//
// A small Eigen network trained with Adam rather than OpenCV's ml::ANN_MLP:
// the project links only OpenCV's core/imgproc/calib3d modules, Adam on
// minibatches with a seeded shuffle is deterministic and needs no tuning of
// RPROP's step bounds, and warm-started updates (the online learning of [E])
// are a plain continuation of training.
//
// Input encoding: the arc length s is periodic (s = 0 and s = perimeter are
// the same point), so it enters as (cos 2πs/L, sin 2πs/L); the angle enters as
// angle / angle_max. So each network sees three numbers for [E]'s two inputs.
#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.hpp"
#include "learning/poking_world.hpp"

namespace oac::learning {

struct Sample {
  Poke poke;
  Outcome outcome;
};
using Dataset = std::vector<Sample>;

struct TrainConfig {
  int hidden = 16;                          // units in each of the two hidden layers
  int epochs = 300;
  int batch = 32;
  double learning_rate = 0.01;              // Adam step
  double weight_decay = 1e-4;               // L2 on the weights, keeps small datasets smooth
};

// One fully connected network: inputs -> tanh(hidden) -> tanh(hidden) -> 1.
class Mlp {
 public:
  Mlp() = default;
  Mlp(int inputs, int hidden, Rng& rng);
  double predict(const Eigen::VectorXd& x) const;
  // Minibatch Adam on (X columns, y); continues from the current weights.
  void train(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const TrainConfig& config, int epochs, Rng& rng);
  int hidden() const { return static_cast<int>(b1_.size()); }

 private:
  Eigen::MatrixXd w1_, w2_, w3_;
  Eigen::VectorXd b1_, b2_, b3_;
};

std::array<double, 3> as_array(const Outcome& o);
Outcome from_array(const std::array<double, 3>& a);

class PokeModel {
 public:
  PokeModel(double perimeter, double angle_max) : perimeter_(perimeter), angle_max_(angle_max) {}
  Eigen::Vector3d encode(const Poke& p) const;
  // Fresh networks from `rng`, output scales from the data, `config.epochs` epochs.
  void fit(const Dataset& data, const TrainConfig& config, Rng& rng);
  // Online update ([E]: "while controlling the motion the robot can update its
  // knowledge base"): a few more epochs on `data` from the current weights.
  void update(const Dataset& data, const TrainConfig& config, int epochs, Rng& rng);
  Outcome predict(const Poke& p) const;
  bool trained() const { return trained_; }
  double perimeter() const { return perimeter_; }
  // Applies the networks to another outline: arc length is encoded as a
  // fraction of the perimeter, so this maps boundaries by that fraction (the
  // generalisation study).
  void set_perimeter(double perimeter) { perimeter_ = perimeter; }
  double angle_max() const { return angle_max_; }

 private:
  double perimeter_, angle_max_;
  bool trained_ = false;
  std::array<Mlp, 3> nets_;
  std::array<double, 3> mean_{}, scale_{1, 1, 1};
};

// The baseline: predicts the training mean whatever the poke.
Outcome mean_outcome(const Dataset& data);

// Root mean square error per output (dx m, dy m, dθ rad) of a predictor on `test`.
template <class Predict>
std::array<double, 3> rms_error(const Dataset& test, Predict&& predict) {
  std::array<double, 3> se{0, 0, 0};
  for (const auto& s : test) {
    const auto p = as_array(predict(s.poke));
    const auto t = as_array(s.outcome);
    for (int k = 0; k < 3; ++k) se[k] += (p[k] - t[k]) * (p[k] - t[k]);
  }
  for (auto& v : se) v = test.empty() ? 0 : std::sqrt(v / static_cast<double>(test.size()));
  return se;
}

}  // namespace oac::learning
