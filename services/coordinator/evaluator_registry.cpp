#include "evaluator_registry.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

namespace srlv::coordinator {

EvaluatorRegistry::Seen EvaluatorRegistry::on_status(const wire::StatusMessage& s, Clock::time_point now) {
  const auto it = live_.find(s.evaluator);
  const bool bound_elsewhere = it != live_.end() && s.sender != it->second.sender;
  if (!s.alive) {
    if (it == live_.end() || (s.sender != 0 && bound_elsewhere)) return Seen::ignored;
    live_.erase(it);  // gone (sender 0: its writer is no longer matched)
    return Seen::gone;
  }
  if (s.sender == 0) return Seen::ignored;
  if (bound_elsewhere) {  // another participant claims a bound id: not believed
    if (++foreign_statuses_ <= 5)
      spdlog::warn("campaign {}: ignored a status for evaluator {} from another participant", campaign_, s.evaluator);
    return Seen::refused;
  }
  if (s.campaign != campaign_ || s.model_version != wire::model_version()) {
    if (it == live_.end()) return Seen::ignored;
    live_.erase(it);
    return Seen::gone;
  }
  const std::uint32_t capacity = std::clamp<std::uint32_t>(s.capacity, 1, kMaxEvaluatorCapacity);
  if (it != live_.end()) {
    it->second.capacity = capacity;
    it->second.weight = std::min(it->second.weight, capacity);
    return Seen::updated;
  }
  const auto ids_of_sender =
      std::count_if(live_.begin(), live_.end(), [&](const auto& entry) { return entry.second.sender == s.sender; });
  if (!wire::addressable_evaluator_id(s.evaluator)) return refuse(s, "not an id of a partition");
  if (live_.size() >= kMaxEvaluators) return refuse(s, "too many evaluators");
  if (static_cast<std::size_t>(ids_of_sender) >= kMaxIdsPerParticipant)
    return refuse(s, "too many evaluator ids from one participant");
  Peer p;
  p.sender = s.sender;
  p.capacity = p.weight = capacity;
  p.joined = now;
  live_.emplace(s.evaluator, p);
  return Seen::joined;
}

EvaluatorRegistry::Seen EvaluatorRegistry::refuse(const wire::StatusMessage& s, const char* why) {
  if (++foreign_statuses_ <= 5) spdlog::warn("campaign {}: ignored evaluator '{}': {}", campaign_, s.evaluator, why);
  return Seen::refused;
}

EvaluatorRegistry::Peer* EvaluatorRegistry::bound(const std::string& id, wire::Sender sender) {
  const auto it = live_.find(id);
  return it != live_.end() && it->second.sender == sender ? &it->second : nullptr;
}

void EvaluatorRegistry::begin_batch(std::uint64_t batch) {
  batch_ = batch;
  late_.clear();
  for (auto& [id, p] : live_) p.in_flight = 0;
}

void EvaluatorRegistry::end_batch() {
  for (auto& [id, p] : live_)  // a batch answered in time: back to full capacity
    if (!p.tripped() && !late_.count(id) && p.recovered_batch != batch_) p.weight = p.capacity;
}

std::vector<std::pair<const std::string*, EvaluatorRegistry::Peer*>> EvaluatorRegistry::turn_order() {
  std::vector<std::pair<const std::string*, Peer*>> order;
  for (auto& [id, p] : live_) order.emplace_back(&id, &p);
  if (!order.empty())
    std::rotate(order.begin(), order.begin() + static_cast<long>(rotation_++ % order.size()), order.end());
  return order;
}

bool EvaluatorRegistry::any_healthy() const {
  return std::any_of(live_.begin(), live_.end(), [](const auto& entry) { return !entry.second.tripped(); });
}

std::size_t EvaluatorRegistry::total_threads(bool healthy_exist) const {
  std::size_t threads = 0;
  for (const auto& [id, p] : live_) threads += threads_of(p, healthy_exist);
  return std::max<std::size_t>(1, threads);
}

void EvaluatorRegistry::trip(const std::string& id, const std::string& why) {
  auto& p = live_.at(id);
  p.weight = 0;
  p.tripped_batch = batch_;
  ++trips_;
  late_.insert(id);
  if (trips_ <= 20)
    spdlog::warn("campaign {}: evaluator {} {}: its candidates go elsewhere, it gets no work until it answers a probe",
                 campaign_, id, why);
}

bool EvaluatorRegistry::recover(const std::string& id) {
  auto& p = live_.at(id);
  if (!p.tripped()) return false;
  p.weight = std::max(1u, p.capacity / 2);
  p.recovered_batch = batch_;
  spdlog::info("campaign {}: evaluator {} answered again: it gets work again", campaign_, id);
  return true;
}

void EvaluatorRegistry::record_evaluation_time(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return;  // not a time
  mean_evaluation_s_ = mean_evaluation_s_ > 0 ? 0.9 * mean_evaluation_s_ + 0.1 * seconds : std::max(seconds, 1e-9);
}

}  // namespace srlv::coordinator
