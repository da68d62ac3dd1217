#include "learning/forward_model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace oac::learning {

namespace {

Eigen::MatrixXd xavier(int rows, int cols, Rng& rng) {
  Eigen::MatrixXd w(rows, cols);
  const double s = std::sqrt(2.0 / (rows + cols));
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) w(i, j) = rng.normal(0, s);
  return w;
}

// Adam state of one parameter block (Kingma and Ba 2015, Algorithm 1).
struct Adam {
  Eigen::MatrixXd m, v;
  void step(Eigen::MatrixXd& p, const Eigen::MatrixXd& g, double lr, int t) {
    constexpr double b1 = 0.9, b2 = 0.999, eps = 1e-8;
    if (m.size() == 0) { m = Eigen::MatrixXd::Zero(p.rows(), p.cols()); v = m; }
    m = b1 * m + (1 - b1) * g;
    v = b2 * v + (1 - b2) * g.cwiseProduct(g);
    const double c1 = 1 - std::pow(b1, t), c2 = 1 - std::pow(b2, t);
    p.array() -= lr * (m.array() / c1) / ((v.array() / c2).sqrt() + eps);
  }
};

}  // namespace

Mlp::Mlp(int inputs, int hidden, Rng& rng)
    : w1_(xavier(hidden, inputs, rng)), w2_(xavier(hidden, hidden, rng)), w3_(xavier(1, hidden, rng)),
      b1_(Eigen::VectorXd::Zero(hidden)), b2_(Eigen::VectorXd::Zero(hidden)), b3_(Eigen::VectorXd::Zero(1)) {}

double Mlp::predict(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd h1 = (w1_ * x + b1_).array().tanh();
  const Eigen::VectorXd h2 = (w2_ * h1 + b2_).array().tanh();
  return (w3_ * h2)(0) + b3_(0);
}

void Mlp::train(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const TrainConfig& config, int epochs, Rng& rng) {
  const int n = static_cast<int>(x.cols());
  if (n == 0) return;
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  Adam a_w1, a_w2, a_w3, a_b1, a_b2, a_b3;
  Eigen::MatrixXd b1 = b1_, b2 = b2_, b3 = b3_;
  int t = 0;
  const int batch = std::max(1, std::min(config.batch, n));
  Eigen::MatrixXd xb(x.rows(), batch);
  Eigen::RowVectorXd yb(batch);
  for (int epoch = 0; epoch < epochs; ++epoch) {
    // Fisher-Yates with our own engine (std::shuffle's use of it is unspecified).
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng.below(static_cast<std::uint64_t>(i) + 1)]);
    for (int start = 0; start < n; start += batch) {
      const int m = std::min(batch, n - start);
      for (int j = 0; j < m; ++j) { xb.col(j) = x.col(order[start + j]); yb(j) = y(order[start + j]); }
      const auto X = xb.leftCols(m);
      const Eigen::MatrixXd h1 = ((w1_ * X).colwise() + b1.col(0)).array().tanh();
      const Eigen::MatrixXd h2 = ((w2_ * h1).colwise() + b2.col(0)).array().tanh();
      const Eigen::RowVectorXd out = (w3_ * h2).array() + b3(0, 0);
      // Mean squared error and its back-propagation.
      const Eigen::RowVectorXd e = (out - yb.leftCols(m)) * (2.0 / m);
      const Eigen::MatrixXd g_w3 = e * h2.transpose() + config.weight_decay * w3_;
      const Eigen::MatrixXd g_b3 = Eigen::MatrixXd::Constant(1, 1, e.sum());
      const Eigen::MatrixXd d2 = (w3_.transpose() * e).cwiseProduct((1.0 - h2.array().square()).matrix());
      const Eigen::MatrixXd g_w2 = d2 * h1.transpose() + config.weight_decay * w2_;
      const Eigen::MatrixXd g_b2 = d2.rowwise().sum();
      const Eigen::MatrixXd d1 = (w2_.transpose() * d2).cwiseProduct((1.0 - h1.array().square()).matrix());
      const Eigen::MatrixXd g_w1 = d1 * X.transpose() + config.weight_decay * w1_;
      const Eigen::MatrixXd g_b1 = d1.rowwise().sum();
      ++t;
      a_w1.step(w1_, g_w1, config.learning_rate, t);
      a_w2.step(w2_, g_w2, config.learning_rate, t);
      a_w3.step(w3_, g_w3, config.learning_rate, t);
      a_b1.step(b1, g_b1, config.learning_rate, t);
      a_b2.step(b2, g_b2, config.learning_rate, t);
      a_b3.step(b3, g_b3, config.learning_rate, t);
    }
  }
  b1_ = b1.col(0);
  b2_ = b2.col(0);
  b3_ = b3.col(0);
}

std::array<double, 3> as_array(const Outcome& o) { return {o.dx, o.dy, o.dtheta}; }
Outcome from_array(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }

Eigen::Vector3d PokeModel::encode(const Poke& p) const {
  const double phase = 2 * M_PI * p.s / perimeter_;
  return {std::cos(phase), std::sin(phase), p.angle / angle_max_};
}

void PokeModel::fit(const Dataset& data, const TrainConfig& config, Rng& rng) {
  for (auto& net : nets_) net = Mlp(3, config.hidden, rng);
  // Outputs standardised with the first training set's statistics (kept for updates).
  for (int k = 0; k < 3; ++k) {
    double mean = 0, sq = 0;
    for (const auto& s : data) mean += as_array(s.outcome)[k];
    mean /= std::max<std::size_t>(1, data.size());
    for (const auto& s : data) sq += std::pow(as_array(s.outcome)[k] - mean, 2);
    const double sd = std::sqrt(sq / std::max<std::size_t>(1, data.size()));
    mean_[k] = mean;
    scale_[k] = sd > 1e-9 ? sd : 1.0;
  }
  trained_ = true;
  update(data, config, config.epochs, rng);
}

void PokeModel::update(const Dataset& data, const TrainConfig& config, int epochs, Rng& rng) {
  if (data.empty()) return;
  Eigen::MatrixXd x(3, static_cast<Eigen::Index>(data.size()));
  for (std::size_t i = 0; i < data.size(); ++i) x.col(static_cast<Eigen::Index>(i)) = encode(data[i].poke);
  for (int k = 0; k < 3; ++k) {
    Eigen::VectorXd y(static_cast<Eigen::Index>(data.size()));
    for (std::size_t i = 0; i < data.size(); ++i) y(static_cast<Eigen::Index>(i)) = (as_array(data[i].outcome)[k] - mean_[k]) / scale_[k];
    nets_[k].train(x, y, config, epochs, rng);
  }
}

Outcome PokeModel::predict(const Poke& p) const {
  const Eigen::VectorXd x = encode(p);
  std::array<double, 3> out{};
  for (int k = 0; k < 3; ++k) out[k] = mean_[k] + scale_[k] * nets_[k].predict(x);
  return from_array(out);
}

Outcome mean_outcome(const Dataset& data) {
  std::array<double, 3> m{0, 0, 0};
  for (const auto& s : data) {
    const auto a = as_array(s.outcome);
    for (int k = 0; k < 3; ++k) m[k] += a[k];
  }
  for (auto& v : m) v /= std::max<std::size_t>(1, data.size());
  return from_array(m);
}

}  // namespace oac::learning
