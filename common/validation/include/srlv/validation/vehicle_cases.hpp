#pragma once
// The validation cases of the vehicle model that the thesis publishes (section 3.5): the solid motors
// of Table 3.3, the liquid engines of Tables 3.4 and 3.8, the liquid stages of Table 3.10 and the
// reusable Falcon 9 FT of Table 3.15. For each figure: the actual value (literature), the thesis's
// model value and ours, from the design parameters of the thesis's tables (data/validation).
// `srlv validate vehicle` prints them; the validation tests hold them to tolerances.

#include <optional>
#include <string>
#include <vector>

#include "srlv/core/statistics.hpp"
#include "srlv/propellants/propellant.hpp"
#include "srlv/vehicle/design.hpp"

namespace srlv::validation {

struct Comparison {
  std::string case_name;         // e.g. "Merlin 1D"
  std::optional<double> actual;  // literature; absent where the thesis has none
  double thesis = 0;             // the thesis's model value
  double ours = 0;
};

struct Figure {
  std::string quantity;  // e.g. "corrected vacuum thrust"
  std::string unit;
  std::vector<Comparison> rows;
  std::string statistics_key;  // the quantity in data/validation/table_statistics.csv, if any
};

struct ValidationTable {
  std::string title;             // e.g. "Table 3.4: liquid rocket engine propulsion"
  std::string statistics_table;  // e.g. "3.6", empty when the thesis gives none
  std::vector<Figure> figures;
  std::string note;  // what a reader should know to read the comparison
};

// Thesis statistics of a figure (mu, E, sigma), from table_statistics.csv.
std::optional<ErrorStatistics> thesis_statistics(const std::string& table, const std::string& key);

// Our statistics against the actual values of the rows that have one.
std::optional<ErrorStatistics> our_statistics(const Figure& figure);

ValidationTable solid_motor_propulsion(const PropellantCatalog& propellants, const VehicleModelConstants& constants);
ValidationTable liquid_engine_propulsion(const PropellantCatalog& propellants, const VehicleModelConstants& constants);
ValidationTable liquid_engine_length_and_mass(const PropellantCatalog& propellants,
                                              const VehicleModelConstants& constants);
// Stage length and inert mass before the 1.31862 correction (the thesis's Table 3.10 is uncorrected,
// Table 3.11's mu of -24.2 % is what the correction removes). Lower stages include their interstage;
// the top stages are bare stages (their equipment bay belongs to a vehicle).
ValidationTable liquid_stages(const PropellantCatalog& propellants, const VehicleModelConstants& constants);

// The expendable and RTLS Falcon 9 FT of Table 3.15: first-stage inert mass and the ideal delta-V of
// each stage's ascent burn (vacuum Isp; the RTLS first stage keeps its reserved propellant).
ValidationTable reusable_falcon9(const PropellantCatalog& propellants, const VehicleModelConstants& constants);

// The Falcon 9 FT of Table 4.1 (data/validation/falcon9_ft_design.csv) with a payload and reuse.
VehicleDesign falcon9_ft(double payload_kg, ReuseMode mode, double reserved_fraction);
ReuseMode reuse_mode_named(const std::string& name);  // "EXPENDABLE", "RTLS", "DRL"

std::vector<ValidationTable> all_vehicle_tables(const PropellantCatalog& propellants,
                                                const VehicleModelConstants& constants);

}  // namespace srlv::validation
