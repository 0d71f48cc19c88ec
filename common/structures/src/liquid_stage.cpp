#include "srlv/structures/liquid_stage.hpp"

#include <cmath>

#include "srlv/core/constants.hpp"

namespace srlv {

double engine_length_m(double thrust_vac_N, EngineRelations relations) {
  return relations == EngineRelations::hydrocarbon ? 0.1362 * std::pow(thrust_vac_N, 0.2279)
                                                   : 0.1667 * std::pow(thrust_vac_N, 0.2238);
}

double engine_mass_kg(double thrust_vac_N, EngineRelations relations) {
  return relations == EngineRelations::hydrocarbon
             ? 1.104e-3 * thrust_vac_N + 27.702
             : 1.866e-10 * thrust_vac_N * thrust_vac_N + 0.00130 * thrust_vac_N + 77.4;
}

double intertank_mass_kg(double diameter_m, bool first_stage, double length_per_diameter) {
  const double area_m2 = kPi * diameter_m * diameter_m * length_per_diameter;
  const double diameter_ft = kFeetPerMetre * diameter_m;
  return first_stage ? 5.4015 * area_m2 * std::pow(diameter_ft, 0.5169)
                     : 3.8664 * area_m2 * std::pow(diameter_ft, 0.6025);
}

LiquidStageSizing size_liquid_stage(const LiquidStageInput& in, const LiquidStageConstants& c) {
  const Propellant& p = *in.propellant;
  const double d = in.diameter_m;
  const double oxidizer_kg = in.propellant_mass_kg * in.mixture_ratio / (1.0 + in.mixture_ratio);
  const double fuel_kg = in.propellant_mass_kg - oxidizer_kg;
  const double oxidizer_volume_m3 = oxidizer_kg / p.oxidizer_density_kg_per_m3;
  const double fuel_volume_m3 = fuel_kg / p.fuel_density_kg_per_m3;
  const double dome_volume_m3 = kPi * d * d * d / 6.0;
  const double section_m2 = kPi * d * d / 4.0;

  LiquidStageSizing s;
  s.tank_length_m =
      (oxidizer_volume_m3 + fuel_volume_m3 + dome_volume_m3) * (1.0 + c.ullage_fraction) / section_m2;  // Eq. 3.22
  s.engine_length_m = engine_length_m(in.thrust_vac_per_engine_N, p.engine_relations);

  // Each tank takes the share of the stack that its volume takes.
  const double oxidizer_share = oxidizer_volume_m3 / (oxidizer_volume_m3 + fuel_volume_m3);
  const double tank_pressure_Pa = c.tank_pressure_Pa + c.injector_pressure_drop_fraction * in.chamber_pressure_Pa;
  s.tank_wall_thickness_m =
      tank_pressure_Pa * c.wall_safety_factor * d / (2.0 * c.tank_allowable_stress_Pa);  // Eq. 3.23
  // Each tank a cylinder closed by two hemispherical domes (a sphere's area per tank). Re-read for
  // small upper stages (issue 9): one dome pair for the whole stack, as Eq. 3.22's volume term and
  // Eq. 3.24's area might suggest, would make a 1.8 m, 9 t upper stage's modelled mass about 20 %
  // lighter, but the thesis's own model values of Table 3.10 refute it (Zenit stage 3 -4 % -> -26 %,
  // Ariane 5 stage 2 -5 % -> -28 %, Centaur +10 % -> -2 %); Eq. 3.20-3.27 give no other reading
  // that separates small stages from large ones, so the relations stay as printed.
  const double sphere_m2 = kPi * d * d;
  const auto tank_wall_area_m2 = [&](double share) { return kPi * d * s.tank_length_m * share + sphere_m2; };
  const double wall_kg_per_m2 = s.tank_wall_thickness_m * c.tank_density_kg_per_m3;

  auto& m = s.masses;
  m[Element::oxidizer_tank] = wall_kg_per_m2 * tank_wall_area_m2(oxidizer_share);
  m[Element::fuel_tank] = wall_kg_per_m2 * tank_wall_area_m2(1.0 - oxidizer_share);
  const double insulated_area_m2 = kPi * d * s.tank_length_m + sphere_m2;  // Eq. 3.24-3.25, over the tank stack
  m[Element::thermal_protection] = (p.oxidizer_insulation_kg_per_m2 + p.fuel_insulation_kg_per_m2) * insulated_area_m2;
  m[Element::intertank] = intertank_mass_kg(d, in.first_stage, c.intertank_length_per_diameter);
  const double thrust_vac_N = in.engines * in.thrust_vac_per_engine_N;
  m[Element::thrust_structure] = c.thrust_structure_kg_per_N * thrust_vac_N;
  m[Element::engines] = in.engines * engine_mass_kg(in.thrust_vac_per_engine_N, p.engine_relations);
  return s;
}

}  // namespace srlv
