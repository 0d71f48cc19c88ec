#include "srlv/problem/launcher_problem.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "srlv/config/read_flight.hpp"

namespace srlv::problem {

struct LauncherProblem::Prepared {
  config::Config base;
  DesignSpace space;
  LauncherProblemSettings settings;
  ProblemInputs inputs;  // the candidates' values are placeholders, set by space.apply
};

LauncherProblemSettings launcher_settings_of(const config::Document& doc) {
  LauncherProblemSettings s;
  const auto& o = doc.config().optimizer();
  if (o.has_objective()) s.objective = o.objective() == config::GTOW ? ObjectiveKind::gtow : ObjectiveKind::price;
  if (o.has_formulation())
    s.formulation = o.formulation() == config::CONSTRAINED ? FormulationKind::constrained : FormulationKind::piecewise;
  s.coupled_return = o.coupled_return();
  return s;
}

int launcher_case_of(const optim::Fitness& f, const LauncherProblemSettings& s) {
  if (s.formulation == FormulationKind::constrained)
    return f.violation >= 1e6 ? 1 : f.violation >= 1 ? 2 : f.violation > 0 ? 3 : 4;
  const double v = f.objectives.front();
  return v >= 1e6 ? 1 : v < -2e9 ? 4 : v <= -1e5 ? 3 : 2;
}

double orbit_not_reached_fitness(const Mission& mission, const EarthModel& earth, const AscentResult& ascent) {
  const double h_target = mission.target_altitude_m;
  const auto& orbit = ascent.final_orbit;
  const double a_target = earth.radius_m + h_target;
  const double s_a = std::min(2.0, std::abs(orbit.semi_major_axis_m / a_target));  // Eq. 6.4
  const double s_e = 1.0 - orbit.eccentricity;                                     // Eq. 6.5, a circular target
  const double h = ascent.final_altitude_m;
  const double p = h > 0.9 * h_target   ? 16
                   : h > 0.8 * h_target ? 8
                   : h > 0.6 * h_target ? 4
                   : h > 0              ? 2
                                        : 1;  // Eq. 6.6
  // The ORBIT criterion adds the periapsis (a project addition, issue 10): Eq. 6.4-6.5 alone reward
  // a high arc whose periapsis is underground as much as an orbit.
  const double s_p = mission.criterion == OrbitCriterion::orbit && orbit.eccentricity < 1
                         ? std::clamp(orbit.periapsis_altitude_m / h_target, -1.0, 1.0)
                     : mission.criterion == OrbitCriterion::orbit ? -1.0
                                                                  : 0.0;
  return -1e6 * (s_a + s_e + s_p) * p;  // Eq. 6.3
}

LauncherProblem::LauncherProblem(const config::Document& doc, LauncherProblemSettings settings) {
  // What the flight needs to its end (the return included) is checked now, on the config as written,
  // so that a problem lacking it is refused, with its file:line, before a campaign starts.
  config::check_flight_inputs(doc);
  auto inputs =
      read_problem_inputs(doc, config::FreeParameters::mid_range,
                          settings.coupled_return ? FlightInputsOf::ascent_and_return : FlightInputsOf::ascent);
  inputs.design.flight.settings.stop_at_first_violation = true;  // a violation decides the fitness (Eq. 6.2)
  DesignSpace space(doc, settings.coupled_return ? Scope::everything : Scope::vehicle_and_ascent);
  p_ = std::make_unique<Prepared>(Prepared{doc.config(), std::move(space), settings, std::move(inputs)});
}

LauncherProblem::~LauncherProblem() = default;
const DesignSpace& LauncherProblem::space() const { return p_->space; }
const LauncherProblemSettings& LauncherProblem::settings() const { return p_->settings; }

config::Config LauncherProblem::filled(std::span<const double> x) const { return p_->space.fill(p_->base, x); }

Evaluation LauncherProblem::evaluate(std::span<const double> x) const {
  DesignInputs candidate = p_->inputs.design;
  p_->space.apply(x, candidate);
  const auto& s = p_->settings;
  const EvaluationOptions options{.flights = s.coupled_return ? Flights::return_after_orbit : Flights::ascent,
                                  .candidate = true};
  return launcher_fitness(problem::evaluate(p_->inputs.models, candidate, options), candidate.flight, s);
}

Evaluation launcher_fitness(const EvaluationOutput& e, const config::FlightInputs& flight,
                            const LauncherProblemSettings& s) {
  const bool piecewise = s.formulation == FormulationKind::piecewise;
  Evaluation out;
  if (!e.built()) {
    out.fitness_case = FitnessCase::infeasible_vehicle;
    out.reason = e.infeasible_reason;
    out.fitness = piecewise ? optim::Fitness{{1e6}, 0} : optim::Fitness{{0}, 1e6};  // Eq. 6.1
    return out;
  }
  const Vehicle& v = *e.vehicle;
  out.price_per_flight = e.price_per_flight;
  out.gtow_kg = v.gtow_kg;
  const double objective = s.objective == ObjectiveKind::price ? out.price_per_flight : v.gtow_kg;
  const auto& ascent = *e.ascent;
  out.reason = ascent.reason;
  const double h_target = flight.mission.target_altitude_m;
  if (!ascent.violations.empty() || ascent.outcome == FlightOutcome::crashed ||
      ascent.outcome == FlightOutcome::integrator_failure) {
    const double h = ascent.violations.empty() ? 0.0 : std::max(0.0, ascent.violations.front().altitude_m);
    out.fitness_case = FitnessCase::path_violation;
    out.fitness = piecewise ? optim::Fitness{{-1e3 * h / h_target}, 0}  // Eq. 6.2
                            : optim::Fitness{{objective}, 1 + 1e3 * (1 - std::min(1.0, h / h_target))};
    if (!ascent.violations.empty())
      out.reason = fmt::format("{} violated at {:.1f} km", ascent.violations.front().constraint, h / 1e3);
    return out;
  }
  if (!ascent.orbit_reached) {
    out.fitness_case = FitnessCase::orbit_not_reached;
    out.fitness =
        piecewise
            ? optim::Fitness{{orbit_not_reached_fitness(flight.mission, flight.settings.earth, ascent)}, 0}
            : optim::Fitness{
                  {objective},
                  std::max(assess_orbit(flight.mission, ascent.final_altitude_m, ascent.final_orbit).miss(), 1e-9)};
    return out;
  }
  if (e.descent) {
    const auto& descent = *e.descent;
    out.landed = descent.landed;
    if (!descent.landed) {
      const double distance_km = std::isnan(descent.landing_distance_m) ? 0.0 : descent.landing_distance_m / 1e3;
      const double miss = std::abs(descent.landing_altitude_m) + descent.landing_speed_mps + distance_km;
      out.fitness_case = FitnessCase::orbit_not_reached;
      out.reason = "the orbit is reached, the landing is not: " + descent.reason;
      out.fitness =
          piecewise ? optim::Fitness{{-1e9 - 1e8 / (1 + miss)}, 0} : optim::Fitness{{objective}, 1e-3 * (1 + miss)};
      return out;
    }
  }
  out.fitness_case = FitnessCase::orbit_reached;
  out.fitness =
      piecewise
          ? optim::Fitness{{-1e10 + (s.objective == ObjectiveKind::price ? 10.0 * objective : 1e4 * objective)}, 0}
          // Eq. 6.7
          : optim::Fitness{{objective}, 0};
  return out;
}

}  // namespace srlv::problem
