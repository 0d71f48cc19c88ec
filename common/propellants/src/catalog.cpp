#include <fmt/format.h>

#include "srlv/core/csv.hpp"
#include "srlv/core/error.hpp"
#include "srlv/data/embedded.hpp"
#include "srlv/propellants/propellant.hpp"

namespace srlv {

Propellant propellant_from_table(std::string_view csv_text, std::string table_name) {
  const CsvTable table(csv_text, table_name);
  Propellant p;
  p.name = table.meta("propellant");
  const auto& kind = table.meta("kind");
  if (kind == "liquid") {
    p.kind = PropellantKind::liquid;
    p.oxidizer_density_kg_per_m3 = table.meta_number("oxidizer_density_kg_per_m3");
    p.fuel_density_kg_per_m3 = table.meta_number("fuel_density_kg_per_m3");
    p.oxidizer_insulation_kg_per_m2 = table.meta_number("oxidizer_insulation_kg_per_m2");
    p.fuel_insulation_kg_per_m2 = table.meta_number("fuel_insulation_kg_per_m2");
    p.oxidizer_price_eur_per_kg = table.meta_number("oxidizer_price_eur_per_kg");
    p.fuel_price_eur_per_kg = table.meta_number("fuel_price_eur_per_kg");
    const auto& relations = table.meta("engine_relations");
    if (relations == "RP1")
      p.engine_relations = EngineRelations::hydrocarbon;
    else if (relations == "LH2")
      p.engine_relations = EngineRelations::hydrogen;
    else
      throw InputError(fmt::format("{}: engine_relations is '{}', not RP1 or LH2", table_name, relations));
  } else if (kind == "solid") {
    p.kind = PropellantKind::solid;
    p.propellant_density_kg_per_m3 = table.meta_number("propellant_density_kg_per_m3");
  } else {
    throw InputError(fmt::format("{}: kind is '{}', not liquid or solid", table_name, kind));
  }
  p.chamber = std::make_shared<CeaTable>(csv_text, std::move(table_name));
  return p;
}

PropellantCatalog PropellantCatalog::builtin() {
  PropellantCatalog catalog;
  for (const auto& file : data::embedded_files())
    if (file.path.starts_with("propellants/") && file.path.ends_with(".csv"))
      catalog.add(propellant_from_table(file.text, std::string(file.path)));
  return catalog;
}

void PropellantCatalog::add(Propellant propellant) {
  if (find(propellant.name)) throw InputError(fmt::format("propellant {} is defined twice", propellant.name));
  propellants_.push_back(std::move(propellant));
}

void PropellantCatalog::replace(Propellant propellant) {
  for (auto& p : propellants_)
    if (p.name == propellant.name) {
      p = std::move(propellant);
      return;
    }
  throw InputError(fmt::format("no propellant {} to replace", propellant.name));
}

const Propellant* PropellantCatalog::find(std::string_view name) const {
  for (const auto& p : propellants_)
    if (p.name == name) return &p;
  return nullptr;
}

const Propellant& PropellantCatalog::get(std::string_view name) const {
  if (const auto* p = find(name)) return *p;
  throw InputError(fmt::format("no propellant data for '{}' (known: {})", name, fmt::join(names(), ", ")));
}

std::vector<std::string> PropellantCatalog::names() const {
  std::vector<std::string> out;
  for (const auto& p : propellants_) out.push_back(p.name);
  return out;
}

}  // namespace srlv
