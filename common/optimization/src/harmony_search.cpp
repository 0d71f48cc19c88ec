#include "srlv/optimization/harmony_search.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>

#include "srlv/core/error.hpp"

namespace srlv::optim {
namespace {

// Crowding distance of each member within its front (Deb et al. 2002).
std::vector<double> crowding(const std::vector<Member>& members, const std::vector<int>& ranks) {
  std::vector<double> distance(members.size(), 0.0);
  const std::size_t objectives = members.front().f.objectives.size();
  const int fronts = *std::max_element(ranks.begin(), ranks.end()) + 1;
  for (int r = 0; r < fronts; ++r) {
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < members.size(); ++i)
      if (ranks[i] == r) front.push_back(i);
    for (std::size_t k = 0; k < objectives; ++k) {
      std::sort(front.begin(), front.end(),
                [&](std::size_t a, std::size_t b) { return members[a].f.objectives[k] < members[b].f.objectives[k]; });
      const double span = members[front.back()].f.objectives[k] - members[front.front()].f.objectives[k];
      distance[front.front()] = distance[front.back()] = std::numeric_limits<double>::infinity();
      if (span <= 0) continue;
      for (std::size_t j = 1; j + 1 < front.size(); ++j)
        distance[front[j]] += (members[front[j + 1]].f.objectives[k] - members[front[j - 1]].f.objectives[k]) / span;
    }
  }
  return distance;
}

}  // namespace

std::vector<int> pareto_ranks(const std::vector<Member>& m) {
  const std::size_t n = m.size();
  std::vector<int> rank(n, -1), dominated_by(n, 0);
  std::vector<std::vector<std::size_t>> dominates_list(n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (i != j && dominates(m[i].f, m[j].f)) {
        dominates_list[i].push_back(j);
        ++dominated_by[j];
      }
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < n; ++i)
    if (dominated_by[i] == 0) front.push_back(i);
  for (int r = 0; !front.empty(); ++r) {
    std::vector<std::size_t> next;
    for (auto i : front) {
      rank[i] = r;
      for (auto j : dominates_list[i])
        if (--dominated_by[j] == 0) next.push_back(j);
    }
    front = std::move(next);
  }
  return rank;
}

HarmonySearch::HarmonySearch(Bounds bounds, IhsSettings settings)
    : bounds_(std::move(bounds)), settings_(settings), random_(settings.seed) {
  const auto& s = settings_;
  if (bounds_.size() == 0 || bounds_.lower.size() != bounds_.upper.size())
    throw InputError(
        fmt::format("harmony search: bad bounds ({} lower, {} upper)", bounds_.lower.size(), bounds_.upper.size()));
  if (s.memory_size < 2)
    throw InputError(fmt::format("harmony search needs a memory of at least 2, not {}", s.memory_size));
  if (s.batch < 1) throw InputError(fmt::format("harmony search needs a batch of at least 1, not {}", s.batch));
  if (!(s.hmcr >= 0 && s.hmcr <= 1) || !(s.par_min <= s.par_max) || !(s.bw_min > 0 && s.bw_min <= s.bw_max))
    throw InputError(
        fmt::format("harmony search: HMCR in [0, 1], par_min <= par_max, 0 < bw_min <= bw_max, "
                    "not HMCR {}, par {} to {}, bw {} to {}",
                    s.hmcr, s.par_min, s.par_max, s.bw_min, s.bw_max));
}

std::vector<Vector> HarmonySearch::ask() {
  const std::size_t n = bounds_.size();
  pending_.clear();
  if (memory_.empty()) {
    for (int k = 0; k < settings_.memory_size; ++k) {
      Vector x(n);
      for (std::size_t j = 0; j < n; ++j) x[j] = random_.uniform(bounds_.lower[j], bounds_.upper[j]);
      pending_.push_back(std::move(x));
    }
    return pending_;
  }
  const double progress =
      std::min(1.0, static_cast<double>(evaluations_) / static_cast<double>(std::max(1L, settings_.improvisations)));
  const double par = settings_.par_min + (settings_.par_max - settings_.par_min) * progress;
  const double bw = settings_.bw_max * std::exp(std::log(settings_.bw_min / settings_.bw_max) * progress);
  for (int k = 0; k < settings_.batch; ++k) {
    Vector x(n);
    for (std::size_t j = 0; j < n; ++j) {
      const double lo = bounds_.lower[j], hi = bounds_.upper[j];
      if (random_.uniform() < settings_.hmcr) {
        x[j] = memory_[random_.index(memory_.size())].x[j];
        if (random_.uniform() < par) x[j] = std::clamp(x[j] + (2 * random_.uniform() - 1) * bw * (hi - lo), lo, hi);
      } else {
        x[j] = random_.uniform(lo, hi);
      }
    }
    pending_.push_back(std::move(x));
  }
  return pending_;
}

void HarmonySearch::admit(const Member& m) {
  if (m.f.objectives.size() == 1) {
    auto worst = std::max_element(memory_.begin(), memory_.end(),
                                  [](const Member& a, const Member& b) { return better(a.f, b.f); });
    if (better(m.f, worst->f)) *worst = m;
    return;
  }
  memory_.push_back(m);
  const auto ranks = pareto_ranks(memory_);
  const auto distance = crowding(memory_, ranks);
  std::size_t worst = 0;
  for (std::size_t i = 1; i < memory_.size(); ++i)
    if (ranks[i] > ranks[worst] || (ranks[i] == ranks[worst] && distance[i] < distance[worst])) worst = i;
  memory_.erase(memory_.begin() + static_cast<std::ptrdiff_t>(worst));
}

void HarmonySearch::tell(std::span<const Fitness> fitness) {
  check_told(fitness.size(), pending_.size(), "harmony search");
  evaluations_ += static_cast<long>(fitness.size());
  if (memory_.empty()) {
    for (std::size_t i = 0; i < pending_.size(); ++i) memory_.push_back({pending_[i], fitness[i]});
  } else {
    for (std::size_t i = 0; i < pending_.size(); ++i) admit({pending_[i], fitness[i]});
  }
  ++steps_;
  if (memory_.front().f.objectives.size() == 1) progress_.record(steps_, best().front().f);
}

bool HarmonySearch::done() const {
  if (settings_.improvisations > 0 && evaluations_ >= settings_.improvisations + settings_.memory_size) return true;
  return progress_.done(settings_.stop, steps_, evaluations_);
}

std::vector<Member> HarmonySearch::best() const {
  if (memory_.empty()) return {};
  if (memory_.front().f.objectives.size() == 1)
    return {*std::min_element(memory_.begin(), memory_.end(),
                              [](const Member& a, const Member& b) { return better(a.f, b.f); })};
  const auto ranks = pareto_ranks(memory_);
  std::vector<Member> front;
  for (std::size_t i = 0; i < memory_.size(); ++i)
    if (ranks[i] == 0) front.push_back(memory_[i]);
  return front;
}

}  // namespace srlv::optim
