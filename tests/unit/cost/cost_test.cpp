// The cost model's pieces against hand calculations: learning, CERs (Table 5.3), development and
// manufacturing (Appendix C, Eq. 5.5-5.7), operations segments (Table 5.6), money conversion
// (Appendices D and E). The reference values of the development, manufacturing and operations
// tests are the test vectors of the project's cost-model notes (section 8 there), worked by hand
// from the formulas.
#include <gtest/gtest.h>

#include <cmath>

#include "srlv/core/error.hpp"
#include "srlv/cost/cers.hpp"
#include "srlv/cost/development.hpp"
#include "srlv/cost/learning.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/cost/operations.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

// All factors 1 but c_p, as the notes' test vectors take them.
CostParameters unit_factors() {
  CostParameters p;
  p.profit_retention_factor = 0.969466;
  p.transcost = {.f1 = 1.0,
                 .f3 = 1,
                 .f8 = 1,
                 .fc = 1,
                 .fv = 1,
                 .f10_development = 1,
                 .f10_manufacturing = 1,
                 .f11_development = 1,
                 .f11_manufacturing = 1,
                 .f11_operations = 1};
  return p;
}

TEST(Learning, WrightCurveAtNinetyPercent) {
  // n^(ln 0.9 / ln 2): each doubling costs 10 % less.
  EXPECT_TRUE(within_relative(wright_unit_factor(2, 0.9), 0.9, 1e-12));
  EXPECT_TRUE(within_relative(wright_unit_factor(100, 0.9), 0.4966, 1e-3));
  // Cumulative averages of the notes' table: 0.799 (10), 0.643 (50), 0.581 (100), 0.525 (200).
  EXPECT_NEAR(mean_unit_factor(1, 10, 0.9), 0.799, 5e-4);
  EXPECT_NEAR(mean_unit_factor(1, 50, 0.9), 0.643, 5e-4);
  EXPECT_NEAR(mean_unit_factor(1, 100, 0.9), 0.581, 5e-4);
  EXPECT_NEAR(mean_unit_factor(1, 200, 0.9), 0.525, 5e-4);
}

TEST(Learning, LongRunsMatchTheDirectSum) {
  for (long last : {64L, 65L, 900L, 5000L}) {
    for (long first : {1L, 37L}) {
      double direct = 0;
      for (long k = first; k <= last; ++k) direct += wright_unit_factor(static_cast<double>(k), 0.85);
      EXPECT_TRUE(
          within_relative(mean_unit_factor(first, last, 0.85), direct / static_cast<double>(last - first + 1), 1e-9))
          << first << ".." << last;
    }
  }
}

TEST(Cers, Table5_3HandCalculations) {
  const auto cers = CerTable::builtin();
  EXPECT_TRUE(within_relative(cers.get("engine").unit_cost_keur(1000), 31.48271 * std::pow(1000, 0.78811), 1e-12));
  EXPECT_TRUE(within_relative(cers.get("engine").unit_cost_keur(1000), 7284.54, 1e-6));
  EXPECT_TRUE(within_relative(cers.get("solid_casing").unit_cost_keur(10000), 5427.76, 1e-6));
  EXPECT_TRUE(within_relative(cers.get("interstage").unit_cost_keur(500), 459.960, 1e-6));
  EXPECT_DOUBLE_EQ(*cers.get("engine").se_log, 0.3469);
  EXPECT_FALSE(cers.get("comms").se_log.has_value());  // "one data point"
  EXPECT_THROW(cers.get("warp_drive"), InputError);
}

TEST(Development, OneUnitTestVector) {
  // The notes' vector (TFU 1000 k EUR, #HW 1: FM1 947.5, ENG 2842.5, MAIT 3884.75, MP/A 353.18,
  // C_dev 6864.2) reads Eq. C.1 as FM1 = TFU (1 - M/PA). Issue 9's reading, FM1 = TFU with M&PA on
  // top (what the thesis's chapter-7 development figures imply), divides each by 0.9475:
  // FM1 1000, ENG 3000, MAIT 4100, MP/A 0.0525 * 7100 = 372.75, C_dev 0.969466 * 7472.75 = 7244.6.
  const auto p = unit_factors();
  const auto d = element_development(1000, 1, p);
  EXPECT_NEAR(d.fm1, 1000, 1e-9);
  EXPECT_NEAR(d.eng, 3000, 1e-9);
  EXPECT_NEAR(d.mait, 4100, 1e-9);
  EXPECT_NEAR(d.mpa, 372.75, 1e-9);
  EXPECT_NEAR(p.profit_retention_factor * (d.without_mpa() + d.mpa), 6864.2 / 0.9475, 0.06);
}

TEST(Development, NineUnitTestVector) {
  // #HW 9, L_d the mean learning over the nine units: the notes' MAIT 9844.33 and C_dev 12 945.2,
  // divided by 0.9475 as above.
  const auto p = unit_factors();
  const auto d = element_development(1000, 9, p);
  EXPECT_NEAR(d.mait, 9844.33 / 0.9475, 0.02);
  EXPECT_NEAR(p.profit_retention_factor * (d.without_mpa() + d.mpa), 12945.2 / 0.9475, 0.06);
}

TEST(Development, TransCostFactors) {
  // Eq. 5.4 with the defaults: c_p 0.9695, f0 = 1.04^2, f1 1.0 (expendable) or 1.2 (reusable), f3 1,
  // f10 0.8, f11 0.5.
  const CostParameters p;
  EXPECT_NEAR(development_factor(p, ReuseMode::expendable, 2), 0.9695 * 1.0816 * 0.8 * 0.5, 1e-12);
  EXPECT_NEAR(development_factor(p, ReuseMode::rtls, 2), 0.9695 * 1.0816 * 1.2 * 0.8 * 0.5, 1e-12);
  EXPECT_NEAR(manufacturing_factor(p), 0.9695 * 0.8 * 0.55, 1e-12);
}

TEST(Manufacturing, UnitTestVectors) {
  // C_man = c_p FM1 L(n) (1 + M/PA): 966.79 for the first unit, 533.44 for the 50th (n-th unit).
  auto p = unit_factors();
  p.learning_mode = LearningMode::nth;
  const double fm1 = 947.5;
  EXPECT_NEAR(p.profit_retention_factor * element_manufacturing_per_vehicle(fm1, 1, 1, p) * 1.0525, 966.79, 0.01);
  EXPECT_NEAR(p.profit_retention_factor * element_manufacturing_per_vehicle(fm1, 1, 50, p) * 1.0525, 533.44, 0.01);
  // Average over 100 units built: FM1 times the mean factor 0.5814.
  p.learning_mode = LearningMode::average;
  EXPECT_NEAR(element_manufacturing_per_vehicle(fm1, 1, 100, p), fm1 * 0.58141, 0.01);
  // Nine engines a vehicle, 100 vehicles: the engines are one series of 900 units.
  EXPECT_NEAR(element_manufacturing_per_vehicle(fm1, 9, 100, p), 9 * fm1 * 0.418782, 0.01);
}

TEST(Operations, TestVectors) {
  // W 301 200, 10 launches a year, M0 13 Mg, N 2, fv 0.8, fc 1, f8 1, f11 0.5, L_ops 0.64284:
  // ground 706.6, flight and mission (Q_N 0.8) 693.5, indirect (S 0.2) 4027.2 k EUR (printed to 0.1).
  auto p = unit_factors();
  p.launches_per_year = 10;
  p.transcost.fv = 0.8;
  p.transcost.f11_operations = 0.5;
  EXPECT_NEAR(ground_operations_keur(p, 13, 2, 0.64284), 706.6, 0.05);
  EXPECT_NEAR(flight_and_mission_operations_keur(p, 0.8, 0.64284), 693.5, 0.1);
  EXPECT_NEAR(indirect_operations_keur(p), 4027.2, 0.05);
  // Table 5.5 defaults: I 100 + F 1220 + 5.51 EUR/kg * 500 kg; T_S 5.365 EUR/kg * 13 Mg.
  const CostParameters d;
  EXPECT_NEAR(fees_and_insurance_keur(d, 500), 1322.755, 1e-9);
  EXPECT_NEAR(transport_keur(d, 13), 69.745, 1e-9);
  // 10 t at O/F 2.5: 2857.1 kg of fuel at 3.7 EUR/kg and 7142.9 kg of LOX at 0.27 EUR/kg.
  EXPECT_NEAR(propellant_keur(10000, 2.5, 3.7, 0.27), (2857.142857 * 3.7 + 7142.857143 * 0.27) / 1000, 1e-6);
}

TEST(Money, AppendicesDAndE) {
  // Section 5.2: 286 764 k EUR (2015) is 292.8 M$ (2010): 1.1101 $/EUR (Table D.1), then 2010 -> 2015
  // 1.087 (Table E.1); the thesis prints 0.1 M$.
  EXPECT_NEAR(MoneyConverter("USD", 2010).from_keur2015(286764) / 1e3, 292.8, 0.1);
  // FY2018: 1.1101 * 1.063 (Table E.1).
  EXPECT_NEAR(MoneyConverter("USD", 2018).from_keur2015(1000), 1180.04, 0.01);
  EXPECT_NEAR(MoneyConverter("EUR", 2015).from_keur2015(1000), 1000, 1e-9);
  EXPECT_EQ(MoneyConverter("USD", 2018).unit(), "k USD (FY2018)");
  EXPECT_THROW(MoneyConverter("GBP", 2018), InputError);
  EXPECT_THROW(MoneyConverter("USD", 1990), InputError);
  EXPECT_THROW(MoneyConverter("EUR", 2030), InputError);  // no exchange rate for 2030
}

}  // namespace
}  // namespace srlv
