#include "srlv/config/read_vehicle.hpp"

#include <fmt/format.h>

#include <cmath>

#include "srlv/core/constants.hpp"
#include "srlv/vehicle/design_rules.hpp"

namespace srlv::config {
namespace {

FieldPath child(FieldPath path, std::string_view field, int index = -1) {
  path.push_back({field, index});
  return path;
}

void check_positive(const Document& doc, const FieldPath& path, double value) {
  if (!std::isfinite(value) || value <= 0) doc.fail(path, fmt::format("must be positive, not {}", value));
}

// The value of a parameter that the vehicle needs fixed; with FreeParameters::mid_range, a free one
// (both bounds: DesignSpace checks them) reads as the middle of its range, a placeholder that the
// optimiser replaces with each candidate's value.
double fixed_value(const Document& doc, const Parameter& p, const FieldPath& path, FreeParameters free) {
  if (free == FreeParameters::mid_range && p.has_min() && p.has_max()) return (p.min() + p.max()) / 2;
  if (p.has_min() || p.has_max())
    doc.fail(path, "is free (min/max) where a fixed value is needed: give it as { value: ... } to build the vehicle");
  if (!p.has_value()) doc.fail(path, "has no value");
  if (!std::isfinite(p.value())) doc.fail(path, "is not a finite number");
  return p.value();
}

// A constant override: keeps the default unless the config sets the field, which must be positive.
void override_positive(const Document& doc, const FieldPath& path, bool has, double value, double& target) {
  if (!has) return;
  check_positive(doc, path, value);
  target = value;
}

void override_fraction(const Document& doc, const FieldPath& path, bool has, double value, double& target) {
  if (!has) return;
  if (!(value >= 0 && value < 1)) doc.fail(path, fmt::format("must be a fraction in [0, 1), not {}", value));
  target = value;
}

// A stage's design. Its values are checked (positive, within the propellant's data) only when every
// parameter is fixed: a candidate's values are the optimiser's to check (build_vehicle, design_rules).
StageDesign read_stage(const Document& doc, const Stage& s, int k, const PropellantCatalog& propellants,
                       const StageDesign* below, FreeParameters free) {
  const FieldPath at = {{"stage", k}};
  const bool check_values = free == FreeParameters::refused;
  StageDesign d;
  if (!s.has_kind()) doc.fail(at, "has no kind (LIQUID or SOLID)");
  d.kind = s.kind() == SOLID ? ::srlv::StageKind::solid : ::srlv::StageKind::liquid;
  if (!s.has_propellant()) doc.fail(at, "has no propellant");
  d.propellant = Propellant_Name(s.propellant());
  const srlv::Propellant* p = propellants.find(d.propellant);
  if (!p) doc.fail(child(at, "propellant"), fmt::format("no propellant data for {}", d.propellant));
  const bool solid = d.kind == ::srlv::StageKind::solid;
  if ((p->kind == PropellantKind::solid) != solid)
    doc.fail(child(at, "propellant"),
             fmt::format("{} is a {} propellant, the stage is {}", d.propellant,
                         p->kind == PropellantKind::solid ? "solid" : "liquid", solid ? "SOLID" : "LIQUID"));
  d.engines = s.has_engines() ? s.engines() : 1;
  if (d.engines < 1) doc.fail(child(at, "engines"), fmt::format("must be at least 1, not {}", d.engines));
  if (solid && d.engines != 1) doc.fail(child(at, "engines"), "a solid stage has one motor");

  const auto need = [&](bool has, const Parameter& param, std::string_view name) {
    if (!has) doc.fail(at, fmt::format("has no {}", name));
    return fixed_value(doc, param, child(at, name), free);
  };
  const auto check_positive_value = [&](std::string_view name, double value) {
    if (check_values) check_positive(doc, child(at, name), value);
  };
  const double pc_bar = need(s.has_chamber_pressure_bar(), s.chamber_pressure_bar(), "chamber_pressure_bar");
  check_positive_value("chamber_pressure_bar", pc_bar);
  const auto pressures = p->chamber->chamber_pressure_range_Pa();
  if (check_values && !pressures.contains(bar_to_Pa(pc_bar)))
    doc.fail(child(at, "chamber_pressure_bar"),
             fmt::format("{} bar is outside the {} data ({} to {} bar)", pc_bar, d.propellant,
                         pressures.min / kPascalPerBar, pressures.max / kPascalPerBar));
  d.chamber_pressure_Pa = bar_to_Pa(pc_bar);

  const double pe_bar = need(s.has_exit_pressure_bar(), s.exit_pressure_bar(), "exit_pressure_bar");
  check_positive_value("exit_pressure_bar", pe_bar);
  if (check_values && pe_bar >= pc_bar)
    doc.fail(
        child(at, "exit_pressure_bar"),
        fmt::format("{} bar is not below the chamber pressure {} bar: the nozzle would not expand", pe_bar, pc_bar));
  d.exit_pressure_Pa = bar_to_Pa(pe_bar);

  if (s.has_stage_diameter_m()) {
    d.diameter_m = fixed_value(doc, s.stage_diameter_m(), child(at, "stage_diameter_m"), free);
    check_positive_value("stage_diameter_m", d.diameter_m);
  } else if (below) {
    d.diameter_m = below->diameter_m;  // an upper stage takes the diameter of the stage below (DESIGN.md)
  } else {
    doc.fail(at, "has no stage_diameter_m (only an upper stage may take the diameter of the stage below)");
  }

  d.exit_diameter_m = need(s.has_exit_diameter_m(), s.exit_diameter_m(), "exit_diameter_m");
  check_positive_value("exit_diameter_m", d.exit_diameter_m);
  d.burn_time_s = need(s.has_burn_time_s(), s.burn_time_s(), "burn_time_s");
  check_positive_value("burn_time_s", d.burn_time_s);
  if (s.has_coast_time_s()) d.coast_time_s = fixed_value(doc, s.coast_time_s(), child(at, "coast_time_s"), free);

  if (solid) {
    if (s.has_mixture_ratio()) doc.fail(child(at, "mixture_ratio"), "a solid stage has no mixture ratio");
    d.thrust_vector_control = s.thrust_vector_control();
  } else {
    d.mixture_ratio = need(s.has_mixture_ratio(), s.mixture_ratio(), "mixture_ratio");
    const auto ratios = p->chamber->mixture_ratio_range();
    if (check_values && !ratios.contains(d.mixture_ratio))
      doc.fail(child(at, "mixture_ratio"), fmt::format("{} is outside the {} data ({} to {})", d.mixture_ratio,
                                                       d.propellant, ratios.min, ratios.max));
    if (s.has_thrust_vector_control())
      doc.fail(child(at, "thrust_vector_control"), "is for solid stages: liquid engines always gimbal");
  }
  return d;
}

}  // namespace

ReuseDesign read_reuse(const Document& doc) {
  ReuseDesign r;
  if (!doc.config().has_reuse()) return r;
  const auto& c = doc.config().reuse();
  const FieldPath at = {{"reuse"}};
  if (!c.has_mode()) doc.fail(at, "has no mode (EXPENDABLE, RTLS or DRL)");
  r.mode = c.mode() == RTLS  ? ::srlv::ReuseMode::rtls
           : c.mode() == DRL ? ::srlv::ReuseMode::drl
                             : ::srlv::ReuseMode::expendable;
  r.reserved_propellant_fraction = default_reserved_propellant_fraction(r.mode);
  override_fraction(doc, child(at, "reserved_propellant_fraction"), c.has_reserved_propellant_fraction(),
                    c.reserved_propellant_fraction(), r.reserved_propellant_fraction);
  override_fraction(doc, child(at, "hardware_mass_fraction"), c.has_hardware_mass_fraction(),
                    c.hardware_mass_fraction(), r.hardware_mass_fraction);
  if (r.mode == ::srlv::ReuseMode::expendable) r.reserved_propellant_fraction = 0;
  return r;
}

VehicleModelConstants read_model_constants(const Document& doc) {
  VehicleModelConstants k;
  const auto& cfg = doc.config();
  {
    const auto& c = cfg.propulsion_constants();
    const FieldPath at = {{"propulsion_constants"}};
    override_positive(doc, child(at, "xi_liquid"), c.has_xi_liquid(), c.xi_liquid(), k.propulsion.xi_liquid);
    override_positive(doc, child(at, "xi_solid"), c.has_xi_solid(), c.xi_solid(), k.propulsion.xi_solid);
    override_fraction(doc, child(at, "unused_propellant_fraction"), c.has_unused_propellant_fraction(),
                      c.unused_propellant_fraction(), k.propulsion.unused_propellant_fraction);
    override_fraction(doc, child(at, "sliver_fraction"), c.has_sliver_fraction(), c.sliver_fraction(),
                      k.propulsion.sliver_fraction);
  }
  {
    const auto& c = cfg.solid_constants();
    auto& s = k.solid;
    const FieldPath at = {{"solid_constants"}};
#define SRLV_POSITIVE(name) SRLV_POSITIVE_AS(name, name)
#define SRLV_POSITIVE_AS(proto, name) override_positive(doc, child(at, #name), c.has_##proto(), c.proto(), s.name)
    SRLV_POSITIVE(insulation_thickness_m);
    SRLV_POSITIVE(insulation_density_kg_per_m3);
    SRLV_POSITIVE(wall_safety_factor);
    SRLV_POSITIVE(case_density_kg_per_m3);
    SRLV_POSITIVE_AS(case_allowable_stress_pa, case_allowable_stress_Pa);
    SRLV_POSITIVE(convergent_half_angle_deg);
    SRLV_POSITIVE(divergent_half_angle_deg);
    SRLV_POSITIVE(throat_curvature_radius_ratio);
    SRLV_POSITIVE(bell_length_fraction);
    SRLV_POSITIVE(nozzle_areal_density_kg_per_m2);
    SRLV_POSITIVE(igniter_mass_fraction);
    SRLV_POSITIVE(inert_mass_correction);
    SRLV_POSITIVE(fill_factor);
    SRLV_POSITIVE(propellant_diameter_fraction);
#undef SRLV_POSITIVE
#undef SRLV_POSITIVE_AS
  }
  {
    const auto& c = cfg.liquid_constants();
    auto& s = k.liquid;
    const FieldPath at = {{"liquid_constants"}};
#define SRLV_POSITIVE(name) SRLV_POSITIVE_AS(name, name)
#define SRLV_POSITIVE_AS(proto, name) override_positive(doc, child(at, #name), c.has_##proto(), c.proto(), s.name)
    SRLV_POSITIVE(wall_safety_factor);
    SRLV_POSITIVE_AS(tank_pressure_pa, tank_pressure_Pa);
    SRLV_POSITIVE(tank_density_kg_per_m3);
    SRLV_POSITIVE_AS(tank_allowable_stress_pa, tank_allowable_stress_Pa);
    SRLV_POSITIVE(intertank_length_per_diameter);
    SRLV_POSITIVE_AS(thrust_structure_kg_per_n, thrust_structure_kg_per_N);
    SRLV_POSITIVE(inert_mass_correction);
#undef SRLV_POSITIVE
#undef SRLV_POSITIVE_AS
    override_fraction(doc, child(at, "ullage_fraction"), c.has_ullage_fraction(), c.ullage_fraction(),
                      s.ullage_fraction);
    override_fraction(doc, child(at, "injector_pressure_drop_fraction"), c.has_injector_pressure_drop_fraction(),
                      c.injector_pressure_drop_fraction(), s.injector_pressure_drop_fraction);
  }
  {
    const auto& f = cfg.model_factors();
    const FieldPath at = {{"model_factors"}};
    override_positive(doc, child(at, "vacuum_thrust"), f.has_vacuum_thrust(), f.vacuum_thrust(),
                      k.factors.engine.vacuum_thrust);
    override_positive(doc, child(at, "isp"), f.has_isp(), f.isp(), k.factors.engine.isp);
    override_positive(doc, child(at, "stage_length"), f.has_stage_length(), f.stage_length(), k.factors.stage_length);
    override_positive(doc, child(at, "stage_inert_mass"), f.has_stage_inert_mass(), f.stage_inert_mass(),
                      k.factors.stage_inert_mass);
  }
  if (cfg.mass_model().has_correction_allocation())
    k.correction_allocation =
        cfg.mass_model().correction_allocation() == PROPORTIONAL ? ::srlv::CorrectionAllocation::proportional
        : cfg.mass_model().correction_allocation() == EQUIPMENT  ? ::srlv::CorrectionAllocation::equipment
                                                                 : ::srlv::CorrectionAllocation::unpriced;
  return k;
}

VehicleDesign read_vehicle_design(const Document& doc, const PropellantCatalog& propellants, FreeParameters free) {
  const auto& cfg = doc.config();
  VehicleDesign v;
  if (!cfg.has_mission() || !cfg.mission().has_payload_mass_kg()) doc.fail({{"mission"}}, "has no payload_mass_kg");
  v.payload_mass_kg = cfg.mission().payload_mass_kg();
  check_positive(doc, {{"mission"}, {"payload_mass_kg"}}, v.payload_mass_kg);
  if (cfg.stage_size() < 1 || cfg.stage_size() > 3)
    doc.fail({{"stage"}}, fmt::format("a vehicle has one to three stages, this config has {}", cfg.stage_size()));
  for (int k = 0; k < cfg.stage_size(); ++k)
    v.stages.push_back(read_stage(doc, cfg.stage(k), k, propellants, k > 0 ? &v.stages.back() : nullptr, free));
  if (free == FreeParameters::refused)
    if (auto fault = design_rule_fault(v)) doc.fail({{"stage", fault->stage}, {fault->field}}, fault->message);
  v.reuse = read_reuse(doc);
  return v;
}

}  // namespace srlv::config
