// The cost model's THESIS convention against the thesis's chapter-7 results (section 7.1: expendable
// two-stage LOX/RP-1 designs, 20 launches a year, 100 launches, FY2018 k$), as issue 9 gives them:
// GTOW from its Table 7.2, the stage flight-unit costs (TFU), and the operations per flight, the
// amortised development and the average manufacturing. The inputs are the thesis's figures; the
// functions under test are the operations, development and manufacturing of the model. Tolerance 2 %
// (issue 9's acceptance). Chapter 7 prices expendables with f1 = 1.1 (the text of section 5.1.2
// says 1.0), so these cases set it.
#include <gtest/gtest.h>

#include "srlv/cost/cost_model.hpp"
#include "srlv/cost/development.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/cost/operations.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

struct Design {
  const char* name;
  int engines_stage1;
  double gtow_kg, payload_kg;
  double tfu1_kusd, tfu2_kusd;  // FY2018
  double operations_kusd, development_amortized_kusd, manufacturing_kusd;
};

// Issue 9, "Calibration data" (thesis section 7.1, masses from its Table 7.2).
constexpr Design kDesigns[] = {
    {"500 kg, 9 engines", 9, 29158, 500, 21864, 1658.6, 5224.4, 495.44, 5288.7},
    {"100 kg, 9 engines", 9, 13532, 100, 16386, 1352.2, 4947.0, 387.85, 4026.4},
    {"500 kg, 1 engine", 1, 19672, 500, 13564, 1457.0, 5062.4, 517.11, 3915.0},
    {"100 kg, 1 engine", 1, 10717, 100, 10488, 1146.0, 4893.0, 400.51, 3032.3},
};

CostParameters chapter7(CostConvention convention) {
  CostParameters p;  // 20 launches a year, 100 launches (section 6.4), f_c 0.7
  p.convention = convention;
  p.transcost.f1 = 1.1;
  return p;
}

// The propellant cost: Table 7.2's propellant masses are not in the issue; about 92 % of the GTOW
// less the payload is propellant for these designs, at O/F 2.4 and the prices of the model's own
// LOX/RP-1 data. It is under 1 % of the operations.
double propellant_keur2015(const Design& d) {
  const auto& rp1 = PropellantCatalog::builtin().get("LOX_RP1");
  return propellant_keur(0.92 * (d.gtow_kg - d.payload_kg), 2.4, rp1.fuel_price_eur_per_kg,
                         rp1.oxidizer_price_eur_per_kg);
}

double operations_kusd(const Design& d, CostConvention convention) {
  const auto p = chapter7(convention);
  const auto ops = operations_per_flight({.gtow_kg = d.gtow_kg,
                                          .payload_kg = d.payload_kg,
                                          .stages = 2,
                                          .mode = ReuseMode::expendable,
                                          .propellant_keur = propellant_keur2015(d)},
                                         p);
  return MoneyConverter(p.currency, p.year).from_keur2015(ops.total());
}

TEST(ThesisCalibration, OperationsPerFlight) {
  // THESIS: Table 5.6 with f_c 0.7, Q_N 0.4 for the vehicle and the total left in k EUR of 2015 under
  // the k$ label: within 2 % (the reconstruction gives 0.2 %).
  for (const auto& d : kDesigns)
    EXPECT_TRUE(within_relative(operations_kusd(d, CostConvention::thesis), d.operations_kusd, 0.02)) << d.name;
  // CORRECTED converts and counts Q_N per stage: 20 to 30 % more (the ratio of the conversion, 1.18, and
  // the second stage's flight operations).
  for (const auto& d : kDesigns) {
    const double ratio = operations_kusd(d, CostConvention::corrected) / d.operations_kusd;
    EXPECT_GT(ratio, 1.2) << d.name;
    EXPECT_LT(ratio, 1.3) << d.name;
  }
}

// Development (Eq. 5.4, C.1-C.5) and average manufacturing (Eq. 5.5-5.7) of a stage of single-unit
// elements and, for stage 1, its engines, as the model prices each element (ElementPricer, the
// arithmetic of price_vehicle), M&PA included; money is linear in the TFU, so the k$ TFUs go in as
// they are.
struct DevMan {
  double development = 0, manufacturing = 0;
};

DevMan stage_cost(double tfu_single_units, double tfu_engines, int engines, const CostParameters& p) {
  ElementPricer price(p, ReuseMode::expendable, 2);
  DevMan c;
  const auto add = [&](const ElementCost& e) {
    c.development += e.development + e.development_mpa;
    c.manufacturing += e.manufacturing + e.manufacturing_mpa;
  };
  add(price(tfu_single_units, 1, false));
  if (engines > 0 && tfu_engines > 0) add(price(tfu_engines / engines, engines, false));
  return c;
}

TEST(ThesisCalibration, OneEngineDesignsDevelopmentAndManufacturing) {
  // Every element one unit a vehicle: the TFUs of the issue are the whole input.
  const auto p = chapter7(CostConvention::thesis);
  for (const auto& d : kDesigns) {
    if (d.engines_stage1 != 1) continue;
    const auto c = stage_cost(d.tfu1_kusd + d.tfu2_kusd, 0, 0, p);
    EXPECT_TRUE(within_relative(c.development / p.total_launches, d.development_amortized_kusd, 0.02)) << d.name;
    EXPECT_TRUE(within_relative(c.manufacturing, d.manufacturing_kusd, 0.02)) << d.name;
  }
}

TEST(ThesisCalibration, NineEngineDesignsAreConsistent) {
  // The issue does not split stage 1's TFU into engines and the rest. Solve the engines' TFU from
  // the manufacturing figure (nine units a vehicle learn over 900 units), then check the development,
  // which depends on the split differently (Eq. C.5's #HW = 9): within 2 %.
  const auto p = chapter7(CostConvention::thesis);
  for (const auto& d : kDesigns) {
    if (d.engines_stage1 != 9) continue;
    const double total = d.tfu1_kusd + d.tfu2_kusd;
    const auto all_single = stage_cost(total, 0, 0, p);
    const auto engines_only = stage_cost(0, 1.0, 9, p);  // per k$ of engine TFU
    const auto single_per_k = stage_cost(1.0, 0, 0, p);
    const double engines_tfu =
        (all_single.manufacturing - d.manufacturing_kusd) / (single_per_k.manufacturing - engines_only.manufacturing);
    ASSERT_GT(engines_tfu, 0.3 * d.tfu1_kusd) << d.name;  // the engines are a large share of stage 1
    ASSERT_LT(engines_tfu, d.tfu1_kusd) << d.name;
    const auto c = stage_cost(total - engines_tfu, engines_tfu, 9, p);
    EXPECT_TRUE(within_relative(c.development / p.total_launches, d.development_amortized_kusd, 0.02)) << d.name;
  }
}

TEST(ThesisCalibration, F0OfTwoStages) {
  // The thesis's development/TFU implies f0 = 1.04^2 for its three-stage Pegasus XL too.
  auto p = chapter7(CostConvention::thesis);
  EXPECT_DOUBLE_EQ(development_factor(p, ReuseMode::expendable, 3), development_factor(p, ReuseMode::expendable, 2));
  p.convention = CostConvention::corrected;
  EXPECT_NEAR(development_factor(p, ReuseMode::expendable, 3) / development_factor(p, ReuseMode::expendable, 2), 1.04,
              1e-12);
}

}  // namespace
}  // namespace srlv
