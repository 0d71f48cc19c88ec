#pragma once
// Osculating orbit of an inertial state (two-body, about the Earth's centre).

#include "srlv/environment/earth.hpp"

namespace srlv {

struct OrbitalElements {
  double semi_major_axis_m = 0;  // negative for a hyperbola
  double eccentricity = 0;
  double inclination_rad = 0;
  double periapsis_altitude_m = 0;
  double apoapsis_altitude_m = 0;
};

OrbitalElements osculating_elements(const EarthModel& earth, const Vec3& r_m, const Vec3& v_mps);

}  // namespace srlv
