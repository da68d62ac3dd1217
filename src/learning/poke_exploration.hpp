#pragma once
// Exploration ([E]): random pokes, systematic pokes (a grid over contact
// point and angle), and a "demonstration" of representative perpendicular
// pokes from a few sides ([E], last paragraph). Every generator returns only
// pokes the world can execute (PokingWorld::feasible).
#include <array>
#include <vector>

#include "core/choices.hpp"
#include "core/rng.hpp"
#include "learning/forward_model.hpp"
#include "learning/poking_world.hpp"

namespace oac::learning {

std::vector<Poke> random_pokes(const PokingWorld& world, int n, double angle_max, Rng& rng);
// About n pokes on a grid: points evenly spaced in arc length (offset half a
// cell from the vertices), angles evenly spaced in [-angle_max, angle_max].
std::vector<Poke> systematic_pokes(const PokingWorld& world, int n, double angle_max);
// Perpendicular pokes (angle 0) at the middle of each edge and at a quarter
// and three quarters of it: what a teacher would show.
std::vector<Poke> demonstration_pokes(const PokingWorld& world);

// How the pokes a model learns from are chosen, and the names a scenario
// writes (`exploration:`).
enum class PokeExploration { random, systematic, demonstration };
inline constexpr std::array<Choice<PokeExploration>, 3> kPokeExplorationNames{
    {{"random", PokeExploration::random},
     {"systematic", PokeExploration::systematic},
     {"demonstration", PokeExploration::demonstration}}};
// n pokes by `strategy`; `demonstration`: the demonstrated pokes first, the
// rest random exploration.
std::vector<Poke> exploration_pokes(PokeExploration strategy, const PokingWorld& world, int n, double angle_max, Rng& rng);

// Executes each poke from `home` (the object is put back after every poke, as
// a robot clearing its workspace would) and records the measured outcome.
Dataset collect(PokingWorld& world, const std::vector<Poke>& pokes, const Pose2& home, Dataset* truth = nullptr);

}  // namespace oac::learning
