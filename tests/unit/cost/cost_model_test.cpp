// The composition of the cost model (Eq. 5.9-5.10, section 5.1.4's reuse terms) on one vehicle.
#include <gtest/gtest.h>

#include <algorithm>

#include <cmath>
#include <map>
#include <set>
#include <string>

#include "srlv/core/error.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/cost/learning.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

Vehicle small_launcher(const PropellantCatalog& catalog) {
  StageDesign s1{.kind = StageKind::liquid,
                 .propellant = "LOX_RP1",
                 .engines = 9,
                 .chamber_pressure_Pa = 100e5,
                 .exit_pressure_Pa = 0.5e5,
                 .diameter_m = 1.8,
                 .exit_diameter_m = 0.4,
                 .burn_time_s = 160,
                 .coast_time_s = 10,
                 .mixture_ratio = 2.4};
  StageDesign s2{.kind = StageKind::liquid,
                 .propellant = "LOX_RP1",
                 .engines = 1,
                 .chamber_pressure_Pa = 100e5,
                 .exit_pressure_Pa = 0.01e5,
                 .diameter_m = 1.8,
                 .exit_diameter_m = 0.9,
                 .burn_time_s = 400,
                 .mixture_ratio = 2.4};
  const VehicleDesign d{.stages = {s1, s2}, .payload_mass_kg = 500, .reuse = {}};
  return build_vehicle(d, catalog, VehicleModelConstants{}).value();
}

class CostModel : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
  CerTable cers = CerTable::builtin();
  Vehicle expendable = small_launcher(catalog);
  Vehicle with_mode(ReuseMode mode) const {
    Vehicle v = expendable;  // the same masses, priced as another mode
    v.reuse.mode = mode;
    return v;
  }
};

TEST_F(CostModel, PriceIsCostPerFlightWithTheMargin) {
  const CostParameters p;
  const auto c = price_vehicle(expendable, p, cers, catalog);
  // Eq. 5.9: CpF = C_dev / flights + C_man + C_ops (+ recovery and refurbishment, none here); Eq. 5.10: PpF = 1.08 CpF.
  EXPECT_TRUE(within_relative(c.cost_per_flight,
                              c.development.value / 100 + c.manufacturing.value + c.operations.total(), 1e-12));
  EXPECT_TRUE(within_relative(c.price_per_flight, 1.08 * c.cost_per_flight, 1e-12));
  EXPECT_TRUE(within_relative(c.price_per_kg, c.price_per_flight / 500, 1e-12));
  EXPECT_EQ(c.recovery, 0);
  EXPECT_EQ(c.refurbishment, 0);
  // M&PA on manufacturing: 5.25 % (Table 5.4).
  EXPECT_TRUE(within_relative(c.manufacturing_mpa, 0.0525 * (c.manufacturing.value - c.manufacturing_mpa), 1e-9));
}

TEST_F(CostModel, ReusableFirstStageIsAveragedOverItsFlights) {
  CostParameters p;
  p.first_stage_reuses = 4;  // 100 flights: 25 first stages built, each flown 4 times
  const auto e = price_vehicle(expendable, p, cers, catalog);
  const auto r = price_vehicle(with_mode(ReuseMode::rtls), p, cers, catalog);
  // A single-unit first-stage element: mean learning over 25 units against 100 (0.709 and 0.581 in
  // the cost-model notes' table), divided by 4 flights: 0.7085 / 0.5814 / 4 = 0.3047.
  const double ratio = mean_unit_factor(1, 25, 0.9) / mean_unit_factor(1, 100, 0.9) / 4;
  EXPECT_NEAR(ratio, 0.3047, 2e-4);
  for (std::size_t i = 0; i < e.items.size(); ++i) {
    const auto& a = e.items[i];
    const auto& b = r.items[i];
    if (a.item.stage == 0 && a.item.units == 1) {
      EXPECT_TRUE(within_relative(b.manufacturing.value, ratio * a.manufacturing.value, 1e-9)) << a.item.name;
    }
    if (a.item.stage == 1) {
      EXPECT_TRUE(within_relative(b.manufacturing.value, a.manufacturing.value, 1e-12)) << a.item.name;
    }
  }
  // Refurbishment: 50 % of the reusable stage's average manufacturing per flight, with its M&PA.
  EXPECT_TRUE(within_relative(r.refurbishment, 0.5 * 1.0525 * r.stages[0].manufacturing.value, 1e-9));
  // RTLS: no recovery by default; DRL: 50 % of operations (chapter 7's defaults).
  EXPECT_EQ(r.recovery, 0);
  const auto drl = price_vehicle(with_mode(ReuseMode::drl), p, cers, catalog);
  EXPECT_TRUE(within_relative(drl.recovery, 0.5 * drl.operations.total(), 1e-12));
  // Reuse raises the vehicle complexity Q_N from 0.4 N to 0.7 N (Table 5.5) and f1 from 1.0 to 1.2.
  EXPECT_TRUE(within_relative(r.operations.flight_and_mission, 0.7 / 0.4 * e.operations.flight_and_mission, 1e-12));
  EXPECT_TRUE(within_relative(r.stages[1].development.value, 1.2 * e.stages[1].development.value, 1e-12));
}

TEST_F(CostModel, BoundsFollowTheStandardErrors) {
  const auto c = price_vehicle(expendable, CostParameters{}, cers, catalog);
  for (const auto& i : c.items) {
    if (i.item.name != "engines") continue;
    EXPECT_TRUE(within_relative(i.tfu.high, i.tfu.value * std::exp(0.3469), 1e-12));
    EXPECT_TRUE(within_relative(i.tfu.low, i.tfu.value * std::exp(-0.3469), 1e-12));
  }
  EXPECT_LT(c.tfu.low, c.tfu.value);
  EXPECT_GT(c.tfu.high, c.tfu.value);
  EXPECT_LT(c.development.low, c.development.value);
}

TEST_F(CostModel, EveryElementIsPriced) {
  const auto c = price_vehicle(expendable, CostParameters{}, cers, catalog);
  double mass_in_items = 0;
  for (const auto& i : c.items) mass_in_items += i.item.units * i.item.unit_mass_kg;
  double correction_kg = 0;
  for (const auto& s : expendable.stages) correction_kg += s.masses[Element::inert_mass_correction];
  // The default correction allocation (UNPRICED) adds mass that no CER prices (issue 9, item 2):
  // 0.31862 of the modelled liquid-stage elements.
  EXPECT_GT(correction_kg, 0.2 * expendable.inert_mass_kg());
  // Every other inert kilogram of the stages, the fairing and the adapter is in some priced element.
  EXPECT_TRUE(within_relative(mass_in_items + correction_kg, expendable.inert_mass_kg(), 1e-9));
}

// Issue 9: the conventions differ only where the README says; each switch moves only its item.
TEST_F(CostModel, EachConventionSwitchMovesOnlyItsItem) {
  CostParameters base;
  base.first_stage_reuses = 4;
  const Vehicle v = with_mode(ReuseMode::rtls);
  const auto figures = [&](const CostParameters& p) {
    const auto c = price_vehicle(v, p, cers, catalog);
    return std::map<std::string, double>{{"tfu", c.tfu.value},
                                         {"tfu stage 1", c.stages[0].tfu.value},
                                         {"development", c.development.value},
                                         {"manufacturing", c.manufacturing.value},
                                         {"manufacturing stage 2", c.stages[1].manufacturing.value},
                                         {"refurbishment", c.refurbishment},
                                         {"ground", c.operations.ground},
                                         {"flight and mission", c.operations.flight_and_mission},
                                         {"indirect", c.operations.indirect},
                                         {"fees", c.operations.fees_and_insurance}};
  };
  const auto corrected = figures(base);
  ASSERT_EQ(base.switches().reused_stage_divided_twice, false);  // CORRECTED: all off
  struct Case {
    const char* name;
    bool ConventionSwitches::*flag;
    std::set<std::string> moves;
  };
  const std::vector<Case> cases = {
      // Avionics, power, adapter, fairing and equipment bay go to stage 1 and, reused with it, are
      // amortised over its flights (and, with its own refurbishment, refurbished).
      {"vehicle_items_with_first_stage",
       &ConventionSwitches::vehicle_items_with_first_stage,
       {"tfu stage 1", "manufacturing", "manufacturing stage 2", "refurbishment"}},
      {"reused_stage_divided_twice", &ConventionSwitches::reused_stage_divided_twice, {"manufacturing"}},
      {"refurbishment_of_last_unit", &ConventionSwitches::refurbishment_of_last_unit, {"refurbishment"}},
      {"f0_of_two_stages", &ConventionSwitches::f0_of_two_stages, {}},  // two stages: 1.04^2 either way
      {"vehicle_complexity_not_per_stage",
       &ConventionSwitches::vehicle_complexity_not_per_stage,
       {"flight and mission"}},
      {"operations_not_converted",
       &ConventionSwitches::operations_not_converted,
       {"ground", "flight and mission", "indirect", "fees"}},
  };
  for (const auto& k : cases) {
    CostParameters p = base;
    ConventionSwitches sw;
    sw.*k.flag = true;
    p.switches_override = sw;
    const auto flipped = figures(p);
    for (const auto& [name, value] : corrected) {
      if (k.moves.contains(name)) {
        EXPECT_NE(flipped.at(name), value) << k.name << " should move " << name;
      } else {
        EXPECT_EQ(flipped.at(name), value) << k.name << " moved " << name;
      }
    }
  }
  // Every switch on is the THESIS convention.
  CostParameters thesis = base;
  thesis.convention = CostConvention::thesis;
  const auto all = thesis.switches();
  for (const auto& k : cases) EXPECT_TRUE(all.*k.flag) << k.name;
}

TEST_F(CostModel, ThesisDividesTheReusedStageTwice) {
  // Table 5.11: the thesis's reusable stage-1 manufacturing is its cost over the units built divided
  // by the flights per stage twice; CORRECTED divides once. Stage-1 elements of one unit only.
  CostParameters p;
  p.first_stage_reuses = 4;
  const Vehicle v = with_mode(ReuseMode::rtls);
  const auto corrected = price_vehicle(v, p, cers, catalog);
  p.convention = CostConvention::thesis;
  const auto thesis = price_vehicle(v, p, cers, catalog);
  const auto item_named = [](const CostBreakdown& c, const std::string& name, std::size_t stage) {
    const auto it = std::find_if(c.items.begin(), c.items.end(),
                                 [&](const auto& i) { return i.item.name == name && i.item.stage == stage; });
    return it == c.items.end() ? nullptr : &*it;
  };
  const auto* tank = item_named(corrected, "oxidizer_tank", 0);
  const auto* tank_thesis = item_named(thesis, "oxidizer_tank", 0);
  ASSERT_TRUE(tank && tank_thesis);
  EXPECT_TRUE(within_relative(tank_thesis->manufacturing.value, tank->manufacturing.value / 4, 1e-12));
  // The fairing: CORRECTED builds one every flight (on the top stage); THESIS amortises it with stage 1.
  EXPECT_NE(item_named(corrected, "payload_fairing", 1), nullptr);
  EXPECT_EQ(item_named(corrected, "payload_fairing", 0), nullptr);
  EXPECT_NE(item_named(thesis, "payload_fairing", 0), nullptr);
  EXPECT_EQ(item_named(thesis, "payload_fairing", 1), nullptr);
}

TEST_F(CostModel, ParametersOutOfRangeAreRefused) {
  CostParameters p;
  p.first_stage_reuses = 150;
  EXPECT_THROW(price_vehicle(with_mode(ReuseMode::rtls), p, cers, catalog), InputError);
  p = {};
  p.learning_factor = 1.2;
  EXPECT_FALSE(cost_parameter_problems(p).empty());
  p = {};
  p.launches_per_year = -1;
  EXPECT_FALSE(cost_parameter_problems(p).empty());
}

}  // namespace
}  // namespace srlv
