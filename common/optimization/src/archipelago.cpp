#include "srlv/optimization/archipelago.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "srlv/core/error.hpp"

namespace srlv::optim {

Archipelago::Archipelago(const Bounds& bounds, ArchipelagoSettings settings) : settings_(settings) {
  if (settings_.islands < 1)
    throw InputError(fmt::format("an archipelago needs at least one island, not {}", settings_.islands));
  for (int k = 0; k < settings_.islands; ++k) {
    DeSettings s = settings_.island;
    s.seed = settings_.island.seed + static_cast<std::uint64_t>(k);
    s.stop = {};  // the archipelago decides when to stop
    islands_.emplace_back(bounds, s);
  }
}

std::vector<Vector> Archipelago::ask() {
  std::vector<Vector> batch;
  batch_sizes_.clear();
  for (auto& island : islands_) {
    auto part = island.ask();
    batch_sizes_.push_back(part.size());
    for (auto& x : part) batch.push_back(std::move(x));
  }
  return batch;
}

void Archipelago::tell(std::span<const Fitness> fitness) {
  std::size_t offset = 0;
  for (std::size_t k = 0; k < islands_.size(); ++k) {
    islands_[k].tell(fitness.subspan(offset, batch_sizes_[k]));
    offset += batch_sizes_[k];
  }
  ++generation_;
  if (settings_.migration_interval > 0 && generation_ % settings_.migration_interval == 0) migrate();
  progress_.record(generation_, best().front().f);
}

void Archipelago::migrate() {
  const std::size_t n = islands_.size();
  if (n < 2) return;
  // Choose every migrant before any island changes, so the order of the islands does not matter.
  std::vector<Member> champions;
  for (const auto& island : islands_) champions.push_back(island.best().front());
  for (std::size_t i = 0; i < n; ++i) {
    if (settings_.topology == Topology::ring) {
      islands_[i].receive(champions[(i + n - 1) % n]);
    } else {
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) islands_[i].receive(champions[j]);
    }
  }
}

Archipelago::State Archipelago::state() const {
  State s{{}, generation_, progress_.last_improvement(), progress_.best_objective()};
  for (const auto& island : islands_) s.islands.push_back(island.state());
  return s;
}

void Archipelago::restore(const State& s) {
  if (s.islands.size() != islands_.size())
    throw std::invalid_argument("archipelago: a checkpoint of another number of islands");
  for (std::size_t k = 0; k < islands_.size(); ++k) islands_[k].restore(s.islands[k]);
  generation_ = s.generation;
  progress_.restore(s.last_improvement, s.best_objective);
}

long Archipelago::evaluations() const {
  long e = 0;
  for (const auto& island : islands_) e += island.evaluations();
  return e;
}

bool Archipelago::done() const { return progress_.done(settings_.stop, generation_, evaluations()); }

std::vector<Member> Archipelago::best() const {
  std::vector<Member> out;
  for (const auto& island : islands_) {
    const auto b = island.best();
    if (!b.empty() && (out.empty() || better(b.front().f, out.front().f))) out = b;
  }
  return out;
}

}  // namespace srlv::optim
