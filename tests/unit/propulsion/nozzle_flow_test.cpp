// Flow separation in the vehicle and the flight (issue 14, section 5): the reference design's vacuum
// upper stage separates at sea level and its sea-level-sized first stage does not (Summerfield's
// criterion, p_e < 0.4 p_a; Sutton and Biblarz, Rocket Propulsion Elements, section 3.3); the flight
// takes its thrust from thrust_at_ambient (tests/unit/propulsion/propulsion_test.cpp checks it against the
// isentropic relations) under the config's convention, read and range-checked at load.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "srlv/config/read_flight.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/propulsion/nozzle_separation.hpp"
#include "srlv/trajectory/propagate.hpp"

#ifndef SRLV_EXAMPLES_DIR
#error "SRLV_EXAMPLES_DIR must name the examples folder"
#endif

namespace srlv {
namespace {

constexpr double kSeaLevel_Pa = 101325.0;  // US Standard Atmosphere 1976

std::string reference_design_text() {
  std::ifstream in(std::string(SRLV_EXAMPLES_DIR) + "/reference_500kg_rp1_design.pbtxt");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Built {
  Vehicle vehicle;
  FlightSettings settings;
};

// The reference design (examples/reference_500kg_rp1_design.pbtxt) with `flight_block` appended.
Built reference_vehicle(const std::string& flight_block = "") {
  const auto doc = config::Document::parse(reference_design_text() + flight_block, "reference_500kg_rp1_design.pbtxt");
  const auto propellants = PropellantCatalog::builtin();
  const auto design = config::read_vehicle_design(*doc, propellants);
  auto built = build_vehicle(design, propellants, config::read_model_constants(*doc));
  EXPECT_TRUE(built.feasible()) << built.reason();
  return {built.value(), config::read_flight_inputs(*doc, design, config::ReturnInputs::skip).settings};
}

TEST(NozzleFlow, TheVacuumUpperStageOfTheReferenceDesignSeparatesAtSeaLevel) {
  // Upper stage: p_e = 0.03849 bar, a tenth of 0.4 x 1.01325 bar; first stage: p_e = 0.6772 bar, above.
  const auto v = reference_vehicle().vehicle;
  ASSERT_EQ(v.stages.size(), 2u);
  const auto& upper = v.stages[1].engine;
  const auto upper_sea_level = thrust_at_ambient(upper, kSeaLevel_Pa);
  EXPECT_TRUE(upper_sea_level.separated);
  EXPECT_LT(upper_sea_level.separation_area_ratio, upper.expansion_ratio);
  EXPECT_GT(upper_sea_level.thrust_N, std::max(0.0, upper.thrust_N(kSeaLevel_Pa)));  // cutting the nozzle gains thrust
  EXPECT_FALSE(thrust_at_ambient(upper, 0.0).separated);                             // in vacuum it flows full
  EXPECT_FALSE(thrust_at_ambient(v.stages[0].engine, kSeaLevel_Pa).separated);
}

TEST(NozzleFlow, TheConfigChoosesTheConventionAndTheCriterion) {
  EXPECT_EQ(reference_vehicle().settings.nozzle_flow.thrust, OverexpandedThrust::separated_flow);
  EXPECT_EQ(reference_vehicle().settings.nozzle_flow.separation_pressure_ratio, kSummerfieldSeparationPressureRatio);
  const auto thesis =
      reference_vehicle("flight { overexpanded_thrust: THESIS separation_pressure_ratio: 0.25 }").settings.nozzle_flow;
  EXPECT_EQ(thesis.thrust, OverexpandedThrust::thesis);
  EXPECT_EQ(thesis.separation_pressure_ratio, 0.25);
  // 0 < k < 1: a ratio of a wall pressure below the ambient to the ambient.
  for (const char* bad : {"0", "1", "-0.1", "nan"})
    EXPECT_THROW(reference_vehicle(std::string("flight { separation_pressure_ratio: ") + bad + " }"),
                 config::ConfigError)
        << bad;
}

TEST(NozzleFlow, TheFlightBurnsWithTheConfiguredThrust) {
  // The upper stage's engine lit at sea level (r = the Earth's radius, at rest): the flight's thrust
  // is thrust_at_ambient's under each convention, throttled as the phase says.
  for (const char* block : {"", "flight { overexpanded_thrust: THESIS }"}) {
    const auto built = reference_vehicle(block);
    const auto& engine = built.vehicle.stages[1].engine;
    const EarthModel earth;
    const Us76Atmosphere atmosphere;
    const PropagationContext context{earth, atmosphere, built.settings, 0.0, 0.0};
    Phase burn;
    burn.engines = 2;
    burn.engine = &engine;
    burn.throttle = 0.7;
    burn.attitude = Attitude::fixed;
    burn.body = {.length_m = 10, .diameter_m = 1};
    const auto c = flight_conditions(burn, context, 0.0, Vec3(earth.radius_m, 0, 0), Vec3::Zero(), 1000);
    const double p_a = c.air.pressure_Pa;
    ASSERT_NEAR(p_a, kSeaLevel_Pa, 1e-6);
    EXPECT_EQ(c.thrust_N, 2 * thrust_at_ambient(engine, p_a, 0.7, built.settings.nozzle_flow).thrust_N) << block;
    const double ideal_N = std::max(0.0, 0.7 * engine.thrust_vac_N - engine.correction * engine.exit_area_m2 * p_a);
    if (built.settings.nozzle_flow.thrust == OverexpandedThrust::thesis)
      EXPECT_EQ(c.thrust_N, 2 * ideal_N);
    else
      EXPECT_GT(c.thrust_N, 2 * ideal_N);
  }
}

}  // namespace
}  // namespace srlv
