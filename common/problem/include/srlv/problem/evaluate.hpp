#pragma once
// The one evaluation pipeline (DESIGN.md, "Data flow"): a design -> its design rules -> the vehicle
// (propulsion, structures, assembly) -> the optimiser's vehicle constraints -> its cost and price ->
// its ascent -> its first stage's return. The optimiser's problems, the commands' reports, sweeps,
// sensitivity and Monte Carlo all evaluate through `evaluate`, so that none can disagree with another.
//
// Inputs are read from a config once (`read_problem_inputs`; bad input throws config::ConfigError
// there, with file:line); a candidate's design vector is then applied to a copy of the design
// (DesignSpace::apply), without going back through the config. A design the models cannot build or
// fly is data (`infeasible_reason`, the flight results), never an exception.

#include <optional>
#include <string>
#include <vector>

#include "srlv/config/document.hpp"
#include "srlv/config/read_flight.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/problem/design_space.hpp"
#include "srlv/trajectory/simulate.hpp"

namespace srlv::problem {

// The constraints the optimiser holds a built vehicle to, beyond the design rules. A fixed design
// breaking them is still built and flown (the commands report it), a candidate is infeasible.
struct VehicleLimits {
  // Section 3.5: the engine-length relation fails for LH2 engines of expansion ratio above about 200
  // (RL10B2 280, Vinci 240 against at most 115 for the others): the project's default limit, 150.
  double max_lh2_expansion_ratio = 150;
};

// What stays the same from one candidate to the next: the models' data and constants.
struct ProblemModels {
  PropellantCatalog propellants;  // with the config's propellant prices
  VehicleModelConstants vehicle;
  CostParameters cost;
  CerTable cers;
  MoneyConverter money;  // k EUR 2015 -> k of the config's currency and year
  VehicleLimits limits;
};

struct ProblemInputs {
  ProblemModels models;
  DesignInputs design;
};

// What of the flight is read: nothing (a vehicle and its price), the ascent, or the return as well.
enum class FlightInputsOf { none, ascent, ascent_and_return };

// The models of a config; `cers` replaces the built-in CER table (a Monte Carlo sample's errors).
ProblemModels read_problem_models(const config::Document& doc, CerTable cers = CerTable::builtin());
// The design of a config: a design to build and fly (FreeParameters::refused: every parameter fixed,
// checked as the commands check it), or a problem to optimise (mid_range: free parameters at the
// middle of their ranges, placeholders for the candidates' values, DesignSpace::apply).
DesignInputs read_design_inputs(const config::Document& doc, const PropellantCatalog& propellants,
                                config::FreeParameters free, FlightInputsOf flight = FlightInputsOf::ascent_and_return);
// Both.
ProblemInputs read_problem_inputs(const config::Document& doc, config::FreeParameters free,
                                  FlightInputsOf flight = FlightInputsOf::ascent_and_return);

// Which flights an evaluation flies.
enum class Flights {
  none,                // build and price only
  ascent,              // the ascent alone
  ascent_and_return,   // and the first stage's return whenever the vehicle is reusable (the commands)
  return_after_orbit,  // the return only after an ascent that reached its orbit within its limits (the coupled search)
};

struct EvaluationOptions {
  Flights flights = Flights::ascent_and_return;
  bool candidate = false;  // a candidate of the optimiser: design rules, vehicle limits and the bottom
                           // stage's nozzle within the stage hold (else infeasible) and evaluation
                           // stops at the first that fails
};
// (The flights' settings, e.g. record_history and stop_at_first_violation, are the design's
// flight.settings.)

struct EvaluationOutput {
  std::string infeasible_reason;      // non-empty: the vehicle was not built, or broke a rule or limit
  std::optional<Vehicle> vehicle;     // set when built
  std::optional<CostBreakdown> cost;  // k EUR 2015; set when built
  double price_per_flight = 0;        // k of the config's currency and year; 0 when not built
  std::optional<AscentResult> ascent;
  std::optional<DescentResult> descent;
  bool built() const { return vehicle.has_value(); }
};

EvaluationOutput evaluate(const ProblemModels& models, const DesignInputs& design, const EvaluationOptions& options);
inline EvaluationOutput evaluate(const ProblemInputs& inputs, const EvaluationOptions& options) {
  return evaluate(inputs.models, inputs.design, options);
}

// The vehicle limits a built vehicle breaks, the first one's reason (empty: none): lift-off thrust
// above weight at sea level, with the flight's nozzle flow (a nozzle that separates there has its
// separated thrust), and LH2 expansion ratios within the engine relations' range.
std::optional<std::string> vehicle_limit_fault(const Vehicle& vehicle, const VehicleLimits& limits,
                                               const NozzleFlowModel& nozzle_flow);

}  // namespace srlv::problem
