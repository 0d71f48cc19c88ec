#include "srlv/problem/evaluate.hpp"

#include <fmt/format.h>

#include "srlv/config/read_cost.hpp"
#include "srlv/core/constants.hpp"
#include "srlv/propulsion/nozzle_separation.hpp"
#include "srlv/vehicle/design_rules.hpp"

namespace srlv::problem {
namespace {

VehicleLimits read_vehicle_limits(const config::Document& doc) {
  VehicleLimits limits;
  const auto& o = doc.config().optimizer();
  if (o.has_max_lh2_expansion_ratio()) {
    if (!(o.max_lh2_expansion_ratio() > 1)) doc.fail({{"optimizer"}, {"max_lh2_expansion_ratio"}}, "must be above 1");
    limits.max_lh2_expansion_ratio = o.max_lh2_expansion_ratio();
  }
  return limits;
}

// Whether the return is flown after this ascent.
bool flies_return(Flights flights, const ReturnPlan& plan, const AscentResult& ascent) {
  if (plan.mode == ReuseMode::expendable) return false;
  if (flights == Flights::ascent_and_return) return true;
  return flights == Flights::return_after_orbit && ascent.orbit_reached && ascent.violations.empty() &&
         ascent.outcome != FlightOutcome::crashed && ascent.outcome != FlightOutcome::integrator_failure;
}

}  // namespace

ProblemModels read_problem_models(const config::Document& doc, CerTable cers) {
  const auto cost = config::read_cost_parameters(doc);
  return {config::with_config_prices(doc, PropellantCatalog::builtin()),
          config::read_model_constants(doc),
          cost,
          std::move(cers),
          MoneyConverter(cost.currency, cost.year),
          read_vehicle_limits(doc)};
}

DesignInputs read_design_inputs(const config::Document& doc, const PropellantCatalog& propellants,
                                config::FreeParameters free, FlightInputsOf flight) {
  DesignInputs in;
  in.vehicle = config::read_vehicle_design(doc, propellants, free);
  if (flight != FlightInputsOf::none)
    in.flight = config::read_flight_inputs(
        doc, in.vehicle, flight == FlightInputsOf::ascent ? config::ReturnInputs::skip : config::ReturnInputs::read,
        free);
  for (int k = 0; k < doc.config().stage_size(); ++k)
    in.diameter_of_stage_below.push_back(k > 0 && !doc.config().stage(k).has_stage_diameter_m());
  return in;
}

ProblemInputs read_problem_inputs(const config::Document& doc, config::FreeParameters free, FlightInputsOf flight) {
  auto models = read_problem_models(doc);
  auto design = read_design_inputs(doc, models.propellants, free, flight);
  return {std::move(models), std::move(design)};
}

std::optional<std::string> vehicle_limit_fault(const Vehicle& v, const VehicleLimits& limits,
                                               const NozzleFlowModel& nozzle_flow) {
  const Stage& first = v.stages.front();
  const double lift_off_thrust_N =
      first.design.engines * thrust_at_ambient(first.engine, kSeaLevelPressure_Pa, 1.0, nozzle_flow).thrust_N;
  if (lift_off_thrust_N <= v.gtow_kg * kStandardGravity_mps2) return "lift-off thrust below weight";
  for (std::size_t k = 0; k < v.stages.size(); ++k)
    if (v.stages[k].design.propellant == "LOX_LH2" &&
        v.stages[k].engine.expansion_ratio > limits.max_lh2_expansion_ratio)
      return fmt::format("stage {}: LH2 expansion ratio {:.0f} above {:.0f}", k + 1, v.stages[k].engine.expansion_ratio,
                         limits.max_lh2_expansion_ratio);
  return std::nullopt;
}

EvaluationOutput evaluate(const ProblemModels& models, const DesignInputs& design, const EvaluationOptions& options) {
  EvaluationOutput out;
  const auto& flight = design.flight;
  if (options.candidate) {
    // The rules a fixed design's reader enforces, here for the candidate's values; the thesis's
    // constraint De <= Ds holds for the bottom stage of a candidate (a fixed design only warns).
    if (auto fault = design_rule_fault(design.vehicle)) {
      out.infeasible_reason = to_string(*fault);
      return out;
    }
    if (flight.plan.mode != ReuseMode::expendable && options.flights == Flights::return_after_orbit)
      if (auto fault = return_plan_fault(flight.plan)) {
        out.infeasible_reason = to_string(*fault);
        return out;
      }
    if (auto wide = bottom_nozzle_wider_than_stage(design.vehicle)) {
      out.infeasible_reason = std::move(*wide);
      return out;
    }
  }
  auto built = build_vehicle(design.vehicle, models.propellants, models.vehicle);
  if (!built.feasible()) {
    out.infeasible_reason = built.reason();
    return out;
  }
  if (options.candidate)
    if (auto fault = vehicle_limit_fault(built.value(), models.limits, flight.settings.nozzle_flow)) {
      out.infeasible_reason = std::move(*fault);
      return out;
    }
  const Vehicle& v = out.vehicle.emplace(std::move(built.value()));
  out.cost = price_vehicle(v, models.cost, models.cers, models.propellants);
  out.price_per_flight = models.money.from_keur2015(out.cost->price_per_flight);
  if (options.flights == Flights::none) return out;

  const auto& ascent = out.ascent.emplace(simulate_ascent(v, flight.mission, flight.settings));
  if (flies_return(options.flights, flight.plan, ascent))
    out.descent = simulate_return(v, flight.mission, ascent, flight.plan, flight.settings);
  return out;
}

}  // namespace srlv::problem
