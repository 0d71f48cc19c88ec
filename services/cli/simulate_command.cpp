// srlv simulate --config FILE [--json] [--out DIR]: flies the design to orbit and, when reusable,
// its first stage back; DIR receives the time histories (one CSV per stage and phase), flight.json
// and the config flown (config.pbtxt), so that `srlv report DIR` has the whole flight, and version.txt.
#include <filesystem>
#include <fstream>
#include <iostream>

#include "commands.hpp"
#include "flight_report.hpp"
#include "version.hpp"

namespace srlv::cli {
namespace {

int run_simulate(const ConfigCommandOptions& options) {
  std::string reason;
  const auto flight = report::fly_config(options.config_path, options.out_dir, &reason);
  if (!flight) {
    std::cerr << "infeasible design: " << reason << '\n';
    return kExitFailure;
  }
  if (!options.out_dir.empty()) {
    const std::filesystem::path dir(options.out_dir);
    std::ofstream(dir / "flight.json") << report::flight_json(*flight).dump(2) << '\n';
    report::write_version_file(dir);
    if (std::filesystem::absolute(options.config_path) != std::filesystem::absolute(dir / "config.pbtxt"))
      std::filesystem::copy_file(options.config_path, dir / "config.pbtxt",
                                 std::filesystem::copy_options::overwrite_existing);
  }
  if (options.json)
    std::cout << report::flight_json(*flight).dump(2) << '\n';
  else
    std::cout << report::flight_text(*flight);
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<ConfigCommandOptions>();
  auto* cmd = add_config_command(app, "simulate", "Fly a fully fixed design to orbit and its first stage back",
                                 run_simulate, options);
  cmd->add_option("--out", options->out_dir,
                  "Directory for the time histories (CSV per stage and phase), flight.json and the config flown");
}

}  // namespace srlv::cli
