#pragma once
// Mass and length relations of the launcher assembly (thesis section 3.3, Eq. 3.27-3.34).
// Masses in kg, lengths and diameters in m.

namespace srlv {

// Interstage length, Eq. 3.27: above a lower stage it covers the stage's nozzle (solid: convergent
// and divergent lengths plus 0.1 m) or engine (liquid: plus 0.2 Ds); on the top stage it is the
// vehicle equipment bay, the nozzle or engine length plus 0.287 Ds.
double interstage_length_m(double nozzle_or_engine_length_m, double diameter_m, bool solid, bool top_stage);

// Interstage mass, Eq. 3.30, with S_int the side area pi Ds L_int and k_sm = 1 (aluminium).
double interstage_mass_kg(double interstage_length_m, double diameter_m, bool first_stage);

double fairing_length_m(double diameter_m);                           // Eq. 3.28
double fairing_mass_kg(double fairing_length_m, double diameter_m);   // Eq. 3.29
double pad_interface_mass_kg(double diameter_m);                      // Eq. 3.31, first stage
double avionics_mass_kg(double diameter_m, double vehicle_length_m);  // Eq. 3.32
double electrical_power_mass_kg(double avionics_mass_kg);             // Eq. 3.33
double payload_adapter_mass_kg(double payload_mass_kg);               // Eq. 3.34

// The diameter of the smallest circle that holds `engines` nozzle exits of `exit_diameter_m`, laid
// out on one ring, on a ring around a central nozzle, or on a hexagonal pattern around a central
// nozzle, whichever is smallest (a project relation: the thesis checks only De <= Ds). One engine:
// its exit diameter; nine: 3.61 De (Falcon 9's octaweb, 8 around 1).
double engine_cluster_diameter_m(int engines, double exit_diameter_m);

}  // namespace srlv
