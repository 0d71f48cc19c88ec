#include "srlv/cost/development.hpp"

#include <cmath>

#include "srlv/cost/learning.hpp"

namespace srlv {

ElementDevelopment element_development(double tfu_unit_keur, int units, const CostParameters& p) {
  ElementDevelopment d;
  d.fm1 = tfu_unit_keur;  // Eq. C.1 "FM1 = TFU - M/PA%": M&PA is not in the CERs' TFU; it is added on top (Eq. C.4)
  d.eng = p.design_development_t1 * d.fm1;
  d.mait = d.fm1 * (p.system_test_hardware_t1 + units * mean_unit_factor(1, units, p.development_learning_factor));
  d.mpa = (d.mait + d.eng) * p.management_product_assurance;
  return d;
}

double development_factor(const CostParameters& p, ReuseMode mode, std::size_t stages) {
  const auto& t = p.transcost;
  // f0 = 1.04^N, N the stages (section 5.1.2); the thesis's own numbers take N = 2 whatever the stages.
  const double n = p.switches().f0_of_two_stages ? 2.0 : static_cast<double>(stages);
  const double f0 = std::pow(1.04, n);
  return p.profit_retention_factor * f0 * p.f1_for(mode) * t.f3 * t.f10_development * t.f11_development;
}

double manufacturing_factor(const CostParameters& p) {
  return p.profit_retention_factor * p.transcost.f10_manufacturing * p.transcost.f11_manufacturing;
}

double manufacturing_learning(int units, long vehicles, const CostParameters& p) {
  return p.learning_mode == LearningMode::average ? mean_unit_factor(1, units * vehicles, p.learning_factor)
                                                  : last_set_learning(units, vehicles, p);
}

double last_set_learning(int units, long vehicles, const CostParameters& p) {
  const long last = units * vehicles;
  return mean_unit_factor(last - units + 1, last, p.learning_factor);
}

double element_manufacturing_per_vehicle(double fm1_keur, int units, long vehicles, const CostParameters& p) {
  return units * fm1_keur * manufacturing_learning(units, vehicles, p);
}

}  // namespace srlv
