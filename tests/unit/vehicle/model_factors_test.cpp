// The model uncertainty factors (issue 12, config `model_factors`): each moves exactly what it should.
// References: the identities the factors are defined by (a factor of 1 is the model, bit for bit;
// a thrust factor k multiplies the vacuum thrust and, at the same Isp, the mass flow and the
// propellant of the same burn by k, Eq. 3.13/3.19 m_p = mdot t_b (1 + K_u) with mdot = F / (Isp g0));
// and which quantities depend on which in the thesis's relations (Eq. 3.17, 3.27, 3.32).
#include <gtest/gtest.h>

#include <cstring>

#include "srlv/config/read_vehicle.hpp"
#include "srlv/core/constants.hpp"
#include "srlv/validation/vehicle_cases.hpp"
#include "srlv/vehicle/vehicle.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

// The Falcon 9 FT of thesis Table 4.1, reusable (RTLS) so that the reuse hardware is there too.
VehicleDesign falcon9_rtls() {
  return validation::falcon9_ft(5282, ReuseMode::rtls, default_reserved_propellant_fraction(ReuseMode::rtls));
}

constexpr double kSeaLevelPressure_Pa = 101325.0;  // US Standard Atmosphere 1976, sea level

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

class ModelFactorsTest : public ::testing::Test {
 protected:
  Vehicle build(const VehicleModelConstants& c) const {
    const auto v = build_vehicle(falcon9_rtls(), catalog, c);
    EXPECT_TRUE(v.feasible()) << v.reason();
    return v.value();
  }
  PropellantCatalog catalog = PropellantCatalog::builtin();
  VehicleModelConstants nominal;
};

TEST_F(ModelFactorsTest, FactorsOfOneChangeNothingBitForBit) {
  // Factors written as 1 in a config are the defaults: the same vehicle to the last bit.
  const auto doc = config::Document::parse(
      "model_factors { vacuum_thrust: 1 isp: 1 stage_length: 1 stage_inert_mass: 1 }\n", "factors.pbtxt");
  const auto a = build(nominal);
  const auto b = build(config::read_model_constants(*doc));
  EXPECT_TRUE(same_bits(a.gtow_kg, b.gtow_kg));
  EXPECT_TRUE(same_bits(a.length_m, b.length_m));
  for (std::size_t k = 0; k < a.stages.size(); ++k) {
    const auto &x = a.stages[k], &y = b.stages[k];
    EXPECT_TRUE(same_bits(x.thrust_vac_N, y.thrust_vac_N));
    EXPECT_TRUE(same_bits(x.thrust_N(kSeaLevelPressure_Pa), y.thrust_N(kSeaLevelPressure_Pa)));
    EXPECT_TRUE(same_bits(x.engine.isp_vac_s, y.engine.isp_vac_s));
    EXPECT_TRUE(same_bits(x.mass_flow_kgps, y.mass_flow_kgps));
    EXPECT_TRUE(same_bits(x.propellant_mass_kg, y.propellant_mass_kg));
    EXPECT_TRUE(same_bits(x.length_m(), y.length_m()));
    for (std::size_t e = 0; e < kElementCount; ++e)
      EXPECT_TRUE(same_bits(x.masses[static_cast<Element>(e)], y.masses[static_cast<Element>(e)]));
  }
}

TEST_F(ModelFactorsTest, ThrustFactorGivesTenPercentMoreThrustAndThePropellantThatFollows) {
  auto c = nominal;
  c.factors.engine.vacuum_thrust = 1.1;
  const auto a = build(nominal), b = build(c);
  for (std::size_t k = 0; k < a.stages.size(); ++k) {
    const auto &x = a.stages[k], &y = b.stages[k];
    EXPECT_TRUE(within_relative(y.thrust_vac_N, 1.1 * x.thrust_vac_N, 1e-14)) << "stage " << k + 1;
    // The same Isp, so 10 % more mass flow and, for the same burn time, 10 % more propellant.
    EXPECT_TRUE(within_relative(y.engine.isp_vac_s, x.engine.isp_vac_s, 1e-14));
    EXPECT_TRUE(within_relative(y.mass_flow_kgps, 1.1 * x.mass_flow_kgps, 1e-14));
    EXPECT_TRUE(within_relative(y.propellant_mass_kg, 1.1 * x.propellant_mass_kg, 1e-14));
    if (k == 0) {
      EXPECT_TRUE(within_relative(y.reserved_propellant_kg, 1.1 * x.reserved_propellant_kg, 1e-14));
    }
    // Eq. 3.10 at every ambient pressure: the whole thrust scales, the pressure term included.
    EXPECT_TRUE(within_relative(y.thrust_N(kSeaLevelPressure_Pa), 1.1 * x.thrust_N(kSeaLevelPressure_Pa), 1e-13));
    // The engine mass (Eq. 3.21) grows with the thrust.
    EXPECT_GT(y.masses[Element::engines], x.masses[Element::engines]);
  }
  EXPECT_GT(b.gtow_kg, a.gtow_kg);
}

TEST_F(ModelFactorsTest, IspFactorKeepsTheThrustAndCutsTheMassFlow) {
  auto c = nominal;
  c.factors.engine.isp = 1.05;
  const auto a = build(nominal), b = build(c);
  for (std::size_t k = 0; k < a.stages.size(); ++k) {
    const auto &x = a.stages[k], &y = b.stages[k];
    EXPECT_TRUE(within_relative(y.thrust_vac_N, x.thrust_vac_N, 1e-14));
    EXPECT_TRUE(within_relative(y.engine.isp_vac_s, 1.05 * x.engine.isp_vac_s, 1e-14));
    EXPECT_TRUE(
        within_relative(y.engine.isp_s(kSeaLevelPressure_Pa), 1.05 * x.engine.isp_s(kSeaLevelPressure_Pa), 1e-13));
    EXPECT_TRUE(within_relative(y.propellant_mass_kg, x.propellant_mass_kg / 1.05, 1e-14));
  }
}

TEST_F(ModelFactorsTest, LengthFactorMovesWhatDependsOnLength) {
  auto c = nominal;
  c.factors.stage_length = 1.2;
  const auto a = build(nominal), b = build(c);
  for (std::size_t k = 0; k < a.stages.size(); ++k) {
    const auto &x = a.stages[k], &y = b.stages[k];
    EXPECT_TRUE(within_relative(y.body_length_m, 1.2 * x.body_length_m, 1e-14));
    EXPECT_TRUE(within_relative(y.nozzle_length_m, 1.2 * x.nozzle_length_m, 1e-14));
    // Eq. 3.27: the interstage covers the nozzle, so it is longer and (Eq. 3.30) heavier.
    EXPECT_GT(y.interstage_length_m, x.interstage_length_m);
    EXPECT_GT(y.masses[Element::interstage], x.masses[Element::interstage]);
    // The propulsion and the tanks do not depend on the length.
    EXPECT_EQ(y.propellant_mass_kg, x.propellant_mass_kg);
    EXPECT_EQ(y.masses[Element::fuel_tank], x.masses[Element::fuel_tank]);
  }
  EXPECT_GT(b.length_m, a.length_m);
  // Eq. 3.32: the avionics mass grows with the vehicle's length.
  EXPECT_GT(b.stages.back().masses[Element::avionics], a.stages.back().masses[Element::avionics]);
  EXPECT_EQ(b.fairing_length_m, a.fairing_length_m);
}

TEST_F(ModelFactorsTest, InertMassFactorScalesEveryStageElementAndTheReuseHardwareFollows) {
  auto c = nominal;
  c.factors.stage_inert_mass = 1.25;
  const auto a = build(nominal), b = build(c);
  for (auto e : {Element::oxidizer_tank, Element::fuel_tank, Element::engines, Element::interstage,
                 Element::pad_interface, Element::inert_mass_correction, Element::reuse_hardware})
    EXPECT_TRUE(within_relative(b.stages[0].masses[e], 1.25 * a.stages[0].masses[e], 1e-14)) << element_name(e);
  EXPECT_EQ(b.stages[0].propellant_mass_kg, a.stages[0].propellant_mass_kg);
  // The first stage's inert mass (reuse hardware, 10 % of the rest, included) scales by the factor.
  EXPECT_TRUE(within_relative(b.stages[0].inert_mass_kg(), 1.25 * a.stages[0].inert_mass_kg(), 1e-13));
  EXPECT_GT(b.gtow_kg, a.gtow_kg);
}

TEST(ModelFactorsConfig, RangeCheckedAtLoadWithFileAndLine) {
  for (const std::string bad : {"0", "-1", "nan", "inf"}) {
    const std::string text =
        "cost { launches_per_year: 10 }\nmodel_factors {\n  isp: 1.0\n  stage_length: " + bad + "\n}\n";
    try {
      // Refused when the file is read (the config's range table) or, at the latest, by the vehicle reader.
      const auto doc = config::Document::parse(text, "f.pbtxt");
      config::read_model_constants(*doc);
      ADD_FAILURE() << "stage_length " << bad << " accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.file(), "f.pbtxt");
      EXPECT_EQ(e.line(), 4) << e.what();
      EXPECT_NE(std::string(e.what()).find("model_factors.stage_length"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace srlv
