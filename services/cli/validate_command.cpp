// srlv validate vehicle: the thesis's validation cases (section 3.5) rebuilt from their design
// parameters, the thesis's actual and model values beside ours, and the error statistics.
#include <fmt/format.h>

#include <iostream>

#include "commands.hpp"
#include "srlv/validation/cost_cases.hpp"
#include "srlv/validation/flight_cases.hpp"
#include "srlv/validation/vehicle_cases.hpp"
#include "text_table.hpp"

namespace srlv::cli {
namespace {

std::string cell(const std::optional<double>& v, int decimals) { return v ? report::fixed(*v, decimals) : "-"; }

std::string percent_error(const std::optional<double>& reference, double value) {
  if (!reference || *reference == 0) return "-";
  return fmt::format("{:+.1f}", 100.0 * (value - *reference) / *reference);
}

std::string stats_text(const std::optional<ErrorStatistics>& s) {
  if (!s) return "-";
  return fmt::format("mu {:+.2f}  E {:.2f}  sigma {:.2f}", s->mean_relative_error_pct, s->mean_absolute_error_pct,
                     s->standard_deviation_pct);
}

void print_table(const validation::ValidationTable& table) {
  std::cout << "\n== " << table.title << " ==\n";
  if (!table.note.empty()) std::cout << '\n' << table.note << '\n';
  for (const auto& figure : table.figures) {
    const int decimals = figure.unit == "kg" ? 0 : figure.unit == "m" ? 3 : 1;
    report::TextTable t({fmt::format("{} [{}]", figure.quantity, figure.unit), "actual", "thesis", "ours",
                         "ours-thesis %", "ours-actual %"});
    for (const auto& r : figure.rows)
      t.add_row({r.case_name, cell(r.actual, decimals), report::fixed(r.thesis, decimals),
                 report::fixed(r.ours, decimals), percent_error(r.thesis, r.ours), percent_error(r.actual, r.ours)});
    std::cout << '\n' << t.render();
    if (!figure.statistics_key.empty()) {
      std::cout << "  against actual values, Eq. 3.35-3.37 [%]:  ours   "
                << stats_text(validation::our_statistics(figure))
                << "\n                                            thesis "
                << stats_text(validation::thesis_statistics(table.statistics_table, figure.statistics_key))
                << "  (Table " << table.statistics_table << ")\n";
    }
  }
}

int run_validate(const std::string& what) {
  const auto propellants = PropellantCatalog::builtin();
  const VehicleModelConstants constants;
  if (what == "vehicle") {
    for (const auto& table : validation::all_vehicle_tables(propellants, constants)) print_table(table);
    return kExitOk;
  }
  if (what == "cost") {
    for (const auto& table : validation::falcon9_cost_tables(propellants, constants)) print_table(table);
    return kExitOk;
  }
  if (what == "flight") {
    print_table(validation::ses10_table(validation::fly_ses10(propellants, constants)));
    return kExitOk;
  }
  std::cerr << "error: nothing to validate under '" << what << "' (known: vehicle, cost, flight)\n";
  return kExitBadInput;
}

}  // namespace

void add_validate_command(CLI::App& app) {
  auto what = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand("validate", "Compare the models with the thesis's validation cases");
  cmd->add_option("model", *what, "What to validate: vehicle, cost, flight")->required();
  cmd->callback([what] {
    const int status = run_validate(*what);
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
