// Issue 8's performance targets: one poke simulated in at most 20 ms wall
// (with the image measurement at its end), and training the three networks
// on 1,000 pokes in at most 5 s.
#include <benchmark/benchmark.h>

#include "learning/poke_exploration.hpp"
#include "learning/forward_model.hpp"

using namespace oac::learning;

static void BM_PokeImageMeasured(benchmark::State& state) {
  PokingWorld world(PokingWorldSpec{});
  world.reset({});
  const Pose2 start = world.measure();
  int i = 0;
  for (auto _ : state) {
    // Putting the object back is the exploration's business, not the poke's.
    state.PauseTiming();
    world.reset({});
    state.ResumeTiming();
    const PokeRecord r = world.poke({0.01 * (i++ % 32), 0.3}, start);
    benchmark::DoNotOptimize(r.measured.dx);
  }
}
BENCHMARK(BM_PokeImageMeasured)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_PokeOracle(benchmark::State& state) {
  PokingWorld world(PokingWorldSpec{}, Measurement::Oracle);
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    world.reset({});
    state.ResumeTiming();
    const PokeRecord r = world.poke({0.01 * (i++ % 32), 0.3}, world.true_pose());
    benchmark::DoNotOptimize(r.truth.dx);
  }
}
BENCHMARK(BM_PokeOracle)->Unit(benchmark::kMillisecond)->UseRealTime();

static void BM_TrainThreeNetworks1000(benchmark::State& state) {
  static const Dataset data = [] {
    PokingWorld world(PokingWorldSpec{}, Measurement::Oracle);
    oac::Rng rng(1);
    return collect(world, random_pokes(world, 1000, 1.0, rng), {});
  }();
  for (auto _ : state) {
    PokeModel model(0.32, 1.0);
    oac::Rng rng(2);
    model.fit(data, TrainConfig{}, rng);
    benchmark::DoNotOptimize(model.predict({0.1, 0.0}).dx);
  }
}
BENCHMARK(BM_TrainThreeNetworks1000)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();

BENCHMARK_MAIN();
