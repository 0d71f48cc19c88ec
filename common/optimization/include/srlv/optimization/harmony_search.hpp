#pragma once
// Improved harmony search (Mahdavi, Fesanghary and Damangir 2007): a harmony memory of HMS members;
// each new harmony takes every variable from the memory with probability HMCR (then, with
// probability PAR, moves it by up to the bandwidth) or uniformly from the bounds. PAR grows linearly
// from par_min to par_max and the bandwidth shrinks exponentially from bw_max to bw_min (fractions of
// each variable's range) over the improvisations. Deviation from the paper, for batch evaluation:
// each step improvises `batch` harmonies from the same memory; they then enter it one by one, in
// batch order. With several objectives the memory keeps the best by non-dominated sorting and
// crowding distance (the worst of memory plus newcomer leaves).

#include "srlv/optimization/algorithm.hpp"
#include "srlv/optimization/random.hpp"

namespace srlv::optim {

struct IhsSettings {
  int memory_size = 10;  // HMS
  double hmcr = 0.85;    // harmony memory consideration rate
  double par_min = 0.35, par_max = 0.99;
  double bw_min = 1e-5, bw_max = 1.0;
  int batch = 8;                // improvisations per step
  long improvisations = 10000;  // the schedule's length (NI); also a stopping rule
  std::uint64_t seed = 1;
  StoppingRules stop;
};

class HarmonySearch final : public Algorithm {
 public:
  HarmonySearch(Bounds bounds, IhsSettings settings);  // throws InputError (bad settings), naming the values
  std::vector<Vector> ask() override;
  void tell(std::span<const Fitness> fitness) override;
  long generation() const override { return steps_; }
  long evaluations() const override { return evaluations_; }
  bool done() const override;
  std::vector<Member> best() const override;  // single objective: the best; several: the non-dominated
  const std::vector<Member>& memory() const { return memory_; }

 private:
  void admit(const Member& m);
  Bounds bounds_;
  IhsSettings settings_;
  Random random_;
  std::vector<Member> memory_;
  std::vector<Vector> pending_;
  long steps_ = 0;
  long evaluations_ = 0;
  Progress progress_;
};

// Non-dominated sorting: the front index of every member (0: the non-dominated).
std::vector<int> pareto_ranks(const std::vector<Member>& members);

}  // namespace srlv::optim
