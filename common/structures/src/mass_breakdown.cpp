#include "srlv/structures/mass_breakdown.hpp"

#include <numeric>

namespace srlv {

std::string_view element_name(Element e) {
  switch (e) {
    case Element::oxidizer_tank: return "oxidizer_tank";
    case Element::fuel_tank: return "fuel_tank";
    case Element::pressurant_tank: return "pressurant_tank";
    case Element::thermal_protection: return "thermal_protection";
    case Element::intertank: return "intertank";
    case Element::thrust_structure: return "thrust_structure";
    case Element::engines: return "engines";
    case Element::thrust_vector_control: return "thrust_vector_control";
    case Element::pressurization_system: return "pressurization_system";
    case Element::pipes: return "pipes";
    case Element::valves: return "valves";
    case Element::stage_harness: return "stage_harness";
    case Element::motor_case: return "motor_case";
    case Element::case_insulation: return "case_insulation";
    case Element::nozzle: return "nozzle";
    case Element::igniter: return "igniter";
    case Element::interstage: return "interstage";
    case Element::pad_interface: return "pad_interface";
    case Element::reuse_hardware: return "reuse_hardware";
    case Element::avionics: return "avionics";
    case Element::electrical_power: return "electrical_power";
    case Element::inert_mass_correction: return "inert_mass_correction";
    case Element::count: break;
  }
  return "unknown";
}

double MassBreakdown::total_kg() const { return std::accumulate(mass_kg_.begin(), mass_kg_.end(), 0.0); }

double MassBreakdown::sum_kg(std::initializer_list<Element> elements) const {
  double sum = 0;
  for (auto e : elements) sum += (*this)[e];
  return sum;
}

void apply_inert_mass_correction(MassBreakdown& masses, double factor, std::initializer_list<Element> modelled,
                                 CorrectionAllocation allocation, std::span<const EquipmentShare> shares) {
  if (allocation == CorrectionAllocation::proportional) {
    for (auto e : modelled) masses[e] *= factor;
    return;
  }
  const double added_kg = (factor - 1.0) * masses.sum_kg(modelled);
  if (allocation == CorrectionAllocation::unpriced) {
    masses[Element::inert_mass_correction] += added_kg;
    return;
  }
  for (const auto& s : shares) masses[s.element] += s.share * added_kg;
}

}  // namespace srlv
