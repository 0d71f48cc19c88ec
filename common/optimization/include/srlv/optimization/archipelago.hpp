#pragma once
// The island model: several differential-evolution populations evolving side by side, one generation
// of every island in one batch, with the best of a neighbouring island replacing an island's worst
// member (if better) every migration_interval generations. Topologies: ring (island i receives from
// i - 1) and fully connected (from every other island).

#include <memory>

#include "srlv/optimization/differential_evolution.hpp"

namespace srlv::optim {

enum class Topology { ring, fully_connected };

struct ArchipelagoSettings {
  int islands = 4;
  int migration_interval = 10;  // generations; 0: no migration
  Topology topology = Topology::ring;
  DeSettings island;  // each island's; island k is seeded with seed + k
  StoppingRules stop;
};

class Archipelago final : public Algorithm {
 public:
  Archipelago(const Bounds& bounds, ArchipelagoSettings settings);  // throws InputError (bad settings)
  std::vector<Vector> ask() override;
  void tell(std::span<const Fitness> fitness) override;
  long generation() const override { return generation_; }
  long evaluations() const override;
  bool done() const override;
  std::vector<Member> best() const override;
  const std::vector<DifferentialEvolution>& islands() const { return islands_; }

  struct State {
    std::vector<DeState> islands;
    long generation = 0, last_improvement = 0;
    double best_objective = 1e300;
  };
  State state() const;
  void restore(const State& state);  // throws std::invalid_argument if it does not fit

 private:
  void migrate();
  ArchipelagoSettings settings_;
  std::vector<DifferentialEvolution> islands_;
  std::vector<std::size_t> batch_sizes_;
  long generation_ = 0;
  Progress progress_;
};

}  // namespace srlv::optim
