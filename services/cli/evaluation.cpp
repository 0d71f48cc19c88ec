#include "evaluation.hpp"

#include "load.hpp"
#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_vehicle.hpp"

namespace srlv::cli {

PricedOrInfeasible price_config(const std::string& config_path) {
  const auto doc = load_config(config_path);
  const auto constants = config::read_model_constants(*doc);
  const auto propellants = config::with_config_prices(*doc, PropellantCatalog::builtin());
  const auto design = config::read_vehicle_design(*doc, propellants);
  const auto parameters = config::read_cost_parameters(*doc);
  const auto vehicle = build_vehicle(design, propellants, constants);
  if (!vehicle.feasible()) return {std::nullopt, vehicle.reason()};
  const auto cers = CerTable::builtin();
  auto other = parameters;
  other.convention = parameters.convention == CostConvention::thesis ? CostConvention::corrected : CostConvention::thesis;
  PricedDesign out{design, vehicle.value(), parameters, price_vehicle(vehicle.value(), parameters, cers, propellants),
                   MoneyConverter(parameters.currency, parameters.year), std::nullopt, price_vehicle(vehicle.value(), other, cers, propellants),
                   vehicle_warnings(design)};
  if (design.reuse.mode != ReuseMode::expendable) {
    const auto twin = build_vehicle(expendable_twin(design), propellants, constants);
    if (twin.feasible()) out.expendable_twin_cost = price_vehicle(twin.value(), parameters, cers, propellants);
  }
  return {std::move(out), {}};
}

}  // namespace srlv::cli
