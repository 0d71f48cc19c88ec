#pragma once
// The validation cases of the cost model that the thesis publishes (section 5.2): the Falcon 9 FT
// of Tables 5.10 and 5.11 (TFU, development and manufacturing by stage, expendable and RTLS) and the
// figures of the text (development cost, price per flight at 20 launches a year, the reusable price
// drop). `srlv validate cost` prints them; the validation tests hold them to tolerances.

#include "srlv/cost/cost_model.hpp"
#include "srlv/validation/vehicle_cases.hpp"

namespace srlv::validation {

// Table 5.11's assumptions: 100 units, 20 launches per year, 4 flights per reusable first stage.
CostParameters table_5_11_parameters(CostConvention convention = CostConvention::thesis);

// The vehicle model of the Falcon 9 cost cases: the inert-mass correction priced on the unmodelled
// equipment (mass_model EQUIPMENT), which is how Table 5.11's TFU comes out.
VehicleModelConstants falcon9_cost_constants(VehicleModelConstants constants);

// Tables 5.10-5.11 and section 5.2's figures under THESIS, then CORRECTED; then section 7.1's
// calibration designs (issue 9) under each.
std::vector<ValidationTable> falcon9_cost_tables(const PropellantCatalog& propellants,
                                                 const VehicleModelConstants& constants);

// One design of section 7.1 from its GTOW and TFUs (k USD FY2018): operations, amortised development
// and average manufacturing, every element taken as one unit a vehicle (right for the one-engine
// designs only) and priced as price_vehicle prices it (ElementPricer), f1 1.1 as chapter 7, the
// propellant at the catalog's LOX/RP-1 prices.
struct CalibrationInputs {
  double gtow_kg = 0, payload_kg = 0;
  int engines_stage1 = 1;
  double tfu_kusd = 0;  // both stages
};
struct CalibrationCost {
  int engines_stage1 = 1;
  double operations_kusd = 0, development_amortized_kusd = 0, manufacturing_kusd = 0;
};
CalibrationCost calibration_case(const CalibrationInputs& inputs, CostConvention convention,
                                 const PropellantCatalog& propellants);

}  // namespace srlv::validation
