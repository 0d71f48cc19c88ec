// Ideal rocket theory (thesis Eq. 3.3-3.10) and the thrust of a separated overexpanded nozzle
// (Summerfield's criterion, Sutton and Biblarz, Rocket Propulsion Elements, section 3.3) against
// independent analytic results.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "srlv/core/constants.hpp"
#include "srlv/propulsion/ideal_rocket.hpp"
#include "srlv/propulsion/nozzle_separation.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

// Area ratio of an isentropic nozzle at exit Mach number M (Anderson, Modern Compressible Flow,
// Eq. 5.20), independent of Eq. 3.5's pressure-ratio form.
double area_ratio_at_mach(double gamma, double mach) {
  return 1.0 / mach *
         std::pow(2.0 / (gamma + 1.0) * (1.0 + (gamma - 1.0) / 2.0 * mach * mach),
                  (gamma + 1.0) / (2.0 * (gamma - 1.0)));
}
double pressure_ratio_at_mach(double gamma, double mach) {
  return std::pow(1.0 + (gamma - 1.0) / 2.0 * mach * mach, -gamma / (gamma - 1.0));
}

TEST(IdealRocket, VandenkerckhoveFunctionOfAir) {
  // Gamma(1.4) = 0.6847 (Zandbergen, Thermal Rocket Propulsion lecture notes; sqrt(1.4)(2/2.4)^3).
  EXPECT_TRUE(within_relative(vandenkerckhove(1.4), 0.684731, 1e-6));
}

TEST(IdealRocket, ExpansionRatioMatchesTheMachNumberForm) {
  for (double gamma : {1.15, 1.2, 1.3}) {
    for (double mach : {2.0, 3.5, 5.0}) {
      EXPECT_TRUE(within_relative(expansion_ratio(gamma, pressure_ratio_at_mach(gamma, mach)),
                                  area_ratio_at_mach(gamma, mach), 1e-10))
          << "gamma " << gamma << ", Mach " << mach;
    }
  }
}

TEST(IdealRocket, ThrustIsChamberPressureTimesThroatAreaTimesThrustCoefficient) {
  // Vacuum thrust of an ideal nozzle: F = p_c A_t (C_F + eps p_e/p_c) (Sutton and Biblarz, Eq. 3-30),
  // and the exhaust velocity is the isentropic expansion of the chamber gas (Eq. 3-16).
  const ChamberState chamber{.temperature_K = 3500, .gamma = 1.2, .molar_mass_kg_per_kmol = 22};
  const NozzleDesign nozzle{.chamber_pressure_Pa = 1e7, .exit_pressure_Pa = 5e4, .exit_diameter_m = 1.0};
  const auto e = ideal_rocket(chamber, nozzle, 1.0);
  const double g = chamber.gamma, R = kUniversalGasConstant_J_per_kmol_K / 22.0, pr = 5e-3;
  const double cf_vac = e.thrust_coefficient + e.expansion_ratio * pr;
  EXPECT_TRUE(within_relative(e.thrust_vac_N, 1e7 * e.throat_area_m2 * cf_vac, 1e-12));
  const double ve = std::sqrt(2 * g / (g - 1) * R * 3500 * (1 - std::pow(pr, (g - 1) / g)));
  EXPECT_TRUE(within_relative(e.exhaust_velocity_mps, ve, 1e-12));
  EXPECT_TRUE(within_relative(e.exit_area_m2, kPi / 4, 1e-12));
  EXPECT_TRUE(within_relative(e.exit_area_m2 / e.throat_area_m2, e.expansion_ratio, 1e-12));
}

TEST(IdealRocket, CorrectionScalesThrustAndAmbientPressureReducesIt) {
  const ChamberState chamber{.temperature_K = 3500, .gamma = 1.2, .molar_mass_kg_per_kmol = 22};
  const NozzleDesign nozzle{.chamber_pressure_Pa = 1e7, .exit_pressure_Pa = 5e4, .exit_diameter_m = 1.0};
  const auto ideal = ideal_rocket(chamber, nozzle, 1.0);
  const auto corrected = ideal_rocket(chamber, nozzle, 0.92744);
  EXPECT_TRUE(within_relative(corrected.thrust_vac_N, 0.92744 * ideal.thrust_vac_N, 1e-12));
  // Eq. 3.10: at sea level the pressure term loses A_e * 101325 Pa.
  EXPECT_TRUE(within_relative(ideal.thrust_vac_N - ideal.thrust_N(101325.0), ideal.exit_area_m2 * 101325.0, 1e-9));
}

// The supersonic Mach number whose area ratio is `area_ratio` (Eq. 5.20 above inverted by bisection on
// M in [1, 100], where it increases with M): the area-Mach relation solved without the model's Eq. 3.5.
double supersonic_mach_at_area_ratio(double gamma, double area_ratio) {
  double low = 1.0, high = 100.0;
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i) {
    const double mid = 0.5 * (low + high);
    (area_ratio_at_mach(gamma, mid) < area_ratio ? low : high) = mid;
  }
  return 0.5 * (low + high);
}

// The engine of the tests above with a given exit pressure (1 m exit, 100 bar, gamma 1.2, 3500 K).
constexpr double kSeaLevel_Pa = 101325.0;  // US Standard Atmosphere 1976
const ChamberState kChamber{.temperature_K = 3500, .gamma = 1.2, .molar_mass_kg_per_kmol = 22};
EnginePerformance engine_with_exit_pressure(double exit_pressure_Pa) {
  return ideal_rocket(
      kChamber, {.chamber_pressure_Pa = 1e7, .exit_pressure_Pa = exit_pressure_Pa, .exit_diameter_m = 1.0}, 0.92744);
}

TEST(NozzleSeparation, AnAttachedNozzleHasTheIdealThrust) {
  // p_e >= k p_a: the nozzle flows full and Eq. 3.10 holds as it is; here p_e = 0.5 bar, so up to
  // p_a = p_e / 0.4 = 1.25 bar, sea level included; the throttled engine down to its own p_e.
  const auto e = engine_with_exit_pressure(5e4);
  for (const double p_a : {0.0, 2e4, kSeaLevel_Pa, 1.2e5, 1.25e5}) {
    const auto t = thrust_at_ambient(e, p_a);
    EXPECT_FALSE(t.separated) << p_a;
    EXPECT_TRUE(within_relative(t.thrust_N, e.thrust_N(p_a), 1e-12)) << p_a;
    EXPECT_EQ(t.separation_area_ratio, e.expansion_ratio);
  }
  // Throttled to 0.9: p_e 0.45 bar, attached up to 1.125 bar; the thrust is 0.9 F_vac - xi A_e p_a.
  const auto t = thrust_at_ambient(e, 1.1e5, 0.9);
  EXPECT_FALSE(t.separated);
  EXPECT_TRUE(within_relative(
      t.thrust_N,
      e.correction * (0.9 * e.mass_flow_kgps * e.exhaust_velocity_mps + e.exit_area_m2 * (0.9 * 5e4 - 1.1e5)), 1e-12));
}

TEST(NozzleSeparation, TheFlowLeavesTheWallWhereTheIsentropicPressureIsKTimesTheAmbient) {
  // A vacuum nozzle (p_e = 0.02 bar) at sea level, full and throttled: the station's area ratio lies
  // on the supersonic branch of the area-Mach relation (Anderson, Eq. 5.20) at the Mach number whose
  // isentropic pressure (Anderson, Eq. 3.30) is k p_a over the (throttled) chamber pressure.
  const auto e = engine_with_exit_pressure(2e3);
  for (const double throttle : {1.0, 0.5}) {
    for (const double k : {0.4, 0.25}) {
      const auto t = thrust_at_ambient(e, kSeaLevel_Pa, throttle, {.separation_pressure_ratio = k});
      ASSERT_TRUE(t.separated);
      EXPECT_GT(t.separation_area_ratio, 1.0);
      EXPECT_LT(t.separation_area_ratio, e.expansion_ratio);
      const double mach = supersonic_mach_at_area_ratio(kChamber.gamma, t.separation_area_ratio);
      EXPECT_TRUE(
          within_relative(pressure_ratio_at_mach(kChamber.gamma, mach), k * kSeaLevel_Pa / (throttle * 1e7), 1e-9))
          << "throttle " << throttle << ", k " << k;
    }
  }
}

TEST(NozzleSeparation, TheSeparatedThrustLiesBetweenTheIdealAndTheCutNozzles) {
  // Cutting the nozzle where the flow separates removes wall that pushed backwards (its pressure is
  // below ambient), so the separated thrust exceeds Eq. 3.10's; the wall downstream carries at most
  // the ambient pressure, so it is at most the thrust of the nozzle cut at the station. The model
  // takes it at the ambient pressure: the cut nozzle's thrust. By hand: the station's Mach number from
  // the isentropic pressure k p_a / p_c, its area from the area-Mach relation (Anderson, Eq. 3.30,
  // 5.20), its velocity from the isentropic expansion (Sutton and Biblarz, Eq. 3-16).
  const double g = kChamber.gamma, k = 0.4;
  const double gas_constant = kUniversalGasConstant_J_per_kmol_K / kChamber.molar_mass_kg_per_kmol;
  for (const double exit_pressure_Pa : {2e3, 1e4, 3e4}) {
    const auto e = engine_with_exit_pressure(exit_pressure_Pa);
    const auto t = thrust_at_ambient(e, kSeaLevel_Pa);
    ASSERT_TRUE(t.separated);
    const double station_ratio = k * kSeaLevel_Pa / 1e7;
    const double mach = std::sqrt(2 / (g - 1) * (std::pow(station_ratio, -(g - 1) / g) - 1));
    const double station_area_m2 = e.throat_area_m2 * area_ratio_at_mach(g, mach);
    const double velocity_mps =
        std::sqrt(2 * g / (g - 1) * gas_constant * kChamber.temperature_K * (1 - std::pow(station_ratio, (g - 1) / g)));
    const double cut_N =
        e.correction * (e.mass_flow_kgps * velocity_mps + station_area_m2 * (k * kSeaLevel_Pa - kSeaLevel_Pa));
    EXPECT_GT(t.thrust_N, std::max(0.0, e.thrust_N(kSeaLevel_Pa))) << exit_pressure_Pa;
    EXPECT_LE(t.thrust_N, cut_N * (1 + 1e-12)) << exit_pressure_Pa;
    EXPECT_TRUE(within_relative(t.thrust_N, cut_N, 1e-9)) << exit_pressure_Pa;
    // The THESIS convention keeps Eq. 3.10, clamped at 0, and still says the flow separates.
    const auto thesis = thrust_at_ambient(e, kSeaLevel_Pa, 1.0, {.thrust = OverexpandedThrust::thesis});
    EXPECT_TRUE(thesis.separated);
    EXPECT_EQ(thesis.thrust_N, std::max(0.0, e.thrust_vac_N - e.correction * e.exit_area_m2 * kSeaLevel_Pa));
  }
}

TEST(NozzleSeparation, TheThrustIsContinuousWhereTheFlowSeparates) {
  // At p_e = k p_a the separation station is the exit: the cut nozzle is the whole nozzle.
  const auto e = engine_with_exit_pressure(3e4);
  const double onset_Pa = 3e4 / 0.4;
  const auto attached = thrust_at_ambient(e, onset_Pa * (1 - 1e-12));
  const auto separated = thrust_at_ambient(e, onset_Pa * (1 + 1e-12));
  EXPECT_FALSE(attached.separated);
  EXPECT_TRUE(separated.separated);
  EXPECT_TRUE(within_relative(separated.thrust_N, attached.thrust_N, 1e-9));
}

TEST(NozzleSeparation, FiniteAndNotNegativeEverywhere) {
  // Down to a chamber pressure where k p_a exceeds the throat's pressure (the station is the throat),
  // and ambient pressures far above the sea level's.
  const auto e = engine_with_exit_pressure(2e3);
  for (double p_a = 0; p_a <= 1e7; p_a = p_a * 1.5 + 100) {
    for (const double throttle : {1.0, 0.3, 0.05, 0.01}) {
      const auto t = thrust_at_ambient(e, p_a, throttle);
      EXPECT_TRUE(std::isfinite(t.thrust_N) && t.thrust_N >= 0) << p_a << " Pa, throttle " << throttle;
      EXPECT_TRUE(t.separation_area_ratio >= 1 && t.separation_area_ratio <= e.expansion_ratio)
          << p_a << " Pa, throttle " << throttle;
    }
  }
  // 0.01 of 100 bar against 10 bar: k p_a = 4 bar is above the chamber's 1 bar, the station the throat.
  EXPECT_EQ(thrust_at_ambient(e, 1e6, 0.01).separation_area_ratio, 1.0);
}

TEST(IdealRocket, PropellantMassCarriesTheUnburnedFraction) {
  // Eq. 3.19 with K_u = 0.32 %: 100 kg/s for 100 s loads 10 032 kg.
  EXPECT_DOUBLE_EQ(loaded_propellant_kg(100.0, 100.0, 0.0032), 10032.0);
}

}  // namespace
}  // namespace srlv
