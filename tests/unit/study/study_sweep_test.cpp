// The re-pricing sweeps (common/study/sweep.hpp) on the reference design: every point is the cost
// model's price at that parameter, the twin is the design without reuse, and the break-even is where
// the reusable price first meets the twin's.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/core/error.hpp"
#include "srlv/study/sweep.hpp"

#ifndef SRLV_EXAMPLES_DIR
#error "SRLV_EXAMPLES_DIR must name the examples folder"
#endif

namespace {

using namespace srlv;

struct Reference {
  std::unique_ptr<config::Document> doc;
  PropellantCatalog propellants = PropellantCatalog::builtin();
  VehicleDesign design;
  CostParameters parameters;
  VehicleModelConstants constants;
};

Reference reference() {
  std::ifstream in(std::string(SRLV_EXAMPLES_DIR) + "/reference_500kg_rp1_design.pbtxt");
  std::stringstream text;
  text << in.rdbuf();
  Reference r;
  r.doc = config::Document::parse(text.str(), "reference_500kg_rp1_design.pbtxt");
  r.propellants = config::with_config_prices(*r.doc, r.propellants);
  r.design = config::read_vehicle_design(*r.doc, r.propellants);
  r.parameters = config::read_cost_parameters(*r.doc);
  r.constants = config::read_model_constants(*r.doc);
  return r;
}

TEST(Sweep, TwinIsTheDesignWithoutReuseHardwareOrReservedPropellant) {
  const auto r = reference();
  ASSERT_NE(r.design.reuse.mode, ReuseMode::expendable);
  const study::Repricer repricer(r.design, r.propellants, r.constants);
  const auto& first = repricer.vehicle().stages.front();
  const auto& twin_first = repricer.twin().stages.front();
  const double hardware = first.masses[Element::reuse_hardware];
  EXPECT_GT(hardware, 0);
  EXPECT_GT(first.reserved_propellant_kg, 0);
  EXPECT_EQ(twin_first.masses[Element::reuse_hardware], 0);
  EXPECT_EQ(twin_first.reserved_propellant_kg, 0);
  // Same stages and loads: the lift-off masses differ by the reuse hardware alone.
  EXPECT_NEAR(repricer.vehicle().gtow_kg - repricer.twin().gtow_kg, hardware, 1e-6 * hardware);
  EXPECT_EQ(twin_first.propellant_mass_kg, first.propellant_mass_kg);
}

TEST(Sweep, ExpendableDesignIsRefused) {
  auto r = reference();
  r.design.reuse.mode = ReuseMode::expendable;
  EXPECT_THROW(study::Repricer(r.design, r.propellants, r.constants), InputError);
}

TEST(Sweep, EveryPointIsTheCostModelsPriceAtThatParameter) {
  const auto r = reference();
  const study::Repricer repricer(r.design, r.propellants, r.constants);
  const auto report = study::run_sweeps(repricer, r.parameters);
  const MoneyConverter money(r.parameters.currency, r.parameters.year);
  ASSERT_EQ(report.sweeps.size(), 5u);
  const auto& reuses = report.sweeps[0];
  ASSERT_EQ(reuses.parameter, "cost.first_stage_reuses");
  ASSERT_EQ(reuses.values.size(), 20u);
  ASSERT_EQ(reuses.series.size(), 3u);
  const auto cers = CerTable::builtin();
  const auto vehicle = build_vehicle(r.design, r.propellants, r.constants).value();
  const auto twin = build_vehicle(expendable_twin(r.design), r.propellants, r.constants).value();
  for (const auto& s : reuses.series) {
    for (std::size_t i = 0; i < reuses.values.size(); ++i) {
      auto p = r.parameters;
      p.total_launches = s.total_launches;
      p.first_stage_reuses = static_cast<int>(reuses.values[i]);
      EXPECT_DOUBLE_EQ(s.price_per_flight[i],
                       money.from_keur2015(price_vehicle(vehicle, p, cers, r.propellants).price_per_flight));
      EXPECT_DOUBLE_EQ(s.expendable_price_per_flight[i],
                       money.from_keur2015(price_vehicle(twin, p, cers, r.propellants).price_per_flight));
      // An expendable vehicle builds a new first stage every flight: its price ignores the reuses.
      EXPECT_DOUBLE_EQ(s.expendable_price_per_flight[i], s.expendable_price_per_flight[0]);
      EXPECT_NEAR(s.reduction_pct[i], 100 * (1 - s.price_per_flight[i] / s.expendable_price_per_flight[i]), 1e-9);
      if (i > 0) {
        EXPECT_LT(s.price_per_flight[i], s.price_per_flight[i - 1]) << "more flights per stage, fewer stages to build";
      }
    }
  }
  // The grid's row of 100 launches is the reuses sweep's series of 100 launches.
  const auto& grid = report.grid;
  const auto row = std::find(grid.total_launches.begin(), grid.total_launches.end(), 100) - grid.total_launches.begin();
  for (std::size_t i = 0; i < grid.reuses.size(); ++i)
    EXPECT_DOUBLE_EQ(grid.price_per_flight[row][i], reuses.series[1].price_per_flight[i]);
}

TEST(Sweep, BreakEvenIsTheFirstReuseCountAtOrBelowTheTwin) {
  const auto r = reference();
  const study::Repricer repricer(r.design, r.propellants, r.constants);
  const auto report = study::run_sweeps(repricer, r.parameters);
  for (const auto& s : report.sweeps[0].series) {
    const auto n = report.break_even_reuses.at(s.total_launches);
    ASSERT_TRUE(n.has_value());
    const std::size_t k = static_cast<std::size_t>(*n - 1);  // values are 1, 2, ...
    EXPECT_LE(s.price_per_flight[k], s.expendable_price_per_flight[k]);
    if (k > 0) {
      EXPECT_GT(s.price_per_flight[k - 1], s.expendable_price_per_flight[k - 1]);
    }
  }
  // A single flight per stage is the expendable vehicle plus reuse hardware and its costs: dearer.
  EXPECT_GT(report.sweeps[0].series[0].price_per_flight[0], report.sweeps[0].series[0].expendable_price_per_flight[0]);
}

TEST(Sweep, TwinHasNoRecoveryOrRefurbishment) {
  const auto r = reference();
  const study::Repricer repricer(r.design, r.propellants, r.constants);
  auto p = r.parameters;
  p.recovery_fraction = 0.5;
  p.refurbishment_fraction = 0.5;
  const auto twin = repricer.twin_price(p);
  EXPECT_EQ(twin.recovery, 0);
  EXPECT_EQ(twin.refurbishment, 0);
  EXPECT_GT(repricer.price(p).recovery, 0);
}

}  // namespace
