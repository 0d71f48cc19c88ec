// Monte Carlo of the cost model (issue 12 target: 10 000 cost-only samples in under 1 s on 2
// cores): the reference design's vehicle built and flown once, then every sample drawn (its own
// seeded stream), its cost parameters set into the config by path and read, its CERs moved by their
// sampled log errors, the vehicle re-priced; the statistics at the end. Two threads, as srlv
// montecarlo --threads 2.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "srlv/uncertainty/montecarlo.hpp"
#include "srlv/optimization/thread_evaluator.hpp"

namespace {

// The cost factors of issue 12's default set, and every CER's error.
constexpr const char* kCostFactors = R"(
sensitivity {
  parameter { path: "cost.transcost.f1" change: 0.1 }
  parameter { path: "cost.transcost.f3" change: 0.1 }
  parameter { path: "cost.transcost.f10_development" change: 0.05 }
  parameter { path: "cost.transcost.f10_manufacturing" change: 0.05 }
  parameter { path: "cost.transcost.f11_manufacturing" change: 0.05 }
  parameter { path: "cost.transcost.fc" change: 0.3 one_sided: true }
  parameter { path: "cost.learning_factor" change: 0.05 change_down: 0.15 }
  parameter { path: "cost.launches_per_year" change: 0.5 relative: true }
  cer_errors: true
}
)";

void BM_MonteCarlo10000CostOnlySamples(benchmark::State& state) {
  std::ifstream in(std::string(SRLV_EXAMPLES_DIR) + "/reference_500kg_rp1_design.pbtxt");
  std::stringstream text;
  text << in.rdbuf() << kCostFactors;
  const auto doc = srlv::config::Document::parse(text.str(), "reference_500kg_rp1_design.pbtxt");
  const srlv::uncertainty::MonteCarloPlan plan(*doc);
  srlv::optim::ThreadPool pool(2);
  constexpr std::size_t kSamples = 10000;
  for (auto _ : state) {
    std::vector<srlv::uncertainty::SampleOutcome> results(kSamples);
    pool.parallel_for(kSamples, [&](std::size_t i) { results[i] = plan.evaluate(plan.draw(1, i)); });
    const auto report = plan.summarize(results, 1);
    benchmark::DoNotOptimize(report.price.mean);
  }
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(kSamples) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MonteCarlo10000CostOnlySamples)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
