#pragma once
// Ideal rocket theory with the thesis's regression correction (thesis section 3.1, Eq. 3.1-3.10),
// and the propellant mass of a burn (Eq. 3.13, 3.19).
//
// Inputs: the chamber state (T_c, gamma, M from CEA), chamber and exit pressures and the nozzle exit
// diameter. Everything else follows: expansion ratio from the pressure ratio (Eq. 3.5), throat area
// from the exit area, mass flow (3.6), c* (3.7), C_F (3.8), exhaust velocity (3.9) and the corrected
// thrust F = xi (mdot v_e + A_e (p_e - p_a)) (3.10). The specific impulse is F / (mdot g0).

#include "srlv/propellants/propellant.hpp"

namespace srlv {

// Constants of the propulsion model.
struct PropulsionConstants {
  double xi_liquid = 0.92744;                  // thrust correction for liquid engines, thesis section 3.5 (Table 3.6)
  double xi_solid = 0.93630;                   // thrust correction for solid motors, thesis section 3.5 (Table 3.5)
  double unused_propellant_fraction = 0.0032;  // K_u of liquid stages, thesis Eq. 3.19 (Castellini [23])
  double sliver_fraction = 0.03;               // SF of solid motors, thesis Eq. 3.13 (upper limit, [43])
};

// Model uncertainty factors on an engine's results (issue 12, config `model_factors`): the vacuum
// thrust at the same specific impulse (so the mass flow, and the propellant of a burn, follow it)
// and the specific impulse at the same thrust (so the mass flow falls as 1/factor). 1: the model.
struct EngineFactors {
  double vacuum_thrust = 1.0;
  double isp = 1.0;
};

struct NozzleDesign {
  double chamber_pressure_Pa = 0;
  double exit_pressure_Pa = 0;
  double exit_diameter_m = 0;
};

// The performance of one engine or motor.
struct EnginePerformance {
  double expansion_ratio = 0;  // A_e / A_t
  double throat_area_m2 = 0;
  double throat_diameter_m = 0;
  double exit_area_m2 = 0;
  double exit_pressure_Pa = 0;
  double chamber_pressure_Pa = 0;  // at full thrust
  double gamma = 0;                // the chamber gas's ratio of specific heats (CEA), for the flow inside the nozzle
  double mass_flow_kgps = 0;
  double characteristic_velocity_mps = 0;  // c*
  double thrust_coefficient = 0;           // C_F (momentum part, without the pressure term)
  double exhaust_velocity_mps = 0;         // v_e (times the Isp factor over the thrust factor)
  double correction = 1;                   // xi (times the thrust factor)
  double thrust_vac_N = 0;
  double isp_vac_s = 0;

  // Thrust and specific impulse against an ambient pressure (Eq. 3.10), the ideal nozzle flowing
  // full at any ambient pressure; with flow separation: thrust_at_ambient (nozzle_separation.hpp).
  double thrust_N(double ambient_pressure_Pa) const;
  double isp_s(double ambient_pressure_Pa) const;
};

// Vandenkerckhove function Gamma(gamma), Eq. 3.3.
double vandenkerckhove(double gamma);

// Expansion ratio for a pressure ratio p_e / p_c, Eq. 3.5.
double expansion_ratio(double gamma, double exit_to_chamber_pressure);

// Eq. 3.3-3.10 for one engine. The nozzle must expand (0 < p_e < p_c) and have a positive exit diameter.
// The factors keep F = correction (mdot v_e + A_e (p_e - p_a)) and Isp = F / (mdot g0) true at every
// ambient pressure: the thrust factor multiplies the correction and the mass flow, the Isp factor
// divides the mass flow and multiplies v_e (v_e is also divided by the thrust factor, so that the
// momentum term grows by the thrust factor once). Factors of 1 change no bit of the result.
EnginePerformance ideal_rocket(const ChamberState& chamber, const NozzleDesign& nozzle, double correction,
                               const EngineFactors& factors = {});

// Propellant loaded for a burn of burn_time_s at mass flow, with the fraction that is never burned
// (K_u of a liquid stage, Eq. 3.19, or the sliver of a solid, Eq. 3.13).
double loaded_propellant_kg(double mass_flow_kgps, double burn_time_s, double unburned_fraction);

}  // namespace srlv
