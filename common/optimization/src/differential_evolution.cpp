#include "srlv/optimization/differential_evolution.hpp"

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "srlv/core/error.hpp"

namespace srlv::optim {

DifferentialEvolution::DifferentialEvolution(Bounds bounds, DeSettings settings)
    : bounds_(std::move(bounds)), settings_(settings), random_(settings.seed) {
  if (bounds_.size() == 0 || bounds_.lower.size() != bounds_.upper.size())
    throw InputError(
        fmt::format("differential evolution: the bounds are empty or of different sizes "
                    "({} lower, {} upper)",
                    bounds_.lower.size(), bounds_.upper.size()));
  for (std::size_t i = 0; i < bounds_.size(); ++i)
    if (!(bounds_.lower[i] <= bounds_.upper[i]))
      throw InputError(fmt::format("differential evolution: lower bound {} ({}) is above the upper ({})", i,
                                   bounds_.lower[i], bounds_.upper[i]));
  if (settings_.population < 5)
    throw InputError(
        fmt::format("differential evolution needs a population of at least 5, not {}", settings_.population));
  if (!(settings_.F > 0 && settings_.F <= 2) || !(settings_.CR >= 0 && settings_.CR <= 1))
    throw InputError(fmt::format("differential evolution: F must be in (0, 2] and CR in [0, 1], not F {} and CR {}",
                                 settings_.F, settings_.CR));
  F_.assign(settings_.population, settings_.F);
  CR_.assign(settings_.population, settings_.CR);
}

std::size_t DifferentialEvolution::best_index() const {
  std::size_t b = 0;
  for (std::size_t i = 1; i < population_.size(); ++i)
    if (better(population_[i].f, population_[b].f)) b = i;
  return b;
}

std::vector<Vector> DifferentialEvolution::ask() {
  const std::size_t np = settings_.population, n = bounds_.size();
  trials_.assign(np, Vector(n));
  if (population_.empty()) {  // the first generation: uniform in the bounds
    for (auto& x : trials_)
      for (std::size_t j = 0; j < n; ++j) x[j] = random_.uniform(bounds_.lower[j], bounds_.upper[j]);
    return trials_;
  }
  const std::size_t b = best_index();
  trial_F_ = F_;
  trial_CR_ = CR_;
  for (std::size_t i = 0; i < np; ++i) {
    std::size_t r[3];
    for (int k = 0; k < 3; ++k) {
      do r[k] = random_.index(np);
      while (r[k] == i || (k > 0 && r[k] == r[0]) || (k > 1 && r[k] == r[1]));
    }
    if (settings_.variant == DeVariant::jde) {
      if (random_.uniform() < 0.1) trial_F_[i] = 0.1 + 0.9 * random_.uniform();
      if (random_.uniform() < 0.1) trial_CR_[i] = random_.uniform();
    }
    const double F = trial_F_[i], CR = trial_CR_[i];
    const Vector& xi = population_[i].x;
    const Vector& xb = population_[b].x;
    const std::size_t forced = random_.index(n);
    for (std::size_t j = 0; j < n; ++j) {
      const Vector &a = population_[r[0]].x, &c = population_[r[1]].x, &d = population_[r[2]].x;
      double mutant = 0;
      switch (settings_.variant) {
        case DeVariant::rand_1_bin:
        case DeVariant::jde: mutant = a[j] + F * (c[j] - d[j]); break;
        case DeVariant::best_1_bin: mutant = xb[j] + F * (c[j] - d[j]); break;
        case DeVariant::current_to_best_1_bin: mutant = xi[j] + F * (xb[j] - xi[j]) + F * (c[j] - d[j]); break;
      }
      double v = (j == forced || random_.uniform() < CR) ? mutant : xi[j];
      if (v < bounds_.lower[j] || v > bounds_.upper[j]) v = random_.uniform(bounds_.lower[j], bounds_.upper[j]);
      trials_[i][j] = v;
    }
  }
  return trials_;
}

void DifferentialEvolution::tell(std::span<const Fitness> fitness) {
  check_told(fitness.size(), trials_.size(), "differential evolution");
  evaluations_ += static_cast<long>(fitness.size());
  if (population_.empty()) {
    for (std::size_t i = 0; i < trials_.size(); ++i) population_.push_back({trials_[i], fitness[i]});
  } else {
    for (std::size_t i = 0; i < trials_.size(); ++i)
      if (!better(population_[i].f, fitness[i])) {  // the trial wins ties (pagmo)
        population_[i] = {trials_[i], fitness[i]};
        F_[i] = trial_F_[i];
        CR_[i] = trial_CR_[i];
      }
  }
  ++generation_;
  progress_.record(generation_, population_[best_index()].f);
}

bool DifferentialEvolution::done() const { return progress_.done(settings_.stop, generation_, evaluations_); }

std::vector<Member> DifferentialEvolution::best() const {
  if (population_.empty()) return {};
  return {population_[best_index()]};
}

DeState DifferentialEvolution::state() const {
  return {population_,
          F_,
          CR_,
          random_.state(),
          generation_,
          evaluations_,
          progress_.last_improvement(),
          progress_.best_objective()};
}

void DifferentialEvolution::restore(const DeState& s) {
  const auto np = static_cast<std::size_t>(settings_.population);
  if (s.population.size() != np || s.F.size() != np || s.CR.size() != np)
    throw std::invalid_argument("differential evolution: a checkpoint of another population size");
  for (const auto& m : s.population)
    if (m.x.size() != bounds_.size())
      throw std::invalid_argument("differential evolution: a checkpoint of another problem size");
  population_ = s.population;
  F_ = s.F;
  CR_ = s.CR;
  random_.restore(s.random_state);
  generation_ = s.generation;
  evaluations_ = s.evaluations;
  progress_.restore(s.last_improvement, s.best_objective);
}

void DifferentialEvolution::receive(const Member& migrant) {
  std::size_t w = 0;
  for (std::size_t i = 1; i < population_.size(); ++i)
    if (better(population_[w].f, population_[i].f)) w = i;
  if (better(migrant.f, population_[w].f)) population_[w] = migrant;
}

}  // namespace srlv::optim
