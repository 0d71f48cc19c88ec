#pragma once
// The vehicle's mass breakdown as the cost model sees it: one item per priced element of Tables 5.1
// and 5.2, with its CER, the mass of one unit and the number of identical units per vehicle (#HW).
// The structures the mass relations add (intertank, pad interface, reuse hardware) are priced with
// the structural CER (section 5.1.1). The vehicle-level items (avionics, power, payload adapter,
// fairing, the equipment-bay structure) belong to the top stage, or, under the THESIS convention,
// to the first stage (ConventionSwitches::vehicle_items_with_first_stage). The mass an inert-mass
// correction adds under CorrectionAllocation::unpriced is not an item.

#include <string_view>
#include <vector>

#include "srlv/cost/cost_parameters.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv {

struct CostItem {
  std::string_view name;  // e.g. "engines"
  std::string_view cer;   // a CER of data/cost/cers.csv
  double unit_mass_kg = 0;
  int units = 1;
  std::size_t stage = 0;       // 0-based: the stage it is priced with
  bool vehicle_level = false;  // avionics, power, adapter, fairing, equipment bay
};

std::vector<CostItem> cost_items(const Vehicle& vehicle, const CostParameters& parameters);

}  // namespace srlv
