#pragma once
// The mass of a stage element by element. The elements are those the cost model prices (thesis
// Tables 5.1 and 5.2) plus the structures the mass relations add (intertank, thrust structure, pad
// interface, interstage, reuse hardware), so that the cost model can price each one.

#include <array>
#include <cstddef>
#include <initializer_list>
#include <span>
#include <string_view>

namespace srlv {

enum class Element : std::size_t {
  // Liquid stage (Table 5.2)
  oxidizer_tank,
  fuel_tank,
  pressurant_tank,
  thermal_protection,  // tank insulation, Eq. 3.24-3.25 (cost part S-SS-THM)
  intertank,           // Eq. 3.26 (priced as a skirt, S-SS-SKI)
  thrust_structure,    // thrust cone, S-SS-TRC
  engines,             // all engines of the stage, Eq. 3.21
  thrust_vector_control,
  pressurization_system,
  pipes,
  valves,
  stage_harness,
  // Solid motor (Table 5.1: the casing, including the nozzle)
  motor_case,
  case_insulation,
  nozzle,
  igniter,
  // Structures of the launcher assembly that belong to a stage
  interstage,      // Eq. 3.30; the top stage's is its equipment bay structure
  pad_interface,   // Eq. 3.31, first stage only
  reuse_hardware,  // landing legs, grid fins, cold-gas thrusters: section 3.4
  // Equipment bay of the top stage
  avionics,          // Eq. 3.32
  electrical_power,  // Eq. 3.33
  // The mass an inert-mass correction adds under CorrectionAllocation::unpriced: counted in the
  // stage's inert mass, priced by no CER (thesis Eq. 3.18 adds mass; Table 5.2's TVC,
  // pressurisation, pipes, valves and harness have no mass relation).
  inert_mass_correction,
  count
};

inline constexpr std::size_t kElementCount = static_cast<std::size_t>(Element::count);

std::string_view element_name(Element e);  // snake_case, as in the JSON output

class MassBreakdown {
 public:
  double& operator[](Element e) { return mass_kg_[static_cast<std::size_t>(e)]; }
  double operator[](Element e) const { return mass_kg_[static_cast<std::size_t>(e)]; }
  double total_kg() const;
  double sum_kg(std::initializer_list<Element> elements) const;

 private:
  std::array<double, kElementCount> mass_kg_{};
};

// Where the mass that an inert-mass correction factor adds goes. The factor (1.31862 liquid, 1.3
// solid; thesis section 3.5) calibrates a stage's total inert mass against real stages.
enum class CorrectionAllocation {
  // Every modelled element scaled by the factor: the thesis's reading (its Falcon 9 FT upper-stage
  // flight-unit cost, Table 5.10, is reproduced this way), with no mass on the unmodelled equipment.
  proportional,
  // The modelled elements unchanged and the added mass given to the equipment the relations leave
  // out (TVC, pressurisation, pipes, valves, harness), so that the cost model prices that equipment.
  // No source gives the split or says that the thesis priced it.
  equipment,
  // The modelled elements unchanged and the added mass in Element::inert_mass_correction, which the
  // cost model does not price: what the thesis's cost results imply (its stage flight-unit costs are
  // those of the modelled elements at their uncorrected mass). The default.
  unpriced,
};

struct EquipmentShare {
  Element element;
  double share;  // of the added mass; the shares of a stage kind sum to 1
};

// Multiplies the sum of the modelled elements by `factor`, allocating the added mass as told.
void apply_inert_mass_correction(MassBreakdown& masses, double factor, std::initializer_list<Element> modelled,
                                 CorrectionAllocation allocation, std::span<const EquipmentShare> shares);

}  // namespace srlv
