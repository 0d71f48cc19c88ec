#pragma once
// Semi-empirical aerodynamics of a slender body of revolution (a nose or fairing on a cylinder), in
// place of the thesis's Missile DATCOM database, after the project's aerodynamics notes:
// - nose-first (ascent, angle of attack 0-90 deg): axial force from turbulent skin friction with
//   compressibility (Niskanen, OpenRocket technical documentation, 2013, section 3.4; Barrowman
//   1967), nose wave drag of a cone of the nose's fineness (Hoerner, Fluid-Dynamic Drag; Niskanen
//   Appendix B) and base drag (Fleeman, Tactical Missile Design, 2006; power-on on the base area
//   left around the nozzles), times cos^2(alpha); normal force by Jorgensen (NASA TR R-474, 1977):
//   potential sin(2a) cos(a/2) plus viscous crossflow eta C_dc (S_p/S_ref) sin^2(a);
// - base-first (the returning stage, angle of attack near 180 deg): a flat face of stagnation
//   pressure 0.85 q_stag/q (Hoerner, via Niskanen Eq. B.1-B.2) plus the base drag of the leeward
//   end, reduced by retro-propulsion with the thrust coefficient (Jarvinen and Adams 1970; Korzun,
//   Cruz and Braun 2009: about 5 % of the no-jet drag is left for C_T above 1), and optional grid fins.
// Coefficients refer to S_ref = pi d^2 / 4.

namespace srlv {

struct SlenderBody {
  double length_m = 0;
  double diameter_m = 0;
  double nose_length_m = 0;               // fairing or nose cone; 0 for a flat (interstage) end
  double nozzle_exit_area_m2 = 0;         // all nozzles, for the power-on base and the face of base-first flight
  double roughness_m = 10e-6;             // painted surface (Niskanen: 5-20 um)
  double grid_fin_axial_coefficient = 0;  // added to the base-first axial force (0: no grid fins)
  // Fraction of the base-first drag left under retro-thrust at C_T >= 1. 1 (no reduction) is the
  // thesis's model (its Missile DATCOM database has no plume effects); supersonic retro-propulsion
  // data suggest about 0.05 for a central nozzle (aerodynamics notes, section 1.5).
  double retro_drag_floor = 1.0;
};

struct FlowConditions {
  double mach = 0;
  double reynolds_per_m = 0;       // V / nu
  double angle_of_attack_rad = 0;  // 0..pi
  bool thrusting = false;          // power-on base (nose-first) or retro-propulsion (base-first)
  double thrust_coefficient = 0;   // T / (q S_ref), base-first retro-propulsion
};

struct ForceCoefficients {
  double axial = 0;   // along the body, opposing nose-first motion (C_A)
  double normal = 0;  // across the body, toward the side the nose is tilted (C_N)
  double drag = 0;    // along the relative wind (C_D)
  double lift = 0;    // across the relative wind, in the plane of the angle of attack (C_L)
};

ForceCoefficients aerodynamic_coefficients(const SlenderBody& body, const FlowConditions& flow);

// Pieces, exposed for their tests.
double skin_friction_coefficient(double reynolds, double mach, double relative_roughness);
double cone_wave_drag(double mach, double half_angle_rad);
double base_drag(double mach);                 // on the base area
double flat_face_drag(double mach);            // 0.85 q_stag / q
double crossflow_drag(double crossflow_mach);  // C_dc, subcritical circular cylinder
double jorgensen_eta(double fineness);

}  // namespace srlv
