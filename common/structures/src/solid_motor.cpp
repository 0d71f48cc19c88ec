#include "srlv/structures/solid_motor.hpp"

#include <cmath>

#include "srlv/core/constants.hpp"

namespace srlv {
namespace {

// Lateral area of a conical frustum between two diameters over an axial length.
double frustum_area_m2(double d1_m, double d2_m, double length_m) {
  const double r1 = d1_m / 2, r2 = d2_m / 2;
  return kPi * (r1 + r2) * std::hypot(length_m, r1 - r2);
}

}  // namespace

double convergent_length_m(double diameter_m, double throat_diameter_m, double half_angle_rad) {
  return (diameter_m - throat_diameter_m) / (2.0 * std::sin(half_angle_rad));  // Eq. 3.15 as printed
}

double conical_divergent_length_m(double exit_diameter_m, double throat_diameter_m, double curvature_radius_m,
                                  double half_angle_rad) {
  const double r = curvature_radius_m;
  return r * std::sin(half_angle_rad) +
         (exit_diameter_m - throat_diameter_m - 2.0 * (r - r * std::cos(half_angle_rad))) /
             (2.0 * std::tan(half_angle_rad));
}

double gimbal_mass_kg(double thrust_N, double chamber_pressure_Pa) {
  return 237.8 * std::pow(thrust_N / chamber_pressure_Pa, 0.9375);
}

SolidMotorSizing size_solid_motor(const SolidMotorInput& in, const SolidMotorConstants& c) {
  SolidMotorSizing s;
  const double d = in.diameter_m;
  const double grain_radius_m = c.propellant_diameter_fraction * d / 2.0;
  s.case_length_m = in.propellant_mass_kg / (in.propellant_density_kg_per_m3 * kPi * grain_radius_m * grain_radius_m *
                                             c.fill_factor);  // Eq. 3.14
  s.convergent_length_m = convergent_length_m(d, in.throat_diameter_m, deg_to_rad(c.convergent_half_angle_deg));
  const double curvature_m = c.throat_curvature_radius_ratio * in.throat_diameter_m / 2.0;
  s.divergent_length_m =
      c.bell_length_fraction * conical_divergent_length_m(in.exit_diameter_m, in.throat_diameter_m, curvature_m,
                                                          deg_to_rad(c.divergent_half_angle_deg));
  s.case_wall_thickness_m = in.chamber_pressure_Pa * c.wall_safety_factor * d / (2.0 * c.case_allowable_stress_Pa);

  const double case_area_m2 = kPi * d * s.case_length_m + kPi * d * d;  // cylinder and two hemispherical domes
  auto& m = s.masses;
  m[Element::motor_case] = case_area_m2 * s.case_wall_thickness_m * c.case_density_kg_per_m3;
  m[Element::case_insulation] = case_area_m2 * c.insulation_thickness_m * c.insulation_density_kg_per_m3;
  const double nozzle_area_m2 = frustum_area_m2(d, in.throat_diameter_m, s.convergent_length_m) +
                                frustum_area_m2(in.throat_diameter_m, in.exit_diameter_m, s.divergent_length_m);
  m[Element::nozzle] = c.nozzle_areal_density_kg_per_m2 * nozzle_area_m2;
  m[Element::igniter] = c.igniter_mass_fraction * in.propellant_mass_kg;
  if (in.thrust_vector_control)
    m[Element::thrust_vector_control] = gimbal_mass_kg(in.thrust_vac_N, in.chamber_pressure_Pa);
  return s;
}

}  // namespace srlv
