// srlv cost --config FILE [--json]: prices a fully fixed design over its life cycle.
#include <iostream>

#include "commands.hpp"
#include "evaluation.hpp"
#include "vehicle_report.hpp"

namespace srlv::cli {
namespace {

int run_cost(const ConfigCommandOptions& options) {
  const auto result = report::price_config(options.config_path);
  if (!result.priced) {
    std::cerr << "infeasible design: " << result.infeasible_reason << '\n';
    return kExitFailure;
  }
  for (const auto& w : result.priced->warnings) std::cerr << options.config_path << ": warning: " << w << '\n';
  if (options.json) {
    auto out = report::vehicle_json(*result.priced);
    out["cost"] = report::cost_json(*result.priced);
    std::cout << out.dump(2) << '\n';
  } else {
    std::cout << report::cost_text(*result.priced);
  }
  return kExitOk;
}

}  // namespace

void add_cost_command(CLI::App& app) {
  add_config_command(app, "cost",
                     "Price a fully fixed design: TFU, development, manufacturing, operations, price per flight",
                     run_cost, std::make_shared<ConfigCommandOptions>());
}

}  // namespace srlv::cli
