#pragma once
// The seam between the optimisation algorithms and whatever computes fitness. An algorithm is asked
// for a batch of candidates and told their fitness; it never calls the model itself, so a batch can
// be evaluated on a thread pool or, later, by evaluator processes over DDS. Everything an algorithm
// draws comes from its own seeded generator, in an order that does not depend on how or in what
// order the fitness values were computed: the same seed gives the same batches and the same result.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace srlv::optim {

using Vector = std::vector<double>;

// The fitness of a candidate: its objectives (minimised) and, for the constrained formulation, its
// total constraint violation (0: feasible). Compared by Deb's feasibility rules: a feasible candidate
// beats an infeasible one, two infeasible ones by their violation, two feasible ones by objective.
struct Fitness {
  std::vector<double> objectives;
  double violation = 0;
};

bool better(const Fitness& a, const Fitness& b);     // single objective (the first)
bool dominates(const Fitness& a, const Fitness& b);  // Pareto, with the feasibility rules first

struct Bounds {
  Vector lower, upper;
  std::size_t size() const { return lower.size(); }
};

struct Member {
  Vector x;
  Fitness f;
};

// Computes the fitness of a batch of candidates; the result is in the order of the batch.
class BatchEvaluator {
 public:
  virtual ~BatchEvaluator() = default;
  virtual std::vector<Fitness> evaluate(std::span<const Vector> batch) = 0;
};

// When to stop (any of them; 0: not used).
struct StoppingRules {
  long generations = 0;
  long evaluations = 0;
  long stagnation_generations = 0;  // no improvement of the best for this many generations
  double target_fitness = -1e300;   // stop once the best objective is at or below it (feasible)
};

// What the stopping rules need to remember, shared by every algorithm.
class Progress {
 public:
  // After a generation: the best member's fitness now.
  void record(long generation, const Fitness& best);
  bool done(const StoppingRules& rules, long generation, long evaluations) const;

  // For checkpoints.
  long last_improvement() const { return last_improvement_; }
  double best_objective() const { return best_objective_; }
  void restore(long last_improvement, double best_objective) {
    last_improvement_ = last_improvement;
    best_objective_ = best_objective;
  }

 private:
  long last_improvement_ = 0;
  double best_objective_ = 1e300;  // feasible only
};

// Throws std::invalid_argument naming the algorithm when a batch's fitness does not match its size.
void check_told(std::size_t told, std::size_t asked, const char* algorithm);

class Algorithm {
 public:
  virtual ~Algorithm() = default;
  virtual std::vector<Vector> ask() = 0;                    // the next batch
  virtual void tell(std::span<const Fitness> fitness) = 0;  // its fitness, in batch order
  virtual long generation() const = 0;
  virtual long evaluations() const = 0;
  virtual bool done() const = 0;
  virtual std::vector<Member> best() const = 0;  // one member, or the Pareto front
};

// Drives an algorithm to its end with an evaluator; `progress` is called after every generation.
void run(Algorithm& algorithm, BatchEvaluator& evaluator, const std::function<void(const Algorithm&)>& progress = {});

}  // namespace srlv::optim
