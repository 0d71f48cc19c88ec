// The mass and length relations of thesis chapter 3 against hand calculations of their equations
// (values worked out by hand from the equations as printed, for the inputs in each test), and the
// engine relations against the thesis's own Table 3.8.
#include <gtest/gtest.h>

#include <cmath>

#include "srlv/core/constants.hpp"
#include "srlv/propellants/propellant.hpp"
#include "srlv/structures/launcher_elements.hpp"
#include "srlv/structures/liquid_stage.hpp"
#include "srlv/structures/solid_motor.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

TEST(EngineRelations, ReproduceTable3_8) {
  // Table 3.8 (LER and MER values) at the corrected thrust of Table 3.4; the thrust there is rounded
  // to 0.1 kN, hence the 0.2 % tolerance.
  EXPECT_TRUE(within_relative(engine_length_m(708.1e3, EngineRelations::hydrocarbon), 2.934, 2e-3));  // Merlin 1D
  EXPECT_TRUE(within_relative(engine_mass_kg(708.1e3, EngineRelations::hydrocarbon), 809.4, 2e-3));
  EXPECT_TRUE(within_relative(engine_length_m(63.8e3, EngineRelations::hydrogen), 1.983, 2e-3));  // HM7B
  EXPECT_TRUE(within_relative(engine_mass_kg(63.8e3, EngineRelations::hydrogen), 161.1, 2e-3));
  EXPECT_TRUE(within_relative(engine_mass_kg(1109.9e3, EngineRelations::hydrogen), 1750.2, 2e-3));  // LE7A
}

TEST(LiquidStage, TankLengthThicknessAndIntertank) {
  // 10 t of LOX/RP-1 at O/F 2.5 in a 2 m stage, p_c = 100 bar, Table 6.2 constants:
  // Eq. 3.22: (7142.9/1141 + 2857.1/807 + pi 2^3/6) 1.1 / (pi 2^2 / 4) = 4.898 m;
  // Eq. 3.23: (4 bar + 1 % of 100 bar) 1.4 * 2 / (2 * 400 MPa) = 1.75 mm;
  // Eq. 3.26, first stage, over pi Ds^2 / 4: 5.4015 pi 1 (6.5616)^0.5169 = 44.87 kg.
  const auto catalog = PropellantCatalog::builtin();
  const auto s = size_liquid_stage({.propellant = &catalog.get("LOX_RP1"),
                                    .propellant_mass_kg = 10000,
                                    .mixture_ratio = 2.5,
                                    .diameter_m = 2.0,
                                    .engines = 1,
                                    .thrust_vac_per_engine_N = 200e3,
                                    .chamber_pressure_Pa = 100e5,
                                    .first_stage = true},
                                   LiquidStageConstants{});
  EXPECT_TRUE(within_relative(s.tank_length_m, 4.8983, 1e-4));
  EXPECT_TRUE(within_relative(s.tank_wall_thickness_m, 1.75e-3, 1e-9));
  EXPECT_TRUE(within_relative(s.masses[Element::intertank], 44.872, 1e-4));
  // Walls: the stack's side plus two spheres, 1.75 mm of aluminium at 2700 kg/m^3.
  const double walls_kg = (kPi * 2 * 4.8983 + 2 * kPi * 4) * 1.75e-3 * 2700;
  EXPECT_TRUE(within_relative(s.masses[Element::oxidizer_tank] + s.masses[Element::fuel_tank], walls_kg, 1e-4));
  // Eq. 3.24 (LOX), RP-1 uninsulated (Eq. 3.25).
  EXPECT_TRUE(within_relative(s.masses[Element::thermal_protection], 0.9765 * (kPi * 2 * 4.8983 + kPi * 4), 1e-4));
}

TEST(LauncherElements, HandCalculations) {
  EXPECT_TRUE(within_relative(intertank_mass_kg(2.0, false, 0.25), 37.732, 1e-4));  // Eq. 3.26
  EXPECT_TRUE(within_relative(fairing_length_m(1.2), 3.8584, 1e-4));                // Eq. 3.28
  EXPECT_TRUE(within_relative(fairing_mass_kg(3.8583844, 1.2), 197.54, 1e-4));      // Eq. 3.29
  // Eq. 3.27 and 3.30 for a 2 m liquid stage with a 2.5 m engine.
  EXPECT_TRUE(within_relative(interstage_length_m(2.5, 2.0, false, false), 2.9, 1e-12));
  EXPECT_TRUE(within_relative(interstage_length_m(2.5, 2.0, false, true), 3.074, 1e-12));
  EXPECT_TRUE(within_relative(interstage_length_m(1.2, 2.0, true, false), 1.3, 1e-12));
  EXPECT_TRUE(within_relative(interstage_mass_kg(2.9, 2.0, true), 350.54, 1e-4));
  EXPECT_TRUE(within_relative(interstage_mass_kg(3.074, 2.0, false), 284.28, 1e-4));
  EXPECT_TRUE(within_relative(pad_interface_mass_kg(2.0), 227.45, 1e-4));          // Eq. 3.31
  EXPECT_TRUE(within_relative(avionics_mass_kg(2.0, 30.0), 81.4645, 1e-6));        // Eq. 3.32
  EXPECT_TRUE(within_relative(electrical_power_mass_kg(81.4645), 27.0544, 1e-5));  // Eq. 3.33
  EXPECT_TRUE(within_relative(payload_adapter_mass_kg(500), 2.5913, 1e-4));        // Eq. 3.34
}

TEST(SolidMotor, CaseAndNozzleLengths) {
  // Eq. 3.14: 5 t of propellant at 1766 kg/m^3 in a 1.5 m case, 99 % and 95 %: 1.7207 m.
  // Eq. 3.15: (1.5 - 0.2) / (2 sin 30 deg) = 1.3 m. Eq. 3.16 with R_u = 0.382 * 0.1 m, 15 deg,
  // De = 1.0 m: 1.4978 m as a cone, times the 80 % bell.
  SolidMotorConstants c;
  const auto s = size_solid_motor({.propellant_mass_kg = 5000,
                                   .propellant_density_kg_per_m3 = 1766,
                                   .diameter_m = 1.5,
                                   .throat_diameter_m = 0.2,
                                   .exit_diameter_m = 1.0,
                                   .chamber_pressure_Pa = 60e5,
                                   .thrust_vac_N = 1e6,
                                   .thrust_vector_control = true},
                                  c);
  EXPECT_TRUE(within_relative(s.case_length_m, 1.72073, 1e-5));
  EXPECT_TRUE(within_relative(s.convergent_length_m, 1.3, 1e-12));
  EXPECT_TRUE(within_relative(s.divergent_length_m, 0.8 * 1.49785, 1e-5));
  // Thin-wall pressure vessel: 60 bar * 1.4 * 1.5 m / (2 * 800 MPa) = 7.875 mm.
  EXPECT_TRUE(within_relative(s.case_wall_thickness_m, 7.875e-3, 1e-12));
  // Akin's gimbal relation at 1 MN and 100 bar: 237.8 (0.1)^0.9375 = 27.46 kg.
  EXPECT_TRUE(within_relative(gimbal_mass_kg(1e6, 1e7), 27.4607, 1e-5));
}

TEST(MassBreakdown, CorrectionAddsItsMassToTheUnmodelledEquipment) {
  MassBreakdown m;
  m[Element::engines] = 1000;
  m[Element::fuel_tank] = 500;
  const EquipmentShare shares[] = {{Element::pipes, 0.25}, {Element::valves, 0.75}};
  apply_inert_mass_correction(m, 1.31862, {Element::engines, Element::fuel_tank}, CorrectionAllocation::equipment,
                              shares);
  EXPECT_TRUE(within_relative(m.total_kg(), 1.31862 * 1500, 1e-12));
  EXPECT_TRUE(within_relative(m[Element::valves], 0.75 * 0.31862 * 1500, 1e-12));
  EXPECT_EQ(m[Element::engines], 1000);
}

TEST(MassBreakdown, ProportionalCorrectionScalesEveryModelledElement) {
  MassBreakdown m;
  m[Element::engines] = 1000;
  m[Element::fuel_tank] = 500;
  m[Element::avionics] = 100;  // not among the modelled elements: unchanged
  apply_inert_mass_correction(m, 1.31862, {Element::engines, Element::fuel_tank}, CorrectionAllocation::proportional,
                              {});
  EXPECT_TRUE(within_relative(m[Element::engines], 1318.62, 1e-12));
  EXPECT_TRUE(within_relative(m[Element::fuel_tank], 659.31, 1e-12));
  EXPECT_EQ(m[Element::avionics], 100);
}

TEST(EngineCluster, RingAndHexagonalPatterns) {
  // Circles of diameter d in the smallest enclosing circle, by hand: one ring of n touching circles has
  // its centres at d / (2 sin(pi/n)); 2 side by side: 2d; 7 (6 around 1): 3d; 9 (8 around 1, Falcon 9's
  // octaweb): (1 / sin(22.5 deg) + 1) d = 3.613 d; 19 on the hexagonal pattern (1 + 6 + 12): 5d.
  EXPECT_DOUBLE_EQ(engine_cluster_diameter_m(1, 1.422), 1.422);
  EXPECT_NEAR(engine_cluster_diameter_m(2, 1.0), 2.0, 1e-12);
  EXPECT_NEAR(engine_cluster_diameter_m(3, 1.0), 1.0 / std::sin(kPi / 3) + 1.0, 1e-12);
  EXPECT_NEAR(engine_cluster_diameter_m(7, 1.0), 3.0, 1e-12);
  EXPECT_NEAR(engine_cluster_diameter_m(9, 1.0), 1.0 / std::sin(kPi / 8) + 1.0, 1e-12);
  EXPECT_NEAR(engine_cluster_diameter_m(19, 1.0), 5.0, 1e-12);
  // Falcon 9 FT (Table 4.1): nine 0.988 m exits pack in its 3.66 m; nine 1.9 m exits do not fit 1.95 m.
  EXPECT_LT(engine_cluster_diameter_m(9, 0.988), 3.66);
  EXPECT_GT(engine_cluster_diameter_m(9, 1.9), 1.95);
}

}  // namespace
}  // namespace srlv
