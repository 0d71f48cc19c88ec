#pragma once
// Physical constants and unit conversions used across the models. SI inside; conversions at the edges.

namespace srlv {

inline constexpr double kPi = 3.14159265358979323846;

// Standard acceleration of gravity [m/s^2] (3rd CGPM, 1901), g0 of thesis Eq. 3.2.
inline constexpr double kStandardGravity_mps2 = 9.80665;

// Universal gas constant [J/(kmol K)] as thesis Eq. 3.4 uses it (R_A = 8314).
inline constexpr double kUniversalGasConstant_J_per_kmol_K = 8314.0;

// Feet per metre: the mass estimation relations of Castellini (thesis Eq. 3.26, 3.30, 3.31) take the
// stage diameter in feet. (Eq. 3.30 prints 3.3208; DESIGN.md errata: it is 3.2808.)
inline constexpr double kFeetPerMetre = 3.2808;

inline constexpr double kPascalPerBar = 1.0e5;

// Sea-level pressure of the US Standard Atmosphere 1976 [Pa]: where sea-level thrust and Isp are
// quoted, and the lift-off check.
inline constexpr double kSeaLevelPressure_Pa = 101325.0;

constexpr double bar_to_Pa(double bar) { return bar * kPascalPerBar; }
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace srlv
