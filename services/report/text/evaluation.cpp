#include "evaluation.hpp"

#include "load.hpp"
#include "srlv/problem/evaluate.hpp"

namespace srlv::report {

PricedOrInfeasible price_config(const std::string& config_path) { return price_design(*load_config(config_path)); }

PricedOrInfeasible price_design(const config::Document& doc) {
  const auto inputs = problem::read_problem_inputs(doc, config::FreeParameters::refused, problem::FlightInputsOf::none);
  const problem::EvaluationOptions price_only{.flights = problem::Flights::none};
  const auto priced = problem::evaluate(inputs, price_only);
  if (!priced.built()) return {std::nullopt, priced.infeasible_reason};
  const auto& models = inputs.models;
  const auto& design = inputs.design.vehicle;
  auto other = models.cost;
  other.convention =
      models.cost.convention == CostConvention::thesis ? CostConvention::corrected : CostConvention::thesis;
  PricedDesign out{design,
                   *priced.vehicle,
                   models.cost,
                   *priced.cost,
                   models.money,
                   std::nullopt,
                   price_vehicle(*priced.vehicle, other, models.cers, models.propellants),
                   vehicle_warnings(design)};
  if (design.reuse.mode != ReuseMode::expendable) {
    auto twin = inputs.design;
    twin.vehicle = expendable_twin(design);
    if (const auto twin_priced = problem::evaluate(models, twin, price_only); twin_priced.built())
      out.expendable_twin_cost = twin_priced.cost;
  }
  return {std::move(out), {}};
}

}  // namespace srlv::report
