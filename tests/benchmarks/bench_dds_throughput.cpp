// The coordinator's throughput over DDS (issue 14, section 3): how many candidates per second one
// coordinator moves through N evaluator processes that answer at once (srlv-evaluator --null: the sum
// of squares instead of a flight), on loopback DDS. With real evaluations of a few milliseconds this
// is the ceiling of the cluster the coordinator can keep busy: 50 evaluators of 1 ms need 50 000
// candidates/s. Each iteration is one batch of twenty-parameter candidates through
// DdsCampaignEvaluator, as a campaign's generations are: 10 000 (the coordinator's ceiling) and 80
// (the reference campaign's 4 islands of 20: one round trip per generation dominates); the processes,
// their discovery and a first batch are set up before the timing.
//   bench_dds_throughput [--benchmark_filter=...]   (from the build folder: it starts bin/srlv-evaluator)
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdlib>
#include <random>

#include "bus.hpp"
#include "campaign.hpp"
#include "campaign_evaluators.hpp"

namespace {

using namespace srlv;

constexpr std::size_t kParameters = 20;

void BM_NullEvaluatorThroughput(benchmark::State& state) {
  const int evaluators = static_cast<int>(state.range(0));
  const auto batch_size = static_cast<std::size_t>(state.range(1));
  setenv("CYCLONEDDS_URI", "file://" SRLV_DEPLOY_DIR "/cyclonedds/loopback.xml", 1);
  const int domain = 40 + static_cast<int>((getpid() + evaluators) % 150);
  const std::string campaign = "throughput-" + std::to_string(getpid()) + "-" + std::to_string(evaluators);
  wire::Bus bus(domain, campaign, wire::Role::coordinator);
  bus.publish(wire::ProblemMessage{
      campaign, "# a null problem: the evaluators do not read it", wire::model_version(), 0x5eed, {}});
  coordinator::EvaluatorProcesses processes(SRLV_EVALUATOR, evaluators, domain, std::vector<std::string>{campaign},
                                            {"--null"});
  coordinator::DdsCampaignEvaluator dds(bus, campaign,
                                        {.result_deadline = std::chrono::milliseconds(30000),
                                         .evaluator_wait = std::chrono::milliseconds(30000),
                                         .problem_hash = 0x5eed});
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<optim::Vector> batch(batch_size, optim::Vector(kParameters));
  for (auto& x : batch)
    for (auto& v : x) v = uniform(random);
  // Until every evaluator is in the campaign (the first batch waits for the claim window, and the
  // later ones for discovery), then one more batch to settle the chunk size.
  dds.evaluate(batch);
  for (int k = 0; k < 100 && dds.live_evaluators() < static_cast<std::size_t>(evaluators); ++k) dds.evaluate(batch);
  dds.evaluate(batch);
  for (auto _ : state) benchmark::DoNotOptimize(dds.evaluate(batch));
  state.counters["evaluators"] = static_cast<double>(dds.live_evaluators());
  state.counters["candidates_per_s"] =
      benchmark::Counter(static_cast<double>(batch_size * state.iterations()), benchmark::Counter::kIsRate);
  state.counters["resent"] = static_cast<double>(dds.reassigned());
}
BENCHMARK(BM_NullEvaluatorThroughput)
    ->ArgNames({"evaluators", "batch"})
    ->ArgsProduct({{1, 2, 4, 8, 16, 32}, {80, 10000}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
