// The ascent (thesis section 4.1): each stage burns its ascent propellant along its pitch program,
// the first stage throttled between two altitudes, then coasts and separates; the fairing goes at its
// jettison time; the top stage cuts off when its osculating orbit has the target's semi-major axis
// (or burns out). The thrust is pitched from the local horizontal toward the inertial plane that the
// launch azimuth defines (GuidancePlane, propagate.hpp).
#include <fmt/format.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "srlv/core/constants.hpp"
#include "flight_phases.hpp"
#include "srlv/trajectory/propagate.hpp"

namespace srlv {
namespace {

std::vector<double> pitch_fractions(std::size_t stage, std::size_t count) {
  if (stage == 0 && count == 5) return {0.0, 0.05, 0.20, 0.60, 1.0};  // section 4.1
  if (count == 3) return {0.0, 0.5, 1.0};
  std::vector<double> f;
  for (std::size_t i = 0; i < count; ++i)
    f.push_back(count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1));
  return f;
}

// The stack from stage k up, for the aerodynamics.
SlenderBody stack_body(const Vehicle& v, std::size_t k, bool fairing_on) {
  SlenderBody b;
  for (std::size_t j = k; j < v.stages.size(); ++j) b.length_m += v.stages[j].length_m();
  if (fairing_on) b.length_m += v.fairing_length_m;
  b.diameter_m = v.stages[k].design.diameter_m;
  b.nose_length_m = fairing_on ? v.fairing_length_m : 0.0;
  b.nozzle_exit_area_m2 = v.stages[k].design.engines * v.stages[k].engine.exit_area_m2;
  return b;
}

double mass_above(const Vehicle& v, std::size_t k, bool fairing_on) {
  double m = v.payload_mass_kg + v.payload_adapter_mass_kg + (fairing_on ? v.fairing_mass_kg : 0.0);
  for (std::size_t j = k + 1; j < v.stages.size(); ++j) m += v.stages[j].wet_mass_kg();
  return m;
}

// What the whole ascent shares: the vehicle, the mission, the integrator's context and the guidance plane.
struct AscentContext {
  const Vehicle& vehicle;
  const Mission& mission;
  const FlightSettings& settings;
  const PropagationContext& ctx;
  const GuidancePlane& plane;
};

// The ascent flown so far.
struct Ascent {
  StateAt s;
  bool fairing_on = true;
  AscentResult out;
  FlightRecord record;
};

// How an ascent ends: its outcome and why.
struct Ending {
  FlightOutcome outcome;
  std::string reason;
};

// The result: the outcome, and the record's peaks, path-constraint crossings and work.
AscentResult finish(Ascent& a, Ending ending) {
  a.out.outcome = ending.outcome;
  a.out.reason = std::move(ending.reason);
  a.out.max_dynamic_pressure_Pa = a.record.max_dynamic_pressure_Pa;
  a.out.max_axial_acceleration_g = a.record.max_axial_acceleration_g;
  a.out.violations = a.record.violations;
  a.out.rhs_evaluations = a.record.rhs_evaluations;
  return std::move(a.out);
}

// How a phase's stop ends the ascent, if it does: the same for burns and coasts.
std::optional<Ending> ends_flight(const PhaseStop& stop, const std::string& phase) {
  switch (stop.reason) {
    case StopReason::failure: return Ending{FlightOutcome::integrator_failure, phase + ": " + stop.message};
    case StopReason::non_finite: return Ending{FlightOutcome::non_finite_state, phase + ": " + stop.message};
    case StopReason::ground: return Ending{FlightOutcome::crashed, phase + ": the vehicle hit the ground"};
    case StopReason::violation: return Ending{FlightOutcome::orbit_not_reached, phase + ": path constraint violated"};
    default: return std::nullopt;
  }
}

// Launch azimuth: set, or from the target inclination (DESIGN.md errata: Table 6.3's 280 deg).
std::optional<Ending> set_launch_azimuth(const EarthModel& earth, const Mission& mission, AscentResult& out) {
  if (mission.launch_azimuth_rad) {
    out.launch_azimuth_rad = *mission.launch_azimuth_rad;
  } else if (mission.target_inclination_rad) {
    const double orbital_speed =
        std::sqrt(earth.gravitational_parameter / (earth.radius_m + mission.target_altitude_m));
    out.launch_azimuth_rad =
        launch_azimuth_rad(earth, mission.latitude_rad, *mission.target_inclination_rad, orbital_speed);
    if (!std::isfinite(out.launch_azimuth_rad))
      return Ending{FlightOutcome::orbit_not_reached,
                    "the target inclination cannot be reached directly from the launch latitude"};
  } else {
    return Ending{FlightOutcome::integrator_failure, "no launch azimuth and no target inclination"};
  }
  return std::nullopt;
}

// The state at lift-off: on the pad at t = 0 with the vehicle's GTOW, moving with the Earth plus the
// initial speed along the launch azimuth at the initial flight-path angle.
StateAt lift_off(const EarthModel& earth, const Mission& mission, const Vehicle& vehicle, double launch_azimuth) {
  StateAt s;
  s.r_m = earth_fixed_point_m(earth, mission.latitude_rad, 0.0, mission.site_altitude_m, 0.0);
  const LocalFrame f0 = local_frame(s.r_m);
  const double gamma0 = mission.initial_flight_path_angle_rad;
  const Vec3 azimuth0 = std::cos(launch_azimuth) * f0.north + std::sin(launch_azimuth) * f0.east;
  const Vec3 direction0 = std::cos(gamma0) * azimuth0 + std::sin(gamma0) * f0.up;
  s.v_mps = earth_rotation_velocity_mps(earth, s.r_m) + mission.initial_speed_mps * direction0;
  s.mass_kg = vehicle.gtow_kg;
  return s;
}

// The guidance plane, fixed in inertial space: through the Earth's centre and the launch point r0 at
// the inertial azimuth of the launch azimuth (the target's circular speed along the ground azimuth
// plus the Earth's surface speed, the convention of launch_azimuth_rad).
GuidancePlane guidance_plane(const EarthModel& earth, const Mission& mission, double launch_azimuth, const Vec3& r0_m) {
  const LocalFrame f0 = local_frame(r0_m);
  GuidancePlane plane;
  plane.target_speed_mps = std::sqrt(earth.gravitational_parameter / (earth.radius_m + mission.target_altitude_m));
  plane.gravitational_parameter = earth.gravitational_parameter;
  const double inertial_azimuth =
      inertial_azimuth_rad(earth, mission.latitude_rad, launch_azimuth, plane.target_speed_mps);
  plane.normal = f0.up.cross(std::cos(inertial_azimuth) * f0.north + std::sin(inertial_azimuth) * f0.east).normalized();
  return plane;
}

// When the fairing goes: at its jettison time, or, without one, at the top stage's ignition.
double fairing_due(const AscentContext& ac, const Ascent& a, std::size_t k) {
  if (!a.fairing_on) return std::numeric_limits<double>::infinity();
  if (ac.mission.fairing_jettison_time_s) return *ac.mission.fairing_jettison_time_s;
  return k + 1 == ac.vehicle.stages.size() ? a.s.t_s : std::numeric_limits<double>::infinity();
}

void drop_fairing(const AscentContext& ac, Ascent& a) {
  a.fairing_on = false;
  a.s.mass_kg -= ac.vehicle.fairing_mass_kg;
}

// Stage k's burn from the present state: its engines, its pitch program over the nominal burn of its
// ascent propellant, and, for the top stage, the cutoff at the target's orbital energy.
std::optional<Ending> stage_burn(const AscentContext& ac, const Ascent& a, std::size_t k, Phase& burn) {
  const Stage& stage = ac.vehicle.stages[k];
  const Mission& mission = ac.mission;
  const EarthModel& earth = ac.ctx.earth;
  const double usable_kg = stage.mass_flow_kgps * stage.design.burn_time_s - stage.reserved_propellant_kg;
  if (!(usable_kg > 0))
    return Ending{FlightOutcome::orbit_not_reached, fmt::format("stage {} has no ascent propellant", k + 1)};
  const double burn_start_s = a.s.t_s;
  burn.name = fmt::format("stage{}_burn", k + 1);
  burn.engines = stage.design.engines;
  burn.engine = &stage.engine;
  burn.attitude = Attitude::pitch_program;
  burn.start_time_s = burn_start_s;
  burn.guidance = ac.plane;
  if (k + 1 == ac.vehicle.stages.size() && mission.cutoff == UpperStageCutoff::target_energy)
    burn.cutoff_specific_energy_Jpkg =
        -earth.gravitational_parameter / (2 * (earth.radius_m + mission.target_altitude_m));
  burn.min_mass_kg = a.s.mass_kg - usable_kg;
  burn.limits = mission.ascent;
  const auto& points = k < mission.pitch_deg.size() ? mission.pitch_deg[k] : std::vector<double>{};
  if (points.empty())
    return Ending{FlightOutcome::integrator_failure, fmt::format("stage {} has no pitch points", k + 1)};
  const double nominal_burn_s = usable_kg / stage.mass_flow_kgps;
  const auto fractions = pitch_fractions(k, points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    burn.pitch.times_s.push_back(fractions[i] * nominal_burn_s);
    burn.pitch.pitch_rad.push_back(deg_to_rad(points[i]));
  }
  return std::nullopt;
}

// The burn, split where the throttle changes and where the fairing goes, to the end of its ascent
// propellant or the top stage's cutoff.
std::optional<Ending> fly_burn(const AscentContext& ac, Ascent& a, std::size_t k, Phase& burn) {
  const bool first = k == 0;
  while (true) {
    burn.body = stack_body(ac.vehicle, k, a.fairing_on);
    burn.heat_flux_constrained = !a.fairing_on;
    const double h = a.s.r_m.norm() - ac.ctx.earth.radius_m;
    const auto& th = ac.mission.throttle;
    const bool throttled = first && th.fraction < 1.0 && h >= th.from_altitude_m && h < th.to_altitude_m;
    burn.throttle = throttled ? th.fraction : 1.0;
    burn.ascending_through_m.clear();
    if (first && th.fraction < 1.0) {
      if (h < th.from_altitude_m) burn.ascending_through_m.push_back(th.from_altitude_m);
      if (h < th.to_altitude_m) burn.ascending_through_m.push_back(th.to_altitude_m);
    }
    burn.end_time_s = fairing_due(ac, a, k);
    const auto stop = propagate(burn, ac.ctx, a.s, a.record);
    if (auto end = ends_flight(stop, burn.name)) return end;
    if (stop.reason == StopReason::end_time) drop_fairing(ac, a);
    if (stop.reason == StopReason::propellant || stop.reason == StopReason::target_energy) return std::nullopt;
  }
}

// MECO, where the first stage's burn ends: its time, altitude, downrange and ground speed, and section
// 4.3's boundary constraint of a reusable ascent (a steep MECO, for the way back).
std::optional<Ending> record_meco(const AscentContext& ac, Ascent& a, const std::string& phase) {
  const EarthModel& earth = ac.ctx.earth;
  const auto& s = a.s;
  auto& out = a.out;
  const auto geo = geographic(earth, s.r_m, s.t_s);
  out.meco_time_s = s.t_s;
  out.meco_altitude_m = geo.altitude_m;
  out.meco_downrange_m =
      great_circle_distance_m(earth, ac.mission.latitude_rad, 0.0, geo.latitude_rad, geo.longitude_rad);
  out.meco_speed_mps = (s.v_mps - earth_rotation_velocity_mps(earth, s.r_m)).norm();
  if (ac.mission.meco_altitude_above_downrange && out.meco_downrange_m > out.meco_altitude_m) {
    a.record.violations.push_back({"meco_downrange", phase, s.t_s, out.meco_altitude_m, out.meco_altitude_m});
    if (ac.settings.stop_at_first_violation)
      return Ending{FlightOutcome::orbit_not_reached,
                    fmt::format("MECO downrange {:.1f} km beyond the MECO altitude {:.1f} km",
                                out.meco_downrange_m / 1e3, out.meco_altitude_m / 1e3)};
  }
  return std::nullopt;
}

// Stage k's coast with the stage still attached (the fairing going at its time).
std::optional<Ending> fly_coast(const AscentContext& ac, Ascent& a, std::size_t k) {
  const double coast_end_s = a.s.t_s + ac.vehicle.stages[k].design.coast_time_s;
  while (a.s.t_s < coast_end_s) {
    Phase coast;
    coast.name = fmt::format("stage{}_coast", k + 1);
    coast.attitude = Attitude::prograde;
    coast.body = stack_body(ac.vehicle, k, a.fairing_on);
    coast.limits = ac.mission.ascent;
    coast.heat_flux_constrained = !a.fairing_on;
    const double fairing_at = fairing_due(ac, a, k);
    coast.end_time_s = std::min(coast_end_s, fairing_at);
    const auto stop = propagate(coast, ac.ctx, a.s, a.record);
    if (auto end = ends_flight(stop, coast.name)) return end;
    if (a.s.t_s >= fairing_at) drop_fairing(ac, a);
  }
  return std::nullopt;
}

// Stage k separates: the flight goes on with the stack above it; the first stage's state, with its
// own mass, is where its return starts.
void separate(const AscentContext& ac, Ascent& a, std::size_t k) {
  const double upper_kg = mass_above(ac.vehicle, k, a.fairing_on);
  if (k == 0) {
    a.out.first_stage_separation = a.s;
    a.out.first_stage_separation->mass_kg = a.s.mass_kg - upper_kg;
    a.out.first_stage_separation_mass_kg = a.s.mass_kg - upper_kg;
  }
  a.s.mass_kg = upper_kg;
}

// Each stage burns, then, below the top one, coasts and separates; the top stage's burn ends at cutoff.
std::optional<Ending> fly_stages(const AscentContext& ac, Ascent& a) {
  const std::size_t n = ac.vehicle.stages.size();
  for (std::size_t k = 0; k < n; ++k) {
    Phase burn;
    if (auto end = stage_burn(ac, a, k, burn)) return end;
    if (fairing_due(ac, a, k) <= a.s.t_s) drop_fairing(ac, a);
    if (auto end = fly_burn(ac, a, k, burn)) return end;
    if (k == 0)
      if (auto end = record_meco(ac, a, burn.name)) return end;
    if (k + 1 == n) {
      a.out.propellant_left_kg = std::max(0.0, a.s.mass_kg - burn.min_mass_kg);
      break;
    }
    if (auto end = fly_coast(ac, a, k)) return end;
    separate(ac, a, k);
  }
  return std::nullopt;
}

// The top stage's cutoff: where it is and its osculating orbit, judged by the mission's criterion.
Ending assess_cutoff(const AscentContext& ac, Ascent& a) {
  const auto geo = geographic(ac.ctx.earth, a.s.r_m, a.s.t_s);
  a.out.final_time_s = a.s.t_s;
  a.out.final_altitude_m = geo.altitude_m;
  a.out.final_orbit = osculating_elements(ac.ctx.earth, a.s.r_m, a.s.v_mps);
  auto check = check_orbit(ac.mission, a.out.final_altitude_m, a.out.final_orbit);
  a.out.orbit_reached = check.reached;
  return {check.reached ? FlightOutcome::orbit_reached : FlightOutcome::orbit_not_reached, std::move(check.reason)};
}

}  // namespace

AscentResult simulate_ascent_in(const Vehicle& vehicle, const Mission& mission, const FlightSettings& settings,
                                const Us76Atmosphere& atmosphere) {
  const EarthModel& earth = settings.earth;
  Ascent a;
  if (settings.record_history) a.record.history = &a.out.history;
  if (auto end = set_launch_azimuth(earth, mission, a.out)) return finish(a, std::move(*end));
  a.s = lift_off(earth, mission, vehicle, a.out.launch_azimuth_rad);
  const PropagationContext ctx{earth, atmosphere, settings, mission.latitude_rad, mission.longitude_rad};
  const GuidancePlane plane = guidance_plane(earth, mission, a.out.launch_azimuth_rad, a.s.r_m);
  const AscentContext ac{vehicle, mission, settings, ctx, plane};
  if (auto end = fly_stages(ac, a)) return finish(a, std::move(*end));
  return finish(a, assess_cutoff(ac, a));
}

OrbitAssessment assess_orbit(const Mission& mission, double final_altitude_m, const OrbitalElements& orbit) {
  const double target_m = mission.target_altitude_m;
  const auto altitude = [&](OrbitRequirement r, double altitude_m) {
    return OrbitRequirementCheck{r, altitude_m,
                                 std::abs(altitude_m - target_m) / target_m - mission.altitude_tolerance};
  };
  OrbitAssessment a;
  const auto add = [&](OrbitRequirementCheck c) { a.checks[a.count++] = c; };
  if (mission.criterion == OrbitCriterion::thesis) {
    // REQ-TR-001..002 as printed (Table 2.2): the altitude at cutoff and the eccentricity.
    add(altitude(OrbitRequirement::final_altitude, final_altitude_m));
    add({OrbitRequirement::eccentricity, orbit.eccentricity, orbit.eccentricity - mission.max_eccentricity});
  } else if (!(orbit.eccentricity < 1)) {
    add({OrbitRequirement::escape, orbit.eccentricity,
         2 + (std::isfinite(orbit.eccentricity) ? orbit.eccentricity : 1e6)});
  } else {
    // An orbit: both apsides at the target altitude within the tolerance (so the periapsis is
    // above the atmosphere whenever the target is).
    add(altitude(OrbitRequirement::periapsis, orbit.periapsis_altitude_m));
    add(altitude(OrbitRequirement::apoapsis, orbit.apoapsis_altitude_m));
  }
  if (mission.target_inclination_rad)  // REQ-TR-003
    add({OrbitRequirement::inclination, orbit.inclination_rad,
         std::abs(orbit.inclination_rad - *mission.target_inclination_rad) - mission.inclination_tolerance_rad});
  return a;
}

bool OrbitAssessment::reached() const {
  return std::all_of(checks.begin(), checks.begin() + count, [](const OrbitRequirementCheck& c) { return c.met(); });
}

double OrbitAssessment::miss() const {
  double sum = 0;
  for (std::size_t i = 0; i < count; ++i) sum += std::max(0.0, checks[i].excess);
  return sum;
}

OrbitCheck check_orbit(const Mission& mission, double final_altitude_m, const OrbitalElements& orbit) {
  const double target_m = mission.target_altitude_m;
  const double tolerance_m = mission.altitude_tolerance * target_m;
  const auto km = [](double m) { return m / 1e3; };
  const auto altitude_miss = [&](const char* what, double altitude_m) {
    return fmt::format("{} {:.1f} km, target {:.1f} +- {:.1f} km", what, km(altitude_m), km(target_m), km(tolerance_m));
  };
  const auto words = [&](const OrbitRequirementCheck& c) -> std::string {
    switch (c.requirement) {
      case OrbitRequirement::final_altitude: return altitude_miss("final altitude", c.value);
      case OrbitRequirement::eccentricity:
        return fmt::format("eccentricity {:.4f} above {:.4f}", c.value, mission.max_eccentricity);
      case OrbitRequirement::escape: return fmt::format("escape trajectory (eccentricity {:.3f})", c.value);
      case OrbitRequirement::periapsis: return altitude_miss("periapsis", c.value);
      case OrbitRequirement::apoapsis: return altitude_miss("apoapsis", c.value);
      case OrbitRequirement::inclination:
        return fmt::format("inclination {:.2f} deg, target {:.2f} +- {:.2f} deg", rad_to_deg(c.value),
                           rad_to_deg(*mission.target_inclination_rad), rad_to_deg(mission.inclination_tolerance_rad));
    }
    return "";
  };
  const auto assessment = assess_orbit(mission, final_altitude_m, orbit);
  std::string reason;
  for (std::size_t i = 0; i < assessment.count; ++i)
    if (!assessment.checks[i].met()) reason += (reason.empty() ? "" : "; ") + words(assessment.checks[i]);
  if (reason.empty()) return {true, "the target orbit is reached"};
  return {false, reason};
}

}  // namespace srlv
