#include "srlv/cost/operations.hpp"

#include <cmath>

namespace srlv {

double ground_operations_keur(const CostParameters& p, double gtow_Mg, double stages, double learning) {
  const auto& t = p.transcost;
  return p.work_year_eur * 8.0 * std::pow(gtow_Mg, 0.67) * std::pow(p.launches_per_year, -0.9) * std::pow(stages, 0.7) *
         t.fc * t.fv * learning * t.f8 * t.f11_operations / 1000.0;
}

double flight_and_mission_operations_keur(const CostParameters& p, double complexity, double learning) {
  return p.work_year_eur * 20.0 * complexity * std::pow(p.launches_per_year, -0.65) * learning * p.transcost.f8 /
         1000.0;
}

double transport_keur(const CostParameters& p, double gtow_Mg) { return p.transport_eur_per_kg * gtow_Mg; }

double fees_and_insurance_keur(const CostParameters& p, double payload_kg) {
  return p.public_damage_insurance_keur + p.launch_site_fee_keur + p.payload_charge_eur_per_kg * payload_kg / 1000.0;
}

double indirect_operations_keur(const CostParameters& p) {
  return (40.0 * p.subcontracted_share + 24.0) * std::pow(p.launches_per_year, -0.379) * p.work_year_eur / 1000.0;
}

double propellant_keur(double propellant_kg, double mixture_ratio, double fuel_eur_per_kg, double oxidizer_eur_per_kg) {
  const double fuel_kg = propellant_kg / (mixture_ratio + 1.0);
  return (fuel_kg * fuel_eur_per_kg + (propellant_kg - fuel_kg) * oxidizer_eur_per_kg) / 1000.0;
}

}  // namespace srlv
