// The flight of the Falcon 9 FT SES-10 case (DESIGN.md target: ascent and return under 2 ms median).
// The right-hand-side evaluations are reported as counters, with the landing burns the start solver
// flew and whether the stage landed.
#include <benchmark/benchmark.h>

#include "srlv/validation/flight_cases.hpp"

namespace {

struct Case {
  srlv::Vehicle vehicle;
  srlv::Mission mission = srlv::validation::ses10_mission();
  srlv::ReturnPlan plan = srlv::validation::ses10_plan();
};

Case make_case() {
  const auto catalog = srlv::PropellantCatalog::builtin();
  return {srlv::build_vehicle(srlv::validation::falcon9_ft(5282, srlv::ReuseMode::drl, 0.12), catalog, {}).value()};
}

void BM_Ascent(benchmark::State& state) {
  const auto c = make_case();
  long rhs = 0;
  for (auto _ : state) {
    auto a = srlv::simulate_ascent(c.vehicle, c.mission, srlv::FlightSettings{});
    rhs = a.rhs_evaluations;
    benchmark::DoNotOptimize(a);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
BENCHMARK(BM_Ascent)->Unit(benchmark::kMicrosecond);

void fly(benchmark::State& state, const Case& c) {
  long rhs = 0;
  int trials = 0;
  bool landed = false;
  for (auto _ : state) {
    auto f = srlv::simulate_flight(c.vehicle, c.mission, c.plan, srlv::FlightSettings{});
    rhs = f.ascent.rhs_evaluations + f.descent->rhs_evaluations;
    trials = f.descent->landing_burn_trials;
    landed = f.descent->landed;
    benchmark::DoNotOptimize(f);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
  state.counters["landing_burn_trials"] = trials;  // landing burns flown by the start solver
  state.counters["landed"] = landed;
}

void BM_AscentAndReturnFixedLandingBurn(benchmark::State& state) {
  auto c = make_case();
  c.plan.solve_landing_burn_start = false;
  c.plan.landing_burn_start_altitude_m = 3000;
  fly(state, c);
}
BENCHMARK(BM_AscentAndReturnFixedLandingBurn)->Unit(benchmark::kMicrosecond);

void BM_AscentAndReturnSolvedLandingBurn(benchmark::State& state) { fly(state, make_case()); }
BENCHMARK(BM_AscentAndReturnSolvedLandingBurn)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
