#include "srlv/cost/cers.hpp"

#include <fmt/format.h>

#include <cmath>

#include "srlv/core/csv.hpp"
#include "srlv/core/error.hpp"
#include "srlv/data/embedded.hpp"

namespace srlv {

double Cer::unit_cost_keur(double unit_mass_kg) const { return unit_mass_kg > 0 ? a * std::pow(unit_mass_kg, b) : 0.0; }

double Cer::error_factor(double sigmas) const { return std::exp(sigmas * se_log.value_or(0.0)); }

CerTable CerTable::with_errors(const std::function<double(const Cer&)>& log_error) const {
  CerTable out = *this;
  for (auto& c : out.cers_) c.a *= c.error_factor(log_error(c));
  return out;
}

CerTable CerTable::builtin() {
  const CsvTable t(data::embedded_file("cost/cers.csv"), "cost/cers.csv");
  CerTable table;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    Cer c{t.cell(r, "cer"), t.number(r, "a"), t.number(r, "b"), std::nullopt};
    if (t.has_number(r, "se_log")) c.se_log = t.number(r, "se_log");
    table.cers_.push_back(std::move(c));
  }
  return table;
}

const Cer& CerTable::get(std::string_view name) const {
  for (const auto& c : cers_)
    if (c.name == name) return c;
  throw InputError(fmt::format("no cost estimation relationship '{}' in cost/cers.csv", name));
}

}  // namespace srlv
