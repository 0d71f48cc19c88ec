#pragma once
// Flight of a vehicle (thesis chapter 4): the ascent to orbit and, for a reusable first stage, its
// return to a vertical landing. 3-DOF point mass over a rotating spherical Earth, US 1976
// atmosphere, slender-body aerodynamics; integrated with SUNDIALS ARKODE (explicit Dormand-Prince
// 5(4), adaptive) with root finding for every event. trajectory/README.md lists the phases, their
// events and the state layout.
//
// Everything here is a pure function of the vehicle, the mission and the settings: no global state,
// safe to call from many threads at once. A flight the physics cannot complete is a result with an
// outcome and a reason, never an exception.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "srlv/environment/earth.hpp"
#include "srlv/propulsion/nozzle_separation.hpp"
#include "srlv/trajectory/orbit.hpp"
#include "srlv/vehicle/design_rules.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv {

struct AscentThrottle {
  double fraction = 1.0;  // of full thrust (first stage)
  double from_altitude_m = 0;
  double to_altitude_m = 0;
};

struct PathLimits {
  double max_dynamic_pressure_Pa = 0;
  double max_axial_acceleration_g = 0;
  double max_angle_of_attack_rad = 0;  // 0: unconstrained
  double max_heat_flux_W_per_m2 = 0;   // 0: unconstrained; ascent: after fairing jettison
};

// Section 4.3 of the thesis.
inline PathLimits ascent_limits() { return {90e3, 10.0, 30.0 * 3.14159265358979323846 / 180.0, 1135.0}; }
inline PathLimits descent_limits() { return {200e3, 20.0, 0.0, 0.0}; }

// When the target orbit counts as reached (README, "Conventions where the thesis is wrong").
enum class OrbitCriterion {
  orbit,   // e < 1; periapsis and apoapsis altitudes within the tolerance of the target; inclination within its
           // tolerance
  thesis,  // REQ-TR-001..003 as printed: final altitude within the tolerance, e below max_eccentricity (accepts a
           // suborbital arc)
};

// How the top stage ends its burn.
enum class UpperStageCutoff {
  target_energy,  // when the osculating semi-major axis reaches Earth radius + target altitude (section 4.1)
  burnout,        // at the end of its usable propellant
};

struct Mission {
  double latitude_rad = 0;
  double longitude_rad = 0;
  double site_altitude_m = 0;
  std::optional<double> launch_azimuth_rad;  // clockwise from north; unset: from the target inclination
  double initial_flight_path_angle_rad = 89.5 * 3.14159265358979323846 / 180.0;
  double initial_speed_mps = 1.0;                 // relative to the ground, Table 6.3
  std::optional<double> fairing_jettison_time_s;  // unset: at the top stage's ignition
  AscentThrottle throttle{0.8, 3000, 15000};      // section 4.4: 80 % from 3 to 15 km
  double target_altitude_m = 0;
  std::optional<double> target_inclination_rad;
  double max_eccentricity = 0.1;  // THESIS criterion, REQ-TR-002
  OrbitCriterion criterion = OrbitCriterion::orbit;
  double altitude_tolerance = 0.03;  // fraction of the target altitude, REQ-TR-001
  double inclination_tolerance_rad = 1.0 * 3.14159265358979323846 / 180.0;  // REQ-TR-003
  UpperStageCutoff cutoff = UpperStageCutoff::target_energy;
  // Section 4.3: for reusable vehicles the MECO altitude must exceed the MECO downrange distance
  // (the config's default: on for RTLS, where the stage must fly back).
  bool meco_altitude_above_downrange = false;
  // Pitch points of each stage, degrees from the local horizontal, spread over the stage's burn at
  // 0, 5, 20, 60, 100 % (first stage) and 0, 50, 100 % (upper stages), or evenly for other counts.
  std::vector<std::vector<double>> pitch_deg;
  PathLimits ascent = ascent_limits();
};

struct ReturnPlan {
  ReuseMode mode = ReuseMode::expendable;
  int boostback_engines = 3;  // Falcon 9 practice (thesis section 4.4 uses 3 for re-entry)
  int reentry_engines = 3;
  int landing_engines = 1;
  double landing_throttle = 1.0;
  double boostback_time_s = 0;
  double boostback_pitch_rad = 190.0 * 3.14159265358979323846 / 180.0;  // section 4.2
  double yaw_rad = 0;
  double velocity_reduction_time_s = 0;  // DRL: retrograde burn right after separation (recommendation 10.1)
  double reentry_start_altitude_m = 70e3;
  double reentry_end_altitude_m = 40e3;
  // The re-entry burn also ends when the relative speed falls to this (unset: at its end altitude only).
  std::optional<double> reentry_target_speed_mps;
  double landing_burn_start_altitude_m = 5e3;
  bool solve_landing_burn_start = false;  // find the start altitude where the stage stops at the ground
  double landing_burn_start_min_m = 500;
  double landing_burn_start_max_m = 15000;
  std::optional<double> landing_downrange_m;  // DRL target distance from the launch site; unset: none
  double grid_fin_axial_coefficient = 0;      // added to the base-first axial force
  double retro_propulsion_drag_floor = 1.0;   // drag left under retro-thrust; see SlenderBody::retro_drag_floor
  PathLimits descent = descent_limits();
};

struct FlightSettings {
  EarthModel earth;
  double relative_tolerance = 1e-8;
  double absolute_tolerance_position_m = 1e-2;
  double absolute_tolerance_velocity_mps = 1e-5;
  double absolute_tolerance_mass_kg = 1e-3;
  bool record_history = false;
  bool stop_at_first_violation = false;
  // The thrust of an overexpanded nozzle in every burn (config `flight.overexpanded_thrust`,
  // `flight.separation_pressure_ratio`): by default the separated flow's (thrust_at_ambient).
  NozzleFlowModel nozzle_flow;
};

// Landing requirements of the thesis, REQ-TR-004..006 (Table 2.2).
struct LandingRequirements {
  double max_altitude_error_m = 1.0;
  double max_speed_mps = 5.0;
  double max_distance_m = 5000.0;
};

enum class FlightOutcome {
  orbit_reached,
  orbit_not_reached,  // propellant spent before the target orbit (still a flown trajectory)
  crashed,            // hit the ground during the ascent
  integrator_failure,
  non_finite_state,
};
const char* outcome_name(FlightOutcome o);

struct Violation {
  std::string constraint;  // "dynamic_pressure", "axial_acceleration", "angle_of_attack", "heat_flux"
  std::string phase;
  double time_s = 0;
  double altitude_m = 0;
  double limit = 0;
};

// One recorded point: the inertial state and the dependent variables of section 6.4.
struct Sample {
  double t_s;
  Vec3 r_m, v_mps;
  double mass_kg;
  double altitude_m, speed_mps, flight_path_angle_rad, heading_rad, angle_of_attack_rad;
  double longitude_rad, latitude_rad;
  double semi_major_axis_m, eccentricity, inclination_rad;
  double downrange_m, dynamic_pressure_Pa, heat_flux_W_per_m2, thrust_acceleration_mps2, aerodynamic_acceleration_mps2;
  double mach;                  // relative speed over the local speed of sound (US 1976)
  double axial_acceleration_g;  // along the body axis, in standard g: the path constraint's quantity (Eq. 4.2)
};

struct PhaseHistory {
  std::string name;  // e.g. "stage1_burn", "descent_landing_burn"
  std::vector<Sample> samples;
};

struct StateAt {
  double t_s = 0;
  Vec3 r_m = Vec3::Zero(), v_mps = Vec3::Zero();
  double mass_kg = 0;
};

struct AscentResult {
  FlightOutcome outcome = FlightOutcome::integrator_failure;
  std::string reason;
  double meco_time_s = 0, meco_altitude_m = 0, meco_downrange_m = 0, meco_speed_mps = 0;
  double max_dynamic_pressure_Pa = 0;
  double max_axial_acceleration_g = 0;
  double final_time_s = 0, final_altitude_m = 0;  // at the top stage's engine cutoff
  OrbitalElements final_orbit;
  double launch_azimuth_rad = 0;                  // ground-relative heading at lift-off, clockwise from north
  double propellant_left_kg = 0;                  // the top stage's usable propellant left at cutoff
  bool orbit_reached = false;                     // by the mission's criterion
  std::vector<Violation> violations;              // the first of each kind, in time order
  std::optional<StateAt> first_stage_separation;  // the first stage after its coast, for the return
  double first_stage_separation_mass_kg = 0;
  long rhs_evaluations = 0;
  std::vector<PhaseHistory> history;
};

// How a return ended.
enum class ReturnEnd {
  stopped,                     // the landing burn stopped the fall, landing_altitude_m above the target
  touchdown,                   // the stage reached the ground with its landing burn on, at landing_speed_mps
  ran_dry,                     // a burn ran out of propellant before the fall was stopped: infeasible
  reentry_burn_stopped,        // the re-entry burn stopped the fall (the stage would climb): infeasible
  ground_before_landing_burn,  // the stage reached the ground before its landing burn
  not_flown,                   // no separation state, or the integration failed
};
const char* return_end_name(ReturnEnd e);

struct DescentResult {
  bool flown = false;
  ReturnEnd end = ReturnEnd::not_flown;
  std::string reason;  // why it ended as it did
  // Where the burns really started and ended (0 and false: not flown), not the configured values.
  bool reentry_burn_flown = false, landing_burn_flown = false;
  double boostback_time_s = 0, reentry_start_altitude_m = 0, reentry_end_altitude_m = 0;
  double reentry_start_speed_mps = 0, reentry_end_speed_mps = 0;  // relative to the ground
  double landing_burn_start_altitude_m = 0, landing_burn_start_speed_mps = 0;
  int landing_burn_trials = 0;    // landing burns flown by the start-altitude solver (0: fixed start)
  double landing_altitude_m = 0;  // above the landing target's altitude
  double landing_speed_mps = 0;
  double landing_distance_m = 0;   // from the target (RTLS: the launch site; DRL: the target downrange; NaN: no target)
  double landing_downrange_m = 0;  // from the launch site
  double max_dynamic_pressure_Pa = 0;
  double max_axial_acceleration_g = 0;
  double propellant_left_kg = 0;
  bool landed = false;  // REQ-TR-004..006 all met
  std::vector<Violation> violations;
  long rhs_evaluations = 0;
  std::vector<PhaseHistory> history;
};

struct FlightResult {
  AscentResult ascent;
  std::optional<DescentResult> descent;  // reusable vehicles
};

// The mission's orbit criterion on a final state, requirement by requirement: the one definition of
// "the orbit is reached" (every requirement met: check_orbit, the ascent's outcome) and of "missed by
// how much" (the constrained fitness's violation). THESIS: the final altitude and the eccentricity
// (REQ-TR-001..002 as printed); ORBIT: e < 1, then the periapsis and the apoapsis altitudes; either:
// the inclination (REQ-TR-003), when the mission targets one.
enum class OrbitRequirement { final_altitude, eccentricity, escape, periapsis, apoapsis, inclination };

struct OrbitRequirementCheck {
  OrbitRequirement requirement = OrbitRequirement::final_altitude;
  double value = 0;  // the final state's: altitude m, eccentricity, inclination rad
  // Beyond the tolerance (met when <= 0; NaN: not met): an altitude as a fraction of the target
  // altitude beyond altitude_tolerance; the eccentricity beyond max_eccentricity; the inclination
  // (rad) beyond inclination_tolerance_rad; an escape (e >= 1) 2 + e, or 2 + 1e6 when e is not finite.
  double excess = 0;
  bool met() const { return excess <= 0; }
};

struct OrbitAssessment {
  std::array<OrbitRequirementCheck, 3> checks{};  // the criterion's requirements, checks[0, count)
  std::size_t count = 0;
  bool reached() const;
  double miss() const;  // the excesses beyond the tolerances summed (0 when reached; NaN counts 0)
};
OrbitAssessment assess_orbit(const Mission& mission, double final_altitude_m, const OrbitalElements& orbit);

// The mission's orbit test on a final state: reached, or why not (the requirements missed, in words).
struct OrbitCheck {
  bool reached = false;
  std::string reason;
};
OrbitCheck check_orbit(const Mission& mission, double final_altitude_m, const OrbitalElements& orbit);

// The rules a return plan's values must keep (a fixed plan is refused when read; a candidate that
// breaks one is not flown): an RTLS boostback and a DRL velocity reduction that do not run backwards,
// and a re-entry burn that ends below where it starts.
std::optional<DesignFault> return_plan_fault(const ReturnPlan& plan);

AscentResult simulate_ascent(const Vehicle& vehicle, const Mission& mission, const FlightSettings& settings);

DescentResult simulate_return(const Vehicle& vehicle, const Mission& mission, const AscentResult& ascent,
                              const ReturnPlan& plan, const FlightSettings& settings,
                              const LandingRequirements& requirements = {});

FlightResult simulate_flight(const Vehicle& vehicle, const Mission& mission, const ReturnPlan& plan,
                             const FlightSettings& settings);

}  // namespace srlv
