#include "srlv/uncertainty/design_uncertainty.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/problem/evaluate.hpp"
#include "srlv/study/study.hpp"
#include "srlv/validation/vehicle_cases.hpp"

namespace srlv::uncertainty {
namespace {

using uncertainty::Distribution;
using uncertainty::UncertainParameter;

const validation::Figure& figure_named(const validation::ValidationTable& t, const std::string& quantity) {
  for (const auto& f : t.figures)
    if (f.quantity == quantity) return f;
  throw std::logic_error("validation table '" + t.title + "' has no figure '" + quantity + "'");
}

double largest_error(const validation::Figure& f) {
  double worst = 0;
  for (const auto& r : f.rows)
    if (r.actual && *r.actual != 0) worst = std::max(worst, std::abs(r.ours / *r.actual - 1.0));
  return worst;
}

double mean_absolute_error(const validation::Figure& f) {
  const auto s = validation::our_statistics(f);
  return s ? s->mean_absolute_error_pct / 100.0 : 0.0;
}

// The model's value of the fields the default set moves, where a config leaves them unset.
std::optional<double> model_default(const config::Document& doc, const std::string& path) {
  const auto p = config::read_cost_parameters(doc);
  const auto k = config::read_model_constants(doc);
  const auto reuse = config::read_reuse(doc);
  const auto& t = p.transcost;
  const std::pair<const char*, double> known[] = {
      {"model_factors.vacuum_thrust", k.factors.engine.vacuum_thrust},
      {"model_factors.isp", k.factors.engine.isp},
      {"model_factors.stage_length", k.factors.stage_length},
      {"model_factors.stage_inert_mass", k.factors.stage_inert_mass},
      {"propulsion_constants.unused_propellant_fraction", k.propulsion.unused_propellant_fraction},
      {"propulsion_constants.sliver_fraction", k.propulsion.sliver_fraction},
      {"liquid_constants.ullage_fraction", k.liquid.ullage_fraction},
      {"reuse.hardware_mass_fraction", reuse.hardware_mass_fraction},
      {"reuse.reserved_propellant_fraction", reuse.reserved_propellant_fraction},
      {"cost.launches_per_year", p.launches_per_year},
      {"cost.total_launches", static_cast<double>(p.total_launches)},
      {"cost.first_stage_reuses", static_cast<double>(p.first_stage_reuses)},
      {"cost.learning_factor", p.learning_factor},
      {"cost.development_learning_factor", p.development_learning_factor},
      {"cost.recovery_fraction", p.recovery_fraction_for(reuse.mode)},
      {"cost.refurbishment_fraction", p.refurbishment_fraction_for(reuse.mode)},
      {"cost.vehicle_complexity_per_stage", p.complexity_per_stage_for(reuse.mode)},
      {"cost.profit_margin", p.profit_margin},
      {"cost.transcost.f1", p.f1_for(reuse.mode)},
      {"cost.transcost.f3", t.f3},
      {"cost.transcost.f8", t.f8},
      {"cost.transcost.fc", t.fc},
      {"cost.transcost.fv", t.fv},
      {"cost.transcost.f10_development", t.f10_development},
      {"cost.transcost.f10_manufacturing", t.f10_manufacturing},
      {"cost.transcost.f11_development", t.f11_development},
      {"cost.transcost.f11_manufacturing", t.f11_manufacturing},
      {"cost.transcost.f11_operations", t.f11_operations},
  };
  for (const auto& [name, value] : known)
    if (path == name) return value;
  return std::nullopt;
}

double nominal_of(const config::Document& doc, const std::string& path, int line) {
  if (const auto n = study::number_at(doc.config(), path, doc.file_name(), line)) return n->value;
  if (const auto d = model_default(doc, path)) return *d;
  throw config::ConfigError(
      doc.file_name(), line, path,
      "is not set in the design and has no model default known here: give its value in the config");
}

UncertainParameter make(std::string path, double nominal, double change, bool relative, bool one_sided = false) {
  return {.path = std::move(path),
          .nominal = nominal,
          .change = change,
          .change_down = change,
          .relative = relative,
          .one_sided = one_sided,
          .distribution = Distribution::uniform};
}

// Issue 12's default set; its choices where the issue leaves them open are in the README.
std::vector<ParameterSource> default_parameters(const config::Document& doc) {
  const auto& c = doc.config();
  bool liquid = false, solid = false;
  for (const auto& s : c.stage()) (s.kind() == config::SOLID ? solid : liquid) = true;
  const bool reusable = config::read_reuse(doc).mode != ReuseMode::expendable;
  const auto errors = validation_errors(liquid, solid);
  const auto at = [&](const std::string& path) { return nominal_of(doc, path, 0); };
  std::vector<UncertainParameter> out = {
      make("model_factors.vacuum_thrust", 1.0, errors.vacuum_thrust, false),
      make("model_factors.isp", 1.0, errors.isp, false),
  };
  if (liquid) {
    out.push_back(make("propulsion_constants.unused_propellant_fraction",
                       at("propulsion_constants.unused_propellant_fraction"), 0.5, true));
    out.push_back(make("liquid_constants.ullage_fraction", at("liquid_constants.ullage_fraction"), 0.1, true));
  }
  out.push_back(make("model_factors.stage_length", 1.0, errors.stage_length, false));
  out.push_back(make("model_factors.stage_inert_mass", 1.0, errors.stage_inert_mass, false));
  if (reusable) out.push_back(make("reuse.hardware_mass_fraction", at("reuse.hardware_mass_fraction"), 0.1, true));
  out.push_back(make("cost.transcost.f1", at("cost.transcost.f1"), 0.1, false));
  out.push_back(make("cost.transcost.f3", at("cost.transcost.f3"), 0.1, false));
  out.push_back(make("cost.transcost.f10_development", at("cost.transcost.f10_development"), 0.05, false));
  out.push_back(make("cost.transcost.f10_manufacturing", at("cost.transcost.f10_manufacturing"), 0.05, false));
  out.push_back(make("cost.transcost.f11_manufacturing", at("cost.transcost.f11_manufacturing"), 0.05, false));
  if (const double fc = at("cost.transcost.fc"); fc < 1.0)
    out.push_back(make("cost.transcost.fc", fc, 1.0 - fc, false, true));  // vertical assembly on the pad
  {
    // Learning 0.75-0.95 (the thesis's range; the sweep's too), around the design's own.
    auto learning = make("cost.learning_factor", at("cost.learning_factor"), 0, false);
    learning.change = std::max(0.0, 0.95 - learning.nominal);
    learning.change_down = std::max(0.0, learning.nominal - 0.75);
    learning.one_sided = learning.change_down == 0;
    if (learning.change > 0) out.push_back(learning);
  }
  out.push_back(make("cost.launches_per_year", at("cost.launches_per_year"), 0.5, true));
  if (reusable) {
    const double recovery = at("cost.recovery_fraction");
    out.push_back(make("cost.recovery_fraction", recovery, 0.1, false, recovery < 0.1));
    out.push_back(make("cost.refurbishment_fraction", at("cost.refurbishment_fraction"), 0.1, false,
                       at("cost.refurbishment_fraction") < 0.1));
  }
  std::vector<ParameterSource> sources;
  for (auto& p : out) sources.push_back({std::move(p), 0});
  return sources;
}

}  // namespace

ValidationErrors validation_errors(bool liquid, bool solid) {
  const auto propellants = PropellantCatalog::builtin();
  const VehicleModelConstants constants;
  ValidationErrors e;
  const auto engines = [&](const validation::ValidationTable& t) {
    e.vacuum_thrust = std::max(e.vacuum_thrust, largest_error(figure_named(t, "corrected vacuum thrust")));
    e.isp = std::max(e.isp, largest_error(figure_named(t, "corrected specific impulse")));
  };
  if (liquid || !solid) engines(validation::liquid_engine_propulsion(propellants, constants));
  if (solid) engines(validation::solid_motor_propulsion(propellants, constants));
  const auto stages = validation::liquid_stages(propellants, constants);
  e.stage_length = mean_absolute_error(figure_named(stages, "stage length"));
  e.stage_inert_mass = mean_absolute_error(figure_named(stages, "stage inert mass"));
  return e;
}

std::vector<ParameterSource> uncertain_parameters(const config::Document& doc) {
  const auto& block = doc.config().sensitivity();
  if (block.parameter_size() == 0) return default_parameters(doc);
  std::vector<ParameterSource> out;
  for (int i = 0; i < block.parameter_size(); ++i) {
    const auto& p = block.parameter(i);
    const config::FieldPath where = {{"sensitivity"}, {"parameter", i}};
    const int line = doc.line_of(where);
    if (!p.has_path() || p.path().empty()) doc.fail(where, "names no path");
    if (!p.has_change() || !std::isfinite(p.change()) || !(p.change() > 0))
      doc.fail({{"sensitivity"}, {"parameter", i}, {"change"}},
               "must be given and positive (the sign comes from the + and - rows)");
    if (p.has_change_down() && (!std::isfinite(p.change_down()) || !(p.change_down() > 0)))
      doc.fail({{"sensitivity"}, {"parameter", i}, {"change_down"}}, "must be positive");
    UncertainParameter u{.path = p.path(),
                         .nominal = nominal_of(doc, p.path(), line),
                         .change = p.change(),
                         .change_down = p.has_change_down() ? p.change_down() : p.change(),
                         .relative = p.relative(),
                         .one_sided = p.one_sided(),
                         .distribution = p.distribution() == config::SensitivityParameter::NORMAL ? Distribution::normal
                                         : p.distribution() == config::SensitivityParameter::TRIANGULAR
                                             ? Distribution::triangular
                                             : Distribution::uniform};
    out.push_back({std::move(u), line});
  }
  return out;
}

config::Config with_values(const config::Config& base, const std::vector<ParameterSource>& parameters,
                           const std::vector<double>& values, const std::string& file) {
  config::Config c = base;
  for (std::size_t k = 0; k < parameters.size(); ++k)
    study::set_number(c, parameters[k].parameter.path, values[k], file, parameters[k].line);
  return c;
}

bool vehicle_depends_on(const std::vector<ParameterSource>& parameters) {
  return std::any_of(parameters.begin(), parameters.end(),
                     [](const ParameterSource& p) { return !p.parameter.path.starts_with("cost."); });
}

DesignOutcome evaluate_design(const config::Document& doc, const CerTable& cers, bool fly) {
  DesignOutcome out;
  const auto models = problem::read_problem_models(doc, cers);
  const auto design =
      problem::read_design_inputs(doc, models.propellants, config::FreeParameters::refused,
                                  fly ? problem::FlightInputsOf::ascent_and_return : problem::FlightInputsOf::none);
  auto e = problem::evaluate(models, design,
                             {.flights = fly ? problem::Flights::ascent_and_return : problem::Flights::none});
  if (!e.built()) {
    out.reason = e.infeasible_reason;
    return out;
  }
  out.built = true;
  out.gtow_kg = e.vehicle->gtow_kg;
  out.price_per_flight = e.price_per_flight;
  out.cost = e.cost;
  if (fly) {
    const auto& ascent = *e.ascent;
    out.flown = true;
    out.orbit_reached = ascent.orbit_reached;
    if (!ascent.orbit_reached) out.reason = ascent.reason;
    if (design.vehicle.reuse.mode != ReuseMode::expendable) {
      out.landed = e.descent && e.descent->landed;
      if (!*out.landed && out.reason.empty()) out.reason = e.descent ? e.descent->reason : "no return flown";
    }
  }
  out.vehicle = std::move(e.vehicle);
  return out;
}

}  // namespace srlv::uncertainty
