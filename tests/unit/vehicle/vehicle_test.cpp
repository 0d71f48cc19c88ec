// The launcher assembly: how the parts add up, reuse hardware, and designs the models cannot build.
#include <gtest/gtest.h>

#include "srlv/core/constants.hpp"
#include "srlv/vehicle/vehicle.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

// The Falcon 9 FT of thesis Table 4.1.
VehicleDesign falcon9(ReuseMode mode) {
  StageDesign s1{.kind = StageKind::liquid,
                 .propellant = "LOX_RP1",
                 .engines = 9,
                 .chamber_pressure_Pa = 108e5,
                 .exit_pressure_Pa = 0.852e5,
                 .diameter_m = 3.66,
                 .exit_diameter_m = 0.988,
                 .burn_time_s = 172,
                 .coast_time_s = 11,
                 .mixture_ratio = 2.38};
  StageDesign s2{.kind = StageKind::liquid,
                 .propellant = "LOX_RP1",
                 .engines = 1,
                 .chamber_pressure_Pa = 108e5,
                 .exit_pressure_Pa = 0.04875e5,
                 .diameter_m = 3.66,
                 .exit_diameter_m = 2.97,
                 .burn_time_s = 346,
                 .mixture_ratio = 2.38};
  VehicleDesign v{.stages = {s1, s2}, .payload_mass_kg = 5282, .reuse = {}};
  v.reuse.mode = mode;
  v.reuse.reserved_propellant_fraction = default_reserved_propellant_fraction(mode);
  return v;
}

class VehicleAssembly : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
  VehicleModelConstants constants;
};

TEST_F(VehicleAssembly, GtowIsTheSumOfStagesPayloadAdapterAndFairing) {
  const auto v = build_vehicle(falcon9(ReuseMode::expendable), catalog, constants);
  ASSERT_TRUE(v.feasible()) << v.reason();
  const auto& x = v.value();
  double sum = x.payload_mass_kg + x.payload_adapter_mass_kg + x.fairing_mass_kg;
  for (const auto& s : x.stages) sum += s.inert_mass_kg() + s.propellant_mass_kg;
  EXPECT_TRUE(within_relative(x.gtow_kg, sum, 1e-12));
  // The top stage carries the avionics and power; the first the pad interface.
  EXPECT_GT(x.stages[1].masses[Element::avionics], 0);
  EXPECT_GT(x.stages[0].masses[Element::pad_interface], 0);
  EXPECT_EQ(x.stages[1].masses[Element::pad_interface], 0);
}

TEST_F(VehicleAssembly, CorrectionFactorScalesTheModelledLiquidStage) {
  // Section 3.5: the stage inert mass is 1.31862 times the sum of the relations.
  auto uncorrected = constants;
  uncorrected.liquid.inert_mass_correction = 1.0;
  const auto a = build_stage(falcon9(ReuseMode::expendable).stages[0], {.first = true}, catalog, constants);
  const auto b = build_stage(falcon9(ReuseMode::expendable).stages[0], {.first = true}, catalog, uncorrected);
  EXPECT_TRUE(within_relative(a.value().inert_mass_kg(), 1.31862 * b.value().inert_mass_kg(), 1e-12));
}

TEST_F(VehicleAssembly, ReusableFirstStageCarriesTenPercentMoreInertMass) {
  // Table 3.15: RTLS first stage 29 769.0 kg against 27 062.7 kg expendable, a factor 1.1 (section 3.4).
  const auto e = build_vehicle(falcon9(ReuseMode::expendable), catalog, constants);
  const auto r = build_vehicle(falcon9(ReuseMode::rtls), catalog, constants);
  EXPECT_TRUE(within_relative(r.value().stages[0].inert_mass_kg(),
                              29769.0 / 27062.7 * e.value().stages[0].inert_mass_kg(), 1e-5));
  // Table 6.2: RTLS keeps 17 % of the first stage's propellant; the propellant loaded does not change.
  EXPECT_TRUE(within_relative(r.value().stages[0].reserved_propellant_kg, 0.17 * r.value().stages[0].propellant_mass_kg,
                              1e-12));
  EXPECT_DOUBLE_EQ(r.value().stages[0].propellant_mass_kg, e.value().stages[0].propellant_mass_kg);
}

TEST_F(VehicleAssembly, StageLengthIsBodyPlusInterstage) {
  const auto v = build_vehicle(falcon9(ReuseMode::expendable), catalog, constants).value();
  const auto& s1 = v.stages[0];
  // Eq. 3.27: a lower liquid stage's interstage is its engine length plus 0.2 Ds; the top stage's
  // equipment bay its engine length plus 0.287 Ds.
  EXPECT_TRUE(within_relative(s1.interstage_length_m, s1.nozzle_length_m + 0.2 * 3.66, 1e-12));
  EXPECT_TRUE(within_relative(v.stages[1].interstage_length_m, v.stages[1].nozzle_length_m + 0.287 * 3.66, 1e-12));
  EXPECT_TRUE(within_relative(v.length_m, s1.length_m() + v.stages[1].length_m() + v.fairing_length_m, 1e-12));
}

TEST_F(VehicleAssembly, SolidUpperStageBuilds) {
  auto design = falcon9(ReuseMode::expendable);
  design.stages[1] = {.kind = StageKind::solid,
                      .propellant = "HTPB",
                      .engines = 1,
                      .chamber_pressure_Pa = 60e5,
                      .exit_pressure_Pa = 0.1e5,
                      .diameter_m = 3.66,
                      .exit_diameter_m = 1.5,
                      .burn_time_s = 90,
                      .thrust_vector_control = true};
  const auto v = build_vehicle(design, catalog, constants);
  ASSERT_TRUE(v.feasible()) << v.reason();
  const auto& s = v.value().stages[1];
  EXPECT_GT(s.masses[Element::motor_case], 0);
  EXPECT_GT(s.masses[Element::thrust_vector_control], 0);
  // Table 3.7: van Kesteren's correction 1.3 over the motor's modelled elements; by default its
  // addition is counted but not priced (CorrectionAllocation::unpriced), with EQUIPMENT it is the harness.
  const double modelled = s.masses.sum_kg({Element::motor_case, Element::case_insulation, Element::nozzle,
                                           Element::igniter, Element::thrust_vector_control, Element::interstage});
  EXPECT_TRUE(within_relative(s.masses[Element::inert_mass_correction], 0.3 * modelled, 1e-12));
  EXPECT_EQ(s.masses[Element::stage_harness], 0);
  auto equipment = constants;
  equipment.correction_allocation = CorrectionAllocation::equipment;
  const auto& se = build_vehicle(design, catalog, equipment).value().stages[1];
  EXPECT_TRUE(within_relative(se.masses[Element::stage_harness], 0.3 * modelled, 1e-12));
}

TEST_F(VehicleAssembly, DesignsThatCannotBeBuiltAreInfeasibleWithAReason) {
  struct Case {
    const char* what;
    void (*spoil)(StageDesign&);
  };
  const Case cases[] = {
      {"exit pressure", [](StageDesign& s) { s.exit_pressure_Pa = s.chamber_pressure_Pa; }},
      {"chamber pressure", [](StageDesign& s) { s.chamber_pressure_Pa = 400e5; }},
      {"mixture ratio", [](StageDesign& s) { s.mixture_ratio = 6.0; }},
      {"engines", [](StageDesign& s) { s.engines = 0; }},
      {"burn time", [](StageDesign& s) { s.burn_time_s = -1; }},
      {"does not suit", [](StageDesign& s) { s.propellant = "HTPB"; }},
  };
  for (const auto& c : cases) {
    auto design = falcon9(ReuseMode::expendable);
    c.spoil(design.stages[0]);
    const auto v = build_vehicle(design, catalog, constants);
    ASSERT_FALSE(v.feasible()) << c.what;
    EXPECT_NE(v.reason().find(c.what), std::string::npos) << v.reason();
  }
}

TEST(VehicleWarnings, BottomNozzleWiderThanTheStage) {
  // The thesis's De <= Ds on the bottom stage: Falcon 9's 0.988 m exit on 3.66 m holds it; a 3.7 m
  // exit breaks it, one predicate for the optimiser's constraint and the fixed design's warning.
  auto design = falcon9(ReuseMode::expendable);
  EXPECT_FALSE(bottom_nozzle_wider_than_stage(design));
  EXPECT_TRUE(vehicle_warnings(design).empty());
  design.stages.front().exit_diameter_m = 3.7;
  const auto wide = bottom_nozzle_wider_than_stage(design);
  ASSERT_TRUE(wide);
  EXPECT_NE(wide->find("stage 1"), std::string::npos) << *wide;
  EXPECT_EQ(vehicle_warnings(design), std::vector<std::string>{*wide});
  design.stages.back().exit_diameter_m =
      3.7;  // an upper stage's exit is the interstage's business (config), not this one
  design.stages.front().exit_diameter_m = 0.988;
  EXPECT_FALSE(bottom_nozzle_wider_than_stage(design));
}

}  // namespace
}  // namespace srlv
