#include "srlv/validation/vehicle_cases.hpp"

#include <fmt/format.h>

#include <cmath>

#include "srlv/core/constants.hpp"
#include "srlv/core/csv.hpp"
#include "srlv/data/embedded.hpp"
#include "srlv/structures/liquid_stage.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv::validation {
namespace {

CsvTable table(const char* path) { return CsvTable(data::embedded_file(path), path); }

StageDesign design_of(const CsvTable& t, std::size_t r, StageKind kind, std::string propellant) {
  StageDesign d;
  d.kind = kind;
  d.propellant = std::move(propellant);
  d.chamber_pressure_Pa = bar_to_Pa(t.number(r, "pc_bar"));
  d.exit_pressure_Pa = bar_to_Pa(t.number(r, "pe_bar"));
  d.diameter_m = t.number(r, "ds_m");
  d.exit_diameter_m = t.number(r, "de_m");
  d.burn_time_s = t.number(r, "tb_s");
  if (kind == StageKind::liquid) d.mixture_ratio = t.number(r, "of");
  return d;
}

Stage must_build(const StageDesign& d, StagePosition position, const PropellantCatalog& propellants,
                 const VehicleModelConstants& constants, Interstage interstage, const std::string& name) {
  auto s = build_stage(d, position, propellants, constants, interstage);
  if (!s.feasible()) throw std::runtime_error(fmt::format("validation case {}: {}", name, s.reason()));
  return s.value();
}

std::optional<double> optional_number(const CsvTable& t, std::size_t r, const char* column) {
  if (!t.has_number(r, column)) return std::nullopt;
  return t.number(r, column);
}

// Propulsion figures (thrust, Isp, propellant mass) of single-engine stages from a table.
ValidationTable propulsion_table(const char* path, std::string title, std::string stats, StageKind kind,
                                 const PropellantCatalog& propellants, const VehicleModelConstants& constants) {
  const auto t = table(path);
  ValidationTable out{std::move(title),
                      std::move(stats),
                      {{"corrected vacuum thrust", "kN", {}, "corrected_vacuum_thrust"},
                       {"corrected specific impulse", "s", {}, "corrected_specific_impulse"},
                       {"propellant mass", "kg", {}, "propellant_mass"}}};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto name = t.cell(r, "name");
    auto d = design_of(t, r, kind, kind == StageKind::solid ? "HTPB" : t.cell(r, "propellant"));
    if (kind == StageKind::solid) d.thrust_vector_control = t.cell(r, "tvc") == "1";
    const auto s = must_build(d, {.first = false, .top = true}, propellants, constants, Interstage::omitted, name);
    out.figures[0].rows.push_back(
        {name, t.number(r, "actual_thrust_kN"), t.number(r, "thesis_thrust_kN"), s.thrust_vac_N / 1e3});
    out.figures[1].rows.push_back({name, t.number(r, "actual_isp_s"), t.number(r, "thesis_isp_s"), s.engine.isp_vac_s});
    out.figures[2].rows.push_back(
        {name, t.number(r, "actual_propellant_kg"), t.number(r, "thesis_propellant_kg"), s.propellant_mass_kg});
  }
  return out;
}

}  // namespace

std::optional<ErrorStatistics> thesis_statistics(const std::string& table_name, const std::string& key) {
  const auto t = table("validation/table_statistics.csv");
  for (std::size_t r = 0; r < t.rows(); ++r)
    if (t.cell(r, "table") == table_name && t.cell(r, "quantity") == key)
      return ErrorStatistics{t.number(r, "mu_pct"), t.number(r, "e_pct"), t.number(r, "sigma_pct"), 0};
  return std::nullopt;
}

std::optional<ErrorStatistics> our_statistics(const Figure& figure) {
  std::vector<double> actual, ours;
  for (const auto& row : figure.rows)
    if (row.actual) {
      actual.push_back(*row.actual);
      ours.push_back(row.ours);
    }
  if (actual.size() < 2) return std::nullopt;
  return error_statistics(actual, ours);
}

ValidationTable solid_motor_propulsion(const PropellantCatalog& p, const VehicleModelConstants& c) {
  return propulsion_table("validation/table_3_3_solid_motors.csv", "Table 3.3: solid rocket motor propulsion", "3.5",
                          StageKind::solid, p, c);
}

ValidationTable liquid_engine_propulsion(const PropellantCatalog& p, const VehicleModelConstants& c) {
  return propulsion_table("validation/table_3_4_liquid_engines.csv", "Table 3.4: liquid rocket engine propulsion",
                          "3.6", StageKind::liquid, p, c);
}

ValidationTable liquid_engine_length_and_mass(const PropellantCatalog& propellants, const VehicleModelConstants& c) {
  const auto t = table("validation/table_3_4_liquid_engines.csv");
  ValidationTable out{"Table 3.8: liquid rocket engine length and mass",
                      "3.9",
                      {{"expansion ratio", "-", {}, ""},
                       {"engine length", "m", {}, "engine_length"},
                       {"engine mass", "kg", {}, "engine_mass"}}};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto name = t.cell(r, "name");
    const auto d = design_of(t, r, StageKind::liquid, t.cell(r, "propellant"));
    const auto s = must_build(d, {.first = false, .top = true}, propellants, c, Interstage::omitted, name);
    const auto relations = propellants.get(d.propellant).engine_relations;
    const double F = s.engine.thrust_vac_N;
    // The expansion ratio follows from the pressure ratio; the thesis lists only the actual one.
    out.figures[0].rows.push_back(
        {name, t.number(r, "actual_expansion_ratio"), t.number(r, "actual_expansion_ratio"), s.engine.expansion_ratio});
    out.figures[1].rows.push_back({name, optional_number(t, r, "actual_engine_length_m"),
                                   t.number(r, "thesis_engine_length_m"), engine_length_m(F, relations)});
    out.figures[2].rows.push_back({name, optional_number(t, r, "actual_engine_mass_kg"),
                                   t.number(r, "thesis_engine_mass_kg"), engine_mass_kg(F, relations)});
  }
  return out;
}

ValidationTable liquid_stages(const PropellantCatalog& propellants, const VehicleModelConstants& constants) {
  const auto t = table("validation/table_3_4_liquid_engines.csv");
  auto uncorrected = constants;
  uncorrected.liquid.inert_mass_correction = 1.0;
  ValidationTable out{"Table 3.10: liquid rocket stages (inert mass before the 1.31862 correction)",
                      "3.11",
                      {{"stage length", "m", {}, "stage_length"}, {"stage inert mass", "kg", {}, "stage_inert_mass"}}};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto name = t.cell(r, "vehicle_stage");
    auto d = design_of(t, r, StageKind::liquid, t.cell(r, "propellant"));
    d.engines = static_cast<int>(t.number(r, "engines"));
    const bool top = t.cell(r, "top_stage") == "1";
    const StagePosition position{.first = t.cell(r, "stage_position") == "1", .top = top};
    const auto s =
        must_build(d, position, propellants, uncorrected, top ? Interstage::omitted : Interstage::included, name);
    out.figures[0].rows.push_back(
        {name, optional_number(t, r, "actual_stage_length_m"), t.number(r, "thesis_stage_length_m"), s.body_length_m});
    out.figures[1].rows.push_back({name, optional_number(t, r, "actual_stage_inert_kg"),
                                   t.number(r, "thesis_stage_inert_kg"), s.inert_mass_kg()});
  }
  return out;
}

VehicleDesign falcon9_ft(double payload_kg, ReuseMode mode, double reserved_fraction) {
  const auto design_table = table("validation/falcon9_ft_design.csv");
  VehicleDesign falcon9;
  for (std::size_t r = 0; r < design_table.rows(); ++r) {
    auto d = design_of(design_table, r, StageKind::liquid, design_table.cell(r, "propellant"));
    d.engines = static_cast<int>(design_table.number(r, "engines"));
    d.coast_time_s = design_table.number(r, "tc_s");
    falcon9.stages.push_back(d);
  }
  falcon9.payload_mass_kg = payload_kg;
  falcon9.reuse.mode = mode;
  falcon9.reuse.reserved_propellant_fraction = reserved_fraction;
  return falcon9;
}

ReuseMode reuse_mode_named(const std::string& name) {
  if (name == "RTLS") return ReuseMode::rtls;
  if (name == "DRL") return ReuseMode::drl;
  return ReuseMode::expendable;
}

ValidationTable reusable_falcon9(const PropellantCatalog& propellants, const VehicleModelConstants& c) {
  const auto cases = table("validation/table_3_15_falcon9_ft.csv");
  ValidationTable out{"Table 3.15: expendable and reusable (RTLS) Falcon 9 FT",
                      "",
                      {{"first-stage inert mass", "kg", {}, ""},
                       {"delta-V, first-stage ascent", "m/s", {}, ""},
                       {"delta-V, second stage", "m/s", {}, ""},
                       {"delta-V, total ascent", "m/s", {}, ""}}};
  const std::vector<std::string> quantities{"first_stage_inert_kg", "delta_v1_mps", "delta_v2_mps",
                                            "delta_v_total_mps"};
  for (std::size_t r = 0; r < cases.rows(); ++r) {
    const auto name = cases.cell(r, "case");
    const auto design = falcon9_ft(cases.number(r, "payload_kg"), reuse_mode_named(cases.cell(r, "mode")),
                                   cases.number(r, "reserved_fraction"));
    const auto built = build_vehicle(design, propellants, c);
    if (!built.feasible()) throw std::runtime_error("validation case Falcon 9 FT " + name + ": " + built.reason());
    const auto& v = built.value();
    const auto& s1 = v.stages[0];
    const auto& s2 = v.stages[1];
    const double g0 = kStandardGravity_mps2;
    const double upper_kg = v.gtow_kg - s1.wet_mass_kg();
    const double dv1 = s1.engine.isp_vac_s * g0 *
                       std::log(v.gtow_kg / (v.gtow_kg - (s1.propellant_mass_kg - s1.reserved_propellant_kg)));
    const double dv2 = s2.engine.isp_vac_s * g0 * std::log(upper_kg / (upper_kg - s2.propellant_mass_kg));
    const double ours[] = {s1.inert_mass_kg(), dv1, dv2, dv1 + dv2};
    for (std::size_t q = 0; q < quantities.size(); ++q)
      if (cases.cell(r, "quantity") == quantities[q])
        out.figures[q].rows.push_back({name, cases.number(r, "actual"), cases.number(r, "thesis"), ours[q]});
  }
  return out;
}

std::vector<ValidationTable> all_vehicle_tables(const PropellantCatalog& p, const VehicleModelConstants& c) {
  return {solid_motor_propulsion(p, c), liquid_engine_propulsion(p, c), liquid_engine_length_and_mass(p, c),
          liquid_stages(p, c), reusable_falcon9(p, c)};
}

}  // namespace srlv::validation
