#include "vehicle_report.hpp"

#include <fmt/format.h>

#include "srlv/core/constants.hpp"
#include "srlv/propulsion/nozzle_separation.hpp"
#include "text_table.hpp"

namespace srlv::report {
namespace {

const char* kind_name(StageKind k) { return k == StageKind::solid ? "SOLID" : "LIQUID"; }

// A nozzle whose flow separates at sea level (Summerfield's criterion, thrust_at_ambient with its
// default ratio: the exit pressure below 0.4 of the ambient), or whose thrust there is not positive,
// has no sea-level thrust or Isp to report (a vacuum engine's Eq. 3.10 gave -8 kN): its engine would
// not be run there. A nozzle that does not separate has Eq. 3.10's thrust and Isp.
bool operable_at_sea_level(const Stage& s) {
  const auto sea_level = thrust_at_ambient(s.engine, kSeaLevelPressure_Pa);
  return !sea_level.separated && sea_level.thrust_N > 0;
}
nlohmann::json at_sea_level(const Stage& s, double value) {
  return operable_at_sea_level(s) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace

nlohmann::json vehicle_json(const PricedDesign& priced) {
  const Vehicle& v = priced.vehicle;
  nlohmann::json stages = nlohmann::json::array();
  for (std::size_t k = 0; k < v.stages.size(); ++k) {
    const auto& s = v.stages[k];
    nlohmann::json masses = nlohmann::json::object();
    for (std::size_t i = 0; i < kElementCount; ++i) {
      const auto e = static_cast<Element>(i);
      if (s.masses[e] > 0) masses[std::string(element_name(e))] = s.masses[e];
    }
    stages.push_back({{"kind", kind_name(s.design.kind)},
                      {"propellant", s.design.propellant},
                      {"engines", s.design.engines},
                      {"thrust_vac_N", s.thrust_vac_N},
                      {"thrust_sl_N", at_sea_level(s, s.thrust_N(kSeaLevelPressure_Pa))},  // null: not operable there
                      {"isp_vac_s", s.engine.isp_vac_s},
                      {"isp_sl_s", at_sea_level(s, s.engine.isp_s(kSeaLevelPressure_Pa))},
                      {"operable_at_sea_level", operable_at_sea_level(s)},
                      {"mass_flow_kgps", s.mass_flow_kgps},
                      {"expansion_ratio", s.engine.expansion_ratio},
                      {"throat_diameter_m", s.engine.throat_diameter_m},
                      {"propellant_mass_kg", s.propellant_mass_kg},
                      {"reserved_propellant_kg", s.reserved_propellant_kg},
                      {"engine_mass_kg", s.masses[Element::engines]},
                      {"inert_mass_kg", s.inert_mass_kg()},
                      {"length_m", s.length_m()},
                      {"interstage_length_m", s.interstage_length_m},
                      {"diameter_m", s.design.diameter_m},
                      {"masses_kg", masses},
                      {"tfu_cost", priced.money.from_keur2015(priced.cost.stages[k].tfu.value)}});
  }
  return {{"stages", stages},
          {"cost_unit", priced.money.unit()},
          {"vehicle",
           {{"gtow_kg", v.gtow_kg},
            {"inert_mass_kg", v.inert_mass_kg()},
            {"fairing_mass_kg", v.fairing_mass_kg},
            {"fairing_length_m", v.fairing_length_m},
            {"payload_mass_kg", v.payload_mass_kg},
            {"payload_adapter_mass_kg", v.payload_adapter_mass_kg},
            {"length_m", v.length_m}}}};
}

std::string vehicle_text(const PricedDesign& priced) {
  const Vehicle& v = priced.vehicle;
  std::vector<std::string> header{"stage"};
  for (std::size_t k = 0; k < v.stages.size(); ++k) header.push_back(fmt::format("{}", k + 1));
  TextTable t(header);
  const auto row = [&](const std::string& label, auto value_of, int decimals) {
    std::vector<std::string> cells{label};
    for (const auto& s : v.stages) cells.push_back(fixed(value_of(s), decimals));
    t.add_row(cells);
  };
  std::vector<std::string> kinds{"kind"};
  for (const auto& s : v.stages)
    kinds.push_back(fmt::format("{} {} x{}", kind_name(s.design.kind), s.design.propellant, s.design.engines));
  t.add_row(kinds);
  row(
      "vacuum thrust [kN]", [](const Stage& s) { return s.thrust_vac_N / 1e3; }, 1);
  const auto sea_level_row = [&](const std::string& label, auto value_of) {
    std::vector<std::string> cells{label};
    for (const auto& s : v.stages)
      cells.push_back(operable_at_sea_level(s) ? fixed(value_of(s), 1) : "not operable at sea level");
    t.add_row(cells);
  };
  sea_level_row("sea-level thrust [kN]", [](const Stage& s) { return s.thrust_N(kSeaLevelPressure_Pa) / 1e3; });
  row(
      "vacuum Isp [s]", [](const Stage& s) { return s.engine.isp_vac_s; }, 1);
  sea_level_row("sea-level Isp [s]", [](const Stage& s) { return s.engine.isp_s(kSeaLevelPressure_Pa); });
  row(
      "mass flow [kg/s]", [](const Stage& s) { return s.mass_flow_kgps; }, 1);
  row(
      "expansion ratio [-]", [](const Stage& s) { return s.engine.expansion_ratio; }, 1);
  row(
      "propellant [kg]", [](const Stage& s) { return s.propellant_mass_kg; }, 0);
  row(
      "  reserved for return [kg]", [](const Stage& s) { return s.reserved_propellant_kg; }, 0);
  row(
      "inert mass [kg]", [](const Stage& s) { return s.inert_mass_kg(); }, 0);
  for (std::size_t i = 0; i < kElementCount; ++i) {
    const auto e = static_cast<Element>(i);
    bool any = false;
    for (const auto& s : v.stages) any = any || s.masses[e] > 0;
    if (any)
      row(
          fmt::format("  {} [kg]", element_name(e)), [e](const Stage& s) { return s.masses[e]; }, 0);
  }
  row(
      "length [m]", [](const Stage& s) { return s.length_m(); }, 2);
  row(
      "  interstage / equipment bay [m]", [](const Stage& s) { return s.interstage_length_m; }, 2);
  row(
      "diameter [m]", [](const Stage& s) { return s.design.diameter_m; }, 2);
  std::vector<std::string> tfu{fmt::format("flight unit cost [{}]", priced.money.unit())};
  for (const auto& sc : priced.cost.stages) tfu.push_back(fixed(priced.money.from_keur2015(sc.tfu.value), 0));
  t.add_row(tfu);

  TextTable whole({"vehicle", "value"});
  whole.add_row({"payload [kg]", fixed(v.payload_mass_kg, 0)});
  whole.add_row({"payload adapter [kg]", fixed(v.payload_adapter_mass_kg, 1)});
  whole.add_row({"fairing [kg]", fixed(v.fairing_mass_kg, 1)});
  whole.add_row({"fairing length [m]", fixed(v.fairing_length_m, 2)});
  whole.add_row({"inert mass [kg]", fixed(v.inert_mass_kg(), 0)});
  whole.add_row({"length [m]", fixed(v.length_m, 2)});
  whole.add_row({"GTOW [kg]", fixed(v.gtow_kg, 0)});
  return t.render() + "\n" + whole.render();
}

}  // namespace srlv::report
