// The flight model against the thesis's SES-10 downrange-landing case (section 4.4, Tables 4.1 and
// 4.2; values in data/validation/table_4_2_ses10.csv, transcribed from the thesis).
#include <gtest/gtest.h>

#include <cmath>

#include "srlv/validation/flight_cases.hpp"
#include "support/reference.hpp"

namespace srlv::validation {
namespace {

using test::within_relative;

class Ses10 : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto catalog = PropellantCatalog::builtin();
    flown = new Ses10Flight(fly_ses10(catalog, VehicleModelConstants{}));
    table = new ValidationTable(ses10_table(*flown));
  }
  static void TearDownTestSuite() {
    delete flown;
    delete table;
  }
  static const Comparison& figure(const std::string& quantity) {
    for (const auto& f : table->figures)
      if (f.quantity == quantity) return f.rows.front();
    throw std::runtime_error("no figure " + quantity);
  }
  static Ses10Flight* flown;
  static ValidationTable* table;
};
Ses10Flight* Ses10::flown = nullptr;
ValidationTable* Ses10::table = nullptr;

TEST_F(Ses10, MecoWithinTenPercentOfTheThesis) {
  // Issue: MECO time, altitude, downrange and speed within 10 % of the thesis's model values.
  for (const char* q : {"meco_time", "meco_altitude", "meco_downrange", "meco_speed"})
    EXPECT_TRUE(within_relative(figure(q).ours, figure(q).thesis, 0.10)) << q;
}

TEST_F(Ses10, MaximumDynamicPressure) {
  // 27.14 kPa in the thesis's model, 30.49 kPa reconstructed from the webcast: within 15 % of both.
  EXPECT_TRUE(within_relative(figure("max_dynamic_pressure").ours, figure("max_dynamic_pressure").thesis, 0.15));
  EXPECT_TRUE(within_relative(figure("max_dynamic_pressure").ours, *figure("max_dynamic_pressure").actual, 0.15));
}

TEST_F(Ses10, TheStageLandsWithinTheRequirements) {
  // After its solved landing burn the first stage stops within REQ-TR-004 and -005 (1 m, 5 m/s); the
  // SES-10 mission had no landing target distance in the thesis's inputs.
  const auto& d = *flown->flight.descent;
  EXPECT_TRUE(d.landed) << d.reason;
  EXPECT_LE(std::abs(d.landing_altitude_m), 1.0);
  EXPECT_LE(d.landing_speed_mps, 5.0);
  // The drone ship was 626.9 km downrange; the thesis's model landed at 555.7 km: ours within 20 % of both.
  EXPECT_TRUE(within_relative(d.landing_downrange_m, 626.9e3, 0.20));
  EXPECT_TRUE(within_relative(d.landing_downrange_m, 555.7e3, 0.20));
}

TEST_F(Ses10, TheReentryBurnIsFlownBetweenItsAltitudes) {
  // Configured 72 -> 38.5 km (Table 4.2's model values): the report gives where the burn really
  // started and ended (1 m, the event's accuracy is far better), and it slows the stage.
  const auto& d = *flown->flight.descent;
  ASSERT_TRUE(d.reentry_burn_flown) << d.reason;
  EXPECT_NEAR(d.reentry_start_altitude_m, 72000, 1.0);
  EXPECT_NEAR(d.reentry_end_altitude_m, 38500, 1.0);
  EXPECT_LT(d.reentry_end_speed_mps, d.reentry_start_speed_mps - 300);
  EXPECT_TRUE(d.landing_burn_flown);
  EXPECT_GE(d.landing_burn_start_altitude_m, 500);
  EXPECT_LE(d.landing_burn_start_altitude_m, 15000);
}

TEST_F(Ses10, TheStageLandsWithoutGridFins) {
  // Issue 10: with the re-entry burn ending at its altitude and the landing burn solved, the SES-10
  // stage lands within REQ-TR-004/005 without any grid-fin drag, inside the descent's 200 kPa and
  // 20 g (section 4.3).
  auto plan = ses10_plan();
  plan.grid_fin_axial_coefficient = 0;
  const auto d = simulate_return(flown->vehicle, ses10_mission(), flown->flight.ascent, plan, FlightSettings{});
  EXPECT_TRUE(d.landed) << d.reason;
  EXPECT_LE(std::abs(d.landing_altitude_m), 1.0);
  EXPECT_LE(d.landing_speed_mps, 5.0);
  EXPECT_TRUE(d.violations.empty());
  EXPECT_LT(d.max_dynamic_pressure_Pa, 200e3);
  EXPECT_GT(d.propellant_left_kg, 0.0);
}

}  // namespace
}  // namespace srlv::validation
