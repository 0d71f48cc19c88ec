#pragma once
// The reuse-trajectory problem (thesis section 6.2.2): for a vehicle and its ascent, the return
// parameters that are free in the config (boostback time, yaw, re-entry start and end, ...) -> the
// return -> three objectives (Eq. 6.8-6.11), for the harmony search. A free landing-burn start
// altitude is not searched but solved in each evaluation, so that the stage stops at the ground:
//   f1 = p (h_final - h_target), f2 = p v_final, f3 = p |d_final - d_target|
//   p = 1e12 if v > 400 m/s and dd > 50 km, 1e9 if v > 100 m/s and dd > 10 km, 1e6 if v > 40 m/s and
//       dd > 5 km, else 1 (a DRL return without a target distance counts dd = 0).
// Project additions: a return that breaks a descent path constraint (200 kPa, 20 g), and an
// infeasible return (its re-entry burn stopped the fall, or a burn ran out of propellant before the
// stage was down) take p = 1e6 at least: never better than a 5 km miss at 40 m/s, finite, and still
// ordered by how close they came (the altitude where the fall stopped, the speed the stage hit the
// ground with, the distance). A return the integrator could not fly, or a parameter set the config
// refuses, scores 1e15 on all three.

#include <memory>

#include "srlv/config/document.hpp"
#include "srlv/problem/design_space.hpp"
#include "srlv/trajectory/simulate.hpp"

namespace srlv::problem {

inline constexpr double kPenaltyMultiplier = 1e6;  // p of Eq. 6.11's 5 km / 40 m/s case
inline constexpr double kNotFlownFitness = 1e15;

// The return could not be flown to the ground as planned: its re-entry burn stopped the fall, or a
// burn ran out of propellant (and the stage did not land anyway).
bool infeasible_return(const DescentResult& d);

// The three objectives of a flown (or not flown) return, as above.
optim::Fitness return_fitness(const DescentResult& d);

struct ReuseEvaluation {
  optim::Fitness fitness;
  DescentResult descent;
};

class ReuseProblem {
 public:
  // `doc` is the config with the vehicle's parameters fixed (the first loop's optimum).
  explicit ReuseProblem(const config::Document& doc);
  ~ReuseProblem();
  const DesignSpace& space() const;
  bool ascent_flown() const;  // false: the first stage never separated, nothing to optimise
  ReuseEvaluation evaluate(std::span<const double> x) const;
  config::Config filled(std::span<const double> x) const;

 private:
  struct Prepared;
  std::unique_ptr<Prepared> p_;
};

}  // namespace srlv::problem
