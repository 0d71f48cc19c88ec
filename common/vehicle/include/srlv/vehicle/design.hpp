#pragma once
// The design of a launch vehicle: what the config fixes or the optimiser chooses (thesis Table 3.1),
// in SI units. Guidance and return-trajectory parameters join it with the flight model.

#include <string>
#include <vector>

#include "srlv/propulsion/ideal_rocket.hpp"
#include "srlv/structures/liquid_stage.hpp"
#include "srlv/structures/mass_breakdown.hpp"
#include "srlv/structures/solid_motor.hpp"

namespace srlv {

enum class StageKind { liquid, solid };
enum class ReuseMode { expendable, rtls, drl };

struct StageDesign {
  StageKind kind = StageKind::liquid;
  std::string propellant;  // a name of the PropellantCatalog, e.g. "LOX_RP1"
  int engines = 1;
  double chamber_pressure_Pa = 0;
  double exit_pressure_Pa = 0;
  double diameter_m = 0;
  double exit_diameter_m = 0;
  double burn_time_s = 0;  // a reusable first stage: the time to burn all its propellant
  double coast_time_s = 0;
  double mixture_ratio = 0;            // O/F by mass, liquid stages
  bool thrust_vector_control = false;  // solid motors; liquid engines always gimbal
};

struct ReuseDesign {
  ReuseMode mode = ReuseMode::expendable;
  double reserved_propellant_fraction = 0;  // of the first stage's propellant, kept for the return
  double hardware_mass_fraction = 0.10;     // of the first stage's inert mass, thesis section 3.4
};

struct VehicleDesign {
  std::vector<StageDesign> stages;  // bottom first
  double payload_mass_kg = 0;
  ReuseDesign reuse;
};

// Reserved propellant of a reusable first stage when the config does not set it: 10 % for a
// downrange landing, 17 % for a return to the launch site (thesis Table 6.2).
double default_reserved_propellant_fraction(ReuseMode mode);

// Model uncertainty factors (issue 12, config `model_factors`): multipliers of the model's results
// for every stage, applied where each quantity is computed so that what depends on it follows: the
// engine's vacuum thrust and Isp (EngineFactors: mass flow, propellant, engine and thrust-structure
// masses), the stage body and nozzle lengths (interstage, vehicle length, avionics, aerodynamics)
// and the stage's element masses (reuse hardware, GTOW, the masses the cost model prices). 1: the
// model as validated; the sensitivity analysis moves them by the model's validation errors.
struct ModelFactors {
  EngineFactors engine;
  double stage_length = 1.0;
  double stage_inert_mass = 1.0;
};

// Every constant of the vehicle model; each default carries its source where it is declared.
struct VehicleModelConstants {
  ModelFactors factors;
  PropulsionConstants propulsion;
  LiquidStageConstants liquid;
  SolidMotorConstants solid;
  CorrectionAllocation correction_allocation = CorrectionAllocation::unpriced;
  // With CorrectionAllocation::equipment, the shares of the added mass. No source gives this split:
  // equal shares over the equipment that the liquid-stage relations leave out, and, for a solid
  // motor, its harness, the one element of Table 5.1 its relations leave out.
  std::vector<EquipmentShare> liquid_equipment = {{Element::thrust_vector_control, 1.0 / 6},
                                                  {Element::pressurization_system, 1.0 / 6},
                                                  {Element::pressurant_tank, 1.0 / 6},
                                                  {Element::pipes, 1.0 / 6},
                                                  {Element::valves, 1.0 / 6},
                                                  {Element::stage_harness, 1.0 / 6}};
  std::vector<EquipmentShare> solid_equipment = {{Element::stage_harness, 1.0}};
};

}  // namespace srlv
