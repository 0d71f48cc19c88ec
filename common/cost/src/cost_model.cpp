#include "srlv/cost/cost_model.hpp"

#include <fmt/format.h>

#include <cmath>

#include "srlv/core/error.hpp"
#include "srlv/cost/development.hpp"
#include "srlv/cost/learning.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/cost/operations.hpp"

namespace srlv {
namespace {

CostRange scaled(double value, const Cer& cer) {
  return {value, value * cer.error_factor(-1), value * cer.error_factor(+1)};
}

CostRange operator*(const CostRange& r, double f) { return {r.value * f, r.low * f, r.high * f}; }

OperationsCost scaled(OperationsCost o, double f) {
  for (double* x : {&o.ground, &o.propellant, &o.flight_and_mission, &o.transport, &o.fees_and_insurance, &o.indirect})
    *x *= f;
  return o;
}

}  // namespace

OperationsCost operations_per_flight(const OperationsInputs& in, const CostParameters& p) {
  const double gtow_Mg = in.gtow_kg / 1000.0;
  // Operations learn over the programme's flights: the mean unit factor over all of them (Table 5.5's L).
  const double learning = mean_unit_factor(1, p.total_launches, p.learning_factor);
  OperationsCost ops;
  ops.ground = ground_operations_keur(p, gtow_Mg, in.stages, learning);
  ops.propellant = in.propellant_keur;
  const auto sw = p.switches();
  // Q_N: per stage (Table 5.5's 0.4N), or for the whole vehicle (the thesis's results).
  const double complexity =
      p.complexity_per_stage_for(in.mode) * (sw.vehicle_complexity_not_per_stage ? 1.0 : in.stages);
  ops.flight_and_mission = flight_and_mission_operations_keur(p, complexity, learning);
  ops.transport = transport_keur(p, gtow_Mg);
  ops.fees_and_insurance = fees_and_insurance_keur(p, in.payload_kg);
  ops.indirect = indirect_operations_keur(p);
  // The thesis published its operations in k EUR of 2015 as if they were the output currency: so
  // that the output shows that number, the cost is divided by the conversion applied at the edge.
  if (sw.operations_not_converted) ops = scaled(ops, 1.0 / keur2015_to_output_factor(p.currency, p.year));
  return ops;
}

namespace {

OperationsCost operations_cost(const Vehicle& v, const CostParameters& p, const PropellantCatalog& propellants) {
  OperationsInputs in{.gtow_kg = v.gtow_kg,
                      .payload_kg = v.payload_mass_kg,
                      .stages = static_cast<double>(v.stages.size()),
                      .mode = v.reuse.mode,
                      .propellant_keur = 0};
  for (const auto& s : v.stages) {
    if (s.design.kind != StageKind::liquid) continue;  // a solid's propellant is priced with its casing
    const auto& prop = propellants.get(s.design.propellant);
    in.propellant_keur += propellant_keur(s.propellant_mass_kg, s.design.mixture_ratio, prop.fuel_price_eur_per_kg,
                                          prop.oxidizer_price_eur_per_kg);
  }
  return operations_per_flight(in, p);
}

}  // namespace

std::string_view convention_name(CostConvention c) { return c == CostConvention::thesis ? "THESIS" : "CORRECTED"; }

ConventionSwitches switches_for(CostConvention c) {
  if (c == CostConvention::corrected) return {};
  return {.vehicle_items_with_first_stage = true,
          .reused_stage_divided_twice = true,
          .refurbishment_of_last_unit = true,
          .f0_of_two_stages = true,
          .vehicle_complexity_not_per_stage = true,
          .operations_not_converted = true};
}

const std::vector<ConventionDifference>& convention_differences() {
  static const std::vector<ConventionDifference> d = {
      {"vehicle_items_with_first_stage",
       "avionics, power, adapter, fairing, equipment bay priced with stage 1 (amortised over its flights when reused)",
       "priced with the top stage, built for every flight", &ConventionSwitches::vehicle_items_with_first_stage},
      {"reused_stage_divided_twice", "reusable stage-1 manufacturing divided by its flights twice (Table 5.11)",
       "divided once", &ConventionSwitches::reused_stage_divided_twice},
      {"refurbishment_of_last_unit", "refurbishment a fraction of the last stage 1 built, per flight",
       "of the average stage 1, per flight (section 5.1.4)", &ConventionSwitches::refurbishment_of_last_unit},
      {"f0_of_two_stages", "f0 = 1.04^2 whatever the stages", "f0 = 1.04^N (section 5.1.2)",
       &ConventionSwitches::f0_of_two_stages},
      {"vehicle_complexity_not_per_stage", "flight operations with Q_N = 0.4 (0.7 reusable) for the vehicle",
       "Q_N per stage (Table 5.5: 0.4N)", &ConventionSwitches::vehicle_complexity_not_per_stage},
      {"operations_not_converted", "operations in k EUR of 2015 shown as the output currency",
       "converted like every other cost", &ConventionSwitches::operations_not_converted},
  };
  return d;
}

std::vector<std::string> cost_parameter_problems(const CostParameters& p) {
  std::vector<std::string> out;
  if (!(p.launches_per_year > 0))
    out.push_back(fmt::format("launches_per_year is {}, it must be positive", p.launches_per_year));
  if (p.total_launches < 1) out.push_back(fmt::format("total_launches is {}, it must be at least 1", p.total_launches));
  if (p.first_stage_reuses < 1)
    out.push_back(fmt::format("first_stage_reuses is {}, it must be at least 1", p.first_stage_reuses));
  if (p.first_stage_reuses > p.total_launches)
    out.push_back(
        fmt::format("first_stage_reuses ({}) is above total_launches ({})", p.first_stage_reuses, p.total_launches));
  if (!(p.learning_factor > 0 && p.learning_factor <= 1))
    out.push_back(fmt::format("learning_factor is {}, it must be in (0, 1]", p.learning_factor));
  if (!(p.development_learning_factor > 0 && p.development_learning_factor <= 1))
    out.push_back(
        fmt::format("development_learning_factor is {}, it must be in (0, 1]", p.development_learning_factor));
  if (!(p.profit_margin >= 0))
    out.push_back(fmt::format("profit_margin is {}, it must not be negative", p.profit_margin));
  return out;
}

ElementPricer::ElementPricer(const CostParameters& p, ReuseMode mode, std::size_t stages) : p_(p), mode_(mode) {
  if (const auto problems = cost_parameter_problems(p); !problems.empty()) throw InputError(problems.front());
  development_factor_ = development_factor(p, mode, stages);
  manufacturing_factor_ = manufacturing_factor(p);
}

double ElementPricer::learning_of(int units, long vehicles) {
  for (const auto& s : series_)
    if (s.units == units && s.vehicles == vehicles) return s.learning;
  series_.push_back({units, vehicles, manufacturing_learning(units, vehicles, p_)});
  return series_.back().learning;
}

ElementCost ElementPricer::operator()(double tfu_unit_keur, int units, bool reusable) {
  const auto sw = p_.switches();
  const double mpa = p_.management_product_assurance;
  const double reuses = p_.first_stage_reuses;
  const auto dev = element_development(tfu_unit_keur, units, p_);
  const long vehicles = reusable ? p_.first_stages_built(mode_) : p_.total_launches;
  const double per_unit_set = manufacturing_factor_ * units * dev.fm1;  // before learning
  ElementCost e;
  e.tfu = units * tfu_unit_keur;
  e.development = development_factor_ * dev.without_mpa();
  e.development_mpa = development_factor_ * dev.mpa;
  e.manufacturing = per_unit_set * learning_of(units, vehicles);
  if (reusable) {
    e.manufacturing /= reuses;
    // Refurbishment per flight: a fraction of the stage's average unit cost (section 5.1.4) or, as
    // the thesis's results, of the last unit built; in either case per flight of it.
    const double basis = sw.refurbishment_of_last_unit ? per_unit_set * last_set_learning(units, vehicles, p_) / reuses
                                                       : e.manufacturing;
    e.refurbishment = p_.refurbishment_fraction_for(mode_) * basis * (1.0 + mpa);
    if (sw.reused_stage_divided_twice) e.manufacturing /= reuses;  // Table 5.11's arithmetic
  }
  e.manufacturing_mpa = mpa * e.manufacturing;
  return e;
}

CostBreakdown price_vehicle(const Vehicle& v, const CostParameters& p, const CerTable& cers,
                            const PropellantCatalog& propellants) {
  const ReuseMode mode = v.reuse.mode;
  ElementPricer price_element(p, mode, v.stages.size());
  const auto sw = p.switches();
  CostBreakdown c;
  c.convention = p.convention;
  c.stages.resize(v.stages.size());
  for (const auto& item : cost_items(v, p)) {
    const Cer& cer = cers.get(item.cer);
    // A reusable first stage's units are built for first_stage_reuses flights each; vehicle-level
    // items fly with it only when they are priced with it (ConventionSwitches).
    const bool reusable =
        item.stage == 0 && mode != ReuseMode::expendable && (!item.vehicle_level || sw.vehicle_items_with_first_stage);
    const auto e = price_element(cer.unit_cost_keur(item.unit_mass_kg), item.units, reusable);
    const ItemCost ic{item, scaled(e.tfu, cer), scaled(e.development, cer), scaled(e.manufacturing, cer)};
    c.development_mpa += e.development_mpa;
    c.manufacturing_mpa += e.manufacturing_mpa;
    c.refurbishment += e.refurbishment;
    auto& stage = c.stages[item.stage];
    stage.tfu += ic.tfu;
    stage.development += ic.development;
    stage.manufacturing += ic.manufacturing;
    c.items.push_back(ic);
  }
  for (const auto& s : c.stages) {
    c.tfu += s.tfu;
    c.development += s.development;
    c.manufacturing += s.manufacturing;
  }
  // M&PA on top of the element sums, its range in proportion.
  const auto with_share = [](CostRange r, double share) { return r * (1.0 + share); };
  c.development = with_share(c.development, c.development_mpa / c.development.value);
  c.manufacturing = with_share(c.manufacturing, p.management_product_assurance);

  c.operations = operations_cost(v, p, propellants);
  c.recovery = p.recovery_fraction_for(mode) * c.operations.total();
  c.development_amortized = c.development.value / p.total_launches;
  c.cost_per_flight =
      c.development_amortized + c.manufacturing.value + c.operations.total() + c.recovery + c.refurbishment;
  c.price_per_flight = (1.0 + p.profit_margin) * c.cost_per_flight;
  c.price_per_kg = c.price_per_flight / v.payload_mass_kg;
  return c;
}

VehicleDesign expendable_twin(const VehicleDesign& design) {
  VehicleDesign twin = design;
  twin.reuse.mode = ReuseMode::expendable;
  twin.reuse.reserved_propellant_fraction = 0;
  return twin;
}

}  // namespace srlv
