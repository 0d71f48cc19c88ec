#include "srlv/problem/reuse_problem.hpp"

#include <algorithm>
#include <cmath>

#include "srlv/problem/evaluate.hpp"

namespace srlv::problem {

bool infeasible_return(const DescentResult& d) {
  return !d.landed && (d.end == ReturnEnd::reentry_burn_stopped || d.end == ReturnEnd::ran_dry);
}

optim::Fitness return_fitness(const DescentResult& d) {
  if (!d.flown) return {{kNotFlownFitness, kNotFlownFitness, kNotFlownFitness}, 0};
  const double v = d.landing_speed_mps;
  const double dd = std::isnan(d.landing_distance_m) ? 0.0 : d.landing_distance_m;
  double p = (v > 400 && dd > 50e3)   ? 1e12
             : (v > 100 && dd > 10e3) ? 1e9
             : (v > 40 && dd > 5e3)   ? 1e6
                                      : 1.0;                         // Eq. 6.11
  if (!d.violations.empty()) p = std::max(p, kPenaltyMultiplier);  // a descent path constraint broken (section 4.3)
  if (infeasible_return(d)) p = std::max(p, kPenaltyMultiplier);
  return {{p * std::abs(d.landing_altitude_m), p * v, p * dd}, 0};  // Eq. 6.8-6.10
}

struct ReuseProblem::Prepared {
  config::Config base;
  DesignSpace space;
  DesignInputs design;  // the return's free parameters are placeholders, set by space.apply
  Vehicle vehicle;
  AscentResult ascent;
};

ReuseProblem::ReuseProblem(const config::Document& doc) {
  // The return's own parameters are free here: read at mid-range, then set by each candidate. The
  // landing-burn start, when free, is solved inside every evaluation (the stage stops at the
  // ground) rather than searched: the search then only has to bring the stage over its target.
  auto inputs = read_problem_inputs(doc, config::FreeParameters::mid_range);
  DesignSpace space(doc, Scope::return_trajectory, {"landing_burn_start_altitude_m"});
  const EvaluationOptions ascent_only{.flights = Flights::ascent};
  auto flown = problem::evaluate(inputs, ascent_only);
  if (!flown.built())
    throw std::invalid_argument("the reuse problem needs a feasible vehicle: " + flown.infeasible_reason);
  p_ = std::make_unique<Prepared>(Prepared{doc.config(), std::move(space), std::move(inputs.design),
                                           std::move(*flown.vehicle), std::move(*flown.ascent)});
}

ReuseProblem::~ReuseProblem() = default;
const DesignSpace& ReuseProblem::space() const { return p_->space; }
bool ReuseProblem::ascent_flown() const { return p_->ascent.first_stage_separation.has_value(); }
config::Config ReuseProblem::filled(std::span<const double> x) const { return p_->space.fill(p_->base, x); }

ReuseEvaluation ReuseProblem::evaluate(std::span<const double> x) const {
  ReuseEvaluation out;
  DesignInputs candidate = p_->design;
  p_->space.apply(x, candidate);
  const auto& flight = candidate.flight;
  if (return_plan_fault(flight.plan)) {
    out.fitness = {{kNotFlownFitness, kNotFlownFitness, kNotFlownFitness},
                   0};  // e.g. a re-entry burn ending above its start
    return out;
  }
  out.descent = simulate_return(p_->vehicle, flight.mission, p_->ascent, flight.plan, flight.settings);
  out.fitness = return_fitness(out.descent);
  return out;
}

}  // namespace srlv::problem
