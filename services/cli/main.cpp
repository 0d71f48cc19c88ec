// srlv: the command-line front end. `srlv --help` lists the subcommands.
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.hpp"
#include "exit_status.hpp"
#include "version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"srlv: design, price and optimise small reusable launch vehicles"};
  app.require_subcommand(1);
  app.set_version_flag("--version", srlv::version_text());
  srlv::cli::add_vehicle_command(app);
  srlv::cli::add_cost_command(app);
  srlv::cli::add_simulate_command(app);
  srlv::cli::add_optimize_command(app);
  srlv::cli::add_sweep_command(app);
  srlv::cli::add_study_command(app);
  srlv::cli::add_sensitivity_command(app);
  srlv::cli::add_montecarlo_command(app);
  srlv::cli::add_report_command(app);
  srlv::cli::add_validate_command(app);
  // An unknown word in the command's place is an error even beside --help (which CLI11 would answer).
  const auto known = [&app](const std::string& word) {
    for (const auto* sub : app.get_subcommands([](CLI::App*) { return true; }))
      if (sub->get_name() == word) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !known(argv[1])) {
    std::cerr << "error: unknown command '" << argv[1] << "' (srlv --help lists the commands)\n";
    return srlv::cli::kExitBadInput;
  }
  return srlv::wire::run_main(
      [&] {
        try {
          app.parse(argc, argv);
        } catch (const CLI::RuntimeError& e) {  // a command's own exit status
          return e.get_exit_code();
        } catch (const CLI::ParseError& e) {
          const int status = app.exit(e);
          return status == 0 ? 0 : srlv::cli::kExitBadInput;
        }
        return srlv::cli::kExitOk;
      },
      {.bad_input = "error", .internal = "internal error"});
}
