#pragma once
// Differential evolution (Storn and Price 1997) evaluated a generation at a time: every trial of a
// generation is built from the population before it (as pagmo's de does), so a generation is one
// batch. Variants rand/1/bin, best/1/bin, current-to-best/1/bin and the self-adaptive jDE (Brest et
// al. 2006: F and CR per member, regenerated with probability 0.1). A trial outside the bounds is
// redrawn uniformly in them (pagmo's repair).

#include "srlv/optimization/algorithm.hpp"
#include "srlv/optimization/random.hpp"

namespace srlv::optim {

enum class DeVariant { rand_1_bin, best_1_bin, current_to_best_1_bin, jde };

struct DeSettings {
  int population = 20;
  DeVariant variant = DeVariant::rand_1_bin;
  double F = 0.8;   // differential weight
  double CR = 0.9;  // crossover probability
  std::uint64_t seed = 1;
  StoppingRules stop;
};

// Everything a generation leaves behind, for checkpoints: restoring it continues bit for bit.
struct DeState {
  std::vector<Member> population;
  std::vector<double> F, CR;
  std::string random_state;
  long generation = 0, evaluations = 0;
  long last_improvement = 0;
  double best_objective = 1e300;
};

class DifferentialEvolution final : public Algorithm {
 public:
  DifferentialEvolution(Bounds bounds, DeSettings settings);  // throws InputError (bad settings), naming the values
  std::vector<Vector> ask() override;
  void tell(std::span<const Fitness> fitness) override;
  long generation() const override { return generation_; }
  long evaluations() const override { return evaluations_; }
  bool done() const override;
  std::vector<Member> best() const override;

  // For the islands: the population, and a migrant taking the worst member's place if it is better.
  const std::vector<Member>& population() const { return population_; }
  void receive(const Member& migrant);

  DeState state() const;
  void restore(const DeState& state);  // throws std::invalid_argument if it does not fit the settings

 private:
  std::size_t best_index() const;
  Bounds bounds_;
  DeSettings settings_;
  Random random_;
  std::vector<Member> population_;
  std::vector<Vector> trials_;
  std::vector<double> F_, CR_, trial_F_, trial_CR_;  // jDE
  long generation_ = 0;
  long evaluations_ = 0;
  Progress progress_;
};

}  // namespace srlv::optim
