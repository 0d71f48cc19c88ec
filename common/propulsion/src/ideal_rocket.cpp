#include "srlv/propulsion/ideal_rocket.hpp"

#include <cmath>

#include "srlv/core/constants.hpp"

namespace srlv {

double vandenkerckhove(double gamma) {
  return std::sqrt(gamma) * std::pow(2.0 / (gamma + 1.0), (gamma + 1.0) / (2.0 * (gamma - 1.0)));
}

double expansion_ratio(double gamma, double exit_to_chamber_pressure) {
  const double r = exit_to_chamber_pressure;
  return vandenkerckhove(gamma) /
         std::sqrt(2.0 * gamma / (gamma - 1.0) * std::pow(r, 2.0 / gamma) * (1.0 - std::pow(r, (gamma - 1.0) / gamma)));
}

EnginePerformance ideal_rocket(const ChamberState& chamber, const NozzleDesign& nozzle, double correction,
                               const EngineFactors& factors) {
  const double g = chamber.gamma;
  const double big_gamma = vandenkerckhove(g);                                                      // Eq. 3.3
  const double gas_constant = kUniversalGasConstant_J_per_kmol_K / chamber.molar_mass_kg_per_kmol;  // Eq. 3.4
  const double pressure_ratio = nozzle.exit_pressure_Pa / nozzle.chamber_pressure_Pa;
  const double sqrt_RT = std::sqrt(gas_constant * chamber.temperature_K);

  EnginePerformance e;
  e.correction = correction;
  e.exit_pressure_Pa = nozzle.exit_pressure_Pa;
  e.chamber_pressure_Pa = nozzle.chamber_pressure_Pa;
  e.gamma = g;
  e.expansion_ratio = expansion_ratio(g, pressure_ratio);  // Eq. 3.5
  e.exit_area_m2 = kPi * nozzle.exit_diameter_m * nozzle.exit_diameter_m / 4.0;
  e.throat_area_m2 = e.exit_area_m2 / e.expansion_ratio;
  e.throat_diameter_m = std::sqrt(4.0 * e.throat_area_m2 / kPi);
  e.mass_flow_kgps = nozzle.chamber_pressure_Pa * e.throat_area_m2 * big_gamma / sqrt_RT;  // Eq. 3.6
  e.characteristic_velocity_mps = sqrt_RT / big_gamma;                                     // Eq. 3.7
  e.thrust_coefficient =
      big_gamma * std::sqrt(2.0 * g / (g - 1.0) * (1.0 - std::pow(pressure_ratio, (g - 1.0) / g)));  // Eq. 3.8
  e.exhaust_velocity_mps = e.characteristic_velocity_mps * e.thrust_coefficient;                     // Eq. 3.9
  // The model factors (see the header): exact identities when they are 1.
  e.correction *= factors.vacuum_thrust;
  e.mass_flow_kgps = e.mass_flow_kgps * factors.vacuum_thrust / factors.isp;
  e.exhaust_velocity_mps = e.exhaust_velocity_mps * factors.isp / factors.vacuum_thrust;
  e.thrust_vac_N = e.thrust_N(0.0);
  e.isp_vac_s = e.isp_s(0.0);
  return e;
}

double EnginePerformance::thrust_N(double ambient_pressure_Pa) const {
  return correction *
         (mass_flow_kgps * exhaust_velocity_mps + exit_area_m2 * (exit_pressure_Pa - ambient_pressure_Pa));  // Eq. 3.10
}

double EnginePerformance::isp_s(double ambient_pressure_Pa) const {
  return thrust_N(ambient_pressure_Pa) / (mass_flow_kgps * kStandardGravity_mps2);  // Eq. 3.2 with F = mdot v_eff
}

double loaded_propellant_kg(double mass_flow_kgps, double burn_time_s, double unburned_fraction) {
  return mass_flow_kgps * burn_time_s * (1.0 + unburned_fraction);
}

}  // namespace srlv
