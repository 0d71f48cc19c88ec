// One candidate of the reference problem (examples/reference_500kg_rp1.pbtxt) through
// LauncherProblem::evaluate: the whole pipeline from a design vector to its fitness. Three
// candidates: one refused by a design rule (nine 2 m nozzles on a 1 m stage: what the evaluation
// costs beyond the physics), one the models build that is too heavy to lift off (built, then refused), and
// the middle of every range (build, price and fly the ascent).
#include <benchmark/benchmark.h>

#include <map>

#include "srlv/problem/launcher_problem.hpp"

namespace {

const srlv::problem::LauncherProblem& reference_problem() {
  static const auto problem = [] {
    const std::string path = SRLV_EXAMPLES_DIR "/reference_500kg_rp1.pbtxt";
    const auto doc = srlv::config::Document::parse(srlv::config::read_config_file(path), path);
    return std::make_unique<srlv::problem::LauncherProblem>(*doc, srlv::problem::launcher_settings_of(*doc));
  }();
  return *problem;
}

// Every parameter at `at` of its range (0: the lower bound, 1: the upper), but those named in `set`
// (a fraction of their range too).
std::vector<double> candidate(double at, const std::map<std::string, double>& set = {}) {
  const auto& space = reference_problem().space();
  std::vector<double> x;
  for (std::size_t i = 0; i < space.size(); ++i) {
    const double lo = space.bounds().lower[i], hi = space.bounds().upper[i];
    const auto given = set.find(space.names()[i]);
    x.push_back(lo + (given == set.end() ? at : given->second) * (hi - lo));
  }
  return x;
}

void evaluate(benchmark::State& state, const std::vector<double>& x) {
  const auto& problem = reference_problem();
  for (auto _ : state) {
    auto e = problem.evaluate(x);
    benchmark::DoNotOptimize(e);
  }
  const auto e = problem.evaluate(x);
  state.counters["case"] = static_cast<double>(e.fitness_case);
  state.SetLabel(e.reason.substr(0, 40));
}

void BM_CandidateRefusedByADesignRule(benchmark::State& state) {
  evaluate(state, candidate(0.0, {{"stage[1].exit_diameter_m", 1.0}}));
}
BENCHMARK(BM_CandidateRefusedByADesignRule)->Unit(benchmark::kMicrosecond);

void BM_CandidateBuiltTooHeavy(benchmark::State& state) {
  evaluate(state, candidate(0.5, {{"stage[1].exit_diameter_m", 0.0},
                                  {"stage[2].exit_diameter_m", 1.0},
                                  {"stage[1].stage_diameter_m", 1.0},
                                  {"stage[2].stage_diameter_m", 1.0},
                                  {"stage[2].burn_time_s", 1.0}}));
}
BENCHMARK(BM_CandidateBuiltTooHeavy)->Unit(benchmark::kMicrosecond);

void BM_CandidateFlown(benchmark::State& state) {
  evaluate(state, candidate(0.5, {{"stage[1].exit_diameter_m", 0.0}, {"stage[2].exit_diameter_m", 0.0}}));
}
BENCHMARK(BM_CandidateFlown)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
