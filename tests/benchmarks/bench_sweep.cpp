// Re-pricing a fixed design (issue 11 target: a sweep of 1 000 re-pricings under 0.1 s): the
// vehicle and its twin are built once, every point is one cost-model evaluation.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/study/sweep.hpp"

namespace {

struct Reference {
  srlv::PropellantCatalog propellants = srlv::PropellantCatalog::builtin();
  srlv::VehicleDesign design;
  srlv::CostParameters parameters;
  srlv::VehicleModelConstants constants;
};

Reference reference() {
  std::ifstream in(std::string(SRLV_EXAMPLES_DIR) + "/reference_500kg_rp1_design.pbtxt");
  std::stringstream text;
  text << in.rdbuf();
  const auto doc = srlv::config::Document::parse(text.str(), "reference_500kg_rp1_design.pbtxt");
  Reference r;
  r.propellants = srlv::config::with_config_prices(*doc, r.propellants);
  r.design = srlv::config::read_vehicle_design(*doc, r.propellants);
  r.parameters = srlv::config::read_cost_parameters(*doc);
  r.constants = srlv::config::read_model_constants(*doc);
  return r;
}

// 1 000 re-pricings: first-stage reuses 1-20 x 50 programme sizes (20-510 launches).
void BM_Sweep1000Repricings(benchmark::State& state) {
  const auto r = reference();
  const srlv::study::Repricer repricer(r.design, r.propellants, r.constants);
  for (auto _ : state) {
    auto p = r.parameters;
    double sum = 0;
    for (int total = 20; total < 520; total += 10)
      for (int n = 1; n <= 20; ++n) {
        p.total_launches = total;
        p.first_stage_reuses = n;
        sum += repricer.price(p).price_per_flight;
      }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Sweep1000Repricings)->Unit(benchmark::kMillisecond);

// Every sweep of `srlv sweep` (about 700 re-pricings and the break-even searches).
void BM_AllSweeps(benchmark::State& state) {
  const auto r = reference();
  const srlv::study::Repricer repricer(r.design, r.propellants, r.constants);
  for (auto _ : state) {
    auto report = srlv::study::run_sweeps(repricer, r.parameters);
    benchmark::DoNotOptimize(report);
  }
}
BENCHMARK(BM_AllSweeps)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
