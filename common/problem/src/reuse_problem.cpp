#include "srlv/problem/reuse_problem.hpp"

#include <algorithm>
#include <cmath>

#include "srlv/config/read_flight.hpp"
#include "srlv/config/read_vehicle.hpp"

namespace srlv::problem {

bool infeasible_return(const DescentResult& d) {
  return !d.landed && (d.end == ReturnEnd::reentry_burn_stopped || d.end == ReturnEnd::ran_dry);
}

optim::Fitness return_fitness(const DescentResult& d) {
  if (!d.flown) return {{kNotFlownFitness, kNotFlownFitness, kNotFlownFitness}, 0};
  const double v = d.landing_speed_mps;
  const double dd = std::isnan(d.landing_distance_m) ? 0.0 : d.landing_distance_m;
  double p = (v > 400 && dd > 50e3) ? 1e12 : (v > 100 && dd > 10e3) ? 1e9 : (v > 40 && dd > 5e3) ? 1e6 : 1.0;  // Eq. 6.11
  if (!d.violations.empty()) p = std::max(p, kPenaltyMultiplier);  // a descent path constraint broken (section 4.3)
  if (infeasible_return(d)) p = std::max(p, kPenaltyMultiplier);
  return {{p * std::abs(d.landing_altitude_m), p * v, p * dd}, 0};  // Eq. 6.8-6.10
}

struct ReuseProblem::Prepared {
  config::Config base;
  std::string name;
  DesignSpace space;
  VehicleDesign design;
  Vehicle vehicle;
  config::FlightInputs flight;
  AscentResult ascent;
};

ReuseProblem::ReuseProblem(const config::Document& doc) {
  const auto propellants = PropellantCatalog::builtin();
  auto design = config::read_vehicle_design(doc, propellants);
  // The return's own parameters are free here: read the mission with them at their lower bounds.
  // The landing-burn start, when free, is solved inside every evaluation (the stage stops at the
  // ground) rather than searched: the search then only has to bring the stage over its target.
  DesignSpace space(doc, Scope::return_trajectory, {"landing_burn_start_altitude_m"});
  const auto probe_doc = config::Document::from_config(space.fill(doc.config(), space.bounds().lower), doc.file_name());
  auto flight = config::read_flight_inputs(*probe_doc, design);
  const auto built = build_vehicle(design, propellants, config::read_model_constants(doc));
  if (!built.feasible()) throw std::invalid_argument("the reuse problem needs a feasible vehicle: " + built.reason());
  auto ascent = simulate_ascent(built.value(), flight.mission, flight.settings);
  p_ = std::make_unique<Prepared>(Prepared{doc.config(), doc.file_name(), std::move(space), design, built.value(), flight, ascent});
}

ReuseProblem::~ReuseProblem() = default;
const DesignSpace& ReuseProblem::space() const { return p_->space; }
bool ReuseProblem::ascent_flown() const { return p_->ascent.first_stage_separation.has_value(); }
config::Config ReuseProblem::filled(std::span<const double> x) const { return p_->space.fill(p_->base, x); }

ReuseEvaluation ReuseProblem::evaluate(std::span<const double> x) const {
  ReuseEvaluation out;
  const auto doc = config::Document::from_config(filled(x), p_->name);
  config::FlightInputs inputs;
  try {
    inputs = config::read_flight_inputs(*doc, p_->design);
  } catch (const config::ConfigError&) {
    out.fitness = {{kNotFlownFitness, kNotFlownFitness, kNotFlownFitness}, 0};  // e.g. a re-entry burn ending above its start
    return out;
  }
  out.descent = simulate_return(p_->vehicle, inputs.mission, p_->ascent, inputs.plan, inputs.settings);
  out.fitness = return_fitness(out.descent);
  return out;
}

}  // namespace srlv::problem
