#include "srlv/validation/cost_cases.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "srlv/core/csv.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/cost/operations.hpp"
#include "srlv/data/embedded.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv::validation {
namespace {

struct PricedCase {
  Vehicle vehicle;
  CostBreakdown cost;
};

PricedCase price(const VehicleDesign& design, const CostParameters& parameters, const PropellantCatalog& propellants,
                 const VehicleModelConstants& constants) {
  const auto v = build_vehicle(design, propellants, constants);
  if (!v.feasible()) throw std::runtime_error("validation case Falcon 9 FT: " + v.reason());
  return {v.value(), price_vehicle(v.value(), parameters, CerTable::builtin(), propellants)};
}

double part_value(const CostBreakdown& c, const std::string& quantity, const std::string& part) {
  const auto stage_range = [&](const StageCost& s) -> const CostRange& {
    return quantity == "tfu" ? s.tfu : quantity == "development" ? s.development : s.manufacturing;
  };
  if (part == "stage 1") return stage_range(c.stages.at(0)).value;
  if (part == "stage 2") return stage_range(c.stages.at(1)).value;
  if (part == "m&pa") return quantity == "development" ? c.development_mpa : c.manufacturing_mpa;
  return quantity == "tfu" ? c.tfu.value : quantity == "development" ? c.development.value : c.manufacturing.value;
}

}  // namespace

CostParameters table_5_11_parameters(CostConvention convention) {
  CostParameters p;
  p.convention = convention;
  p.total_launches = 100;
  p.launches_per_year = 20;
  p.first_stage_reuses = 4;
  return p;
}

namespace {

std::vector<ValidationTable> falcon9_tables(const PropellantCatalog& propellants,
                                            const VehicleModelConstants& model_constants, CostConvention convention) {
  const CsvTable t(data::embedded_file("validation/table_5_10_5_11_falcon9_cost.csv"),
                   "table_5_10_5_11_falcon9_cost.csv");
  const auto parameters = table_5_11_parameters(convention);
  const auto constants = falcon9_cost_constants(model_constants);
  const std::string which = std::string(" (") + std::string(convention_name(convention)) + ")";
  ValidationTable breakdown{"Tables 5.10-5.11: Falcon 9 FT cost by stage [k EUR 2015]" + which,
                            "",
                            {{"flight unit cost (TFU)", "k EUR", {}, ""},
                             {"development cost", "k EUR", {}, ""},
                             {"manufacturing, average per flight", "k EUR", {}, ""}}};
  const std::vector<std::string> quantities{"tfu", "development", "manufacturing"};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto design =
        falcon9_ft(t.number(r, "payload_kg"), reuse_mode_named(t.cell(r, "mode")), t.number(r, "reserved_fraction"));
    const auto priced = price(design, parameters, propellants, constants);
    const auto& quantity = t.cell(r, "quantity");
    for (std::size_t q = 0; q < quantities.size(); ++q)
      if (quantity == quantities[q])
        breakdown.figures[q].rows.push_back({t.cell(r, "case") + ", " + t.cell(r, "part"), std::nullopt,
                                             t.number(r, "thesis_keur2015"),
                                             part_value(priced.cost, quantity, t.cell(r, "part"))});
  }

  breakdown.note =
      convention == CostConvention::thesis
          ? "THESIS: the vehicle-level items (avionics, power, adapter, fairing, equipment bay) priced with stage 1 "
            "and the\n"
            "reusable stage-1 manufacturing divided by the 4 flights twice, as the thesis's tables do. The Falcon 9 of "
            "section\n"
            "5.2 is priced with its inert-mass correction on the unmodelled equipment (mass_model EQUIPMENT): with "
            "the\n"
            "correction unpriced (the default, which the thesis's chapter-7 results imply) its TFU would be 27 % low."
          : "CORRECTED: the vehicle-level items are the top stage's, built for every flight; the reusable stage-1\n"
            "manufacturing is divided by its flights once. The vehicle totals of the expendable are THESIS's; the "
            "split\n"
            "between the stages and the reusable figures differ.";

  // Section 5.2's figures.
  const CsvTable text(data::embedded_file("validation/section_5_2_falcon9_price.csv"), "section_5_2_falcon9_price.csv");
  const auto figure = [&](const std::string& name, int column_actual) -> std::pair<double, std::optional<double>> {
    for (std::size_t r = 0; r < text.rows(); ++r)
      if (text.cell(r, "figure") == name)
        return {text.number(r, "thesis"),
                column_actual && text.has_number(r, "actual") ? std::optional(text.number(r, "actual")) : std::nullopt};
    throw std::runtime_error("no figure " + name);
  };
  const auto expendable = price(falcon9_ft(22800, ReuseMode::expendable, 0), parameters, propellants, constants);
  const auto reusable = price(falcon9_ft(13680, ReuseMode::rtls, 0.17), parameters, propellants, constants);
  const MoneyConverter usd2010("USD", 2010), usd2015("USD", 2015);
  ValidationTable prices{"Section 5.2: Falcon 9 FT development and price per flight" + which, "", {}};
  const auto add = [&](const std::string& name, const std::string& label, const std::string& unit, double ours) {
    const auto [thesis, actual] = figure(name, 1);
    prices.figures.push_back({label, unit, {{"Falcon 9 FT", actual, thesis, ours}}, ""});
  };
  add("development_musd2010", "development cost, expendable", "M USD 2010",
      usd2010.from_keur2015(expendable.cost.development.value) / 1e3);
  add("price_20lpa_musd2010", "price per flight, expendable, 20 launches a year", "M USD 2010",
      usd2010.from_keur2015(expendable.cost.price_per_flight) / 1e3);
  add("price_expendable_musd2015", "price per flight, expendable", "M USD 2015",
      usd2015.from_keur2015(expendable.cost.price_per_flight) / 1e3);
  add("price_reusable_musd2015", "price per flight, RTLS, 4 flights per first stage", "M USD 2015",
      usd2015.from_keur2015(reusable.cost.price_per_flight) / 1e3);
  add("price_drop_pct", "reusable price drop", "%",
      100.0 * (1.0 - reusable.cost.price_per_flight / expendable.cost.price_per_flight));
  return {breakdown, prices};
}

ValidationTable calibration_table(CostConvention convention, const PropellantCatalog& propellants) {
  const CsvTable t(data::embedded_file("validation/section_7_1_calibration.csv"), "section_7_1_calibration.csv");
  ValidationTable table{
      std::string("Section 7.1: expendable RP-1 designs from their GTOW and stage TFUs [k USD FY2018] (") +
          std::string(convention_name(convention)) + ")",
      "",
      {{"operations per flight", "k USD", {}, ""},
       {"development, amortised (one-engine designs)", "k USD", {}, ""},
       {"manufacturing, average (one-engine designs)", "k USD", {}, ""}}};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const auto c = calibration_case({.gtow_kg = t.number(r, "gtow_kg"),
                                     .payload_kg = t.number(r, "payload_kg"),
                                     .engines_stage1 = static_cast<int>(t.number(r, "engines_stage1")),
                                     .tfu_kusd = t.number(r, "tfu1_kusd2018") + t.number(r, "tfu2_kusd2018")},
                                    convention, propellants);
    const auto& name = t.cell(r, "design");
    table.figures[0].rows.push_back({name, std::nullopt, t.number(r, "operations_kusd2018"), c.operations_kusd});
    if (c.engines_stage1 != 1) continue;  // the stage-1 TFU is not split into its engines and the rest
    table.figures[1].rows.push_back(
        {name, std::nullopt, t.number(r, "development_amortized_kusd2018"), c.development_amortized_kusd});
    table.figures[2].rows.push_back({name, std::nullopt, t.number(r, "manufacturing_kusd2018"), c.manufacturing_kusd});
  }
  table.note =
      "Chapter 7 prices expendables with f1 = 1.1 (section 5.1.2's text: 1.0). Propellant: 92 % of GTOW less payload "
      "at\n"
      "O/F 2.4 (Table 7.2's propellant masses are not given). THESIS reproduces the operations with Q_N 0.4 for the\n"
      "vehicle and the total left in k EUR of 2015 under the k$ label; CORRECTED converts it and counts Q_N per stage.";
  return table;
}

}  // namespace

VehicleModelConstants falcon9_cost_constants(VehicleModelConstants constants) {
  constants.correction_allocation = CorrectionAllocation::equipment;
  return constants;
}

CalibrationCost calibration_case(const CalibrationInputs& in, CostConvention convention,
                                 const PropellantCatalog& propellants) {
  CostParameters p;  // 20 launches a year, 100 launches (section 6.4)
  p.convention = convention;
  p.transcost.f1 = 1.1;  // chapter 7's expendables
  const double money = MoneyConverter(p.currency, p.year).from_keur2015(1.0);
  const double propellant_kg = 0.92 * (in.gtow_kg - in.payload_kg);
  const auto& rp1 = propellants.get("LOX_RP1");
  const auto ops =
      operations_per_flight({.gtow_kg = in.gtow_kg,
                             .payload_kg = in.payload_kg,
                             .stages = 2,
                             .mode = ReuseMode::expendable,
                             .propellant_keur = propellant_keur(propellant_kg, 2.4, rp1.fuel_price_eur_per_kg,
                                                                rp1.oxidizer_price_eur_per_kg)},
                            p);
  // Every element one unit a vehicle (the one-engine designs): money is linear in the TFU.
  const auto e = ElementPricer(p, ReuseMode::expendable, 2)(in.tfu_kusd, 1, false);
  return {.engines_stage1 = in.engines_stage1,
          .operations_kusd = money * ops.total(),
          .development_amortized_kusd = (e.development + e.development_mpa) / p.total_launches,
          .manufacturing_kusd = e.manufacturing + e.manufacturing_mpa};
}

std::vector<ValidationTable> falcon9_cost_tables(const PropellantCatalog& propellants,
                                                 const VehicleModelConstants& constants) {
  std::vector<ValidationTable> out;
  for (const auto convention : {CostConvention::thesis, CostConvention::corrected})
    for (auto& t : falcon9_tables(propellants, constants, convention)) out.push_back(std::move(t));
  out.push_back(calibration_table(CostConvention::thesis, propellants));
  out.push_back(calibration_table(CostConvention::corrected, propellants));
  return out;
}

}  // namespace srlv::validation
