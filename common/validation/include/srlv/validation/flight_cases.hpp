#pragma once
// The validation case of the flight model that the thesis publishes (section 4.4): the SES-10
// downrange landing of Tables 4.1 and 4.2, our flight beside the mission's and the thesis's values.

#include "srlv/trajectory/simulate.hpp"
#include "srlv/validation/vehicle_cases.hpp"

namespace srlv::validation {

Mission
ses10_mission();  // Table 4.1: KSC LC-39A, 85 deg, 89.5 deg, fairing at 169 s, 80 % from 3 to 15 km, pitch points
ReturnPlan
ses10_plan();  // section 4.4: DRL, re-entry 72 -> 38.5 km on 3 engines, landing on 1, start solved; grid fins

struct Ses10Flight {
  Vehicle vehicle;
  FlightResult flight;
};
Ses10Flight fly_ses10(const PropellantCatalog& propellants, const VehicleModelConstants& constants);

ValidationTable ses10_table(const Ses10Flight& flown);

}  // namespace srlv::validation
