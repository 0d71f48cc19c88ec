// The flight's report (flight_report.hpp): JSON, tables and time histories of a flown design, shared
// by `srlv simulate` and the campaign's results writer.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "flight_report.hpp"
#include "load.hpp"
#include "srlv/core/constants.hpp"
#include "srlv/problem/evaluate.hpp"
#include "text_table.hpp"

namespace srlv::report {
namespace {

void write_histories(const std::vector<PhaseHistory>& phases, const std::filesystem::path& dir);

}  // namespace

nlohmann::json violations_json(const std::vector<Violation>& violations) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : violations)
    out.push_back({{"constraint", v.constraint},
                   {"phase", v.phase},
                   {"time_s", v.time_s},
                   {"altitude_m", v.altitude_m},
                   {"limit", v.limit}});
  return out;
}

nlohmann::json flight_json(const FlightResult& f) {
  const auto& a = f.ascent;
  nlohmann::json out = {{"ascent",
                         {{"outcome", outcome_name(a.outcome)},
                          {"reason", a.reason},
                          {"launch_azimuth_deg", a.launch_azimuth_rad * 180 / kPi},
                          {"meco_time_s", a.meco_time_s},
                          {"meco_altitude_m", a.meco_altitude_m},
                          {"meco_downrange_m", a.meco_downrange_m},
                          {"meco_speed_mps", a.meco_speed_mps},
                          {"max_dynamic_pressure_Pa", a.max_dynamic_pressure_Pa},
                          {"max_axial_acceleration_g", a.max_axial_acceleration_g},
                          {"final_time_s", a.final_time_s},
                          {"final_altitude_m", a.final_altitude_m},
                          {"final_semi_major_axis_m", a.final_orbit.semi_major_axis_m},
                          {"final_eccentricity", a.final_orbit.eccentricity},
                          {"final_inclination_deg", a.final_orbit.inclination_rad * 180 / kPi},
                          {"final_periapsis_altitude_m", a.final_orbit.periapsis_altitude_m},
                          {"final_apoapsis_altitude_m", a.final_orbit.apoapsis_altitude_m},
                          {"cutoff_time_s", a.final_time_s},
                          {"propellant_left_kg", a.propellant_left_kg},
                          {"orbit_reached", a.orbit_reached},
                          {"violations", violations_json(a.violations)},
                          {"rhs_evaluations", a.rhs_evaluations}}}};
  if (f.descent) {
    const auto& d = *f.descent;
    out["descent"] = {{"reason", d.reason},
                      {"end", return_end_name(d.end)},
                      {"boostback_time_s", d.boostback_time_s},
                      {"reentry_burn_flown", d.reentry_burn_flown},
                      {"reentry_start_speed_mps", d.reentry_start_speed_mps},
                      {"reentry_end_speed_mps", d.reentry_end_speed_mps},
                      {"landing_burn_flown", d.landing_burn_flown},
                      {"landing_burn_start_speed_mps", d.landing_burn_start_speed_mps},
                      {"landing_burn_trials", d.landing_burn_trials},
                      {"reentry_start_altitude_m", d.reentry_start_altitude_m},
                      {"reentry_end_altitude_m", d.reentry_end_altitude_m},
                      {"landing_burn_start_altitude_m", d.landing_burn_start_altitude_m},
                      {"landing_altitude_m", d.landing_altitude_m},
                      {"landing_speed_mps", d.landing_speed_mps},
                      {"landing_distance_m", std::isnan(d.landing_distance_m) ? nlohmann::json(nullptr)
                                                                              : nlohmann::json(d.landing_distance_m)},
                      {"landing_downrange_m", d.landing_downrange_m},
                      {"max_dynamic_pressure_Pa", d.max_dynamic_pressure_Pa},
                      {"max_axial_acceleration_g", d.max_axial_acceleration_g},
                      {"propellant_left_kg", d.propellant_left_kg},
                      {"landed", d.landed},
                      {"violations", violations_json(d.violations)},
                      {"rhs_evaluations", d.rhs_evaluations}};
  }
  return out;
}

std::string flight_text(const FlightResult& f) {
  const auto& a = f.ascent;
  TextTable t({"ascent", "value"});
  t.add_row({"outcome", outcome_name(a.outcome)});
  t.add_row({"launch azimuth [deg]", fixed(a.launch_azimuth_rad * 180 / kPi, 2)});
  t.add_row({"MECO time [s]", fixed(a.meco_time_s, 1)});
  t.add_row({"MECO altitude [km]", fixed(a.meco_altitude_m / 1e3, 2)});
  t.add_row({"MECO downrange [km]", fixed(a.meco_downrange_m / 1e3, 2)});
  t.add_row({"MECO speed [m/s]", fixed(a.meco_speed_mps, 1)});
  t.add_row({"max dynamic pressure [kPa]", fixed(a.max_dynamic_pressure_Pa / 1e3, 2)});
  t.add_row({"max axial acceleration [g]", fixed(a.max_axial_acceleration_g, 2)});
  t.add_row({"final altitude [km]", fixed(a.final_altitude_m / 1e3, 2)});
  t.add_row({"top-stage cutoff [s]", fixed(a.final_time_s, 1)});
  t.add_row({"top-stage propellant left [kg]", fixed(a.propellant_left_kg, 0)});
  t.add_row({"final periapsis / apoapsis [km]", fmt::format("{:.1f} / {:.1f}", a.final_orbit.periapsis_altitude_m / 1e3,
                                                            a.final_orbit.apoapsis_altitude_m / 1e3)});
  t.add_row({"final eccentricity [-]", fixed(a.final_orbit.eccentricity, 4)});
  t.add_row({"final inclination [deg]", fixed(a.final_orbit.inclination_rad * 180 / kPi, 2)});
  t.add_row({"orbit reached", a.orbit_reached ? "yes" : "no"});
  std::string out = t.render() + a.reason + "\n";
  for (const auto& v : a.violations)
    out += fmt::format("  violation: {} above {} in {} at {:.1f} s, {:.1f} km\n", v.constraint, v.limit, v.phase,
                       v.time_s, v.altitude_m / 1e3);
  if (f.descent) {
    const auto& d = *f.descent;
    TextTable r({"return", "value"});
    r.add_row({"boostback time [s]", fixed(d.boostback_time_s, 1)});
    r.add_row({"re-entry burn [km]",
               d.reentry_burn_flown
                   ? fmt::format("{:.1f} -> {:.1f}", d.reentry_start_altitude_m / 1e3, d.reentry_end_altitude_m / 1e3)
                   : "not flown"});
    if (d.reentry_burn_flown)
      r.add_row(
          {"re-entry burn [m/s]", fmt::format("{:.0f} -> {:.0f}", d.reentry_start_speed_mps, d.reentry_end_speed_mps)});
    r.add_row({"landing burn start [km, m/s]",
               d.landing_burn_flown ? fmt::format("{:.3f} at {:.0f}", d.landing_burn_start_altitude_m / 1e3,
                                                  d.landing_burn_start_speed_mps)
                                    : "not flown"});
    r.add_row({"how it ended", return_end_name(d.end)});
    r.add_row({"landing altitude [m]", fixed(d.landing_altitude_m, 2)});
    r.add_row({"landing speed [m/s]", fixed(d.landing_speed_mps, 2)});
    r.add_row({"landing downrange [km]", fixed(d.landing_downrange_m / 1e3, 2)});
    r.add_row({"distance to target [km]",
               std::isnan(d.landing_distance_m) ? "no target" : fixed(d.landing_distance_m / 1e3, 2)});
    r.add_row({"max dynamic pressure [kPa]", fixed(d.max_dynamic_pressure_Pa / 1e3, 2)});
    r.add_row({"max axial acceleration [g]", fixed(d.max_axial_acceleration_g, 2)});
    r.add_row({"propellant left [kg]", fixed(d.propellant_left_kg, 0)});
    r.add_row({"landed (REQ-TR-004..006)", d.landed ? "yes" : "no"});
    // Appended piece by piece: "\n" + std::string trips GCC 12's -Wrestrict false positive here.
    out += '\n';
    out += r.render();
    out += d.reason;
    out += '\n';
    for (const auto& v : d.violations)
      out += fmt::format("  violation: {} above {} in {} at {:.1f} s, {:.1f} km\n", v.constraint, v.limit, v.phase,
                         v.time_s, v.altitude_m / 1e3);
  }
  return out;
}

namespace {

void write_histories(const std::vector<PhaseHistory>& phases, const std::filesystem::path& dir) {
  for (const auto& phase : phases) {
    std::ofstream csv(dir / (phase.name + ".csv"));
    if (!csv) throw std::runtime_error("cannot write " + (dir / (phase.name + ".csv")).string());
    csv << "t_s,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,mass_kg,altitude_m,speed_mps,flight_path_angle_rad,heading_rad,"
           "angle_of_attack_rad,longitude_rad,latitude_rad,semi_major_axis_m,eccentricity,inclination_rad,downrange_km,"
           "dynamic_pressure_Pa,heat_flux_W_per_m2,thrust_acceleration_mps2,aerodynamic_acceleration_mps2,mach,axial_"
           "acceleration_g\n";
    for (const auto& s : phase.samples)
      csv << fmt::format(
          "{:.6f},{:.3f},{:.3f},{:.3f},{:.6f},{:.6f},{:.6f},{:.3f},{:.3f},{:.6f},{:.8f},{:.8f},{:.8f},{:.9f},{:.9f},{:."
          "3f},{:.8f},{:.9f},{:.6f},{:.4f},{:.4f},{:.6f},{:.6f},{:.5f},{:.5f}\n",
          s.t_s, s.r_m.x(), s.r_m.y(), s.r_m.z(), s.v_mps.x(), s.v_mps.y(), s.v_mps.z(), s.mass_kg, s.altitude_m,
          s.speed_mps, s.flight_path_angle_rad, s.heading_rad, s.angle_of_attack_rad, s.longitude_rad, s.latitude_rad,
          s.semi_major_axis_m, s.eccentricity, s.inclination_rad, s.downrange_m / 1e3, s.dynamic_pressure_Pa,
          s.heat_flux_W_per_m2, s.thrust_acceleration_mps2, s.aerodynamic_acceleration_mps2, s.mach,
          s.axial_acceleration_g);
  }
}

}  // namespace

std::optional<FlightResult> fly_config(const std::string& config_path, const std::string& out_dir,
                                       std::string* infeasible_reason) {
  return fly_design(*load_config(config_path), out_dir, infeasible_reason);
}

std::optional<FlightResult> fly_design(const config::Document& doc, const std::string& out_dir,
                                       std::string* infeasible_reason) {
  auto inputs = problem::read_problem_inputs(doc, config::FreeParameters::refused);
  inputs.design.flight.settings.record_history = !out_dir.empty();
  const auto flown = problem::evaluate(inputs, {.flights = problem::Flights::ascent_and_return});
  if (!flown.built()) {
    if (infeasible_reason) *infeasible_reason = flown.infeasible_reason;
    return std::nullopt;
  }
  FlightResult flight{*flown.ascent, flown.descent};
  if (!out_dir.empty()) {
    std::filesystem::create_directories(out_dir);
    write_histories(flight.ascent.history, out_dir);
    if (flight.descent) write_histories(flight.descent->history, out_dir);
  }
  return flight;
}

}  // namespace srlv::report
