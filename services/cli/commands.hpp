#pragma once
// The subcommands of `srlv`. Each returns the process exit status: 0 success, 2 bad input.

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "exit_status.hpp"

namespace srlv::cli {

void add_vehicle_command(CLI::App& app);
void add_validate_command(CLI::App& app);
void add_cost_command(CLI::App& app);
void add_simulate_command(CLI::App& app);
void add_optimize_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_study_command(CLI::App& app);
void add_sensitivity_command(CLI::App& app);
void add_montecarlo_command(CLI::App& app);
void add_report_command(CLI::App& app);

// The options every config command takes.
struct ConfigCommandOptions {
  std::string config_path;
  bool json = false;
  std::string out_dir;  // simulate only
};

// Registers `name --config FILE [--json]` running `run` (returning the exit status).
CLI::App* add_config_command(CLI::App& app, const std::string& name, const std::string& description,
                             int (*run)(const ConfigCommandOptions&), std::shared_ptr<ConfigCommandOptions> options);

// Exit statuses of the contract (DESIGN.md), the same for every executable.
using wire::kExitBadInput;
using wire::kExitFailure;
using wire::kExitOk;

}  // namespace srlv::cli
