// Building and pricing a vehicle from a design (DESIGN.md target: vehicle and cost under 20 us).
#include <benchmark/benchmark.h>

#include "srlv/cost/cost_model.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace {

srlv::VehicleDesign reference_design() {
  // The reference 500 kg design of examples/reference_500kg_rp1_design.pbtxt.
  srlv::StageDesign s1{.kind = srlv::StageKind::liquid,
                       .propellant = "LOX_RP1",
                       .engines = 9,
                       .chamber_pressure_Pa = 100e5,
                       .exit_pressure_Pa = 0.5e5,
                       .diameter_m = 1.8,
                       .exit_diameter_m = 0.4,
                       .burn_time_s = 160,
                       .coast_time_s = 10,
                       .mixture_ratio = 2.4};
  srlv::StageDesign s2{.kind = srlv::StageKind::liquid,
                       .propellant = "LOX_RP1",
                       .engines = 1,
                       .chamber_pressure_Pa = 100e5,
                       .exit_pressure_Pa = 0.05e5,
                       .diameter_m = 1.8,
                       .exit_diameter_m = 0.9,
                       .burn_time_s = 400,
                       .mixture_ratio = 2.4};
  srlv::VehicleDesign v{.stages = {s1, s2}, .payload_mass_kg = 500, .reuse = {}};
  v.reuse.mode = srlv::ReuseMode::rtls;
  v.reuse.reserved_propellant_fraction = 0.17;
  return v;
}

void BM_BuildVehicle(benchmark::State& state) {
  const auto catalog = srlv::PropellantCatalog::builtin();
  const srlv::VehicleModelConstants constants;
  const auto design = reference_design();
  for (auto _ : state) {
    auto v = srlv::build_vehicle(design, catalog, constants);
    benchmark::DoNotOptimize(v);
  }
}
BENCHMARK(BM_BuildVehicle);

// Build and price together (the DESIGN.md figure): 100 launches, 9 engines a first stage.
void BM_BuildAndPriceVehicle(benchmark::State& state) {
  const auto catalog = srlv::PropellantCatalog::builtin();
  const auto cers = srlv::CerTable::builtin();
  const srlv::VehicleModelConstants constants;
  const srlv::CostParameters parameters;
  const auto design = reference_design();
  for (auto _ : state) {
    auto v = srlv::build_vehicle(design, catalog, constants);
    auto c = srlv::price_vehicle(v.value(), parameters, cers, catalog);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_BuildAndPriceVehicle);

// The same under the THESIS cost convention (its operations take the output-currency factor).
void BM_BuildAndPriceVehicleThesisConvention(benchmark::State& state) {
  const auto catalog = srlv::PropellantCatalog::builtin();
  const auto cers = srlv::CerTable::builtin();
  const srlv::VehicleModelConstants constants;
  srlv::CostParameters parameters;
  parameters.convention = srlv::CostConvention::thesis;
  const auto design = reference_design();
  for (auto _ : state) {
    auto v = srlv::build_vehicle(design, catalog, constants);
    auto c = srlv::price_vehicle(v.value(), parameters, cers, catalog);
    benchmark::DoNotOptimize(c);
  }
}
BENCHMARK(BM_BuildAndPriceVehicleThesisConvention);

}  // namespace

BENCHMARK_MAIN();
