#pragma once
// Cost estimation relationships C = a m^b (thesis Eq. 5.2, Table 5.3), kept as data
// (data/cost/cers.csv): C in k EUR (2015) per unit, m in kg per unit.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace srlv {

struct Cer {
  std::string name;  // e.g. "engine"
  double a = 0;
  double b = 0;
  std::optional<double> se_log;  // standard error of the log fit, for cost bounds; absent where the thesis has none

  double unit_cost_keur(double unit_mass_kg) const;
  // exp(sigmas SE): the factor on the estimate `sigmas` standard errors of the log fit away (the
  // bounds of Eq. 8.1-8.2 at +-1; 1 for a CER without SE).
  double error_factor(double sigmas) const;
};

class CerTable {
 public:
  static CerTable builtin();                    // Table 5.3
  const Cer& get(std::string_view name) const;  // throws InputError for an unknown CER
  const std::vector<Cer>& all() const { return cers_; }
  // The table with every CER's estimate times exp(log_error(cer) SE): the CERs at their bounds
  // (log_error +-1, or 0 to leave one alone) or at a sampled error (a standard normal draw each).
  CerTable with_errors(const std::function<double(const Cer&)>& log_error) const;

 private:
  std::vector<Cer> cers_;
};

}  // namespace srlv
