#pragma once
// The launch vehicle built from a design (thesis chapter 3): per stage its propulsion, geometry and
// element masses; for the vehicle its fairing, payload adapter, length and gross take-off weight.
//
// Data flow: StageDesign -> chamber state (propellant table) -> ideal rocket (one engine) ->
// propellant mass -> stage body (liquid tanks and engines, or solid motor) -> interstage (the top
// stage: equipment bay structure) and pad interface -> inert-mass correction -> vehicle assembly
// (fairing, avionics and power in the equipment bay, payload adapter) -> reuse hardware.

#include <optional>
#include <string>
#include <vector>

#include "srlv/core/error.hpp"
#include "srlv/propellants/propellant.hpp"
#include "srlv/vehicle/design.hpp"

namespace srlv {

struct Stage {
  StageDesign design;
  EnginePerformance engine;           // one engine or motor
  double thrust_vac_N = 0;            // all engines
  double mass_flow_kgps = 0;          // all engines
  double propellant_mass_kg = 0;      // loaded, with K_u or the sliver
  double reserved_propellant_kg = 0;  // of it, kept for the return of a reusable first stage
  double body_length_m = 0;           // tanks and engine (Eq. 3.17) or motor (Eq. 3.11)
  double interstage_length_m = 0;     // Eq. 3.27; the top stage: its equipment bay
  double nozzle_length_m = 0;         // liquid: engine length (Eq. 3.20); solid: convergent + divergent
  MassBreakdown masses;

  double length_m() const { return body_length_m + interstage_length_m; }
  double inert_mass_kg() const { return masses.total_kg(); }
  double wet_mass_kg() const { return inert_mass_kg() + propellant_mass_kg; }
  double thrust_N(double ambient_pressure_Pa) const { return design.engines * engine.thrust_N(ambient_pressure_Pa); }
};

struct Vehicle {
  std::vector<Stage> stages;  // bottom first
  double payload_mass_kg = 0;
  double payload_adapter_mass_kg = 0;
  double fairing_length_m = 0;
  double fairing_mass_kg = 0;
  double length_m = 0;  // stages with interstages and the fairing
  double gtow_kg = 0;
  ReuseDesign reuse;

  double inert_mass_kg() const;  // stages, fairing and payload adapter
};

enum class Interstage { included, omitted };

struct StagePosition {
  bool first = false;
  bool top = false;
};

// One stage with its interstage (or, for the top stage, its equipment bay structure) and, for the
// first stage, its pad interface; the inert-mass correction applied. Avionics and reuse hardware are
// added by build_vehicle. An omitted interstage serves the validation of bare stages (Table 3.10).
Outcome<Stage> build_stage(const StageDesign& design, StagePosition position, const PropellantCatalog& propellants,
                           const VehicleModelConstants& constants, Interstage interstage = Interstage::included);

// The thesis's constraint De <= Ds broken by the bottom stage: its single nozzle wider than the stage
// (legal, real motors have it: Orion 50S XL, 1.422 m on a 1.275 m stage). The optimiser keeps the
// constraint and scores such a candidate infeasible, with these words as its reason; a fixed design
// only warns. Empty when the constraint holds, else why not.
std::optional<std::string> bottom_nozzle_wider_than_stage(const VehicleDesign& design);

// What is legal but unusual in a design, for a fixed design's report (bottom_nozzle_wider_than_stage).
std::vector<std::string> vehicle_warnings(const VehicleDesign& design);

// The whole vehicle. A design the models cannot build (a nozzle that does not expand, a chamber
// state outside the propellant data, no propellant) is infeasible with a reason.
Outcome<Vehicle> build_vehicle(const VehicleDesign& design, const PropellantCatalog& propellants,
                               const VehicleModelConstants& constants);

}  // namespace srlv
