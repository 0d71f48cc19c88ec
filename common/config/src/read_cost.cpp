#include "srlv/config/read_cost.hpp"

#include <fmt/format.h>

#include <cmath>

#include "srlv/core/error.hpp"
#include "srlv/cost/money.hpp"

namespace srlv::config {
namespace {

FieldPath cost_field(std::string_view name) { return {{"cost"}, {name}}; }

void set_positive(const Document& doc, std::string_view name, bool has, double value, double& target) {
  if (!has) return;
  if (!std::isfinite(value) || value <= 0) doc.fail(cost_field(name), fmt::format("must be positive, not {}", value));
  target = value;
}

void set_non_negative(const Document& doc, std::string_view name, bool has, double value, double& target) {
  if (!has) return;
  if (!std::isfinite(value) || value < 0)
    doc.fail(cost_field(name), fmt::format("must not be negative, not {}", value));
  target = value;
}

void set_fraction(const Document& doc, const FieldPath& path, bool has, double value, double& target,
                  bool closed_at_one) {
  if (!has) return;
  const bool ok = closed_at_one ? (value > 0 && value <= 1) : (value >= 0 && value <= 1);
  if (!std::isfinite(value) || !ok)
    doc.fail(path, fmt::format("must be in {}0, 1], not {}", closed_at_one ? "(" : "[", value));
  target = value;
}

}  // namespace

CostParameters read_cost_parameters(const Document& doc) {
  CostParameters p;
  const auto& c = doc.config().cost();
  set_positive(doc, "launches_per_year", c.has_launches_per_year(), c.launches_per_year(), p.launches_per_year);
  if (c.has_total_launches()) {
    if (c.total_launches() < 1)
      doc.fail(cost_field("total_launches"), fmt::format("must be at least 1, not {}", c.total_launches()));
    p.total_launches = c.total_launches();
  }
  if (c.has_first_stage_reuses()) {
    if (c.first_stage_reuses() < 1)
      doc.fail(cost_field("first_stage_reuses"), fmt::format("must be at least 1, not {}", c.first_stage_reuses()));
    p.first_stage_reuses = c.first_stage_reuses();
  }
  if (p.first_stage_reuses > p.total_launches)
    doc.fail(cost_field(c.has_first_stage_reuses() ? "first_stage_reuses" : "total_launches"),
             fmt::format("{} flights per first stage is more than the {} launches of the programme",
                         p.first_stage_reuses, p.total_launches));
  set_fraction(doc, cost_field("learning_factor"), c.has_learning_factor(), c.learning_factor(), p.learning_factor,
               true);
  set_fraction(doc, cost_field("development_learning_factor"), c.has_development_learning_factor(),
               c.development_learning_factor(), p.development_learning_factor, true);
  if (c.has_convention()) {
    if (c.convention() == COST_CONVENTION_UNSET) doc.fail(cost_field("convention"), "must be CORRECTED or THESIS");
    p.convention = c.convention() == THESIS ? ::srlv::CostConvention::thesis : ::srlv::CostConvention::corrected;
  }
  if (c.has_learning_mode())
    p.learning_mode = c.learning_mode() == NTH ? ::srlv::LearningMode::nth : ::srlv::LearningMode::average;
  set_fraction(doc, cost_field("management_product_assurance"), c.has_management_product_assurance(),
               c.management_product_assurance(), p.management_product_assurance, false);
  set_positive(doc, "profit_retention_factor", c.has_profit_retention_factor(), c.profit_retention_factor(),
               p.profit_retention_factor);
  set_non_negative(doc, "design_development_t1", c.has_design_development_t1(), c.design_development_t1(),
                   p.design_development_t1);
  set_non_negative(doc, "system_test_hardware_t1", c.has_system_test_hardware_t1(), c.system_test_hardware_t1(),
                   p.system_test_hardware_t1);
  set_positive(doc, "work_year_eur", c.has_work_year_eur(), c.work_year_eur(), p.work_year_eur);
  if (c.has_vehicle_complexity_per_stage()) {
    double q = 0;
    set_positive(doc, "vehicle_complexity_per_stage", true, c.vehicle_complexity_per_stage(), q);
    p.vehicle_complexity_per_stage = q;
  }
  set_non_negative(doc, "public_damage_insurance_keur", c.has_public_damage_insurance_keur(),
                   c.public_damage_insurance_keur(), p.public_damage_insurance_keur);
  set_non_negative(doc, "launch_site_fee_keur", c.has_launch_site_fee_keur(), c.launch_site_fee_keur(),
                   p.launch_site_fee_keur);
  set_non_negative(doc, "payload_charge_eur_per_kg", c.has_payload_charge_eur_per_kg(), c.payload_charge_eur_per_kg(),
                   p.payload_charge_eur_per_kg);
  set_non_negative(doc, "transport_eur_per_kg", c.has_transport_eur_per_kg(), c.transport_eur_per_kg(),
                   p.transport_eur_per_kg);
  set_fraction(doc, cost_field("subcontracted_share"), c.has_subcontracted_share(), c.subcontracted_share(),
               p.subcontracted_share, false);
  set_non_negative(doc, "profit_margin", c.has_profit_margin(), c.profit_margin(), p.profit_margin);
  if (c.has_recovery_fraction()) {
    double f = 0;
    set_non_negative(doc, "recovery_fraction", true, c.recovery_fraction(), f);
    p.recovery_fraction = f;
  }
  if (c.has_refurbishment_fraction()) {
    double f = 0;
    set_non_negative(doc, "refurbishment_fraction", true, c.refurbishment_fraction(), f);
    p.refurbishment_fraction = f;
  }
  set_fraction(doc, cost_field("avionics_share_comms"), c.has_avionics_share_comms(), c.avionics_share_comms(),
               p.avionics_share_comms, false);
  set_fraction(doc, cost_field("avionics_share_data_handling"), c.has_avionics_share_data_handling(),
               c.avionics_share_data_handling(), p.avionics_share_data_handling, false);
  set_fraction(doc, cost_field("avionics_share_gnc"), c.has_avionics_share_gnc(), c.avionics_share_gnc(),
               p.avionics_share_gnc, false);
  set_fraction(doc, cost_field("avionics_share_harness"), c.has_avionics_share_harness(), c.avionics_share_harness(),
               p.avionics_share_harness, false);
  const double shares =
      p.avionics_share_comms + p.avionics_share_data_handling + p.avionics_share_gnc + p.avionics_share_harness;
  if (std::abs(shares - 1.0) > 1e-9) doc.fail({{"cost"}}, fmt::format("the avionics shares sum to {}, not 1", shares));

  const auto& tc = c.transcost();
  auto& t = p.transcost;
  const auto factor = [&](std::string_view name, bool has, double value, double& target) {
    if (!has) return;
    if (!std::isfinite(value) || value <= 0)
      doc.fail({{"cost"}, {"transcost"}, {name}}, fmt::format("must be positive, not {}", value));
    target = value;
  };
  if (tc.has_f1()) {
    double f1 = 0;
    factor("f1", true, tc.f1(), f1);
    t.f1 = f1;
  }
  factor("f3", tc.has_f3(), tc.f3(), t.f3);
  factor("f8", tc.has_f8(), tc.f8(), t.f8);
  factor("fc", tc.has_fc(), tc.fc(), t.fc);
  factor("fv", tc.has_fv(), tc.fv(), t.fv);
  factor("f10_development", tc.has_f10_development(), tc.f10_development(), t.f10_development);
  factor("f10_manufacturing", tc.has_f10_manufacturing(), tc.f10_manufacturing(), t.f10_manufacturing);
  factor("f11_development", tc.has_f11_development(), tc.f11_development(), t.f11_development);
  factor("f11_manufacturing", tc.has_f11_manufacturing(), tc.f11_manufacturing(), t.f11_manufacturing);
  factor("f11_operations", tc.has_f11_operations(), tc.f11_operations(), t.f11_operations);

  if (c.has_currency()) p.currency = c.currency();
  if (c.has_year()) p.year = c.year();
  try {
    MoneyConverter check(p.currency, p.year);
  } catch (const InputError& e) {
    doc.fail(cost_field(c.has_year() && (p.currency == "USD" || p.currency == "EUR") ? "year" : "currency"), e.what());
  }
  return p;
}

PropellantCatalog with_config_prices(const Document& doc, PropellantCatalog catalog) {
  const auto& c = doc.config().cost();
  for (int i = 0; i < c.propellant_price_size(); ++i) {
    const auto& price = c.propellant_price(i);
    const FieldPath at = {{"cost"}, {"propellant_price", i}};
    if (!price.has_propellant()) doc.fail(at, "has no propellant");
    const auto name = Propellant_Name(price.propellant());
    const auto* known = catalog.find(name);
    if (!known) doc.fail(at, fmt::format("no propellant data for {}", name));
    if (known->kind != PropellantKind::liquid)
      doc.fail(at, fmt::format("{} is priced with its casing, not per kg", name));
    auto updated = *known;
    if (price.has_fuel_eur_per_kg()) {
      if (!(price.fuel_eur_per_kg() >= 0)) doc.fail(at, "fuel_eur_per_kg must not be negative");
      updated.fuel_price_eur_per_kg = price.fuel_eur_per_kg();
    }
    if (price.has_oxidizer_eur_per_kg()) {
      if (!(price.oxidizer_eur_per_kg() >= 0)) doc.fail(at, "oxidizer_eur_per_kg must not be negative");
      updated.oxidizer_price_eur_per_kg = price.oxidizer_eur_per_kg();
    }
    catalog.replace(std::move(updated));
  }
  return catalog;
}

}  // namespace srlv::config
