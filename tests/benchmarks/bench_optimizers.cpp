// Our batch algorithms against pagmo2's de and ihs (Debian's libpagmo-dev), the reference users
// would otherwise pick, at equal evaluation budgets: on Rosenbrock (10 variables) and on the
// reference launcher problem (Tables 6.3-6.4). Wall time is the benchmark's; the best fitness is
// the counter `best`. pagmo evaluates one candidate at a time; ours evaluate a batch on all cores.
#include <benchmark/benchmark.h>

#include <cmath>
#include <fstream>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/ihs.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <sstream>
#include <thread>

#include "srlv/optimization/differential_evolution.hpp"
#include "srlv/optimization/harmony_search.hpp"
#include "srlv/optimization/thread_evaluator.hpp"
#include "srlv/problem/launcher_problem.hpp"

namespace {

using srlv::optim::Fitness;
using srlv::optim::Vector;

constexpr int kVariables = 10;

double rosenbrock(const Vector& x) {
  double s = 0;
  for (std::size_t i = 0; i + 1 < x.size(); ++i) s += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return s;
}

struct PagmoRosenbrock {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const { return {rosenbrock(x)}; }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(kVariables, -5.0), pagmo::vector_double(kVariables, 10.0)};
  }
};

const srlv::problem::LauncherProblem& launcher() {
  static const auto doc = [] {
    std::ifstream in(SRLV_EXAMPLES_DIR "/reference_500kg_rp1.pbtxt");
    std::stringstream text;
    text << in.rdbuf();
    return srlv::config::Document::parse(text.str(), "reference_500kg_rp1.pbtxt");
  }();
  static const srlv::problem::LauncherProblem problem(*doc);
  return problem;
}

struct PagmoLauncher {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    return launcher().evaluate(x).fitness.objectives;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {launcher().space().bounds().lower, launcher().space().bounds().upper};
  }
};

template <class Algorithm>
double ours(Algorithm& a, const std::function<double(const Vector&)>& f) {
  srlv::optim::ThreadEvaluator e(
      [&](const Vector& x) {
        return Fitness{{f(x)}, 0};
      },
      std::thread::hardware_concurrency());
  srlv::optim::run(a, e);
  return a.best().front().f.objectives.front();
}

// Rosenbrock: population 40, 500 generations (20 000 evaluations), rand/1/bin, F 0.8, CR 0.9.
void BM_Rosenbrock_OurDE(benchmark::State& state) {
  double best = 0;
  for (auto _ : state) {
    srlv::optim::DifferentialEvolution de({Vector(kVariables, -5), Vector(kVariables, 10)},
                                          {.population = 40,
                                           .variant = srlv::optim::DeVariant::rand_1_bin,
                                           .F = 0.8,
                                           .CR = 0.9,
                                           .seed = 1,
                                           .stop = {.generations = 500}});
    best = ours(de, rosenbrock);
  }
  state.counters["best"] = best;
}
BENCHMARK(BM_Rosenbrock_OurDE)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Rosenbrock_PagmoDE(benchmark::State& state) {
  double best = 0;
  for (auto _ : state) {
    pagmo::population pop(pagmo::problem(PagmoRosenbrock{}), 40, 1);
    pop = pagmo::de(500, 0.8, 0.9, 7 /* rand/1/bin */, 1e-30, 1e-30, 1).evolve(pop);
    best = pop.champion_f()[0];
  }
  state.counters["best"] = best;
}
BENCHMARK(BM_Rosenbrock_PagmoDE)->Unit(benchmark::kMillisecond)->Iterations(3);

// Harmony search: memory 20, 20 000 improvisations.
void BM_Rosenbrock_OurIHS(benchmark::State& state) {
  double best = 0;
  for (auto _ : state) {
    srlv::optim::HarmonySearch h({Vector(kVariables, -5), Vector(kVariables, 10)}, {.memory_size = 20,
                                                                                    .hmcr = 0.85,
                                                                                    .bw_min = 1e-5,
                                                                                    .bw_max = 1.0,
                                                                                    .batch = 8,
                                                                                    .improvisations = 20000,
                                                                                    .seed = 1});
    best = ours(h, rosenbrock);
  }
  state.counters["best"] = best;
}
BENCHMARK(BM_Rosenbrock_OurIHS)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Rosenbrock_PagmoIHS(benchmark::State& state) {
  double best = 0;
  for (auto _ : state) {
    pagmo::population pop(pagmo::problem(PagmoRosenbrock{}), 20, 1);
    pop = pagmo::ihs(20000, 0.85, 0.35, 0.99, 1e-5, 1.0, 1).evolve(pop);
    best = pop.champion_f()[0];
  }
  state.counters["best"] = best;
}
BENCHMARK(BM_Rosenbrock_PagmoIHS)->Unit(benchmark::kMillisecond)->Iterations(3);

// The reference launcher problem: population 40, 100 generations (4000 evaluations), rand/1/bin.
void BM_Launcher_OurDE(benchmark::State& state) {
  double best = 0;
  for (auto _ : state) {
    srlv::optim::DifferentialEvolution de(launcher().space().bounds(), {.population = 40,
                                                                        .variant = srlv::optim::DeVariant::rand_1_bin,
                                                                        .F = 0.8,
                                                                        .CR = 0.9,
                                                                        .seed = 1,
                                                                        .stop = {.generations = 100}});
    best = ours(de, [](const Vector& x) { return launcher().evaluate(x).fitness.objectives.front(); });
  }
  state.counters["best"] = best;
}
BENCHMARK(BM_Launcher_OurDE)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_Launcher_PagmoDE(benchmark::State& state) {
  double best = 0;
  for (auto _ : state) {
    pagmo::population pop(pagmo::problem(PagmoLauncher{}), 40, 1);
    pop = pagmo::de(100, 0.8, 0.9, 7, 1e-30, 1e-30, 1).evolve(pop);
    best = pop.champion_f()[0];
  }
  state.counters["best"] = best;
}
BENCHMARK(BM_Launcher_PagmoDE)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
