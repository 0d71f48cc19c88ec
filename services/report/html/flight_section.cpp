// The flight's section of a campaign or simulate report: verdicts, the ascent and return tables of
// flight.json, and the plots of the time histories (altitude against downrange with the landing
// site, ground track, altitude, speed, dynamic pressure, Mach, axial acceleration and mass against
// time, the path-constraint limits of the design's config drawn on theirs).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "load.hpp"
#include "report_builder.hpp"
#include "srlv/core/constants.hpp"
#include "srlv/problem/evaluate.hpp"

namespace srlv::report {
namespace {

// Points kept of each phase's curve: enough for a smooth line at the page's width.
constexpr std::size_t kPointsPerPhase = 400;

struct Phase {
  std::string label;  // "ascent: stage1 burn", "return: descent landing burn"
  bool ascent = true;
  CsvTable data;
};

std::vector<Phase> read_phases(const fs::path& dir) {
  std::vector<Phase> phases;
  if (!fs::is_directory(dir)) return phases;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const auto name = entry.path().filename().string();
    if (entry.path().extension() != ".csv") continue;
    const bool ascent = name.starts_with("stage");
    if (!ascent && !name.starts_with("descent_")) continue;
    auto data = read_csv(entry.path());
    if (!data || data->rows() == 0 || !data->column("t_s")) continue;
    std::string stem = entry.path().stem().string();
    std::replace(stem.begin(), stem.end(), '_', ' ');
    phases.push_back({(ascent ? "ascent: " : "return: ") + stem, ascent, std::move(*data)});
  }
  // In the order flown.
  std::sort(phases.begin(), phases.end(), [](const Phase& a, const Phase& b) {
    if (a.ascent != b.ascent) return a.ascent;
    return a.data.column("t_s")->front() < b.data.column("t_s")->front();
  });
  return phases;
}

// One series per phase of column `y` (scaled) against column `x` (scaled).
std::vector<Series> phase_series(const std::vector<Phase>& phases, const std::string& x, double x_scale,
                                 const std::string& y, double y_scale) {
  std::vector<Series> out;
  for (const auto& p : phases) {
    const auto* xs = p.data.column(x);
    const auto* ys = p.data.column(y);
    if (!xs || !ys) continue;
    Series s{p.label, {}, {}, Series::Style::lines, !p.ascent};
    for (std::size_t i = 0; i < xs->size(); ++i) {
      s.x.push_back((*xs)[i] * x_scale);
      s.y.push_back((*ys)[i] * y_scale);
    }
    out.push_back(thinned(std::move(s), kPointsPerPhase));
  }
  return out;
}

// What the design's config says about the flight: its path limits and where the stage lands.
struct FlightFacts {
  PathLimits ascent = ascent_limits(), descent = descent_limits();
  bool from_config = false;
  ReuseMode mode = ReuseMode::expendable;
  std::optional<double> landing_downrange_m;
  double site_latitude_deg = NAN, site_longitude_deg = NAN;
  std::string note;
};

FlightFacts flight_facts(const fs::path& config_path) {
  FlightFacts f;
  if (config_path.empty() || !fs::exists(config_path)) {
    f.note = "the design's config is not in the folder: the limits drawn are the defaults of the thesis's section 4.3";
    return f;
  }
  try {
    const auto doc = load_config(config_path.string());
    const auto inputs = problem::read_problem_inputs(*doc, config::FreeParameters::mid_range).design.flight;
    f.ascent = inputs.mission.ascent;
    f.descent = inputs.plan.descent;
    f.mode = inputs.plan.mode;
    f.landing_downrange_m = inputs.plan.landing_downrange_m;
    f.site_latitude_deg = inputs.mission.latitude_rad * 180 / kPi;
    f.site_longitude_deg = inputs.mission.longitude_rad * 180 / kPi;
    f.from_config = true;
  } catch (const std::exception& e) {
    f.note = fmt::format("{} could not be read ({}): the limits drawn are the defaults of the thesis's section 4.3",
                         config_path.filename().string(), e.what());
  }
  return f;
}

void add_limit(Plot& p, double limit, double scale, const std::string& what, const std::string& unit) {
  if (limit > 0) p.lines.push_back({fmt::format("{} limit {:g} {}", what, limit * scale, unit), limit * scale, false});
}

Plot time_plot(const std::vector<Phase>& phases, std::string name, std::string quantity, std::string y_column,
               std::string column, double scale, std::string unit) {
  Plot p;
  p.name = std::move(name);
  p.title = quantity + " against time";
  p.x_label = "time since lift-off [s]";
  p.y_label = quantity + " [" + unit + "]";
  p.x_column = "t_s";
  p.y_column = std::move(y_column);
  p.series = phase_series(phases, "t_s", 1, column, scale);
  return p;
}

void violation_rows(const nlohmann::json& flight, const std::string& source, const std::string& phase, Page& page) {
  const nlohmann::json::json_pointer p("/" + phase + "/violations");
  if (!flight.contains(p) || flight.at(p).empty()) return;
  Table t({"constraint", "phase", "time [s]", "altitude [km]", "limit"}, source);
  for (std::size_t i = 0; i < flight.at(p).size(); ++i) {
    const auto& v = flight.at(p)[i];
    const std::string base = fmt::format("/{}/violations/{}", phase, i);
    t.add_row({Table::text(v.value("constraint", "")), Table::text(v.value("phase", "")),
               Table::figure(flight, base + "/time_s", 1),
               Table::text(number_text(v.value("altitude_m", NAN) / 1e3, 2)),
               Table::figure(flight, base + "/limit", 2)});
  }
  page.paragraph(phase == "ascent" ? "Path constraints crossed during the ascent (the first crossing of each):"
                                   : "Path constraints crossed during the return (the first crossing of each):");
  page.table(t);
}

// The verdicts of flight.json: whether the ascent reaches the target orbit and whether the first
// stage lands.
void flight_verdicts(Page& page, const nlohmann::json& f) {
  const auto& a = f.at("ascent");
  if (a.value("orbit_reached", false))
    page.verdict(true,
                 fmt::format("The ascent reaches the target orbit: {:.1f} x {:.1f} km, inclination {:.2f} deg.",
                             a.value("final_periapsis_altitude_m", NAN) / 1e3,
                             a.value("final_apoapsis_altitude_m", NAN) / 1e3, a.value("final_inclination_deg", NAN)));
  else
    page.verdict(false,
                 "The ascent does NOT reach the target orbit: " + a.value("reason", std::string("no reason given")));
  if (!f.contains("descent")) return;
  const auto& d = f.at("descent");
  const auto distance = d.contains("landing_distance_m") && d.at("landing_distance_m").is_number()
                            ? fmt::format("{:.0f} m from the landing site", d.at("landing_distance_m").get<double>())
                            : std::string("no landing target");
  const double speed_mps = d.value("landing_speed_mps", NAN);
  if (d.value("landed", false))
    page.verdict(true, fmt::format("The first stage lands (REQ-TR-004..006): {}, at {:.2f} m/s.", distance, speed_mps));
  else
    page.verdict(false, fmt::format("The first stage does NOT land within REQ-TR-004..006 ({}, {:.1f} m/s at the end, "
                                    "ended by: {}): {}",
                                    distance, speed_mps, d.value("end", std::string("?")),
                                    d.value("reason", std::string("no reason given"))));
}

// The ascent's table of flight.json and its path-constraint crossings.
void ascent_tables(Page& page, const nlohmann::json& f, const std::string& source) {
  page.subheading("Ascent");
  page.table(field_table(f, source, "/ascent",
                         {{"outcome", "outcome"},
                          {"launch azimuth [deg]", "launch_azimuth_deg", 2},
                          {"MECO time [s]", "meco_time_s", 1},
                          {"MECO altitude [m]", "meco_altitude_m", 0},
                          {"MECO downrange [m]", "meco_downrange_m", 0},
                          {"MECO speed [m/s]", "meco_speed_mps", 1},
                          {"max dynamic pressure [Pa]", "max_dynamic_pressure_Pa", 0},
                          {"max axial acceleration [g]", "max_axial_acceleration_g", 2},
                          {"top-stage cutoff [s]", "cutoff_time_s", 1},
                          {"final periapsis altitude [m]", "final_periapsis_altitude_m", 0},
                          {"final apoapsis altitude [m]", "final_apoapsis_altitude_m", 0},
                          {"final eccentricity [-]", "final_eccentricity", 5},
                          {"final inclination [deg]", "final_inclination_deg", 3},
                          {"top-stage propellant left [kg]", "propellant_left_kg", 1},
                          {"orbit reached", "orbit_reached"}}));
  violation_rows(f, source, "ascent", page);
}

// The return's table of flight.json and its path-constraint crossings.
void return_tables(Page& page, const nlohmann::json& f, const std::string& source) {
  page.subheading("Return of the first stage");
  page.table(field_table(f, source, "/descent",
                         {{"how it ended", "end"},
                          {"boostback time [s]", "boostback_time_s", 1},
                          {"re-entry burn start altitude [m]", "reentry_start_altitude_m", 0},
                          {"re-entry burn end altitude [m]", "reentry_end_altitude_m", 0},
                          {"re-entry burn start speed [m/s]", "reentry_start_speed_mps", 1},
                          {"re-entry burn end speed [m/s]", "reentry_end_speed_mps", 1},
                          {"landing burn start altitude [m]", "landing_burn_start_altitude_m", 0},
                          {"landing burn start speed [m/s]", "landing_burn_start_speed_mps", 1},
                          {"landing altitude [m]", "landing_altitude_m", 2},
                          {"landing speed [m/s]", "landing_speed_mps", 2},
                          {"landing downrange [m]", "landing_downrange_m", 0},
                          {"distance to the landing site [m]", "landing_distance_m", 0},
                          {"max dynamic pressure [Pa]", "max_dynamic_pressure_Pa", 0},
                          {"max axial acceleration [g]", "max_axial_acceleration_g", 2},
                          {"propellant left [kg]", "propellant_left_kg", 1},
                          {"landed (REQ-TR-004..006)", "landed"}}));
  violation_rows(f, source, "descent", page);
}

// Where the first stage lands, a point on the trajectories: the launch pad (RTLS) or the DRL
// target; nothing without a return or without a DRL target.
std::optional<Series> landing_site(const FlightFacts& facts, bool returns) {
  if (!returns || (facts.mode == ReuseMode::drl && !facts.landing_downrange_m)) return std::nullopt;
  const double site_km = facts.mode == ReuseMode::drl ? *facts.landing_downrange_m / 1e3 : 0.0;
  const char* label = facts.mode == ReuseMode::drl ? "landing site (DRL target)" : "landing site (the launch pad)";
  return Series{label, {site_km}, {0.0}, Series::Style::points, false};
}

// Altitude against downrange, every phase flown, and, with a return, the first stage's flight alone
// (its ascent phases and its return) at a scale where the landing site shows.
void trajectory_plots(ReportBuilder& report, const std::vector<Phase>& phases, const FlightFacts& facts, bool returns) {
  Plot trajectory;
  trajectory.name = "flight_trajectory";
  trajectory.title = "Altitude against downrange: ascent and return";
  trajectory.x_label = "downrange from the launch site [km]";
  trajectory.y_label = "altitude [km]";
  trajectory.x_column = "downrange_km";
  trajectory.y_column = "altitude_km";
  trajectory.series = phase_series(phases, "downrange_km", 1, "altitude_m", 1e-3);
  const auto site = landing_site(facts, returns);
  if (site) trajectory.series.push_back(*site);
  report.plot(trajectory);
  if (!returns) return;
  std::vector<Phase> first_stage;
  for (const auto& ph : phases)
    if (!ph.ascent || ph.label.starts_with("ascent: stage1")) first_stage.push_back(ph);
  Plot close = trajectory;
  close.name = "flight_return_trajectory";
  close.title = "Altitude against downrange: the first stage, up and back";
  close.series = phase_series(first_stage, "downrange_km", 1, "altitude_m", 1e-3);
  if (site) close.series.push_back(*site);
  report.plot(close);
}

// Latitude against longitude, with the launch site when the config gives it.
void ground_track_plot(ReportBuilder& report, const std::vector<Phase>& phases, const FlightFacts& facts) {
  Plot track;
  track.name = "flight_ground_track";
  track.title = "Ground track";
  track.x_label = "longitude [deg]";
  track.y_label = "latitude [deg]";
  track.x_column = "longitude_deg";
  track.y_column = "latitude_deg";
  track.series = phase_series(phases, "longitude_rad", 180 / kPi, "latitude_rad", 180 / kPi);
  if (std::isfinite(facts.site_latitude_deg))
    track.series.push_back(
        {"launch site", {facts.site_longitude_deg}, {facts.site_latitude_deg}, Series::Style::points, false});
  report.plot(track);
}

// The time histories, with the path-constraint limits of the ascent (and of the return, if flown)
// on the dynamic pressure and the axial acceleration.
void time_plots(ReportBuilder& report, const std::vector<Phase>& phases, const FlightFacts& facts, bool returns) {
  report.plot(time_plot(phases, "flight_altitude", "Altitude", "altitude_km", "altitude_m", 1e-3, "km"));
  report.plot(time_plot(phases, "flight_speed", "Speed relative to the ground", "speed_mps", "speed_mps", 1, "m/s"));
  auto q = time_plot(phases, "flight_dynamic_pressure", "Dynamic pressure", "dynamic_pressure_kPa",
                     "dynamic_pressure_Pa", 1e-3, "kPa");
  q.y_from_zero = true;
  add_limit(q, facts.ascent.max_dynamic_pressure_Pa, 1e-3, "ascent", "kPa");
  if (returns) add_limit(q, facts.descent.max_dynamic_pressure_Pa, 1e-3, "return", "kPa");
  report.plot(q);
  auto mach = time_plot(phases, "flight_mach", "Mach number", "mach", "mach", 1, "-");
  mach.y_from_zero = true;
  report.plot(mach);
  auto g = time_plot(phases, "flight_axial_acceleration", "Axial acceleration", "axial_acceleration_g",
                     "axial_acceleration_g", 1, "g");
  g.y_from_zero = true;
  add_limit(g, facts.ascent.max_axial_acceleration_g, 1, "ascent", "g");
  if (returns) add_limit(g, facts.descent.max_axial_acceleration_g, 1, "return", "g");
  report.plot(g);
  auto mass = time_plot(phases, "flight_mass", "Mass", "mass_t", "mass_kg", 1e-3, "t");
  mass.y_from_zero = true;
  report.plot(mass);
}

}  // namespace

void flight_section(ReportBuilder& report, const FlightSectionInputs& in) {
  auto& page = report.page();
  page.heading("Flight");
  const auto facts = flight_facts(in.config_path);
  if (in.flight) {
    flight_verdicts(page, *in.flight);
    ascent_tables(page, *in.flight, in.flight_source);
    if (in.flight->contains("descent")) return_tables(page, *in.flight, in.flight_source);
  } else {
    page.verdict(false,
                 "No flight.json in the folder: the design was not flown "
                 "(a vehicle the models cannot build has no flight).");
  }

  const auto phases = read_phases(in.histories_dir);
  if (phases.empty()) {
    page.paragraph("No time histories in " + in.histories_dir.filename().string() + "/: nothing to plot.");
    return;
  }
  if (!facts.note.empty()) page.paragraph(facts.note + ".");
  const bool returns = std::any_of(phases.begin(), phases.end(), [](const Phase& p) { return !p.ascent; });
  trajectory_plots(report, phases, facts, returns);
  ground_track_plot(report, phases, facts);
  time_plots(report, phases, facts, returns);
}

void simulate_page(ReportBuilder& report) {
  const auto& dir = report.dir();
  report.page().paragraph(
      "The results folder of srlv simulate --out: the time histories of one flight of a fixed design.");
  flight_section(report, {dir, read_json(dir / "flight.json"), "flight.json", dir / "config.pbtxt"});
}

}  // namespace srlv::report
