#include "srlv/trajectory/propagate.hpp"

#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "srlv/core/constants.hpp"
#include "srlv/propulsion/nozzle_separation.hpp"

namespace srlv {
namespace {

// Events of a phase, in the order of the root functions.
enum class RootKind {
  end_time,
  propellant,
  descending,
  ascending,
  vertical_speed,
  orbital_energy,
  speed,
  ground,
  dynamic_pressure,
  axial_acceleration,
  angle_of_attack,
  heat_flux
};

struct Root {
  RootKind kind;
  int index = -1;     // altitude crossing index
  int direction = 0;  // -1 decreasing, +1 increasing, 0 both
};

struct Integration {
  const Phase& phase;
  const PropagationContext& context;
  std::vector<Root> roots;
  long rhs_calls = 0;
  long rhs_budget = 0;  // what is left of the flight's kMaxRhsCallsPerFlight
  // The conditions of the last state asked for. The method's last stage, the root functions and
  // the record all look at the end of a step, the same (t, y) (Dormand-Prince is first same as
  // last): computed once there. Exact comparison, so the results do not change.
  double last_t = std::numeric_limits<double>::quiet_NaN();
  std::array<double, 7> last_y{};
  FlightConditions last;

  const FlightConditions& conditions_at(double t, const double* y) {
    if (!(t == last_t && std::equal(last_y.begin(), last_y.end(), y))) {
      last = flight_conditions(phase, context, t, Vec3(y[0], y[1], y[2]), Vec3(y[3], y[4], y[5]), y[6]);
      last_t = t;
      std::copy(y, y + 7, last_y.begin());
    }
    return last;
  }
};

Vec3 horizontal(const LocalFrame& f, double heading_rad) {
  return std::cos(heading_rad) * f.north + std::sin(heading_rad) * f.east;
}

double heading_of(const LocalFrame& f, const Vec3& v) { return std::atan2(v.dot(f.east), v.dot(f.north)); }

// The work of one flight (one FlightRecord) is bounded. ERKStepSetMaxNumSteps bounds the steps of
// one ERKStepEvolve call only, and in one-step mode every call is one step; a three-stage candidate
// was seen to keep an evaluator busy for minutes (phases that end again and again at once, or a
// step size that collapses). A nominal ascent takes a few thousand evaluations, a solved return
// some tens of thousands: past this bound the right-hand side refuses, the integrator stops and the
// flight ends as an integrator failure, an infeasible design with its reason.
constexpr long kMaxRhsCallsPerFlight = 2000000;

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* user) {
  auto& in = *static_cast<Integration*>(user);
  if (++in.rhs_calls > in.rhs_budget) return -1;
  const double* s = N_VGetArrayPointer(y);
  double* d = N_VGetArrayPointer(ydot);
  const Vec3 r(s[0], s[1], s[2]), v(s[3], s[4], s[5]);
  const double m = s[6];
  const auto& c = in.conditions_at(t, s);
  const Vec3 a = gravity_mps2(in.context.earth, r) + (c.thrust_N * c.body_axis + c.aerodynamic_force_N) / m;
  d[0] = v.x(), d[1] = v.y(), d[2] = v.z();
  d[3] = a.x(), d[4] = a.y(), d[5] = a.z();
  d[6] = -c.mass_flow_kgps;
  return std::isfinite(a.squaredNorm()) ? 0 : -1;  // a non-finite state stops the integration
}

double specific_energy_Jpkg(const EarthModel& earth, const Vec3& r, const Vec3& v) {
  return 0.5 * v.squaredNorm() - earth.gravitational_parameter / r.norm();
}

double root_value(const Root& root, const Phase& p, const PropagationContext& ctx, const FlightConditions& c, double t,
                  const Vec3& r, const Vec3& v, double m) {
  switch (root.kind) {
    case RootKind::end_time: return t - p.end_time_s;
    case RootKind::propellant: return m - p.min_mass_kg;
    case RootKind::descending: return c.altitude_m - p.descending_through_m[root.index];
    case RootKind::ascending: return c.altitude_m - p.ascending_through_m[root.index];
    case RootKind::vertical_speed: return c.vertical_speed_mps;
    case RootKind::orbital_energy: return specific_energy_Jpkg(ctx.earth, r, v) - p.cutoff_specific_energy_Jpkg;
    case RootKind::speed: return c.speed_mps - p.stop_below_speed_mps;
    case RootKind::ground: return c.altitude_m - p.ground_altitude_m;
    case RootKind::dynamic_pressure: return c.dynamic_pressure_Pa - p.limits.max_dynamic_pressure_Pa;
    case RootKind::axial_acceleration: return c.axial_acceleration_g - p.limits.max_axial_acceleration_g;
    case RootKind::angle_of_attack: return c.angle_of_attack_rad - p.limits.max_angle_of_attack_rad;
    case RootKind::heat_flux: return c.heat_flux_W_per_m2 - p.limits.max_heat_flux_W_per_m2;
  }
  return 1.0;
}

int roots_fn(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
  auto& in = *static_cast<Integration*>(user);
  const double* s = N_VGetArrayPointer(y);
  const Vec3 r(s[0], s[1], s[2]), v(s[3], s[4], s[5]);
  const auto& c = in.conditions_at(t, s);
  for (std::size_t i = 0; i < in.roots.size(); ++i)
    g[i] = root_value(in.roots[i], in.phase, in.context, c, t, r, v, s[6]);
  return 0;
}

std::vector<Root> roots_of(const Phase& p) {
  std::vector<Root> roots;
  if (std::isfinite(p.end_time_s)) roots.push_back({RootKind::end_time, -1, +1});
  if (p.engines > 0) roots.push_back({RootKind::propellant, -1, -1});
  for (std::size_t i = 0; i < p.descending_through_m.size(); ++i)
    roots.push_back({RootKind::descending, static_cast<int>(i), -1});
  for (std::size_t i = 0; i < p.ascending_through_m.size(); ++i)
    roots.push_back({RootKind::ascending, static_cast<int>(i), +1});
  if (p.stop_when_vertical_speed_rises_through_zero) roots.push_back({RootKind::vertical_speed, -1, +1});
  if (std::isfinite(p.cutoff_specific_energy_Jpkg)) roots.push_back({RootKind::orbital_energy, -1, +1});
  if (p.stop_below_speed_mps > 0) roots.push_back({RootKind::speed, -1, -1});
  roots.push_back({RootKind::ground, -1, -1});
  if (p.limits.max_dynamic_pressure_Pa > 0) roots.push_back({RootKind::dynamic_pressure, -1, +1});
  if (p.limits.max_axial_acceleration_g > 0) roots.push_back({RootKind::axial_acceleration, -1, +1});
  if (p.limits.max_angle_of_attack_rad > 0 && p.engines > 0) roots.push_back({RootKind::angle_of_attack, -1, +1});
  if (p.limits.max_heat_flux_W_per_m2 > 0 && p.heat_flux_constrained) roots.push_back({RootKind::heat_flux, -1, +1});
  return roots;
}

const char* constraint_name(RootKind k) {
  switch (k) {
    case RootKind::dynamic_pressure: return "dynamic_pressure";
    case RootKind::axial_acceleration: return "axial_acceleration";
    case RootKind::angle_of_attack: return "angle_of_attack";
    case RootKind::heat_flux: return "heat_flux";
    default: return "";
  }
}

double limit_of(RootKind k, const PathLimits& l) {
  switch (k) {
    case RootKind::dynamic_pressure: return l.max_dynamic_pressure_Pa;
    case RootKind::axial_acceleration: return l.max_axial_acceleration_g;
    case RootKind::angle_of_attack: return l.max_angle_of_attack_rad;
    case RootKind::heat_flux: return l.max_heat_flux_W_per_m2;
    default: return 0;
  }
}

bool is_constraint(RootKind k) {
  return k == RootKind::dynamic_pressure || k == RootKind::axial_acceleration || k == RootKind::angle_of_attack ||
         k == RootKind::heat_flux;
}

void record_violation(FlightRecord& record, const Phase& p, RootKind kind, double t, double altitude) {
  for (const auto& v : record.violations)
    if (v.constraint == constraint_name(kind)) return;  // the first of each kind
  record.violations.push_back({constraint_name(kind), p.name, t, altitude, limit_of(kind, p.limits)});
}

// A recorded point from the conditions of its state (conditions_at's, computed once for the step).
Sample sample_of(const FlightConditions& c, const PropagationContext& ctx, double t, const Vec3& r, const Vec3& v,
                 double m) {
  const auto f = local_frame(r);
  const auto geo = geographic(ctx.earth, r, t);
  const auto orbit = osculating_elements(ctx.earth, r, v);
  Sample s{};
  s.t_s = t, s.r_m = r, s.v_mps = v, s.mass_kg = m;
  s.altitude_m = c.altitude_m;
  s.speed_mps = c.speed_mps;
  s.flight_path_angle_rad = c.speed_mps > 0 ? std::asin(std::clamp(c.vertical_speed_mps / c.speed_mps, -1.0, 1.0)) : 0;
  s.heading_rad = heading_of(f, c.v_rel_mps);
  s.angle_of_attack_rad = c.angle_of_attack_rad;
  s.longitude_rad = geo.longitude_rad + ctx.site_longitude_rad;
  s.latitude_rad = geo.latitude_rad;
  s.semi_major_axis_m = orbit.semi_major_axis_m;
  s.eccentricity = orbit.eccentricity;
  s.inclination_rad = orbit.inclination_rad;
  s.downrange_m = great_circle_distance_m(ctx.earth, ctx.site_latitude_rad, 0.0, geo.latitude_rad, geo.longitude_rad);
  s.dynamic_pressure_Pa = c.dynamic_pressure_Pa;
  s.heat_flux_W_per_m2 = c.heat_flux_W_per_m2;
  s.thrust_acceleration_mps2 = c.thrust_N / m;
  s.aerodynamic_acceleration_mps2 = c.aerodynamic_force_N.norm() / m;
  s.mach = c.mach;
  s.axial_acceleration_g = c.axial_acceleration_g;
  return s;
}

// Integrator failures come back as results with a reason; SUNDIALS need not print them.
void quiet_errors(int, const char*, const char*, char*, void*) {}

struct SundialsDeleter {
  void operator()(void* mem) const { ERKStepFree(&mem); }
};

}  // namespace

double PitchProgram::at(double t) const {
  if (times_s.empty()) return 0.0;
  if (t <= times_s.front()) return pitch_rad.front();
  for (std::size_t i = 1; i < times_s.size(); ++i)
    if (t <= times_s[i])
      return pitch_rad[i - 1] +
             (pitch_rad[i] - pitch_rad[i - 1]) * (t - times_s[i - 1]) / (times_s[i] - times_s[i - 1]);
  return pitch_rad.back();
}

Vec3 guidance_heading(const GuidancePlane& plane, const Vec3& r, const Vec3& v, double thrust_accel_mps2) {
  const Vec3 up = r.normalized();
  const Vec3 along = plane.normal.cross(up).normalized();  // downrange in the plane
  const Vec3 across = up.cross(along);                     // the plane's normal, made horizontal
  if (!(thrust_accel_mps2 > 0)) return along;
  // Out of the plane the vehicle is a harmonic oscillator (gravity pulls it back at mu / r^3). The
  // acceleration that brings offset and velocity to zero together over the time to go, at least
  // effort (the linear-quadratic terminal law: -6 z / t^2 - 4 z' / t), plus gravity's share, as a
  // yaw of the thrust; the time to go is the in-plane speed still to gain at the present thrust.
  const double to_gain_mps = std::max(plane.target_speed_mps - v.dot(along), 0.1 * plane.target_speed_mps);
  const double time_to_go_s = std::max(to_gain_mps / thrust_accel_mps2, 20.0);
  const double offset_m = r.dot(plane.normal), rate_mps = v.dot(plane.normal);
  const double r_m = r.norm();
  const double restoring_mps2 = plane.gravitational_parameter * offset_m / (r_m * r_m * r_m);
  const double command_mps2 =
      -6 * offset_m / (time_to_go_s * time_to_go_s) - 4 * rate_mps / time_to_go_s + restoring_mps2;
  const double sin_yaw = std::clamp(command_mps2 / thrust_accel_mps2, -0.5, 0.5);  // at most 30 deg of yaw
  return std::sqrt(1 - sin_yaw * sin_yaw) * along + sin_yaw * across;
}

FlightConditions flight_conditions(const Phase& p, const PropagationContext& ctx, double t, const Vec3& r,
                                   const Vec3& v, double m) {
  FlightConditions c;
  const double rn = r.norm();
  c.altitude_m = rn - ctx.earth.radius_m;
  c.air = ctx.atmosphere.at(c.altitude_m);
  c.v_rel_mps = v - earth_rotation_velocity_mps(ctx.earth, r);
  c.speed_mps = c.v_rel_mps.norm();
  const LocalFrame f = local_frame(r);
  c.vertical_speed_mps = c.v_rel_mps.dot(f.up);
  c.dynamic_pressure_Pa = 0.5 * c.air.density_kgpm3 * c.speed_mps * c.speed_mps;               // Eq. 4.1
  c.heat_flux_W_per_m2 = 0.5 * c.air.density_kgpm3 * c.speed_mps * c.speed_mps * c.speed_mps;  // Eq. 4.3
  c.mach = c.air.speed_of_sound_mps > 0 ? c.speed_mps / c.air.speed_of_sound_mps : 0;
  const bool moving = c.speed_mps > 1e-3;
  const Vec3 wind_axis = moving ? Vec3(c.v_rel_mps / c.speed_mps) : f.up;

  if (p.engines > 0 && m > p.min_mass_kg) {
    const auto& e = *p.engine;
    // Throttling scales the chamber pressure, so the momentum and exit-pressure thrust and the mass
    // flow; the ambient term stays (Eq. 3.10); an overexpanded nozzle separates (thrust_at_ambient).
    c.thrust_N = p.engines * thrust_at_ambient(e, c.air.pressure_Pa, p.throttle, ctx.settings.nozzle_flow).thrust_N;
    c.mass_flow_kgps = p.throttle * p.engines * e.mass_flow_kgps;
  }

  switch (p.attitude) {
    case Attitude::pitch_program: {
      const double pitch = p.pitch.at(t - p.start_time_s);
      c.body_axis =
          std::cos(pitch) * guidance_heading(p.guidance, r, v, m > 0 ? c.thrust_N / m : 0.0) + std::sin(pitch) * f.up;
      break;
    }
    case Attitude::fixed:
      c.body_axis = std::cos(p.fixed_pitch_rad) * horizontal(f, p.heading_rad) + std::sin(p.fixed_pitch_rad) * f.up;
      break;
    case Attitude::retrograde: c.body_axis = c.speed_mps > 1.0 ? Vec3(-wind_axis) : f.up; break;  // no flipping at rest
    case Attitude::landing:
      // Once the fall is stopped, straight up: the thrust does not flip with the velocity, and the
      // stop is a clean event.
      c.body_axis = c.vertical_speed_mps < 0 ? Vec3(-wind_axis) : f.up;
      break;
    case Attitude::prograde: c.body_axis = wind_axis; break;
  }
  c.angle_of_attack_rad = moving ? std::acos(std::clamp(c.body_axis.dot(wind_axis), -1.0, 1.0)) : 0.0;

  // Below a millipascal of dynamic pressure (above about 250 km on an ascent) the aerodynamic
  // acceleration q S C / m is under 1.2e-4 m/s^2 for any vehicle here (S < 20 m^2, C < 3, m > 500
  // kg), under 0.04 m/s over a 300 s burn: not computed.
  constexpr double kNegligibleDynamicPressure_Pa = 1e-3;
  if (moving && c.dynamic_pressure_Pa > kNegligibleDynamicPressure_Pa) {
    const double s_ref = kPi * p.body.diameter_m * p.body.diameter_m / 4;
    const double qs = c.dynamic_pressure_Pa * s_ref;
    FlowConditions flow{
        .mach = c.mach,
        .reynolds_per_m = c.air.viscosity_Pas > 0 ? c.air.density_kgpm3 * c.speed_mps / c.air.viscosity_Pas : 0,
        .angle_of_attack_rad = c.angle_of_attack_rad,
        .thrusting = c.thrust_N > 0,
        .thrust_coefficient = c.thrust_N / qs};
    const auto k = aerodynamic_coefficients(p.body, flow);
    // Lift acts toward the leading end's side of the wind: the nose nose-first, the base base-first.
    const Vec3 leading = c.angle_of_attack_rad > kPi / 2 ? Vec3(-c.body_axis) : c.body_axis;
    Vec3 lift_axis = leading - leading.dot(wind_axis) * wind_axis;
    const double n = lift_axis.norm();
    lift_axis = n > 1e-9 ? Vec3(lift_axis / n) : Vec3::Zero();
    c.aerodynamic_force_N = qs * (-k.drag * wind_axis + k.lift * lift_axis);
  }
  c.axial_acceleration_g =
      std::abs(c.thrust_N + c.aerodynamic_force_N.dot(c.body_axis)) / (m * kStandardGravity_mps2);  // Eq. 4.2
  return c;
}

namespace {
PhaseStop work_exhausted(double t_s) {
  return {StopReason::failure, -1,
          "no end after " + std::to_string(kMaxRhsCallsPerFlight) +
              " evaluations of the equations of motion (at t = " + std::to_string(t_s) + " s)"};
}
}  // namespace

PhaseStop propagate(const Phase& phase, const PropagationContext& ctx, StateAt& state, FlightRecord& record) {
  if (record.rhs_evaluations >= kMaxRhsCallsPerFlight) return work_exhausted(state.t_s);
  Integration in{phase, ctx, roots_of(phase), 0, kMaxRhsCallsPerFlight - record.rhs_evaluations};
  // SUNDIALS objects, freed in reverse order of creation: integrator, vectors, context.
  struct Context {
    SUNContext handle = nullptr;
    ~Context() { SUNContext_Free(&handle); }
  } context;
  if (SUNContext_Create(nullptr, &context.handle) != 0) return {StopReason::failure, -1, "SUNDIALS context"};
  SUNContext sun = context.handle;
  struct Vectors {
    N_Vector y, tolerances;
    ~Vectors() { N_VDestroy(y), N_VDestroy(tolerances); }
  } vec{N_VNew_Serial(7, sun), N_VNew_Serial(7, sun)};
  double* y = N_VGetArrayPointer(vec.y);
  double* tol = N_VGetArrayPointer(vec.tolerances);
  for (int i = 0; i < 3; ++i) {
    y[i] = state.r_m[i], y[i + 3] = state.v_mps[i];
    tol[i] = ctx.settings.absolute_tolerance_position_m, tol[i + 3] = ctx.settings.absolute_tolerance_velocity_mps;
  }
  y[6] = state.mass_kg, tol[6] = ctx.settings.absolute_tolerance_mass_kg;

  std::unique_ptr<void, SundialsDeleter> mem(ERKStepCreate(rhs, state.t_s, vec.y, sun));
  if (!mem) return {StopReason::failure, -1, "ERKStepCreate"};
  ERKStepSetErrHandlerFn(mem.get(), quiet_errors, nullptr);
  ERKStepSetTableNum(mem.get(), ARKODE_DORMAND_PRINCE_7_4_5);
  ERKStepSVtolerances(mem.get(), ctx.settings.relative_tolerance, vec.tolerances);
  ERKStepSetUserData(mem.get(), &in);
  ERKStepSetMaxNumSteps(mem.get(), 200000);
  ERKStepRootInit(mem.get(), static_cast<int>(in.roots.size()), roots_fn);
  std::vector<int> directions;
  for (const auto& r : in.roots) directions.push_back(r.direction);
  ERKStepSetRootDirection(mem.get(), directions.data());
  ERKStepSetNoInactiveRootWarn(mem.get());
  if (std::isfinite(phase.end_time_s)) ERKStepSetStopTime(mem.get(), phase.end_time_s);

  PhaseHistory* history = nullptr;
  if (record.history) {
    if (record.history->empty() || record.history->back().name != phase.name)
      record.history->push_back({phase.name, {}});
    history = &record.history->back();  // a phase split at an event continues its history
  }
  const auto observe = [&](double t) {
    const Vec3 r(y[0], y[1], y[2]), v(y[3], y[4], y[5]);
    const auto c = in.conditions_at(t, y);
    record.max_dynamic_pressure_Pa = std::max(record.max_dynamic_pressure_Pa, c.dynamic_pressure_Pa);
    record.max_axial_acceleration_g = std::max(record.max_axial_acceleration_g, c.axial_acceleration_g);
    if (history) history->samples.push_back(sample_of(c, ctx, t, r, v, y[6]));
    return c;
  };

  // A constraint already broken at the start of the phase is a violation there.
  {
    const auto c = observe(state.t_s);
    for (const auto& root : in.roots)
      if (is_constraint(root.kind) && root_value(root, phase, ctx, c, state.t_s, state.r_m, state.v_mps, y[6]) > 0)
        record_violation(record, phase, root.kind, state.t_s, c.altitude_m);
  }

  PhaseStop stop;
  double t = state.t_s;
  // A phase without an end time still ends: a stage that never comes down (in orbit) stops after
  // a day of flight rather than integrating for ever.
  constexpr double kLongestPhase_s = 86400.0;
  const double far_future = std::isfinite(phase.end_time_s) ? phase.end_time_s : state.t_s + kLongestPhase_s;
  if (!std::isfinite(phase.end_time_s)) ERKStepSetStopTime(mem.get(), far_future);
  std::vector<int> found(in.roots.size());
  while (true) {
    const int flag = ERKStepEvolve(mem.get(), far_future, vec.y, &t, ARK_ONE_STEP);
    if (flag < 0 && in.rhs_calls > in.rhs_budget) {
      stop = work_exhausted(t);
      break;
    }
    if (flag < 0) {
      stop = flag == ARK_RHSFUNC_FAIL
                 ? PhaseStop{StopReason::non_finite, -1, "non-finite state"}
                 : PhaseStop{StopReason::failure, -1, "integrator failure " + std::to_string(flag)};
      break;
    }
    const auto c = observe(t);
    if (flag == ARK_TSTOP_RETURN) {
      stop = {StopReason::end_time, -1, ""};
      break;
    }
    if (flag != ARK_ROOT_RETURN) continue;
    ERKStepGetRootInfo(mem.get(), found.data());
    bool terminal = false;
    for (std::size_t i = 0; i < in.roots.size() && !terminal; ++i) {
      if (!found[i]) continue;
      const auto& root = in.roots[i];
      switch (root.kind) {
        case RootKind::end_time: stop = {StopReason::end_time, -1, ""}, terminal = true; break;
        case RootKind::propellant: stop = {StopReason::propellant, -1, ""}, terminal = true; break;
        case RootKind::descending: stop = {StopReason::descending_altitude, root.index, ""}, terminal = true; break;
        case RootKind::ascending: stop = {StopReason::ascending_altitude, root.index, ""}, terminal = true; break;
        case RootKind::vertical_speed: stop = {StopReason::vertical_speed_zero, -1, ""}, terminal = true; break;
        case RootKind::orbital_energy: stop = {StopReason::target_energy, -1, ""}, terminal = true; break;
        case RootKind::speed: stop = {StopReason::speed_below, -1, ""}, terminal = true; break;
        case RootKind::ground: stop = {StopReason::ground, -1, ""}, terminal = true; break;
        default:
          record_violation(record, phase, root.kind, t, c.altitude_m);
          if (ctx.settings.stop_at_first_violation) stop = {StopReason::violation, -1, ""}, terminal = true;
      }
    }
    if (terminal) break;
  }
  long evaluations = 0;
  ERKStepGetNumRhsEvals(mem.get(), &evaluations);
  record.rhs_evaluations += evaluations;
  state.t_s = t;
  state.r_m = Vec3(y[0], y[1], y[2]);
  state.v_mps = Vec3(y[3], y[4], y[5]);
  state.mass_kg = y[6];
  if (!std::isfinite(state.r_m.squaredNorm() + state.v_mps.squaredNorm() + state.mass_kg))
    stop = {StopReason::non_finite, -1, "non-finite state"};
  return stop;
}

}  // namespace srlv
