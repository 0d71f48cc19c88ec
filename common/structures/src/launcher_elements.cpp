#include "srlv/structures/launcher_elements.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "srlv/core/constants.hpp"

namespace srlv {

double interstage_length_m(double nozzle_or_engine_length_m, double diameter_m, bool solid, bool top_stage) {
  if (top_stage) return nozzle_or_engine_length_m + 0.287 * diameter_m;
  return nozzle_or_engine_length_m + (solid ? 0.1 : 0.2 * diameter_m);
}

double interstage_mass_kg(double interstage_length_m, double diameter_m, bool first_stage) {
  constexpr double k_sm = 1.0;  // classical aluminium-alloy structure, as the thesis fixes it
  const double side_area_m2 = kPi * diameter_m * interstage_length_m;
  const double diameter_ft = kFeetPerMetre * diameter_m;  // DESIGN.md errata: 3.2808, not 3.3208
  return first_stage ? k_sm * 7.7165 * side_area_m2 * std::pow(diameter_ft, 0.4856)
                     : k_sm * 5.5234 * side_area_m2 * std::pow(diameter_ft, 0.5210);
}

double fairing_length_m(double diameter_m) { return 1.1035 * std::pow(diameter_m, 1.6385) + 2.3707; }

double fairing_mass_kg(double fairing_length_m, double diameter_m) {
  return 49.3218 * std::pow(fairing_length_m * diameter_m, 0.9054);
}

double pad_interface_mass_kg(double diameter_m) {
  return 25.736 * kPi * diameter_m * diameter_m / 4.0 * std::pow(kFeetPerMetre * diameter_m, 0.5498);
}

double avionics_mass_kg(double diameter_m, double vehicle_length_m) {
  return 0.25 * (246.76 + 1.3183 * diameter_m * vehicle_length_m);
}

double electrical_power_mass_kg(double avionics_mass_kg) { return 0.3321 * avionics_mass_kg; }

double payload_adapter_mass_kg(double payload_mass_kg) { return 0.00477536 * std::pow(payload_mass_kg, 1.01317); }

double engine_cluster_diameter_m(int engines, double exit_diameter_m) {
  const double d = exit_diameter_m;
  if (engines <= 1) return d;
  // One ring of n touching exits: centre radius d / (2 sin(pi/n)).
  const auto ring_radius = [d](int n) { return n < 2 ? 0.0 : d / (2.0 * std::sin(kPi / n)); };
  double best = 2.0 * ring_radius(engines) + d;
  // A ring of n - 1 around a central exit: the ring at least d from the centre.
  best = std::min(best, 2.0 * std::max(d, ring_radius(engines - 1)) + d);
  // A hexagonal pattern (spacing d) around a central exit: the n lattice points nearest the centre.
  // Their squared distances |i a + j b|^2 / d^2 (a, b 60 degrees apart), sorted once and kept for
  // the 469 nearest (as many as 12 hexagonal rings hold), more exits than any launcher here.
  static const std::vector<double> lattice_r2 = [] {
    constexpr int kRings = 12;
    std::vector<double> r2;
    for (int i = -2 * kRings; i <= 2 * kRings; ++i)
      for (int j = -2 * kRings; j <= 2 * kRings; ++j) r2.push_back(i * i + j * j + i * j);
    std::sort(r2.begin(), r2.end());
    r2.resize(3 * kRings * (kRings + 1) + 1);
    return r2;
  }();
  if (engines > 7 && static_cast<std::size_t>(engines) <= lattice_r2.size())
    best = std::min(best, 2.0 * d * std::sqrt(lattice_r2[static_cast<std::size_t>(engines - 1)]) + d);
  return best;
}

}  // namespace srlv
