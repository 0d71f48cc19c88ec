// The optimisation algorithms on standard test functions with known optima (all minima 0), within
// stated budgets and tolerances, and their determinism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

#include "srlv/core/error.hpp"
#include "srlv/optimization/archipelago.hpp"
#include "srlv/optimization/harmony_search.hpp"
#include "srlv/optimization/thread_evaluator.hpp"

namespace srlv::optim {
namespace {

constexpr double kPi = 3.14159265358979323846;

Fitness sphere(const Vector& x) {
  double s = 0;
  for (double v : x) s += v * v;
  return {{s}, 0};
}
Fitness rosenbrock(const Vector& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return {{s}, 0};
}
Fitness rastrigin(const Vector& x) {
  double s = 10.0 * static_cast<double>(x.size());
  for (double v : x) s += v * v - 10 * std::cos(2 * kPi * v);
  return {{s}, 0};
}
// ZDT1 (Zitzler, Deb and Thiele 2000): the Pareto front is f2 = 1 - sqrt(f1) with g = 1.
double zdt1_g(const Vector& x) {
  return 1 + 9 * std::accumulate(x.begin() + 1, x.end(), 0.0) / static_cast<double>(x.size() - 1);
}
Fitness zdt1(const Vector& x) {
  const double g = zdt1_g(x);
  return {{x[0], g * (1 - std::sqrt(x[0] / g))}, 0};
}

Bounds box(std::size_t n, double lo, double hi) { return {Vector(n, lo), Vector(n, hi)}; }

double solve(Algorithm& a, ThreadEvaluator::Function f) {
  ThreadEvaluator e(std::move(f), 2);
  run(a, e);
  return a.best().front().f.objectives.front();
}

TEST(DifferentialEvolution, ClassicVariantsSolveTheSphere) {
  // 10 variables in [-5, 5]; population 30, 800 generations (24 000 evaluations): below 1e-6.
  for (auto variant : {DeVariant::rand_1_bin, DeVariant::best_1_bin, DeVariant::current_to_best_1_bin}) {
    DifferentialEvolution de(
        box(10, -5, 5),
        {.population = 30, .variant = variant, .F = 0.6, .CR = 0.5, .seed = 3, .stop = {.generations = 800}});
    EXPECT_LT(solve(de, sphere), 1e-6) << static_cast<int>(variant);
  }
}

TEST(DifferentialEvolution, JdeSolvesRosenbrock) {
  // 5 variables in [-5, 10]; population 40, 3000 generations: below 1e-4 (the minimum is at 1, ..., 1).
  DifferentialEvolution de(box(5, -5, 10),
                           {.population = 40, .variant = DeVariant::jde, .seed = 7, .stop = {.generations = 3000}});
  EXPECT_LT(solve(de, rosenbrock), 1e-4);
  const auto best = de.best();
  for (double v : best.front().x) EXPECT_NEAR(v, 1.0, 1e-2);
}

TEST(Archipelago, IslandsSolveRastrigin) {
  // 5 variables in [-5.12, 5.12]; 4 jDE islands of 20 on a ring, migrating every 10 generations,
  // 1000 generations (80 000 evaluations): the global minimum, below 1e-6.
  Archipelago a(box(5, -5.12, 5.12), {.islands = 4,
                                      .migration_interval = 10,
                                      .topology = Topology::ring,
                                      .island = {.population = 20, .variant = DeVariant::jde, .seed = 11},
                                      .stop = {.generations = 1000}});
  EXPECT_LT(solve(a, rastrigin), 1e-6);
}

TEST(Archipelago, StopsOnItsRules) {
  Archipelago a(box(3, -5, 5), {.islands = 2, .island = {.population = 10, .seed = 1}, .stop = {.evaluations = 200}});
  solve(a, sphere);
  EXPECT_EQ(a.evaluations(), 200);
  Archipelago t(
      box(3, -5, 5),
      {.islands = 2, .island = {.population = 10, .seed = 1}, .stop = {.generations = 100000, .target_fitness = 1e-3}});
  EXPECT_LE(solve(t, sphere), 1e-3);
  EXPECT_LT(t.generation(), 100000);
}

TEST(HarmonySearch, SolvesTheSphere) {
  // 5 variables in [-5, 5]; memory 20, 30 000 improvisations in batches of 8: below 1e-4.
  HarmonySearch h(
      box(5, -5, 5),
      {.memory_size = 20, .hmcr = 0.95, .bw_min = 1e-6, .bw_max = 0.2, .batch = 8, .improvisations = 30000, .seed = 5});
  EXPECT_LT(solve(h, sphere), 1e-4);
}

TEST(HarmonySearch, ApproachesTheZdt1Front) {
  // 5 variables in [0, 1]; memory 30, 40 000 improvisations: the kept front within 0.1 of g = 1
  // (f2 = 1 - sqrt(f1)), spread over f1.
  HarmonySearch h(
      box(5, 0, 1),
      {.memory_size = 30, .hmcr = 0.95, .bw_min = 1e-5, .bw_max = 0.2, .batch = 8, .improvisations = 40000, .seed = 9});
  ThreadEvaluator e(zdt1, 2);
  run(h, e);
  const auto front = h.best();
  ASSERT_GE(front.size(), 10u);
  double f1_min = 1, f1_max = 0;
  for (const auto& m : front) {
    EXPECT_LT(zdt1_g(m.x), 1.1);
    f1_min = std::min(f1_min, m.f.objectives[0]);
    f1_max = std::max(f1_max, m.f.objectives[0]);
  }
  EXPECT_GT(f1_max - f1_min, 0.5);
}

// Evaluates a batch in a shuffled order (deterministically), writing each result in its place.
class ShuffledEvaluator final : public BatchEvaluator {
 public:
  std::vector<Fitness> evaluate(std::span<const Vector> batch) override {
    std::vector<std::size_t> order(batch.size());
    std::iota(order.begin(), order.end(), 0);
    std::reverse(order.begin(), order.end());
    std::rotate(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(order.size() / 3), order.end());
    std::vector<Fitness> out(batch.size());
    for (auto i : order) out[i] = rastrigin(batch[i]);
    return out;
  }
};

TEST(Determinism, SameSeedSameResultWhateverTheEvaluationOrder) {
  const ArchipelagoSettings s{.islands = 3,
                              .migration_interval = 5,
                              .topology = Topology::fully_connected,
                              .island = {.population = 12, .variant = DeVariant::jde, .seed = 42},
                              .stop = {.generations = 60}};
  Archipelago one(box(4, -5, 5), s), four(box(4, -5, 5), s), shuffled(box(4, -5, 5), s);
  ThreadEvaluator e1(rastrigin, 1), e4(rastrigin, 4);
  ShuffledEvaluator es;
  run(one, e1);
  run(four, e4);
  run(shuffled, es);
  EXPECT_EQ(one.best().front().x, four.best().front().x);
  EXPECT_EQ(one.best().front().x, shuffled.best().front().x);
  EXPECT_EQ(one.best().front().f.objectives, shuffled.best().front().f.objectives);
}

TEST(Determinism, ARestoredArchipelagoContinuesBitForBit) {
  // A checkpoint after 12 generations, restored into a new archipelago and run to 40, ends where an
  // uninterrupted run of 40 ends.
  const ArchipelagoSettings s{.islands = 3,
                              .migration_interval = 4,
                              .island = {.population = 10, .variant = DeVariant::jde, .seed = 8},
                              .stop = {.generations = 40}};
  ThreadEvaluator e(rastrigin, 2);
  Archipelago whole(box(4, -5, 5), s);
  run(whole, e);
  auto first = s;
  first.stop.generations = 12;
  Archipelago part(box(4, -5, 5), first);
  run(part, e);
  Archipelago resumed(box(4, -5, 5), s);
  resumed.restore(part.state());
  run(resumed, e);
  EXPECT_EQ(resumed.generation(), 40);
  EXPECT_EQ(resumed.best().front().x, whole.best().front().x);
  EXPECT_EQ(resumed.evaluations(), whole.evaluations());
}

// The message of the InputError that `make` throws ("" if it throws none).
template <class Make>
std::string input_error_of(Make make) {
  try {
    make();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// Bad settings are bad input (exit status 2 at a command), and the message names the offending values.
TEST(Algorithms, RefuseBadSettings) {
  EXPECT_EQ(input_error_of([] { DifferentialEvolution(box(2, 0, 1), {.population = 3}); }),
            "differential evolution needs a population of at least 5, not 3");
  EXPECT_EQ(input_error_of([] { DifferentialEvolution(box(2, 0, 1), {.F = 3.0, .CR = 0.5}); }),
            "differential evolution: F must be in (0, 2] and CR in [0, 1], not F 3 and CR 0.5");
  EXPECT_EQ(input_error_of([] {
              DifferentialEvolution({{1.0}, {0.0}}, {});
            }),
            "differential evolution: lower bound 0 (1) is above the upper (0)");
  EXPECT_EQ(input_error_of([] { HarmonySearch(box(2, 0, 1), {.memory_size = 1}); }),
            "harmony search needs a memory of at least 2, not 1");
  EXPECT_EQ(input_error_of([] { Archipelago(box(2, 0, 1), {.islands = 0}); }),
            "an archipelago needs at least one island, not 0");
  // A batch of the wrong size is a bug of the caller, not bad input.
  DifferentialEvolution de(box(2, 0, 1), {});
  de.ask();
  const std::vector<Fitness> too_few(3);
  EXPECT_THROW(de.tell(too_few), std::invalid_argument);
}

}  // namespace
}  // namespace srlv::optim
