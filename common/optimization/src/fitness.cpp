#include <algorithm>
#include <stdexcept>
#include <string>

#include "srlv/optimization/algorithm.hpp"

namespace srlv::optim {

bool better(const Fitness& a, const Fitness& b) {
  if (a.violation > 0 || b.violation > 0) return a.violation < b.violation;
  return a.objectives.front() < b.objectives.front();
}

bool dominates(const Fitness& a, const Fitness& b) {
  if (a.violation > 0 || b.violation > 0) return a.violation < b.violation;
  bool strictly = false;
  for (std::size_t i = 0; i < a.objectives.size(); ++i) {
    if (a.objectives[i] > b.objectives[i]) return false;
    strictly = strictly || a.objectives[i] < b.objectives[i];
  }
  return strictly;
}

void Progress::record(long generation, const Fitness& best) {
  const double objective = best.violation > 0 ? 1e300 : best.objectives.front();
  if (objective < best_objective_) {
    best_objective_ = objective;
    last_improvement_ = generation;
  }
}

bool Progress::done(const StoppingRules& s, long generation, long evaluations) const {
  if (s.generations > 0 && generation >= s.generations) return true;
  if (s.evaluations > 0 && evaluations >= s.evaluations) return true;
  if (s.stagnation_generations > 0 && generation - last_improvement_ >= s.stagnation_generations) return true;
  return best_objective_ <= s.target_fitness;
}

void check_told(std::size_t told, std::size_t asked, const char* algorithm) {
  if (told != asked)
    throw std::invalid_argument(std::string(algorithm) + ": told " + std::to_string(told) + " fitness values for " +
                                std::to_string(asked) + " candidates");
}

void run(Algorithm& algorithm, BatchEvaluator& evaluator, const std::function<void(const Algorithm&)>& progress) {
  while (!algorithm.done()) {
    const auto batch = algorithm.ask();
    const auto fitness = evaluator.evaluate(batch);
    algorithm.tell(fitness);
    if (progress) progress(algorithm);
  }
}

}  // namespace srlv::optim
