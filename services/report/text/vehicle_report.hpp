#pragma once
// The reports of a priced design: JSON objects with the fields of DESIGN.md, and readable tables.

#include <nlohmann/json.hpp>
#include <string>

#include "evaluation.hpp"

namespace srlv::report {

// `stages[]` and `vehicle` of DESIGN.md, with each stage's flight-unit cost (`tfu_cost`).
nlohmann::json vehicle_json(const PricedDesign& priced);
std::string vehicle_text(const PricedDesign& priced);

// The `cost` object of DESIGN.md, with the stage and operations breakdowns, bounds and the
// expendable twin.
nlohmann::json cost_json(const PricedDesign& priced);
std::string cost_text(const PricedDesign& priced);

}  // namespace srlv::report
