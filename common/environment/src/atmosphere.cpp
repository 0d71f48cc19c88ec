#include "srlv/environment/atmosphere.hpp"

#include <cmath>
#include <iterator>

#include "srlv/core/constants.hpp"
#include "srlv/core/csv.hpp"
#include "srlv/data/embedded.hpp"

namespace srlv {
namespace {

// Constants of the standard (COESA 1976, Table 2 and section 1.2).
constexpr double kEarthRadiusUs76_m = 6356766.0;  // r0, for geopotential altitude
constexpr double kGasConstant = 8.31432;          // R*, J/(mol K)
constexpr double kMolarMassSeaLevel = 0.0289644;  // M0, kg/mol
constexpr double kGamma = 1.4;
constexpr double kGM_over_R = kStandardGravity_mps2 * kMolarMassSeaLevel / kGasConstant;  // K/m

struct Layer {
  double base_m;  // geopotential
  double lapse_K_per_m;
  double base_temperature_K;
  double base_pressure_Pa;
};
// Table 4 of the standard.
constexpr Layer kLayers[] = {{0, -6.5e-3, 288.15, 101325.0},    {11000, 0.0, 216.65, 22632.06},
                             {20000, 1.0e-3, 216.65, 5474.889}, {32000, 2.8e-3, 228.65, 868.0187},
                             {47000, 0.0, 270.65, 110.9063},    {51000, -2.8e-3, 270.65, 66.93887},
                             {71000, -2.0e-3, 214.65, 3.956420}};

double sutherland_viscosity(double temperature_K) {
  return 1.458e-6 * temperature_K * std::sqrt(temperature_K) / (temperature_K + 110.4);
}

// Kinetic temperature above 86 km, geometric altitude in km (section 1.2.5 of the standard).
double high_temperature_K(double z_km) {
  if (z_km < 91.0) return 186.8673;
  if (z_km < 110.0) {
    const double x = (z_km - 91.0) / -19.9429;
    return 263.1905 - 76.3232 * std::sqrt(std::max(0.0, 1.0 - x * x));
  }
  if (z_km < 120.0) return 240.0 + 12.0 * (z_km - 110.0);
  const double r0_km = kEarthRadiusUs76_m / 1000.0;
  const double xi = (z_km - 120.0) * (r0_km + 120.0) / (r0_km + z_km);
  return 1000.0 - (1000.0 - 360.0) * std::exp(-0.01875 * xi);
}

}  // namespace

Us76Atmosphere::Us76Atmosphere() {
  const char* path = "environment/us76_above_86km.csv";
  const CsvTable t(data::embedded_file(path), path);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    Band b{t.number(r, "z_km"),
           {t.number(r, "a"), t.number(r, "b"), t.number(r, "c"), t.number(r, "d"), t.number(r, "e")}};
    (t.cell(r, "quantity") == "p" ? pressure_ : density_).push_back(b);
  }
}

AtmosphereState Us76Atmosphere::at(double z_m) const {
  AtmosphereState s;
  if (z_m < 86000.0) {
    const double h = kEarthRadiusUs76_m * z_m / (kEarthRadiusUs76_m + z_m);  // geopotential
    std::size_t i = 0;
    while (i + 1 < std::size(kLayers) && h >= kLayers[i + 1].base_m) ++i;
    const Layer& l = kLayers[i];
    const double molecular_temperature = l.base_temperature_K + l.lapse_K_per_m * (h - l.base_m);
    s.pressure_Pa =
        l.lapse_K_per_m == 0.0
            ? l.base_pressure_Pa * std::exp(-kGM_over_R * (h - l.base_m) / l.base_temperature_K)
            : l.base_pressure_Pa * std::pow(l.base_temperature_K / molecular_temperature, kGM_over_R / l.lapse_K_per_m);
    s.density_kgpm3 = s.pressure_Pa * kMolarMassSeaLevel / (kGasConstant * molecular_temperature);
    s.speed_of_sound_mps = std::sqrt(kGamma * kGasConstant * molecular_temperature / kMolarMassSeaLevel);
    // M/M0 falls from 1 at 80 km to 0.999579 at 86 km (Table 8).
    const double weight_ratio = z_m <= 80000.0 ? 1.0 : 1.0 - (1.0 - 0.999579) * (z_m - 80000.0) / 6000.0;
    s.temperature_K = molecular_temperature * weight_ratio;
  } else if (z_m <= 1.0e6) {
    const double z_km = z_m / 1000.0;
    const auto evaluate = [z_km](const std::vector<Band>& bands) {
      std::size_t i = 0;
      while (i + 1 < bands.size() && z_km >= bands[i + 1].from_km) ++i;
      const auto& c = bands[i].coefficients;
      return std::exp((((c[0] * z_km + c[1]) * z_km + c[2]) * z_km + c[3]) * z_km + c[4]);
    };
    s.temperature_K = high_temperature_K(z_km);
    s.pressure_Pa = evaluate(pressure_);
    s.density_kgpm3 = evaluate(density_);
    s.speed_of_sound_mps = std::sqrt(kGamma * kGasConstant * s.temperature_K / kMolarMassSeaLevel);
  } else {
    s.temperature_K = 1000.0;
    s.speed_of_sound_mps = std::sqrt(kGamma * kGasConstant * 1000.0 / kMolarMassSeaLevel);
  }
  s.viscosity_Pas = sutherland_viscosity(s.temperature_K);
  return s;
}

}  // namespace srlv
