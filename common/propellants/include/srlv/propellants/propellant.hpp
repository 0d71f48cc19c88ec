#pragma once
// Propellant data: the combustion-chamber state (from NASA CEA tables) and the physical properties a
// stage model needs. One small interface, ChamberData, so that a propellant can come from any source
// of chamber properties; the project ships CEA grids (CeaTable) in data/propellants.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace srlv {

// Combustion-chamber properties that ideal rocket theory needs (thesis section 3.1).
struct ChamberState {
  double temperature_K = 0;           // T_c
  double gamma = 0;                   // isentropic exponent of the chamber gas
  double molar_mass_kg_per_kmol = 0;  // M of the gas phase
};

struct Range {
  double min = 0;
  double max = 0;
  bool contains(double x) const { return x >= min && x <= max; }
};

class ChamberData {
 public:
  virtual ~ChamberData() = default;
  // The chamber state at chamber pressure and oxidiser-to-fuel mass ratio (ignored by a solid).
  // Throws InputError outside the data's ranges.
  virtual ChamberState at(double chamber_pressure_Pa, double mixture_ratio) const = 0;
  virtual Range chamber_pressure_range_Pa() const = 0;
  virtual Range mixture_ratio_range() const = 0;  // {0, 0} for a solid
};

enum class PropellantKind { liquid, solid };

// Which engine length and mass relations of thesis Eq. 3.20-3.21 a liquid propellant uses.
enum class EngineRelations { hydrocarbon, hydrogen };

struct Propellant {
  std::string name;  // as in the config, e.g. "LOX_RP1"
  PropellantKind kind = PropellantKind::liquid;
  // Liquid bipropellants.
  double oxidizer_density_kg_per_m3 = 0;
  double fuel_density_kg_per_m3 = 0;
  double oxidizer_insulation_kg_per_m2 = 0;  // thesis Eq. 3.24
  double fuel_insulation_kg_per_m2 = 0;      // thesis Eq. 3.25
  EngineRelations engine_relations = EngineRelations::hydrocarbon;
  double oxidizer_price_eur_per_kg = 0;  // 2015 euros, for the operations cost (Table 5.6)
  double fuel_price_eur_per_kg = 0;
  // Solid propellants.
  double propellant_density_kg_per_m3 = 0;
  std::shared_ptr<const ChamberData> chamber;
};

// A CEA grid: rows of pc_bar (and of, for a bipropellant) with tc_K, gamma and m_1n, interpolated
// bilinearly (linearly for a solid). The gas-phase molar mass m_1n is the one of P = rho R T / M;
// data/propellants/README.md explains why (and not mw) for the aluminised solid.
class CeaTable final : public ChamberData {
 public:
  CeaTable(std::string_view csv_text, std::string name);
  ChamberState at(double chamber_pressure_Pa, double mixture_ratio) const override;
  Range chamber_pressure_range_Pa() const override;
  Range mixture_ratio_range() const override;

 private:
  std::string name_;
  std::vector<double> pressures_Pa_;
  std::vector<double> mixture_ratios_;  // one value 0 for a solid
  std::vector<ChamberState> grid_;      // [pressure index * mixture count + mixture index]
};

// The propellants a model may use, looked up by name. Built once and passed by const reference.
class PropellantCatalog {
 public:
  // The tables of data/propellants compiled into the program.
  static PropellantCatalog builtin();
  void add(Propellant propellant);
  void replace(Propellant propellant);                 // the one of the same name
  const Propellant& get(std::string_view name) const;  // throws InputError naming the known ones
  const Propellant* find(std::string_view name) const;
  std::vector<std::string> names() const;

 private:
  std::vector<Propellant> propellants_;
};

// Reads one propellant from a table of data/propellants (metadata lines and CEA rows).
Propellant propellant_from_table(std::string_view csv_text, std::string table_name);

}  // namespace srlv
