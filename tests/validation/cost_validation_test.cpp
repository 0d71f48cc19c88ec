// The cost model against the thesis's Falcon 9 FT cases (section 5.2, Tables 5.10 and 5.11; values
// in data/validation, transcribed from the thesis), under Table 5.11's assumptions: 100 units, 20
// launches a year, 4 flights per returned first stage; and against its section 7.1 designs (issue 9's
// calibration data, data/validation/section_7_1_calibration.csv). THESIS reproduces the published
// arithmetic; CORRECTED removes its slips (README, "The cost conventions").
#include <gtest/gtest.h>

#include <cmath>

#include "srlv/cost/money.hpp"
#include "srlv/validation/cost_cases.hpp"
#include "support/reference.hpp"

namespace srlv::validation {
namespace {

using test::within_relative;

// The order of falcon9_cost_tables.
constexpr std::size_t kThesisBreakdown = 0, kThesisPrices = 1, kCorrectedBreakdown = 2, kCorrectedPrices = 3,
                      kThesisCalibration = 4, kCorrectedCalibration = 5;
constexpr std::size_t kTfu = 0, kDevelopment = 1, kManufacturing = 2;

class CostValidation : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
  VehicleModelConstants constants;
  std::vector<ValidationTable> tables = falcon9_cost_tables(catalog, constants);

  const Comparison& row(std::size_t table, std::size_t figure, const std::string& name) const {
    for (const auto& r : tables.at(table).figures.at(figure).rows)
      if (r.case_name == name) return r;
    throw std::runtime_error("no row " + name);
  }
  bool within(std::size_t table, std::size_t figure, const std::string& name, double tolerance) const {
    return within_relative(row(table, figure, name).ours, row(table, figure, name).thesis, tolerance);
  }
};

TEST_F(CostValidation, ThesisTable5_11WithinFivePercent) {
  // Issue 9: THESIS within 5 % of Tables 5.10-5.11 (ours: TFU -3.7 % / -4.5 %, development -0.7 %,
  // manufacturing +3.5 %, the reusable stage 1's doubly divided manufacturing -1.9 %).
  for (const char* c : {"expendable, vehicle", "reusable, vehicle"})
    EXPECT_TRUE(within(kThesisBreakdown, kTfu, c, 0.05)) << c;
  // Known deviation (README), no reference for its bound: the observed -6.6 % held to 10 % so that a
  // change shows; stage 2 carries 3 300 k EUR of the vehicle's TFU too much.
  EXPECT_TRUE(within(kThesisBreakdown, kTfu, "expendable, stage 1", 0.10));
  EXPECT_TRUE(within(kThesisBreakdown, kDevelopment, "expendable, vehicle", 0.05));
  EXPECT_TRUE(within(kThesisBreakdown, kDevelopment, "expendable, m&pa", 0.05));
  EXPECT_TRUE(within(kThesisBreakdown, kDevelopment, "expendable, stage 1", 0.05));
  EXPECT_TRUE(within(kThesisBreakdown, kManufacturing, "expendable, vehicle", 0.05));
  EXPECT_TRUE(within(kThesisBreakdown, kManufacturing, "expendable, stage 1", 0.05));
  EXPECT_TRUE(within(kThesisBreakdown, kManufacturing, "reusable, stage 1", 0.05));
  // Not within 5 % (README): the stage split of the TFU (stage 2 +19 %), the reusable development
  // (+7 %) and the stage-2 manufacturing (+50 %): the two tests below.
}

TEST_F(CostValidation, ThesisReusableDevelopmentWithinTheF1Range) {
  // Development is linear in f1, which section 5.1.2 gives for reusable systems as 1.1 to 1.3 (1.2,
  // the model's, its middle): the thesis's reusable development lies between the model's at the ends
  // of that range (ours at 1.2 within -7.7 % and +9.1 % of it; the thesis's figure implies f1 ~1.12).
  const double thesis = row(kThesisBreakdown, kDevelopment, "reusable, vehicle").thesis;
  const auto development_at = [&](double f1) {
    auto p = table_5_11_parameters();
    p.transcost.f1 = f1;
    const auto v = build_vehicle(falcon9_ft(13680, ReuseMode::rtls, 0.17), catalog, falcon9_cost_constants(constants));
    return price_vehicle(v.value(), p, CerTable::builtin(), catalog).development.value;
  };
  EXPECT_TRUE(within_relative(development_at(1.2), row(kThesisBreakdown, kDevelopment, "reusable, vehicle").ours,
                              1e-12));  // the table's case
  EXPECT_LE(development_at(1.1), thesis);
  EXPECT_GE(development_at(1.3), thesis);
}

TEST_F(CostValidation, ThesisStage2ManufacturingIsAKnownDeviation) {
  // Known deviation, no reference tolerance. Every element of the expendable stage 2 is one unit a
  // vehicle, so by Eq. 5.5-5.7 its average manufacturing is c_p f10 f11 L of its TFU, L the mean
  // Wright factor over the 100 units built (p = 0.9): 0.248 (c_p 0.9695, Table 5.4; f10 0.8, f11
  // 0.55, section 5.1.3). The model holds that exactly; Table 5.11's stage 2 makes 0.197 of its TFU
  // (3 369 of 17 071 k EUR), less than any one-unit element learning over 100 units can, and with its
  // TFU 19 % higher the model's stage-2 manufacturing comes out 50 % above the thesis's.
  double learning = 0;
  for (int n = 1; n <= 100; ++n) learning += std::pow(n, std::log2(0.9)) / 100;
  const double one_unit_ratio = 0.9695 * 0.8 * 0.55 * learning;
  const auto& tfu = row(kThesisBreakdown, kTfu, "expendable, stage 2");
  const auto& manufacturing = row(kThesisBreakdown, kManufacturing, "expendable, stage 2");
  EXPECT_TRUE(within_relative(manufacturing.ours / tfu.ours, one_unit_ratio,
                              1e-8));  // learning.cpp: the tail of a long run within 1e-9
  EXPECT_LT(manufacturing.thesis / tfu.thesis, 0.9 * one_unit_ratio);  // the deviation: 20 % below it
}

TEST_F(CostValidation, Section5_2Figures) {
  // Development 292.8 M$ (2010) and the expendable price 54.8 M$ (2015): THESIS within 5 %.
  EXPECT_TRUE(within_relative(row(kThesisPrices, 0, "Falcon 9 FT").ours, 292.8, 0.05));
  EXPECT_TRUE(within_relative(row(kThesisPrices, 2, "Falcon 9 FT").ours, 54.8, 0.05));
  // The reusable price drop: CORRECTED, dividing once and building a fairing every flight, is held to
  // the ~30 % that SpaceX stated (Shotwell, cited in section 5.2) to within 10 points; THESIS, dividing
  // twice, drops more than the thesis's 35.9 %.
  EXPECT_NEAR(row(kCorrectedPrices, 4, "Falcon 9 FT").ours, 30.0, 10.0);
  EXPECT_GT(row(kThesisPrices, 4, "Falcon 9 FT").ours, 35.9);
}

TEST_F(CostValidation, ConventionsAgreeOnExpendableTotals) {
  // The conventions move the vehicle-level items between the stages, not the vehicle's totals.
  for (std::size_t f : {kTfu, kDevelopment, kManufacturing})
    EXPECT_TRUE(within_relative(row(kCorrectedBreakdown, f, "expendable, vehicle").ours,
                                row(kThesisBreakdown, f, "expendable, vehicle").ours, 1e-12));
  // CORRECTED's reusable stage 1 is divided once: four times THESIS's less the vehicle-level items it
  // no longer carries, so at least twice.
  EXPECT_GT(row(kCorrectedBreakdown, kManufacturing, "reusable, stage 1").ours,
            2 * row(kThesisBreakdown, kManufacturing, "reusable, stage 1").ours);
}

TEST_F(CostValidation, ThesisSection7_1CalibrationWithinTwoPercent) {
  // Issue 9: operations (all four designs), amortised development and average manufacturing (the
  // one-engine designs, whose TFU needs no split) within 2 %.
  for (std::size_t f = 0; f < 3; ++f)
    for (const auto& r : tables.at(kThesisCalibration).figures.at(f).rows)
      EXPECT_TRUE(within_relative(r.ours, r.thesis, 0.02)) << r.case_name;
  // CORRECTED's operations: the conversion to k$ and Q_N per stage, 20-30 % above.
  for (const auto& r : tables.at(kCorrectedCalibration).figures.at(0).rows) {
    EXPECT_GT(r.ours / r.thesis, 1.2) << r.case_name;
    EXPECT_LT(r.ours / r.thesis, 1.3) << r.case_name;
  }
}

}  // namespace
}  // namespace srlv::validation
