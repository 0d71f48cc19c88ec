#pragma once
// The propagation of one flight phase: the equations of motion of a point mass over the rotating
// Earth, integrated by SUNDIALS ARKODE (ERKStep, Dormand-Prince 5(4)) from one event to the next.
//
// State (inertial frame, SI): y = [r_x, r_y, r_z, v_x, v_y, v_z, m].
//   dr/dt = v
//   dv/dt = g(r) + (T b + D + L) / m       T along the body axis b, D and L from the relative wind
//   dm/dt = -throttle * engines * mdot
// A phase ends at the first of its terminal events (time, propellant spent, altitude crossings,
// vertical speed rising through zero, the ground), each found by root finding; path-constraint
// crossings are roots too and are recorded where they happen.

#include <limits>
#include <string>
#include <vector>

#include "srlv/aerodynamics/slender_body.hpp"
#include "srlv/environment/atmosphere.hpp"
#include "srlv/trajectory/simulate.hpp"

namespace srlv {

enum class Attitude {
  pitch_program,  // pitch from the local horizontal on a schedule, in the inertial guidance plane
  fixed,          // fixed pitch and heading in the local frame (boostback)
  retrograde,     // thrust against the relative velocity: base-first flight
  landing,        // against the relative velocity while falling, straight up once the fall is stopped
  prograde,       // body along the relative velocity, nose first (ascent coast)
};

struct PitchProgram {
  std::vector<double> times_s;  // from the phase's start
  std::vector<double> pitch_rad;
  double at(double t_s) const;  // linear between points, held beyond them
};

// The ascent's lateral guidance: the target orbit plane, through the Earth's centre and the launch
// point at the inertial launch azimuth (the ground azimuth with the Earth's surface speed added),
// and the circular speed of the target. The body axis is pitched from the local horizontal toward
// the plane, yawed out of it just enough to bring the out-of-plane offset and velocity (the Earth's
// surface speed across the plane at lift-off) to zero by the end of the burn. Without the yaw the
// orbit ends up to 0.6 deg off the plane: gravity turns the out-of-plane motion over the ascent.
struct GuidancePlane {
  Vec3 normal = Vec3::UnitZ();  // inertial, unit
  double target_speed_mps = 7800;
  double gravitational_parameter = EarthModel{}.gravitational_parameter;  // m^3/s^2
};

// The horizontal unit direction the pitch program tilts toward at inertial state (r, v) with a
// thrust acceleration of thrust_accel_mps2.
Vec3 guidance_heading(const GuidancePlane& plane, const Vec3& r_m, const Vec3& v_mps, double thrust_accel_mps2);

struct Phase {
  std::string name;
  int engines = 0;  // burning engines (0: coast)
  const EnginePerformance* engine = nullptr;
  double throttle = 1.0;
  Attitude attitude = Attitude::prograde;
  PitchProgram pitch;
  double start_time_s = 0;
  double fixed_pitch_rad = 0;
  double heading_rad = 0;  // fixed attitude's heading
  GuidancePlane guidance;  // pitch program: the plane it flies into
  SlenderBody body;
  double end_time_s = std::numeric_limits<double>::infinity();
  double min_mass_kg = 0;                    // the propellant of this phase is spent
  std::vector<double> descending_through_m;  // terminal altitude crossings, downward
  std::vector<double> ascending_through_m;   // and upward
  bool stop_when_vertical_speed_rises_through_zero = false;
  double stop_below_speed_mps = 0;  // terminal when the relative speed falls through this (0: none)
  // Terminal when the specific orbital energy v^2/2 - mu/r rises through this value (top-stage
  // cutoff at the target semi-major axis); NaN: no such event.
  double cutoff_specific_energy_Jpkg = std::numeric_limits<double>::quiet_NaN();
  double ground_altitude_m = 0;  // terminal when reached going down
  PathLimits limits;
  bool heat_flux_constrained = false;
};

// What the vehicle sees at one instant: used by the right-hand side, the events and the records.
struct FlightConditions {
  double altitude_m = 0;
  AtmosphereState air;
  Vec3 v_rel_mps = Vec3::Zero();
  double speed_mps = 0;
  double mach = 0;
  double dynamic_pressure_Pa = 0;
  double heat_flux_W_per_m2 = 0;
  double angle_of_attack_rad = 0;
  double vertical_speed_mps = 0;
  double thrust_N = 0;
  double mass_flow_kgps = 0;
  Vec3 body_axis = Vec3::UnitZ();
  Vec3 aerodynamic_force_N = Vec3::Zero();
  double axial_acceleration_g = 0;
};

struct PropagationContext {
  const EarthModel& earth;
  const Us76Atmosphere& atmosphere;
  const FlightSettings& settings;
  double site_latitude_rad = 0;
  double site_longitude_rad = 0;
};

enum class StopReason {
  end_time,
  propellant,
  descending_altitude,
  ascending_altitude,
  vertical_speed_zero,
  target_energy,
  speed_below,
  ground,
  violation,
  failure,
  non_finite
};

struct PhaseStop {
  StopReason reason = StopReason::failure;
  int altitude_index = -1;  // which crossing, for the altitude reasons
  std::string message;      // for failures
};

// What a sequence of phases accumulates.
struct FlightRecord {
  double max_dynamic_pressure_Pa = 0;
  double max_axial_acceleration_g = 0;
  std::vector<Violation> violations;
  long rhs_evaluations = 0;
  std::vector<PhaseHistory>* history = nullptr;  // null: no history
};

FlightConditions flight_conditions(const Phase& phase, const PropagationContext& context, double t_s, const Vec3& r,
                                   const Vec3& v, double m);

// Integrates `state` through `phase` until a terminal event; updates the record.
PhaseStop propagate(const Phase& phase, const PropagationContext& context, StateAt& state, FlightRecord& record);

}  // namespace srlv
