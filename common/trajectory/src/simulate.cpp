#include "srlv/trajectory/simulate.hpp"

#include "flight_phases.hpp"

namespace srlv {

const char* outcome_name(FlightOutcome o) {
  switch (o) {
    case FlightOutcome::orbit_reached: return "orbit_reached";
    case FlightOutcome::orbit_not_reached: return "orbit_not_reached";
    case FlightOutcome::crashed: return "crashed";
    case FlightOutcome::integrator_failure: return "integrator_failure";
    case FlightOutcome::non_finite_state: return "non_finite_state";
  }
  return "unknown";
}

AscentResult simulate_ascent(const Vehicle& vehicle, const Mission& mission, const FlightSettings& settings) {
  return simulate_ascent_in(vehicle, mission, settings, Us76Atmosphere());
}

DescentResult simulate_return(const Vehicle& vehicle, const Mission& mission, const AscentResult& ascent,
                              const ReturnPlan& plan, const FlightSettings& settings,
                              const LandingRequirements& requirements) {
  return simulate_return_in(vehicle, mission, ascent, plan, settings, requirements, Us76Atmosphere());
}

std::optional<DesignFault> return_plan_fault(const ReturnPlan& plan) {
  if (plan.mode == ReuseMode::rtls && plan.boostback_time_s < 0)
    return DesignFault{-1, "boostback_time_s", "must not be negative"};
  if (plan.reentry_end_altitude_m >= plan.reentry_start_altitude_m)
    return DesignFault{-1, "reentry_end_altitude_m", "must be below reentry_start_altitude_m"};
  if (plan.velocity_reduction_time_s < 0) return DesignFault{-1, "velocity_reduction_time_s", "must not be negative"};
  return std::nullopt;
}

FlightResult simulate_flight(const Vehicle& vehicle, const Mission& mission, const ReturnPlan& plan,
                             const FlightSettings& settings) {
  const Us76Atmosphere atmosphere;
  FlightResult r;
  r.ascent = simulate_ascent_in(vehicle, mission, settings, atmosphere);
  if (plan.mode != ReuseMode::expendable)
    r.descent = simulate_return_in(vehicle, mission, r.ascent, plan, settings, {}, atmosphere);
  return r;
}

}  // namespace srlv
