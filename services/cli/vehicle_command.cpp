// srlv vehicle --config FILE [--json]: builds the vehicle of a fully fixed design and reports its
// performance, geometry and mass per stage and for the vehicle.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "evaluation.hpp"
#include "vehicle_report.hpp"

namespace srlv::cli {
namespace {

int run_vehicle(const ConfigCommandOptions& options) {
  const auto result = report::price_config(options.config_path);
  if (!result.priced) {
    std::cerr << "infeasible design: " << result.infeasible_reason << '\n';
    return kExitFailure;
  }
  for (const auto& w : result.priced->warnings) std::cerr << options.config_path << ": warning: " << w << '\n';
  if (options.json)
    std::cout << report::vehicle_json(*result.priced).dump(2) << '\n';
  else
    std::cout << report::vehicle_text(*result.priced);
  return kExitOk;
}

}  // namespace

void add_vehicle_command(CLI::App& app) {
  add_config_command(app, "vehicle", "Build the vehicle of a fully fixed design and report its mass and geometry",
                     run_vehicle, std::make_shared<ConfigCommandOptions>());
}

}  // namespace srlv::cli
