#pragma once
// From a config to the flight model's inputs: the mission (launch site, azimuth, guidance, target
// orbit, path constraints), the first stage's return plan and the integration settings. Parameters
// the flight needs must be fixed, except the landing-burn start altitude, which, left free, is
// solved for (the stage stops at the ground).

#include "srlv/config/document.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/trajectory/simulate.hpp"
#include "srlv/vehicle/design.hpp"

namespace srlv::config {

struct FlightInputs {
  ::srlv::Mission mission;
  ReturnPlan plan;
  FlightSettings settings;
};

// read: everything the flight needs, the return included; skip: the ascent alone (the return's
// parameters are not read).
enum class ReturnInputs { read, skip };

// With FreeParameters::mid_range (a problem to optimise, or checked before its campaign), free
// parameters read as the middle of their ranges, placeholders for each candidate's values
// (DesignSpace::apply).
FlightInputs read_flight_inputs(const Document& doc, const VehicleDesign& design,
                                ReturnInputs return_inputs = ReturnInputs::read,
                                FreeParameters free = FreeParameters::refused);

// Refuses (ConfigError, file:line) a problem whose flight lacks something it needs to its end, the
// return included; free parameters are taken at mid-range. What the flight reads of the vehicle,
// its reuse mode and first-stage engines, comes from the config directly.
void check_flight_inputs(const Document& doc);

}  // namespace srlv::config
