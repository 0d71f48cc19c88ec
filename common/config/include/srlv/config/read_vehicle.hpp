#pragma once
// From a config to the value types of the vehicle model: the design (every parameter the vehicle
// needs must be fixed) and the model constants (defaults of the code, overridden by the config).
// Every check names the file, line and field of the offending value.

#include "srlv/config/document.hpp"
#include "srlv/propellants/propellant.hpp"
#include "srlv/vehicle/design.hpp"

namespace srlv::config {

VehicleModelConstants read_model_constants(const Document& doc);

// The vehicle design of a config whose vehicle parameters are all fixed. Checks the physical ranges:
// positive sizes and times, exit pressure below chamber pressure, exit diameter within the stage,
// chamber pressure and mixture ratio within the propellant data, a propellant that suits the kind.
VehicleDesign read_vehicle_design(const Document& doc, const PropellantCatalog& propellants);

// The reuse block alone (mode, reserved propellant, reuse hardware): fixed fields only, so it reads
// from a problem with free parameters too.
ReuseDesign read_reuse(const Document& doc);

}  // namespace srlv::config
