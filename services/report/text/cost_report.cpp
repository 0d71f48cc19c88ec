#include <fmt/format.h>

#include "text_table.hpp"
#include "vehicle_report.hpp"

namespace srlv::report {
namespace {

nlohmann::json range_json(const MoneyConverter& m, const CostRange& r) {
  return {{"value", m.from_keur2015(r.value)}, {"low", m.from_keur2015(r.low)}, {"high", m.from_keur2015(r.high)}};
}

}  // namespace

nlohmann::json cost_json(const PricedDesign& p) {
  const auto& m = p.money;
  const auto& c = p.cost;
  const auto money = [&](double keur) { return m.from_keur2015(keur); };
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& s : c.stages)
    stages.push_back({{"tfu", range_json(m, s.tfu)},
                      {"development", range_json(m, s.development)},
                      {"manufacturing", range_json(m, s.manufacturing)}});
  nlohmann::json items = nlohmann::json::array();
  for (const auto& i : c.items)
    items.push_back({{"element", i.item.name},
                     {"cer", i.item.cer},
                     {"stage", i.item.stage + 1},
                     {"units", i.item.units},
                     {"unit_mass_kg", i.item.unit_mass_kg},
                     {"tfu", money(i.tfu.value)},
                     {"development", money(i.development.value)},
                     {"manufacturing", money(i.manufacturing.value)}});
  const auto& o = c.operations;
  const auto& other = p.other_convention_cost;
  nlohmann::json differences = nlohmann::json::array();
  for (const auto& d : convention_differences())
    differences.push_back({{"switch", d.name}, {"thesis", d.thesis}, {"corrected", d.corrected}});
  nlohmann::json out = {{"currency", m.currency()},
                        {"year", m.year()},
                        {"convention", convention_name(c.convention)},
                        {"other_convention",
                         {{"convention", convention_name(other.convention)},
                          {"development", money(other.development.value)},
                          {"manufacturing", money(other.manufacturing.value)},
                          {"operations", money(other.operations.total())},
                          {"refurbishment", money(other.refurbishment)},
                          {"price_per_flight", money(other.price_per_flight)}}},
                        {"convention_differences", differences},
                        {"unit", m.unit()},
                        {"tfu", money(c.tfu.value)},
                        {"development", money(c.development.value)},
                        {"development_mpa", money(c.development_mpa)},
                        {"development_amortized", money(c.development_amortized)},
                        {"manufacturing", money(c.manufacturing.value)},
                        {"manufacturing_mpa", money(c.manufacturing_mpa)},
                        {"operations", money(o.total())},
                        {"operations_breakdown",
                         {{"ground", money(o.ground)},
                          {"propellant", money(o.propellant)},
                          {"flight_and_mission", money(o.flight_and_mission)},
                          {"transport", money(o.transport)},
                          {"fees_and_insurance", money(o.fees_and_insurance)},
                          {"indirect", money(o.indirect)}}},
                        {"recovery", money(c.recovery)},
                        {"refurbishment", money(c.refurbishment)},
                        {"cost_per_flight", money(c.cost_per_flight)},
                        {"price_per_flight", money(c.price_per_flight)},
                        {"price_per_kg", money(c.price_per_kg)},
                        {"bounds",
                         {{"tfu", range_json(m, c.tfu)},
                          {"development", range_json(m, c.development)},
                          {"manufacturing", range_json(m, c.manufacturing)}}},
                        {"stages", stages},
                        {"items", items}};
  if (p.expendable_twin_cost) {
    const auto& e = *p.expendable_twin_cost;
    out["expendable_twin"] = {{"price_per_flight", money(e.price_per_flight)},
                              {"price_per_kg", money(e.price_per_kg)},
                              {"development", money(e.development.value)},
                              {"manufacturing", money(e.manufacturing.value)},
                              {"operations", money(e.operations.total())}};
    out["reuse_price_change_pct"] = 100.0 * (c.price_per_flight / e.price_per_flight - 1.0);
  }
  return out;
}

std::string cost_text(const PricedDesign& p) {
  const auto& m = p.money;
  const auto& c = p.cost;
  const auto money = [&](double keur) { return fixed(m.from_keur2015(keur), 0); };
  std::string out =
      fmt::format("All costs in {} (the model's own unit: k EUR of 2015), priced with the {} cost convention.\n\n",
                  m.unit(), convention_name(c.convention));

  TextTable items({"element", "stage", "units", "unit mass [kg]", "TFU", "development", "manufacturing/flight"});
  for (const auto& i : c.items)
    items.add_row({std::string(i.item.name), fmt::format("{}", i.item.stage + 1), fmt::format("{}", i.item.units),
                   fixed(i.item.unit_mass_kg, 1), money(i.tfu.value), money(i.development.value),
                   money(i.manufacturing.value)});
  out += items.render() + "\n";

  TextTable stages({"stage", "TFU", "TFU low", "TFU high", "development", "manufacturing/flight"});
  for (std::size_t k = 0; k < c.stages.size(); ++k) {
    const auto& s = c.stages[k];
    stages.add_row({fmt::format("{}", k + 1), money(s.tfu.value), money(s.tfu.low), money(s.tfu.high),
                    money(s.development.value), money(s.manufacturing.value)});
  }
  stages.add_row({"M&PA", "", "", "", money(c.development_mpa), money(c.manufacturing_mpa)});
  stages.add_row({"vehicle", money(c.tfu.value), money(c.tfu.low), money(c.tfu.high), money(c.development.value),
                  money(c.manufacturing.value)});
  out += stages.render() + "\n";

  const auto& o = c.operations;
  TextTable flight({"per flight", "cost"});
  flight.add_row({"development, amortised", money(c.development_amortized)});
  flight.add_row({"manufacturing", money(c.manufacturing.value)});
  flight.add_row({"operations", money(o.total())});
  flight.add_row({"  ground", money(o.ground)});
  flight.add_row({"  propellant", money(o.propellant)});
  flight.add_row({"  flight and mission", money(o.flight_and_mission)});
  flight.add_row({"  transport", money(o.transport)});
  flight.add_row({"  fees and insurance", money(o.fees_and_insurance)});
  flight.add_row({"  indirect", money(o.indirect)});
  flight.add_row({"recovery", money(c.recovery)});
  flight.add_row({"refurbishment", money(c.refurbishment)});
  flight.add_row({"cost per flight", money(c.cost_per_flight)});
  flight.add_row({"price per flight", money(c.price_per_flight)});
  flight.add_row({"price per kg of payload", fixed(m.from_keur2015(c.price_per_kg), 2)});
  if (p.expendable_twin_cost) {
    const auto& e = *p.expendable_twin_cost;
    flight.add_row({"expendable twin: price per flight", money(e.price_per_flight)});
    flight.add_row({"price change from reuse [%]",
                    fmt::format("{:+.1f}", 100.0 * (c.price_per_flight / e.price_per_flight - 1.0))});
  }
  out += flight.render() + "\n";

  // The other convention beside this one, and the switches by which they differ.
  const auto& other = p.other_convention_cost;
  const std::string here(convention_name(c.convention)), there(convention_name(other.convention));
  TextTable conventions({"per flight", here, there});
  conventions.add_row({"development, amortised", money(c.development_amortized), money(other.development_amortized)});
  conventions.add_row({"manufacturing", money(c.manufacturing.value), money(other.manufacturing.value)});
  conventions.add_row({"operations", money(o.total()), money(other.operations.total())});
  conventions.add_row({"refurbishment", money(c.refurbishment), money(other.refurbishment)});
  conventions.add_row({"price per flight", money(c.price_per_flight), money(other.price_per_flight)});
  out += conventions.render() + "\n";
  TextTable differences({"switch", "THESIS", "CORRECTED"});
  for (const auto& d : convention_differences())
    differences.add_row({std::string(d.name), std::string(d.thesis), std::string(d.corrected)});
  out += differences.render();
  return out;
}

}  // namespace srlv::report
