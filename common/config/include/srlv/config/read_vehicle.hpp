#pragma once
// From a config to the value types of the vehicle model: the design (every parameter the vehicle
// needs must be fixed) and the model constants (defaults of the code, overridden by the config).
// Every check names the file, line and field of the offending value.

#include "srlv/config/document.hpp"
#include "srlv/propellants/propellant.hpp"
#include "srlv/vehicle/design.hpp"

namespace srlv::config {

VehicleModelConstants read_model_constants(const Document& doc);

// refused: a design to build, every parameter fixed. mid_range: a problem to optimise, whose free
// parameters read as the middle of their ranges (placeholders for each candidate's values).
enum class FreeParameters { refused, mid_range };

// The vehicle design of a config. With every parameter fixed, checks the physical ranges: positive
// sizes and times, exit pressure below chamber pressure, chamber pressure and mixture ratio within
// the propellant data, and the design rules (design_rules.hpp: nozzles that fit). With mid_range,
// only what the config must say (kind, propellant, engines, every parameter a stage needs).
VehicleDesign read_vehicle_design(const Document& doc, const PropellantCatalog& propellants,
                                  FreeParameters free = FreeParameters::refused);

// The reuse block alone (mode, reserved propellant, reuse hardware): fixed fields only, so it reads
// from a problem with free parameters too.
ReuseDesign read_reuse(const Document& doc);

}  // namespace srlv::config
