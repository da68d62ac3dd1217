#include "learning/poke_exploration.hpp"

#include <cmath>
#include <stdexcept>

namespace oac::learning {

std::vector<Poke> random_pokes(const PokingWorld& world, int n, double angle_max, Rng& rng) {
  std::vector<Poke> pokes;
  while (static_cast<int>(pokes.size()) < n) {
    const Poke p{rng.uniform(0, world.perimeter()), rng.uniform(-angle_max, angle_max)};
    if (world.feasible(p)) pokes.push_back(p);
  }
  return pokes;
}

std::vector<Poke> systematic_pokes(const PokingWorld& world, int n, double angle_max) {
  // Keep cells roughly square in (arc length / perimeter, angle / range) with
  // more points along the boundary (it has the corners), at least 3 angles.
  const int angles = std::max(3, static_cast<int>(std::lround(std::sqrt(n / 4.0))));
  const int points = std::max(1, (n + angles - 1) / angles);
  std::vector<Poke> pokes;
  for (int i = 0; i < points; ++i)
    for (int j = 0; j < angles; ++j) {
      const Poke p{(i + 0.5) * world.perimeter() / points, -angle_max + 2 * angle_max * j / (angles - 1)};
      if (world.feasible(p)) pokes.push_back(p);
    }
  return pokes;
}

std::vector<Poke> demonstration_pokes(const PokingWorld& world) {
  const auto& o = world.shape().outline;
  std::vector<Poke> pokes;
  double s0 = 0;
  for (std::size_t i = 0; i < o.size(); ++i) {
    const double len = (o[(i + 1) % o.size()] - o[i]).norm();
    for (double f : {0.25, 0.5, 0.75}) {
      const Poke p{s0 + f * len, 0.0};
      if (world.feasible(p)) pokes.push_back(p);
    }
    s0 += len;
  }
  return pokes;
}

std::vector<Poke> exploration_pokes(PokeExploration strategy, const PokingWorld& world, int n, double angle_max, Rng& rng) {
  switch (strategy) {
    case PokeExploration::random: return random_pokes(world, n, angle_max, rng);
    case PokeExploration::systematic: return systematic_pokes(world, n, angle_max);
    case PokeExploration::demonstration: {
      auto pokes = demonstration_pokes(world);
      if (static_cast<int>(pokes.size()) > n) pokes.resize(static_cast<std::size_t>(n));
      const auto more = random_pokes(world, n - static_cast<int>(pokes.size()), angle_max, rng);
      pokes.insert(pokes.end(), more.begin(), more.end());
      return pokes;
    }
  }
  throw std::logic_error("exploration_pokes: a strategy without a case");
}

Dataset collect(PokingWorld& world, const std::vector<Poke>& pokes, const Pose2& home, Dataset* truth) {
  Dataset data;
  world.reset(home);
  // Every poke starts from the same resting pose, so one measurement serves all.
  const Pose2 start = world.measure();
  for (const auto& p : pokes) {
    world.reset(home);
    PokeRecord r;
    try {
      r = world.poke(p, start);
    } catch (const std::runtime_error&) {
      continue;  // the outcome could not be measured: no sample (the robot would look again)
    }
    data.push_back({p, r.measured});
    if (truth) truth->push_back({p, r.truth});
  }
  return data;
}

}  // namespace oac::learning
