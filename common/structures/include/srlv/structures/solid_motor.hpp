#pragma once
// Geometry and mass of a solid rocket motor (thesis section 3.2.1, Eq. 3.11-3.16, Table 6.1).
//
// The thesis adopts van Kesteren's mass model without printing it. The relations here use the inputs
// of Table 6.1 and are, each, a plain structural estimate:
// - case: a filament-wound cylinder of the length of Eq. 3.14 closed by two hemispherical domes, its
//   wall the pressure-vessel thickness t = p_c SF D / (2 sigma) (thin-wall hoop stress, the relation
//   of Eq. 3.23 applied to the chamber pressure), carbon-fibre composite of Table 6.1;
// - insulation: an EPDM layer of Table 6.1's thickness over the case's inner surface;
// - nozzle: conical convergent and divergent shells (the lengths of Eq. 3.15-3.16) of a given areal
//   density (project assumption, below);
// - igniter: a fraction of the propellant mass (project assumption, below);
// - thrust vector control, when the motor has it: Akin's gimbal relation 237.8 (F/p_c)^0.9375 kg
//   (F in N, p_c in Pa; D. L. Akin, ENAE 791, "Mass Estimating Relations");
// then the whole multiplied by van Kesteren's correction 1.3 (Table 3.7).
// The bell nozzle is shorter than the 15 degree cone of Eq. 3.16: an 80 % bell (Rao; Sutton and
// Biblarz, Rocket Propulsion Elements, section 3.4) is the length correction of Table 3.7.

#include "srlv/structures/mass_breakdown.hpp"

namespace srlv {

struct SolidMotorConstants {
  double fill_factor = 0.95;                   // FF of Eq. 3.14, Table 6.1
  double propellant_diameter_fraction = 0.99;  // propellant starts at 99 % of the case diameter, Table 6.1
  double insulation_thickness_m = 0.003;       // Table 6.1
  double insulation_density_kg_per_m3 = 850;   // EPDM, Table 6.1 (printed kg/m^1: errata)
  double wall_safety_factor = 1.4;             // Table 6.1
  double case_density_kg_per_m3 = 2200;        // carbon-fibre composite, Table 6.1
  double case_allowable_stress_Pa = 800e6;     // carbon-fibre composite, Table 6.1
  double convergent_half_angle_deg = 30;       // beta, Table 6.1
  double divergent_half_angle_deg = 15;        // theta_n, Table 6.1
  // R_u of Eq. 3.16 over the throat radius: 0.382, the downstream throat curvature of a Rao bell
  // (Sutton and Biblarz, section 3.4). Not in the thesis.
  double throat_curvature_radius_ratio = 0.382;
  double bell_length_fraction = 0.8;  // 80 % bell against the 15 degree cone (Rao)
  // Project assumptions, not in the thesis (van Kesteren's relations are not public): a
  // carbon-phenolic liner of about 10 mm at 1450 kg/m^3 with its structural shell, 15 kg/m^2; and a
  // pyrogen igniter of 0.1 % of the propellant mass.
  double nozzle_areal_density_kg_per_m2 = 15.0;
  double igniter_mass_fraction = 0.001;
  double inert_mass_correction = 1.3;  // van Kesteren, thesis Table 3.7
};

struct SolidMotorInput {
  double propellant_mass_kg = 0;  // with the sliver
  double propellant_density_kg_per_m3 = 0;
  double diameter_m = 0;
  double throat_diameter_m = 0;
  double exit_diameter_m = 0;
  double chamber_pressure_Pa = 0;
  double thrust_vac_N = 0;
  bool thrust_vector_control = false;
};

struct SolidMotorSizing {
  double case_length_m = 0;        // Eq. 3.14
  double convergent_length_m = 0;  // Eq. 3.15
  double divergent_length_m = 0;   // Eq. 3.16 with the bell correction
  double case_wall_thickness_m = 0;
  MassBreakdown masses;  // case, insulation, nozzle, igniter, TVC (uncorrected)
};

double convergent_length_m(double diameter_m, double throat_diameter_m, double half_angle_rad);  // Eq. 3.15
double conical_divergent_length_m(double exit_diameter_m, double throat_diameter_m, double curvature_radius_m,
                                  double half_angle_rad);            // Eq. 3.16
double gimbal_mass_kg(double thrust_N, double chamber_pressure_Pa);  // Akin

SolidMotorSizing size_solid_motor(const SolidMotorInput& in, const SolidMotorConstants& c);

}  // namespace srlv
