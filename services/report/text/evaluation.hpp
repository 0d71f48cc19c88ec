#pragma once
// A fully fixed design read from a config, built and priced: what `vehicle` and `cost` report.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "srlv/config/document.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv::report {

struct PricedDesign {
  VehicleDesign design;
  Vehicle vehicle;
  CostParameters parameters;
  CostBreakdown cost;
  MoneyConverter money;
  // For a reusable design, its expendable twin priced with the same parameters (Figure 7.10).
  std::optional<CostBreakdown> expendable_twin_cost;
  // The same vehicle priced under the other cost convention (THESIS for CORRECTED and back).
  CostBreakdown other_convention_cost;
  std::vector<std::string> warnings;  // vehicle_warnings of the design
};

// Reads FILE, builds and prices the design. Bad input throws ConfigError (exit 2); a design the
// models cannot build returns the reason instead.
struct PricedOrInfeasible {
  std::optional<PricedDesign> priced;
  std::string infeasible_reason;
};
PricedOrInfeasible price_config(const std::string& config_path);
PricedOrInfeasible price_design(const config::Document& doc);  // the same, of a config already read

}  // namespace srlv::report
