// Config errors name the file, the line and the field (DESIGN.md contracts; issue list of bad inputs).
#include <gtest/gtest.h>

#include <string>

#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_flight.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv::config {
namespace {

// Line numbers of this text matter: the tests below point at them.
const std::string kBase =
    "mission { payload_mass_kg: 500 }\n"               // 1
    "stage {\n"                                        // 2
    "  kind: LIQUID propellant: LOX_RP1 engines: 9\n"  // 3
    "  chamber_pressure_bar { value: 100 }\n"          // 4
    "  exit_pressure_bar { value: 0.8 }\n"             // 5
    "  stage_diameter_m { value: 1.8 }\n"              // 6
    "  exit_diameter_m { value: 0.45 }\n"              // 7
    "  burn_time_s { value: 160 }\n"                   // 8
    "  mixture_ratio { value: 2.4 }\n"                 // 9
    "}\n"                                              // 10
    "stage {\n"                                        // 11
    "  kind: LIQUID propellant: LOX_RP1\n"             // 12
    "  chamber_pressure_bar { value: 100 }\n"          // 13
    "  exit_pressure_bar { value: 0.05 }\n"            // 14
    "  exit_diameter_m { value: 1.2 }\n"               // 15
    "  burn_time_s { value: 300 }\n"                   // 16
    "  mixture_ratio { value: 2.4 }\n"                 // 17
    "}\n";                                             // 18

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

struct Failure {
  int line = 0;
  std::string field;
  std::string message;
};

Failure failure_of(const std::string& text) {
  const auto catalog = PropellantCatalog::builtin();
  try {
    const auto doc = Document::parse(text, "design.pbtxt");
    read_model_constants(*doc);
    read_vehicle_design(*doc, catalog);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), "design.pbtxt");
    EXPECT_NE(std::string(e.what()).find("design.pbtxt:" + std::to_string(e.line())), std::string::npos) << e.what();
    return {e.line(), e.field(), e.what()};
  }
  ADD_FAILURE() << "no ConfigError";
  return {};
}

TEST(Config, TheBaseDesignReads) {
  const auto catalog = PropellantCatalog::builtin();
  const auto doc = Document::parse(kBase, "design.pbtxt");
  const auto design = read_vehicle_design(*doc, catalog);
  ASSERT_EQ(design.stages.size(), 2u);
  EXPECT_DOUBLE_EQ(design.stages[0].chamber_pressure_Pa, 100e5);  // bar -> Pa at the edge
  EXPECT_DOUBLE_EQ(design.stages[1].diameter_m, 1.8);             // inherited from the stage below
  EXPECT_EQ(design.stages[0].engines, 9);
}

TEST(Config, UnknownField) {
  const auto f =
      failure_of(replace(kBase, "  burn_time_s { value: 160 }\n", "  burn_time_s { value: 160 }\n  thrust_kN: 5\n"));
  EXPECT_EQ(f.line, 9);
  EXPECT_EQ(f.field, "thrust_kN");
}

TEST(Config, MissingRequiredValue) {
  const auto f = failure_of(replace(kBase, "  burn_time_s { value: 300 }\n", ""));
  EXPECT_EQ(f.line, 11);
  EXPECT_EQ(f.field, "stage[2]");
  EXPECT_NE(f.message.find("burn_time_s"), std::string::npos);
}

TEST(Config, NegativeDiameter) {
  const auto f = failure_of(replace(kBase, "stage_diameter_m { value: 1.8 }", "stage_diameter_m { value: -1.8 }"));
  EXPECT_EQ(f.line, 6);
  EXPECT_EQ(f.field, "stage[1].stage_diameter_m");
}

TEST(Config, ExitPressureAboveChamberPressure) {
  const auto f = failure_of(replace(kBase, "exit_pressure_bar { value: 0.8 }", "exit_pressure_bar { value: 120 }"));
  EXPECT_EQ(f.line, 5);
  EXPECT_EQ(f.field, "stage[1].exit_pressure_bar");
}

TEST(Config, NozzlesMustPackWithinTheStage) {
  // Nine 1.9 m exits on a 1.8 m stage: no ring or hexagonal pattern holds them (issue 9).
  const auto f = failure_of(replace(kBase, "exit_diameter_m { value: 0.45 }", "exit_diameter_m { value: 1.9 }"));
  EXPECT_EQ(f.line, 7);
  EXPECT_EQ(f.field, "stage[1].exit_diameter_m");
  EXPECT_NE(f.message.find("do not pack"), std::string::npos) << f.message;
}

TEST(Config, BottomStageNozzleMayBeWiderThanTheStage) {
  // The Pegasus XL's Orion 50S XL: a 1.422 m exit on a 1.275 m stage. One engine on the bottom stage:
  // legal, a warning for the report.
  const auto text = replace(replace(kBase, "engines: 9", "engines: 1"), "exit_diameter_m { value: 0.45 }",
                            "exit_diameter_m { value: 1.9 }");
  const auto doc = Document::parse(text, "design.pbtxt");
  const auto design = read_vehicle_design(*doc, PropellantCatalog::builtin());
  ASSERT_EQ(vehicle_warnings(design).size(), 1U);
}

TEST(Config, ExitDiameterLargerThanTheStage) {
  // An upper stage's nozzle must fit its interstage (the 1.8 m of the stage below).
  const auto f = failure_of(replace(kBase, "exit_diameter_m { value: 1.2 }", "exit_diameter_m { value: 2.0 }"));
  EXPECT_EQ(f.line, 15);
  EXPECT_EQ(f.field, "stage[2].exit_diameter_m");
}

TEST(Config, MixtureRatioOutsideThePropellantData) {
  const auto f = failure_of(replace(kBase, "mixture_ratio { value: 2.4 }", "mixture_ratio { value: 5.5 }"));
  EXPECT_EQ(f.line, 9);
  EXPECT_EQ(f.field, "stage[1].mixture_ratio");
  EXPECT_NE(f.message.find("LOX_RP1"), std::string::npos);
}

TEST(Config, ChamberPressureOutsideThePropellantData) {
  const auto f =
      failure_of(replace(kBase, "chamber_pressure_bar { value: 100 }", "chamber_pressure_bar { value: 350 }"));
  EXPECT_EQ(f.line, 4);
}

TEST(Config, FreeParameterWhereAFixedOneIsNeeded) {
  const auto f = failure_of(replace(kBase, "burn_time_s { value: 160 }", "burn_time_s { min: 120 max: 200 }"));
  EXPECT_EQ(f.line, 8);
  EXPECT_EQ(f.field, "stage[1].burn_time_s");
  EXPECT_NE(f.message.find("free"), std::string::npos);
}

TEST(Config, SolidPropellantInALiquidStage) {
  const auto f = failure_of(replace(kBase, "kind: LIQUID propellant: LOX_RP1\n", "kind: LIQUID propellant: HTPB\n"));
  EXPECT_EQ(f.line, 12);
  EXPECT_EQ(f.field, "stage[2].propellant");
}

TEST(Config, ConstantOverrideMustBePhysical) {
  const auto f = failure_of(kBase + "liquid_constants { tank_allowable_stress_Pa: -4e8 }\n");
  EXPECT_EQ(f.line, 19);
  EXPECT_EQ(f.field, "liquid_constants.tank_allowable_stress_Pa");
}

TEST(Config, SyntaxError) {
  const auto f = failure_of(replace(kBase, "  burn_time_s { value: 160 }\n", "  burn_time_s { value: }\n"));
  EXPECT_EQ(f.line, 8);
}

}  // namespace
}  // namespace srlv::config

namespace srlv::config {
namespace {

Failure cost_failure_of(const std::string& cost_block) {
  try {
    const auto doc = Document::parse(kBase + cost_block, "design.pbtxt");
    read_cost_parameters(*doc);
  } catch (const ConfigError& e) {
    return {e.line(), e.field(), e.what()};
  }
  ADD_FAILURE() << "no ConfigError for " << cost_block;
  return {};
}

TEST(CostConfig, DefaultsAndOverrides) {
  const auto doc = Document::parse(
      kBase + "cost { launches_per_year: 12 transcost { f1: 1.1 } currency: \"EUR\" year: 2020 }\n", "d.pbtxt");
  const auto p = read_cost_parameters(*doc);
  EXPECT_EQ(p.launches_per_year, 12);
  EXPECT_EQ(p.total_launches, 100);
  EXPECT_EQ(p.f1_for(::srlv::ReuseMode::rtls), 1.1);
  EXPECT_EQ(p.currency, "EUR");
}

TEST(CostConfig, BadInputsNameTheirField) {
  EXPECT_EQ(cost_failure_of("cost {\n launches_per_year: -3 }\n").field, "cost.launches_per_year");
  EXPECT_EQ(cost_failure_of("cost {\n launches_per_year: -3 }\n").line, 20);
  EXPECT_EQ(cost_failure_of("cost { total_launches: 10 first_stage_reuses: 20 }\n").field, "cost.first_stage_reuses");
  EXPECT_EQ(cost_failure_of("cost { learning_factor: 1.5 }\n").field, "cost.learning_factor");
  EXPECT_EQ(cost_failure_of("cost { learning_factor: 0 }\n").field, "cost.learning_factor");
  EXPECT_EQ(cost_failure_of("cost { currency: \"GBP\" }\n").field, "cost.currency");
  EXPECT_EQ(cost_failure_of("cost { year: 1980 }\n").field, "cost.year");
  EXPECT_EQ(cost_failure_of("cost {\n convention: COST_CONVENTION_UNSET }\n").field, "cost.convention");
  EXPECT_EQ(cost_failure_of("cost {\n convention: COST_CONVENTION_UNSET }\n").line, 20);
}

TEST(CostConfig, Convention) {
  // CORRECTED by default (README, "The cost conventions"); THESIS turns every switch on.
  const auto p = read_cost_parameters(*Document::parse(kBase, "d.pbtxt"));
  EXPECT_EQ(p.convention, ::srlv::CostConvention::corrected);
  EXPECT_FALSE(p.switches().reused_stage_divided_twice);
  const auto t = read_cost_parameters(*Document::parse(kBase + "cost { convention: THESIS }\n", "d.pbtxt"));
  EXPECT_EQ(t.convention, ::srlv::CostConvention::thesis);
  EXPECT_TRUE(t.switches().reused_stage_divided_twice);
  EXPECT_TRUE(t.switches().operations_not_converted);
}

// kBase with a launch site and a target orbit block in its mission, which starts on line 2.
FlightInputs flight_of(const std::string& orbit_block) {
  const auto text =
      replace(kBase, "mission { payload_mass_kg: 500 }\n",
              "mission { payload_mass_kg: 500 launch_site { latitude_deg: 28.6 } launch_azimuth_deg: 90\n" +
                  orbit_block + " }\n");
  std::string with_pitch = text;  // one pitch point per stage, on the lines of their mixture ratios
  const std::string ratio = "mixture_ratio { value: 2.4 }", pitch = "pitch_deg { value: 80 } ";
  for (auto at = with_pitch.find(ratio); at != std::string::npos;
       at = with_pitch.find(ratio, at + pitch.size() + ratio.size()))
    with_pitch.insert(at, pitch);
  const auto doc = Document::parse(with_pitch, "design.pbtxt");
  return read_flight_inputs(*doc, read_vehicle_design(*doc, PropellantCatalog::builtin()));
}

TEST(FlightConfig, TargetOrbitCriterionAndCutoff) {
  // ORBIT and a cutoff at the target energy by default (README, "Orbit reached"); THESIS, the
  // tolerances and BURNOUT as written.
  const auto defaults = flight_of("target_orbit { altitude_m: 650000 }");
  EXPECT_EQ(defaults.mission.criterion, OrbitCriterion::orbit);
  EXPECT_EQ(defaults.mission.cutoff, UpperStageCutoff::target_energy);
  EXPECT_DOUBLE_EQ(defaults.mission.altitude_tolerance, 0.03);  // REQ-TR-001
  const auto thesis = flight_of(
      "target_orbit { altitude_m: 650000 criterion: THESIS altitude_tolerance: 0.05 inclination_tolerance_deg: 2 "
      "cutoff: BURNOUT }");
  EXPECT_EQ(thesis.mission.criterion, OrbitCriterion::thesis);
  EXPECT_EQ(thesis.mission.cutoff, UpperStageCutoff::burnout);
  EXPECT_DOUBLE_EQ(thesis.mission.altitude_tolerance, 0.05);
  EXPECT_NEAR(thesis.mission.inclination_tolerance_rad, 2 * 3.14159265358979323846 / 180, 1e-15);
}

TEST(FlightConfig, BadTargetOrbitNamesItsLine) {
  for (const std::string bad : {"altitude_tolerance: 0", "altitude_tolerance: 1.5", "max_eccentricity: 1",
                                "inclination_deg: 200", "inclination_tolerance_deg: -1"}) {
    try {
      flight_of("target_orbit { altitude_m: 650000\n" + bad + " }");
      ADD_FAILURE() << bad << ": no ConfigError";
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.line(), 3) << bad << ": " << e.what();  // the bad value's line
      EXPECT_EQ(e.field().rfind("mission.target_orbit.", 0), 0u) << e.field();
    }
  }
}

}  // namespace
}  // namespace srlv::config
