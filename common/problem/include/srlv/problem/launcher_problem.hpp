#pragma once
// The vehicle-and-ascent problem (thesis section 6.2.1): a design vector -> the vehicle, its
// constraints, its price and its ascent -> the fitness. Pure and thread-safe: everything it reads is
// prepared once by the constructor.
//
// Fitness, piecewise (Eq. 6.1-6.7, the default), minimised:
//   1 infeasible vehicle:                       f = 1e6
//   2 a path constraint violated at h:          f = -1e3 h / h_target
//   3 propellant spent before the target orbit: f = -1e6 (s_a + s_e [+ s_p]) p, s_a = |a / a_target|
//     (capped at 2), s_e = 1 - e (a circular target), p = 16, 8, 4, 2 for a final altitude above
//     0.9, 0.8, 0.6, 0 of the target (the highest that holds, DESIGN.md errata), else 1; with the
//     ORBIT criterion (the default) s_p = h_periapsis / h_target in [-1, 1], -1 off an ellipse
//   4 the target orbit reached:                 f = -1e10 + 10 C (C: price per flight, k of the
//     config's currency) or -1e10 + 1e4 GTOW (kg)
// In the coupled mode (the thesis's recommendation 10.1) the design vector also holds the return's
// free parameters, every candidate that reaches orbit flies its return, and case 4 needs a landing
// within REQ-TR-004..006; reaching orbit without landing scores -1e9 - 1e8 / (1 + miss), miss =
// altitude (m) + speed (m/s) + distance (km), between cases 3 and 4.
// or constrained: the objective (price or GTOW) with a violation that orders the same cases:
// 1e6 for an infeasible vehicle, 1 + 1e3 (1 - h / h_target) for a path constraint, the relative
// misses of the orbit requirements beyond their tolerance (REQ-TR-001..003) for an orbit not reached.

#include <memory>
#include <optional>
#include <string>

#include "srlv/config/document.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/problem/design_space.hpp"
#include "srlv/problem/evaluate.hpp"
#include "srlv/trajectory/simulate.hpp"

namespace srlv::problem {

enum class ObjectiveKind { price, gtow };
enum class FormulationKind { piecewise, constrained };

struct LauncherProblemSettings {
  ObjectiveKind objective = ObjectiveKind::price;
  FormulationKind formulation = FormulationKind::piecewise;
  bool coupled_return = false;
};

enum class FitnessCase { infeasible_vehicle = 1, path_violation = 2, orbit_not_reached = 3, orbit_reached = 4 };

struct Evaluation {
  optim::Fitness fitness;
  FitnessCase fitness_case = FitnessCase::infeasible_vehicle;
  double price_per_flight = 0;  // k of the config's currency; 0 when not built
  double gtow_kg = 0;
  std::optional<bool>
      landed;  // whether the first stage landed; unset: no return flown (only the coupled mode flies one)
  std::string reason;
};

class LauncherProblem {
 public:
  // Reads the config once; throws ConfigError for bad input.
  explicit LauncherProblem(const config::Document& doc, LauncherProblemSettings settings = {});
  ~LauncherProblem();
  const DesignSpace& space() const;
  const LauncherProblemSettings& settings() const;
  Evaluation evaluate(std::span<const double> x) const;
  config::Config filled(std::span<const double> x) const;  // the config with x as fixed values

 private:
  struct Prepared;
  std::unique_ptr<Prepared> p_;
};

LauncherProblemSettings launcher_settings_of(const config::Document& doc);

// The fitness of an evaluated candidate (the cases above), in the flight it was flown with.
Evaluation launcher_fitness(const EvaluationOutput& evaluation, const config::FlightInputs& flight,
                            const LauncherProblemSettings& settings);

// Case 3 of the piecewise fitness (Eq. 6.3-6.6; with the ORBIT criterion a periapsis score s_p =
// h_p / h_target in [-1, 1] joins s_a + s_e, so the search is pulled toward real orbits).
double orbit_not_reached_fitness(const Mission& mission, const EarthModel& earth, const AscentResult& ascent);

// The case (1-4) a fitness stands for, from its value alone (for the records).
int launcher_case_of(const optim::Fitness& f, const LauncherProblemSettings& settings);

}  // namespace srlv::problem
