#pragma once
// Geometry and mass of a liquid stage (thesis section 3.2.2, Eq. 3.17-3.26, Table 6.2).
//
// Tanks: the oxidiser and fuel tanks have the stage diameter and are stacked; their total length
// follows Eq. 3.22 (propellant volumes plus the empty volume of the domes, Figure 3.1, plus ullage).
// Each tank is a cylinder closed by two hemispherical domes, so the tank walls are the stack's side
// plus two spheres; the wall thickness is the pressure-vessel thickness of Eq. 3.23 at the tank
// pressure plus the injector pressure drop (Table 6.2). Insulation follows Eq. 3.24-3.25 over the
// tank stack, the intertank Eq. 3.26, the engines Eq. 3.20-3.21.

#include "srlv/propellants/propellant.hpp"
#include "srlv/structures/mass_breakdown.hpp"

namespace srlv {

struct LiquidStageConstants {
  double ullage_fraction = 0.10;                  // V_ullage of Eq. 3.22 (Castellini [23])
  double wall_safety_factor = 1.4;                // SF_t of Eq. 3.23, Table 6.2
  double tank_pressure_Pa = 4.0e5;                // P_tank, Table 6.2 (Vandamme)
  double injector_pressure_drop_fraction = 0.01;  // of chamber pressure, added to P_tank: Table 6.2
  double tank_density_kg_per_m3 = 2700;           // aluminium 2014-T6, Table 6.2 (printed kg/m^1: errata)
  double tank_allowable_stress_Pa = 400e6;        // aluminium 2014-T6, Table 6.2
  // Eq. 3.26 prints the intertank's area as pi Ds^2. The thesis's own stage values (Table 3.10) are
  // reproduced only with a shorter intertank, a cylinder of length Ds/4 (area pi Ds^2 / 4); with the
  // printed area the upper stages of Table 3.10 come out 30-50 % heavier than the thesis's model.
  double intertank_length_per_diameter = 0.25;
  // The thesis counts a thrust structure in the stage inert mass (section 3.5) but gives no relation:
  // Akin's mass estimating relation, 2.55e-4 kg per newton of thrust (D. L. Akin, ENAE 791 Launch and
  // Entry Vehicle Design, University of Maryland, "Mass Estimating Relations"), the same collection
  // as the insulation relations of Eq. 3.24-3.25.
  double thrust_structure_kg_per_N = 2.55e-4;
  double inert_mass_correction = 1.31862;  // thesis section 3.5 (Table 3.11)
};

struct LiquidStageInput {
  const Propellant* propellant = nullptr;
  double propellant_mass_kg = 0;  // loaded, with K_u
  double mixture_ratio = 0;       // O/F by mass
  double diameter_m = 0;
  int engines = 0;
  double thrust_vac_per_engine_N = 0;
  double chamber_pressure_Pa = 0;
  bool first_stage = false;  // Eq. 3.26 has its own intertank relation for stage 1
};

struct LiquidStageSizing {
  double tank_length_m = 0;    // Eq. 3.22
  double engine_length_m = 0;  // Eq. 3.20, one engine
  double tank_wall_thickness_m = 0;
  MassBreakdown masses;  // tanks, insulation, intertank, thrust structure, engines (uncorrected)
};

double engine_length_m(double thrust_vac_N, EngineRelations relations);                     // Eq. 3.20
double engine_mass_kg(double thrust_vac_N, EngineRelations relations);                      // Eq. 3.21
double intertank_mass_kg(double diameter_m, bool first_stage, double length_per_diameter);  // Eq. 3.26

LiquidStageSizing size_liquid_stage(const LiquidStageInput& in, const LiquidStageConstants& c);

}  // namespace srlv
