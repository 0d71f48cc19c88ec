#include "srlv/cost/cost_items.hpp"

namespace srlv {

std::vector<CostItem> cost_items(const Vehicle& vehicle, const CostParameters& p) {
  std::vector<CostItem> items;
  const std::size_t top = vehicle.stages.size() - 1;
  const std::size_t vehicle_stage = p.switches().vehicle_items_with_first_stage ? 0 : top;
  const auto add = [&](std::string_view name, std::string_view cer, double mass_kg, std::size_t stage, int units = 1) {
    if (mass_kg > 0) items.push_back({name, cer, mass_kg / units, units, stage, false});
  };
  const auto add_vehicle_level = [&](std::string_view name, std::string_view cer, double mass_kg) {
    if (mass_kg > 0) items.push_back({name, cer, mass_kg, 1, vehicle_stage, true});
  };
  for (std::size_t k = 0; k < vehicle.stages.size(); ++k) {
    const auto& s = vehicle.stages[k];
    const auto& m = s.masses;
    if (s.design.kind == StageKind::solid) {
      // Table 5.3: the casing's CER includes the propellant (and, Table 5.1, the nozzle).
      add("solid_casing", "solid_casing",
          m.sum_kg({Element::motor_case, Element::case_insulation, Element::nozzle, Element::igniter}) +
              s.propellant_mass_kg,
          k);
    }
    add("oxidizer_tank", "oxidizer_tank", m[Element::oxidizer_tank], k);
    add("fuel_tank", "fuel_tank", m[Element::fuel_tank], k);
    add("pressurant_tank", "pressurant_tank", m[Element::pressurant_tank], k);
    add("thrust_structure", "thrust_cone", m[Element::thrust_structure], k);
    add("intertank", "skirt", m[Element::intertank], k);
    add("thermal_protection", "thermal_control", m[Element::thermal_protection], k);
    add("engines", "engine", m[Element::engines], k, s.design.engines);
    add("thrust_vector_control", "thrust_vector_control", m[Element::thrust_vector_control], k);
    add("pressurization_system", "pressurization_system", m[Element::pressurization_system], k);
    add("pipes", "pipes", m[Element::pipes], k);
    add("valves", "valves", m[Element::valves], k);
    add("stage_harness", "stage_harness", m[Element::stage_harness], k);
    if (k == top)
      add_vehicle_level("equipment_bay", "interstage",
                        m[Element::interstage]);  // Eq. 3.27, 3.30: the top stage's "interstage"
    else
      add("interstage", "interstage", m[Element::interstage], k);
    add("pad_interface", "skirt", m[Element::pad_interface], k);
    add("reuse_hardware", "skirt", m[Element::reuse_hardware], k);
    const double avionics_kg = m[Element::avionics];
    add_vehicle_level("comms", "comms", p.avionics_share_comms * avionics_kg);
    add_vehicle_level("data_handling", "data_handling", p.avionics_share_data_handling * avionics_kg);
    add_vehicle_level("gnc", "gnc", p.avionics_share_gnc * avionics_kg);
    add_vehicle_level("avionics_harness", "avionics_harness", p.avionics_share_harness * avionics_kg);
    add_vehicle_level("power", "power", m[Element::electrical_power]);
  }
  add_vehicle_level("payload_adapter", "payload_adapter", vehicle.payload_adapter_mass_kg);
  add_vehicle_level("payload_fairing", "payload_fairing", vehicle.fairing_mass_kg);
  return items;
}

}  // namespace srlv
