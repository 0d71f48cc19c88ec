#pragma once
// US Standard Atmosphere 1976 (COESA 1976, NOAA-S/T 76-1562) from -5 to 1000 km geometric altitude.
// Below 86 km: the standard's defining equations in geopotential altitude (seven layers, R* =
// 8.31432 J/(mol K), M0 = 28.9644 g/mol), with the kinetic temperature's molecular-weight ratio
// between 80 and 86 km (Table 8, interpolated linearly). Above 86 km: the standard's temperature
// profile (elliptical, linear and exponential segments) and fits of its tabulated pressure and
// density (data/environment/us76_above_86km.csv). Above 1000 km: vacuum.
// Speed of sound sqrt(gamma R* T_M / M0) (above 86 km with the kinetic temperature, where the
// standard defines none); viscosity by Sutherland's law.

#include <array>
#include <vector>

namespace srlv {

struct AtmosphereState {
  double temperature_K = 0;  // kinetic
  double pressure_Pa = 0;
  double density_kgpm3 = 0;
  double speed_of_sound_mps = 0;
  double viscosity_Pas = 0;
};

class Us76Atmosphere {
 public:
  Us76Atmosphere();  // reads the high-altitude fits compiled into the program
  AtmosphereState at(double geometric_altitude_m) const;

 private:
  struct Band {
    double from_km;
    std::array<double, 5> coefficients;  // A..E of ln(value) = A z^4 + B z^3 + C z^2 + D z + E
  };
  std::vector<Band> pressure_;
  std::vector<Band> density_;
};

}  // namespace srlv
