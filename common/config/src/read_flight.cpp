#include "srlv/config/read_flight.hpp"

#include <fmt/format.h>

#include <cmath>
#include <functional>

#include "srlv/config/read_vehicle.hpp"
#include "srlv/core/constants.hpp"

namespace srlv::config {
namespace {

double fixed_param(const Document& doc, const Parameter& p, const FieldPath& path) {
  if (p.has_min() || p.has_max())
    doc.fail(path, "is free (min/max) where a fixed value is needed: give it as { value: ... } to fly");
  if (!p.has_value() || !std::isfinite(p.value())) doc.fail(path, "has no finite value");
  return p.value();
}

// A parameter's value, or, when checking a problem before its campaign or reading one to optimise, the
// middle of its range.
double param_value(const Document& doc, const Parameter& p, const FieldPath& path, bool free_allowed) {
  if (!free_allowed || !(p.has_min() || p.has_max())) return fixed_param(doc, p, path);
  if (!p.has_min() || !p.has_max() || !std::isfinite(p.min()) || !std::isfinite(p.max()) || !(p.min() <= p.max()))
    doc.fail(path, "needs finite min <= max to be free");
  return (p.min() + p.max()) / 2;
}

PathLimits read_limits(const Document& doc, const PathConstraints& c, PathLimits limits, std::string_view name) {
  const auto set = [&](std::string_view field, bool has, double value, double& target, double scale) {
    if (!has) return;
    if (!(value >= 0) || !std::isfinite(value))
      doc.fail({{"flight"}, {name}, {field}}, fmt::format("must not be negative, not {}", value));
    target = value * scale;
  };
  set("max_dynamic_pressure_Pa", c.has_max_dynamic_pressure_pa(), c.max_dynamic_pressure_pa(),
      limits.max_dynamic_pressure_Pa, 1.0);
  set("max_axial_acceleration_g", c.has_max_axial_acceleration_g(), c.max_axial_acceleration_g(),
      limits.max_axial_acceleration_g, 1.0);
  set("max_angle_of_attack_deg", c.has_max_angle_of_attack_deg(), c.max_angle_of_attack_deg(),
      limits.max_angle_of_attack_rad, kPi / 180);
  set("max_heat_flux_W_per_m2", c.has_max_heat_flux_w_per_m2(), c.max_heat_flux_w_per_m2(),
      limits.max_heat_flux_W_per_m2, 1.0);
  return limits;
}

}  // namespace

namespace {

using ParamReader = std::function<double(const Parameter&, const FieldPath&)>;

// The mission block: launch site, azimuth, throttle, target orbit, and the stages' pitch points.
::srlv::Mission read_mission(const Document& doc, const ParamReader& param) {
  const auto& cfg = doc.config();
  ::srlv::Mission m;
  const auto& mc = cfg.mission();
  const FieldPath mission_path = {{"mission"}};
  if (!mc.has_launch_site()) doc.fail(mission_path, "has no launch_site");
  const auto& site = mc.launch_site();
  if (!site.has_latitude_deg() || std::abs(site.latitude_deg()) > 90)
    doc.fail({{"mission"}, {"launch_site"}, {"latitude_deg"}}, "must be given, between -90 and 90");
  m.latitude_rad = deg_to_rad(site.latitude_deg());
  m.longitude_rad = deg_to_rad(site.longitude_deg());
  m.site_altitude_m = site.altitude_m();
  if (mc.has_launch_azimuth_deg()) m.launch_azimuth_rad = deg_to_rad(mc.launch_azimuth_deg());
  if (mc.has_initial_flight_path_angle_deg()) {
    if (!(mc.initial_flight_path_angle_deg() > 0 && mc.initial_flight_path_angle_deg() <= 90))
      doc.fail({{"mission"}, {"initial_flight_path_angle_deg"}}, "must be in (0, 90]");
    m.initial_flight_path_angle_rad = deg_to_rad(mc.initial_flight_path_angle_deg());
  }
  if (mc.has_initial_speed_mps()) m.initial_speed_mps = mc.initial_speed_mps();
  if (mc.has_fairing_jettison_time_s()) {
    if (!(mc.fairing_jettison_time_s() >= 0))
      doc.fail({{"mission"}, {"fairing_jettison_time_s"}}, "must not be negative");
    m.fairing_jettison_time_s = mc.fairing_jettison_time_s();
  }
  if (mc.has_ascent_throttle()) {
    const auto& t = mc.ascent_throttle();
    const FieldPath at = {{"mission"}, {"ascent_throttle"}};
    m.throttle = {t.has_fraction() ? t.fraction() : 1.0, t.from_altitude_m(), t.to_altitude_m()};
    if (!(m.throttle.fraction > 0 && m.throttle.fraction <= 1)) doc.fail(at, "fraction must be in (0, 1]");
    if (m.throttle.to_altitude_m < m.throttle.from_altitude_m) doc.fail(at, "to_altitude_m is below from_altitude_m");
  }
  if (!mc.has_target_orbit() || !mc.target_orbit().has_altitude_m())
    doc.fail(mission_path, "has no target_orbit.altitude_m");
  const auto& orbit = mc.target_orbit();
  if (!(orbit.altitude_m() > 0)) doc.fail({{"mission"}, {"target_orbit"}, {"altitude_m"}}, "must be positive");
  m.target_altitude_m = orbit.altitude_m();
  if (orbit.has_inclination_deg()) m.target_inclination_rad = deg_to_rad(orbit.inclination_deg());
  const FieldPath orbit_path = {{"mission"}, {"target_orbit"}};
  const auto orbit_field = [&](std::string_view field) {
    FieldPath path = orbit_path;
    path.push_back({field});
    return path;
  };
  if (orbit.has_inclination_deg() && !(orbit.inclination_deg() >= 0 && orbit.inclination_deg() <= 180))
    doc.fail(orbit_field("inclination_deg"), "must be between 0 and 180");
  if (orbit.has_max_eccentricity()) {
    if (!(orbit.max_eccentricity() >= 0 && orbit.max_eccentricity() < 1))
      doc.fail(orbit_field("max_eccentricity"), "must be in [0, 1)");
    m.max_eccentricity = orbit.max_eccentricity();
  }
  m.criterion = orbit.criterion() == TargetOrbit::THESIS ? OrbitCriterion::thesis : OrbitCriterion::orbit;
  if (orbit.has_altitude_tolerance()) {
    if (!(orbit.altitude_tolerance() > 0 && orbit.altitude_tolerance() < 1))
      doc.fail(orbit_field("altitude_tolerance"), "must be in (0, 1)");
    m.altitude_tolerance = orbit.altitude_tolerance();
  }
  if (orbit.has_inclination_tolerance_deg()) {
    if (!(orbit.inclination_tolerance_deg() > 0 && orbit.inclination_tolerance_deg() <= 180))
      doc.fail(orbit_field("inclination_tolerance_deg"), "must be in (0, 180]");
    m.inclination_tolerance_rad = deg_to_rad(orbit.inclination_tolerance_deg());
  }
  m.cutoff = orbit.cutoff() == TargetOrbit::BURNOUT ? UpperStageCutoff::burnout : UpperStageCutoff::target_energy;
  if (!m.launch_azimuth_rad && !m.target_inclination_rad)
    doc.fail(mission_path, "needs launch_azimuth_deg or target_orbit.inclination_deg");
  for (int k = 0; k < cfg.stage_size(); ++k) {
    std::vector<double> points;
    for (int i = 0; i < cfg.stage(k).pitch_deg_size(); ++i)
      points.push_back(param(cfg.stage(k).pitch_deg(i), {{"stage", k}, {"pitch_deg", i}}));
    if (points.empty()) doc.fail({{"stage", k}}, "has no pitch_deg points");
    m.pitch_deg.push_back(points);
  }
  return m;
}

// The flight block: integration settings, nozzle flow, the ascent's and the descent's path limits.
void read_flight_block(const Document& doc, const VehicleDesign& design, FlightInputs& in) {
  const auto& fl = doc.config().flight();
  auto& s = in.settings;
  auto& m = in.mission;
  auto& p = in.plan;
  if (fl.has_relative_tolerance()) {
    if (!(fl.relative_tolerance() > 0 && fl.relative_tolerance() < 1e-2))
      doc.fail({{"flight"}, {"relative_tolerance"}}, "must be in (0, 0.01)");
    s.relative_tolerance = fl.relative_tolerance();
  }
  s.earth.use_j2 = fl.use_j2();
  s.nozzle_flow.thrust =
      fl.overexpanded_thrust() == Flight::THESIS ? OverexpandedThrust::thesis : OverexpandedThrust::separated_flow;
  if (fl.has_separation_pressure_ratio()) {
    if (!(fl.separation_pressure_ratio() > 0 && fl.separation_pressure_ratio() < 1))
      doc.fail({{"flight"}, {"separation_pressure_ratio"}}, "must be in (0, 1)");
    s.nozzle_flow.separation_pressure_ratio = fl.separation_pressure_ratio();
  }
  m.ascent = read_limits(doc, fl.ascent(), m.ascent, "ascent");
  m.meco_altitude_above_downrange = fl.ascent().has_meco_altitude_above_downrange()
                                        ? fl.ascent().meco_altitude_above_downrange()
                                        : design.reuse.mode == ::srlv::ReuseMode::rtls;

  p.mode = design.reuse.mode;
  p.descent = read_limits(doc, fl.descent(), p.descent, "descent");
  p.grid_fin_axial_coefficient = fl.grid_fin_axial_coefficient();
  if (fl.has_retro_propulsion_drag_floor()) {
    if (!(fl.retro_propulsion_drag_floor() >= 0 && fl.retro_propulsion_drag_floor() <= 1))
      doc.fail({{"flight"}, {"retro_propulsion_drag_floor"}}, "must be in [0, 1]");
    p.retro_propulsion_drag_floor = fl.retro_propulsion_drag_floor();
  }
}

// The reuse block's return plan: engines, throttle, the burns' parameters.
void read_return_plan(const Document& doc, const VehicleDesign& design, const ParamReader& param, ReturnPlan& p) {
  const auto& cfg = doc.config();
  const auto& r = cfg.reuse();
  const int first_engines = design.stages.front().engines;
  const auto engines = [&](std::string_view field, bool has, int value, int& target) {
    if (!has) {
      target = std::min(target, first_engines);
      return;
    }
    if (value < 1 || value > first_engines)
      doc.fail({{"reuse"}, {field}}, fmt::format("must be between 1 and the first stage's {} engines", first_engines));
    target = value;
  };
  engines("boostback_engines", r.has_boostback_engines(), r.boostback_engines(), p.boostback_engines);
  engines("reentry_engines", r.has_reentry_engines(), r.reentry_engines(), p.reentry_engines);
  engines("landing_engines", r.has_landing_engines(), r.landing_engines(), p.landing_engines);
  if (r.has_max_throttle()) {
    if (!(r.max_throttle() > 0 && r.max_throttle() <= 1)) doc.fail({{"reuse"}, {"max_throttle"}}, "must be in (0, 1]");
    p.landing_throttle = r.max_throttle();
  }
  const FieldPath at = {{"reuse"}};
  const auto need = [&](bool has, const Parameter& given, std::string_view field) {
    if (!has) doc.fail(at, fmt::format("has no {} (needed to fly the return)", field));
    return param(given, {{"reuse"}, {field}});
  };
  if (p.mode == ::srlv::ReuseMode::rtls) {
    p.boostback_time_s = need(r.has_boostback_time_s(), r.boostback_time_s(), "boostback_time_s");
  }
  if (r.has_boostback_pitch_deg())
    p.boostback_pitch_rad = deg_to_rad(param(r.boostback_pitch_deg(), {{"reuse"}, {"boostback_pitch_deg"}}));
  if (r.has_yaw_deg()) p.yaw_rad = deg_to_rad(param(r.yaw_deg(), {{"reuse"}, {"yaw_deg"}}));
  p.reentry_start_altitude_m =
      need(r.has_reentry_start_altitude_m(), r.reentry_start_altitude_m(), "reentry_start_altitude_m");
  p.reentry_end_altitude_m = need(r.has_reentry_end_altitude_m(), r.reentry_end_altitude_m(), "reentry_end_altitude_m");
  if (r.has_reentry_target_speed_mps()) {
    if (!(r.reentry_target_speed_mps() > 0 && std::isfinite(r.reentry_target_speed_mps())))
      doc.fail({{"reuse"}, {"reentry_target_speed_mps"}}, "must be a positive speed");
    p.reentry_target_speed_mps = r.reentry_target_speed_mps();
  }
  if (!r.has_landing_burn_start_altitude_m())
    doc.fail(at, "has no landing_burn_start_altitude_m (fixed, or free to be solved)");
  const auto& landing = r.landing_burn_start_altitude_m();
  if (landing.has_min() || landing.has_max()) {
    if (!landing.has_min() || !landing.has_max() || !(landing.min() > 0) || landing.max() <= landing.min())
      doc.fail({{"reuse"}, {"landing_burn_start_altitude_m"}}, "needs 0 < min < max to be solved for");
    p.solve_landing_burn_start = true;
    p.landing_burn_start_min_m = landing.min();
    p.landing_burn_start_max_m = landing.max();
  } else {
    p.landing_burn_start_altitude_m = param(landing, {{"reuse"}, {"landing_burn_start_altitude_m"}});
  }
  if (r.has_velocity_reduction_time_s()) {
    p.velocity_reduction_time_s = param(r.velocity_reduction_time_s(), {{"reuse"}, {"velocity_reduction_time_s"}});
  }
  if (r.has_landing_downrange_m())
    p.landing_downrange_m = param(r.landing_downrange_m(), {{"reuse"}, {"landing_downrange_m"}});
  if (auto fault = return_plan_fault(p)) doc.fail({{"reuse"}, {fault->field}}, fault->message);
}

}  // namespace

FlightInputs read_flight_inputs(const Document& doc, const VehicleDesign& design, ReturnInputs return_inputs,
                                FreeParameters free) {
  const bool free_allowed = free == FreeParameters::mid_range;
  const ParamReader param = [&](const Parameter& p, const FieldPath& path) {
    return param_value(doc, p, path, free_allowed);
  };
  FlightInputs in;
  in.mission = read_mission(doc, param);
  read_flight_block(doc, design, in);
  if (in.plan.mode == ::srlv::ReuseMode::expendable || return_inputs == ReturnInputs::skip) return in;
  read_return_plan(doc, design, param, in.plan);
  return in;
}

void check_flight_inputs(const Document& doc) {
  const auto& c = doc.config();
  VehicleDesign probe;
  probe.reuse = read_reuse(doc);
  probe.stages.resize(1);
  probe.stages.front().engines = c.stage_size() > 0 && c.stage(0).has_engines() ? c.stage(0).engines() : 1;
  read_flight_inputs(doc, probe, ReturnInputs::read, FreeParameters::mid_range);
}

}  // namespace srlv::config
