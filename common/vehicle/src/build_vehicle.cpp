#include <fmt/format.h>

#include <cmath>
#include <optional>

#include "srlv/core/constants.hpp"
#include "srlv/structures/launcher_elements.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv {
namespace {

// Why the models cannot build this stage, if they cannot.
std::optional<std::string> infeasibility(const StageDesign& d, const Propellant& p) {
  const bool solid = d.kind == StageKind::solid;
  if ((p.kind == PropellantKind::solid) != solid)
    return fmt::format("propellant {} does not suit a {} stage", p.name, solid ? "solid" : "liquid");
  if (d.engines < 1) return fmt::format("{} engines", d.engines);
  if (!(d.diameter_m > 0)) return fmt::format("stage diameter {} m", d.diameter_m);
  if (!(d.exit_diameter_m > 0)) return fmt::format("exit diameter {} m", d.exit_diameter_m);
  if (!(d.burn_time_s > 0)) return fmt::format("burn time {} s", d.burn_time_s);
  if (!(d.exit_pressure_Pa > 0 && d.exit_pressure_Pa < d.chamber_pressure_Pa))
    return fmt::format("exit pressure {:.4g} bar is not between 0 and the chamber pressure {:.4g} bar",
                       d.exit_pressure_Pa / kPascalPerBar, d.chamber_pressure_Pa / kPascalPerBar);
  const auto pressures = p.chamber->chamber_pressure_range_Pa();
  if (!pressures.contains(d.chamber_pressure_Pa))
    return fmt::format("chamber pressure {:.4g} bar is outside the {} data ({:.4g} to {:.4g} bar)",
                       d.chamber_pressure_Pa / kPascalPerBar, p.name, pressures.min / kPascalPerBar,
                       pressures.max / kPascalPerBar);
  const auto ratios = p.chamber->mixture_ratio_range();
  if (!solid && !ratios.contains(d.mixture_ratio))
    return fmt::format("mixture ratio {:.4g} is outside the {} data ({:.4g} to {:.4g})", d.mixture_ratio, p.name,
                       ratios.min, ratios.max);
  return std::nullopt;
}

void size_liquid_body(Stage& s, const Propellant& p, StagePosition position, const VehicleModelConstants& c) {
  const auto sizing = size_liquid_stage({.propellant = &p,
                                         .propellant_mass_kg = s.propellant_mass_kg,
                                         .mixture_ratio = s.design.mixture_ratio,
                                         .diameter_m = s.design.diameter_m,
                                         .engines = s.design.engines,
                                         .thrust_vac_per_engine_N = s.engine.thrust_vac_N,
                                         .chamber_pressure_Pa = s.design.chamber_pressure_Pa,
                                         .first_stage = position.first},
                                        c.liquid);
  s.masses = sizing.masses;
  s.nozzle_length_m = sizing.engine_length_m;
  s.body_length_m = sizing.tank_length_m + sizing.engine_length_m;  // Eq. 3.17
}

void size_solid_body(Stage& s, const Propellant& p, const VehicleModelConstants& c) {
  const auto sizing = size_solid_motor({.propellant_mass_kg = s.propellant_mass_kg,
                                        .propellant_density_kg_per_m3 = p.propellant_density_kg_per_m3,
                                        .diameter_m = s.design.diameter_m,
                                        .throat_diameter_m = s.engine.throat_diameter_m,
                                        .exit_diameter_m = s.design.exit_diameter_m,
                                        .chamber_pressure_Pa = s.design.chamber_pressure_Pa,
                                        .thrust_vac_N = s.thrust_vac_N,
                                        .thrust_vector_control = s.design.thrust_vector_control},
                                       c.solid);
  s.masses = sizing.masses;
  s.nozzle_length_m = sizing.convergent_length_m + sizing.divergent_length_m;
  s.body_length_m = sizing.case_length_m + s.nozzle_length_m;  // Eq. 3.11
}

}  // namespace

double default_reserved_propellant_fraction(ReuseMode mode) {
  switch (mode) {
    case ReuseMode::expendable: return 0.0;
    case ReuseMode::drl: return 0.10;
    case ReuseMode::rtls: return 0.17;
  }
  return 0.0;
}

std::optional<std::string> bottom_nozzle_wider_than_stage(const VehicleDesign& design) {
  if (design.stages.empty()) return std::nullopt;
  const auto& s = design.stages.front();
  if (!(s.exit_diameter_m > s.diameter_m)) return std::nullopt;
  return fmt::format("stage 1: the nozzle exit ({} m) is wider than the stage ({} m)", s.exit_diameter_m, s.diameter_m);
}

std::vector<std::string> vehicle_warnings(const VehicleDesign& design) {
  std::vector<std::string> out;
  if (auto wide = bottom_nozzle_wider_than_stage(design)) out.push_back(std::move(*wide));
  return out;
}

double Vehicle::inert_mass_kg() const {
  double sum = fairing_mass_kg + payload_adapter_mass_kg;
  for (const auto& s : stages) sum += s.inert_mass_kg();
  return sum;
}

Outcome<Stage> build_stage(const StageDesign& design, StagePosition position, const PropellantCatalog& propellants,
                           const VehicleModelConstants& c, Interstage interstage) {
  const Propellant* p = propellants.find(design.propellant);
  if (!p) return Outcome<Stage>::infeasible(fmt::format("no propellant data for '{}'", design.propellant));
  if (auto why = infeasibility(design, *p)) return Outcome<Stage>::infeasible(*why);

  const bool solid = design.kind == StageKind::solid;
  Stage s;
  s.design = design;
  s.engine = ideal_rocket(p->chamber->at(design.chamber_pressure_Pa, design.mixture_ratio),
                          {.chamber_pressure_Pa = design.chamber_pressure_Pa,
                           .exit_pressure_Pa = design.exit_pressure_Pa,
                           .exit_diameter_m = design.exit_diameter_m},
                          solid ? c.propulsion.xi_solid : c.propulsion.xi_liquid, c.factors.engine);
  s.thrust_vac_N = design.engines * s.engine.thrust_vac_N;
  s.mass_flow_kgps = design.engines * s.engine.mass_flow_kgps;
  s.propellant_mass_kg = loaded_propellant_kg(
      s.mass_flow_kgps, design.burn_time_s,
      solid ? c.propulsion.sliver_fraction : c.propulsion.unused_propellant_fraction);  // Eq. 3.13, 3.19

  if (solid)
    size_solid_body(s, *p, c);
  else
    size_liquid_body(s, *p, position, c);
  // The length factor on the body and its nozzle, before the interstage that depends on the nozzle.
  s.body_length_m *= c.factors.stage_length;
  s.nozzle_length_m *= c.factors.stage_length;

  if (interstage == Interstage::included) {
    s.interstage_length_m = interstage_length_m(s.nozzle_length_m, design.diameter_m, solid, position.top);
    s.masses[Element::interstage] = interstage_mass_kg(s.interstage_length_m, design.diameter_m, position.first);
  }
  if (position.first) s.masses[Element::pad_interface] = pad_interface_mass_kg(design.diameter_m);

  if (solid) {
    apply_inert_mass_correction(s.masses, c.solid.inert_mass_correction,
                                {Element::motor_case, Element::case_insulation, Element::nozzle, Element::igniter,
                                 Element::thrust_vector_control, Element::interstage, Element::pad_interface},
                                c.correction_allocation, c.solid_equipment);
  } else {
    apply_inert_mass_correction(
        s.masses, c.liquid.inert_mass_correction,
        {Element::oxidizer_tank, Element::fuel_tank, Element::thermal_protection, Element::intertank,
         Element::thrust_structure, Element::engines, Element::interstage, Element::pad_interface},
        c.correction_allocation, c.liquid_equipment);
  }
  // The inert-mass factor on every element of the stage, the correction's mass included.
  for (std::size_t e = 0; e < kElementCount; ++e) s.masses[static_cast<Element>(e)] *= c.factors.stage_inert_mass;
  return s;
}

Outcome<Vehicle> build_vehicle(const VehicleDesign& design, const PropellantCatalog& propellants,
                               const VehicleModelConstants& c) {
  if (design.stages.empty()) return Outcome<Vehicle>::infeasible("the vehicle has no stage");
  if (!(design.payload_mass_kg > 0)) return Outcome<Vehicle>::infeasible("the payload mass is not positive");

  Vehicle v;
  v.payload_mass_kg = design.payload_mass_kg;
  v.reuse = design.reuse;
  const std::size_t n = design.stages.size();
  for (std::size_t k = 0; k < n; ++k) {
    auto stage = build_stage(design.stages[k], {.first = k == 0, .top = k + 1 == n}, propellants, c);
    if (!stage.feasible()) return Outcome<Vehicle>::infeasible(fmt::format("stage {}: {}", k + 1, stage.reason()));
    v.stages.push_back(std::move(stage.value()));
  }

  // The payload sits on the top stage, under a fairing of the top stage's diameter (Eq. 3.28-3.29).
  Stage& top = v.stages.back();
  const double payload_diameter_m = top.design.diameter_m;
  v.fairing_length_m = fairing_length_m(payload_diameter_m);
  v.fairing_mass_kg = fairing_mass_kg(v.fairing_length_m, payload_diameter_m);
  v.payload_adapter_mass_kg = payload_adapter_mass_kg(design.payload_mass_kg);
  v.length_m = v.fairing_length_m;
  for (const auto& s : v.stages) v.length_m += s.length_m();

  // The equipment bay of the top stage holds the avionics and power (Eq. 3.32-3.33).
  top.masses[Element::avionics] = avionics_mass_kg(payload_diameter_m, v.length_m);
  top.masses[Element::electrical_power] = electrical_power_mass_kg(top.masses[Element::avionics]);

  // A reusable first stage carries landing hardware and keeps part of its propellant (section 3.4).
  if (design.reuse.mode != ReuseMode::expendable) {
    Stage& first = v.stages.front();
    first.masses[Element::reuse_hardware] = design.reuse.hardware_mass_fraction * first.inert_mass_kg();
    first.reserved_propellant_kg = design.reuse.reserved_propellant_fraction * first.propellant_mass_kg;
  }

  v.gtow_kg = v.payload_mass_kg + v.payload_adapter_mass_kg + v.fairing_mass_kg;
  for (const auto& s : v.stages) v.gtow_kg += s.wet_mass_kg();
  return v;
}

}  // namespace srlv
