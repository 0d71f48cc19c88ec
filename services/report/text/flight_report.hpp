#pragma once
// The flight's report: JSON with the fields of DESIGN.md, readable tables, and the time histories.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "srlv/config/document.hpp"
#include "srlv/trajectory/simulate.hpp"

namespace srlv::report {

nlohmann::json violations_json(const std::vector<Violation>& violations);
nlohmann::json flight_json(const FlightResult& flight);
std::string flight_text(const FlightResult& flight);

// Reads, builds and flies the design of a config; with `out_dir`, writes the time histories there.
// Bad input throws ConfigError; a design the models cannot build returns nothing (and the reason).
std::optional<FlightResult> fly_config(const std::string& config_path, const std::string& out_dir,
                                       std::string* infeasible_reason);
// The same, of a config already read.
std::optional<FlightResult> fly_design(const config::Document& doc, const std::string& out_dir,
                                       std::string* infeasible_reason);

}  // namespace srlv::report
