#include "srlv/validation/flight_cases.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

#include "srlv/core/constants.hpp"
#include "srlv/core/csv.hpp"
#include "srlv/data/embedded.hpp"

namespace srlv::validation {

Mission ses10_mission() {
  Mission m;
  m.latitude_rad = deg_to_rad(28.61);
  m.longitude_rad = deg_to_rad(-80.60);
  m.launch_azimuth_rad = deg_to_rad(85.0);
  m.initial_flight_path_angle_rad = deg_to_rad(89.5);
  m.fairing_jettison_time_s = 169.0;
  m.throttle = {0.8, 3000, 15000};
  m.target_altitude_m = 218000;
  m.max_eccentricity = 0.1;
  m.pitch_deg = {{89.38, 88.52, 77.35, 48.70, 40.68}, {42.97, 0.0, 0.0}};
  return m;
}

ReturnPlan ses10_plan() {
  ReturnPlan p;
  p.mode = ReuseMode::drl;
  p.reentry_engines = 3;
  p.landing_engines = 1;
  p.reentry_start_altitude_m = 72000;
  p.reentry_end_altitude_m = 38500;
  p.solve_landing_burn_start = true;
  p.landing_burn_start_min_m = 500;
  p.landing_burn_start_max_m = 15000;
  // Falcon 9's grid fins are left out, as the thesis's aerodynamics (section 4.4) left them out:
  // the stage lands without them (examples/falcon9_ft_ses10.pbtxt shows how to add an estimate).
  p.grid_fin_axial_coefficient = 0.0;
  return p;
}

Ses10Flight fly_ses10(const PropellantCatalog& propellants, const VehicleModelConstants& constants) {
  const auto v = build_vehicle(falcon9_ft(5282, ReuseMode::drl, 0.12), propellants, constants);
  if (!v.feasible()) throw std::runtime_error("SES-10 Falcon 9: " + v.reason());
  return {v.value(), simulate_flight(v.value(), ses10_mission(), ses10_plan(), FlightSettings{})};
}

ValidationTable ses10_table(const Ses10Flight& flown) {
  const char* path = "validation/table_4_2_ses10.csv";
  const CsvTable t(data::embedded_file(path), path);
  const auto& a = flown.flight.ascent;
  const auto& d = *flown.flight.descent;
  const auto ours = [&](const std::string& q) {
    if (q == "meco_time") return a.meco_time_s;
    if (q == "meco_altitude") return a.meco_altitude_m / 1e3;
    if (q == "meco_downrange") return a.meco_downrange_m / 1e3;
    if (q == "meco_speed") return a.meco_speed_mps;
    if (q == "max_dynamic_pressure") return a.max_dynamic_pressure_Pa / 1e3;
    if (q == "reentry_start_altitude") return d.reentry_start_altitude_m / 1e3;
    if (q == "reentry_end_altitude") return d.reentry_end_altitude_m / 1e3;
    if (q == "landing_burn_start_altitude") return d.landing_burn_start_altitude_m / 1e3;
    if (q == "landing_altitude") return d.landing_altitude_m / 1e3;
    if (q == "landing_speed") return d.landing_speed_mps;
    if (q == "landing_downrange") return d.landing_downrange_m / 1e3;
    if (q == "final_altitude") return a.final_altitude_m / 1e3;
    if (q == "final_eccentricity") return a.final_orbit.eccentricity;
    if (q == "final_inclination") return a.final_orbit.inclination_rad * 180 / kPi;
    throw std::runtime_error("unknown SES-10 quantity " + q);
  };
  ValidationTable out{"Table 4.2: SES-10 downrange landing (Falcon 9 FT)", "", {}};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto& q = t.cell(r, "quantity");
    std::optional<double> mission;
    if (t.has_number(r, "mission")) mission = t.number(r, "mission");
    out.figures.push_back({q, t.cell(r, "unit"), {{"SES-10", mission, t.number(r, "thesis"), ours(q)}}, ""});
  }
  // The thesis's final inclination is not a target: an 85 deg launch azimuth from 28.61 deg flies
  // into the plane of its inertial azimuth, whatever the vehicle (spherical trigonometry).
  const EarthModel earth;
  const auto mission = ses10_mission();
  const double speed_mps = std::sqrt(earth.gravitational_parameter / (earth.radius_m + mission.target_altitude_m));
  const double inertial = inertial_azimuth_rad(earth, mission.latitude_rad, *mission.launch_azimuth_rad, speed_mps);
  const double plane_deg = std::acos(std::cos(mission.latitude_rad) * std::sin(inertial)) * 180 / kPi;
  const double thesis_inclination_deg = t.number(t.rows() - 1, "thesis");
  const double azimuth_for_thesis_deg =
      launch_azimuth_rad(earth, mission.latitude_rad, deg_to_rad(thesis_inclination_deg), speed_mps) * 180 / kPi;
  out.note =
      "ascent: " + a.reason + "\nreturn: " + d.reason +
      fmt::format(
          "\nfinal_inclination: an 85 deg azimuth from 28.61 deg is an inclination of {:.2f} deg (spherical "
          "trigonometry, "
          "Earth rotation included); the thesis's {:.2f} deg would need an azimuth of {:.1f} deg (or {:.1f}) and "
          "cannot be reached by holding 85 deg. The thesis's upper-stage pitch points (Table 4.1) were tuned to its "
          "model: here they end "
          "short of an orbit (examples/falcon9_ft_ses10.pbtxt carries re-tuned ones).",
          plane_deg, thesis_inclination_deg, azimuth_for_thesis_deg, 180 - azimuth_for_thesis_deg);
  return out;
}

}  // namespace srlv::validation
