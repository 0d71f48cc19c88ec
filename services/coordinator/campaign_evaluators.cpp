#include "campaign_evaluators.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "chunk_size.hpp"
#include "srlv/config/document.hpp"

namespace srlv::coordinator {

using Clock = std::chrono::steady_clock;

std::vector<optim::Fitness> ThreadCampaignEvaluator::evaluate(std::span<const optim::Vector> batch) {
  last_.assign(batch.size(), {});
  pool_.parallel_for(batch.size(), [&](std::size_t i) { last_[i] = problem_.evaluate(batch[i]); });
  std::vector<optim::Fitness> out;
  for (const auto& e : last_) out.push_back(e.fitness);
  return out;
}

DdsCampaignEvaluator::DdsCampaignEvaluator(wire::Bus& bus, std::string campaign, DdsSettings settings)
    : bus_(bus), campaign_(std::move(campaign)), settings_(settings), created_(Clock::now()) {}

std::uint64_t DdsCampaignEvaluator::problem_hash() const {
  return settings_.problem_hash != 0 ? settings_.problem_hash : bus_.published_problem_hash();
}

void DdsCampaignEvaluator::check_ownership(bool claiming) {
  bus_.take_problems([&](wire::ProblemMessage&& p) {
    if (!p.alive || p.campaign != campaign_ || p.coordinator == bus_.coordinator_id()) return;
    if (claiming)
      throw config::ConfigError("--campaign", 0, "--campaign",
                                fmt::format("campaign {} is owned by a live coordinator ({}): choose another id, or stop that one", campaign_,
                                            p.coordinator));
    if (++foreign_problems_ <= 5)
      spdlog::warn("campaign {}: another participant ({}) published a problem for this campaign: ignored (evaluators serve the owner)",
                   campaign_, p.coordinator);
  });
}

namespace {
constexpr std::uint64_t kProbeEvery = 4;                        // batches between probes of a tripped evaluator
constexpr auto kMatchWait = std::chrono::milliseconds(2000);    // how long a new evaluator's reader may take to match
constexpr auto kClaimWindow = std::chrono::milliseconds(1500);  // how long another owner's Problem may take to arrive
constexpr std::size_t kMaxEvaluators = 1024;    // evaluator ids followed at once (a flood of statuses is not)
constexpr std::size_t kMaxIdsPerParticipant = 4; // evaluator ids one participant may announce (srlv-evaluator: one per campaign)
}  // namespace

void DdsCampaignEvaluator::update_evaluators() {
  bus_.take_statuses([&](wire::StatusMessage&& s) {
    const auto it = live_.find(s.evaluator);
    const bool bound_elsewhere = it != live_.end() && s.sender != it->second.sender;
    const auto forget = [&] {
      live_.erase(it);
      bus_.forget_evaluator(s.evaluator);
    };
    if (!s.alive) {
      if (it != live_.end() && (s.sender == 0 || !bound_elsewhere)) forget();  // gone (0: its writer is no longer matched)
      return;
    }
    if (s.sender == 0) return;
    if (bound_elsewhere) {  // another participant claims a bound id: not believed
      if (++foreign_statuses_ <= 5)
        spdlog::warn("campaign {}: ignored a status for evaluator {} from another participant", campaign_, s.evaluator);
      return;
    }
    if (s.campaign != campaign_ || s.model_version != wire::model_version()) {
      if (it != live_.end()) forget();
      return;
    }
    const std::uint32_t capacity = std::clamp<std::uint32_t>(s.capacity, 1, kMaxEvaluatorCapacity);
    if (it != live_.end()) {
      it->second.capacity = capacity;
      it->second.weight = std::min(it->second.weight, capacity);
      return;
    }
    const auto ids_of_sender = std::count_if(live_.begin(), live_.end(), [&](const auto& entry) { return entry.second.sender == s.sender; });
    const char* refused = !wire::addressable_evaluator_id(s.evaluator)                        ? "not an id of a partition"
                          : live_.size() >= kMaxEvaluators                                     ? "too many evaluators"
                          : static_cast<std::size_t>(ids_of_sender) >= kMaxIdsPerParticipant ? "too many evaluator ids from one participant"
                                                                                              : nullptr;
    if (refused) {
      if (++foreign_statuses_ <= 5) spdlog::warn("campaign {}: ignored evaluator '{}': {}", campaign_, s.evaluator, refused);
      return;
    }
    Peer p;
    p.sender = s.sender;
    p.capacity = p.weight = capacity;
    p.joined = Clock::now();
    live_.emplace(s.evaluator, p);
  });
}

std::vector<optim::Fitness> DdsCampaignEvaluator::evaluate(std::span<const optim::Vector> batch) {
  ++batch_;
  // The campaign id is ours alone: a live coordinator that already owns it makes this one refuse to
  // start (its durable Problem reaches us within discovery, kClaimWindow on loopback). The first batch
  // is evaluated meanwhile (an evaluator bound to the other owner drops our chunks; one bound to us
  // is released when we exit), and returns only once the window has passed.
  const bool claiming = batch_ == 1 && settings_.claim_id;
  check_ownership(claiming);
  const auto waiting_since = Clock::now();
  for (update_evaluators(); live_.empty(); update_evaluators()) {
    if (Clock::now() - waiting_since > settings_.evaluator_wait) throw std::runtime_error("no evaluator joined the campaign " + campaign_);
    bus_.wait(100);
    check_ownership(claiming);
  }

  // Every candidate waits in `queue` until a chunk takes it; a chunk that is answered, or given up
  // (its evaluator gone, tripped or past the deadline: its candidates queued again), is closed. A
  // closed chunk's late answer still counts for the candidates not yet done.
  struct Chunk {
    std::string evaluator;
    wire::Sender sender = 0;
    std::vector<std::uint32_t> indices;  // ascending
    Clock::time_point sent;
    bool open = true;
    bool probe = false;  // a tripped evaluator's test: its candidate is also held by a healthy one
  };
  const std::size_t n = batch.size();
  std::vector<Chunk> chunks;
  std::deque<std::uint32_t> queue;
  for (std::uint32_t i = 0; i < n; ++i) queue.push_back(i);
  std::vector<char> done(n, 0);
  std::vector<std::set<std::string>> failed_by(n);  // the evaluators that answered a candidate with an error
  std::vector<std::uint32_t> held;                   // failed candidates, until an evaluator that has not failed them lives
  std::string last_error;
  std::size_t left = n;
  auto last_accepted = Clock::now();  // when a result was last accepted
  std::vector<optim::Fitness> out(n);
  last_.assign(n, {});
  for (auto& [id, p] : live_) p.in_flight = 0;
  std::set<std::string> late;  // evaluators that missed this batch's deadline
  const std::uint64_t hash = problem_hash();

  const auto any_healthy = [&] {
    return std::any_of(live_.begin(), live_.end(), [](const auto& entry) { return !entry.second.tripped(); });
  };
  // When every live evaluator is tripped, they all get work again (by capacity).
  const auto threads_of = [&](const Peer& p, bool healthy_exist) { return healthy_exist ? p.weight : p.capacity; };
  const auto total_threads = [&](bool healthy_exist) {
    std::size_t threads = 0;
    for (const auto& [id, p] : live_) threads += threads_of(p, healthy_exist);
    return std::max<std::size_t>(1, threads);
  };
  const auto send = [&](const std::string& id, Peer& p, std::vector<std::uint32_t> indices, bool probe) {
    std::sort(indices.begin(), indices.end());
    wire::AssignmentMessage m{campaign_, id, batch_, static_cast<std::uint32_t>(chunks.size()), {}, hash};
    m.candidates.reserve(indices.size());
    for (auto i : indices) m.candidates.push_back({i, batch[i]});
    if (!bus_.publish(m)) return false;  // the writer stayed blocked: tried again later
    chunks.push_back({id, p.sender, std::move(indices), Clock::now(), true, probe});
    if (!probe) ++p.in_flight;
    return true;
  };
  // Closes a chunk (answered or given up): its evaluator has room for another.
  const auto close = [&](Chunk& c) {
    if (!c.open) return;
    c.open = false;
    if (const auto peer = live_.find(c.evaluator); peer != live_.end() && peer->second.sender == c.sender && !c.probe && peer->second.in_flight > 0)
      --peer->second.in_flight;
  };
  // Gives a chunk up: closed, its candidates not done wait again.
  const auto give_up = [&](Chunk& c) {
    close(c);
    if (c.probe) return;
    for (auto i : c.indices)
      if (!done[i]) {
        queue.push_front(i);
        ++reassigned_;
      }
  };
  const auto trip = [&](const std::string& id, Peer& p, Clock::time_point now, const std::string& why) {
    p.weight = 0;
    p.tripped_batch = batch_;
    p.tripped_at = now;
    ++trips_;
    late.insert(id);
    if (trips_ <= 20)
      spdlog::warn("campaign {}: evaluator {} {}: its candidates go elsewhere, it gets no work until it answers a probe", campaign_, id, why);
    for (auto& c : chunks)  // a ghost costs one deadline, not one per chunk
      if (c.open && c.evaluator == id && c.sender == p.sender) give_up(c);
  };
  // Chunks to every evaluator with room, one each in turn, while candidates wait.
  const auto dispatch = [&] {
    const bool healthy_exist = any_healthy();
    // In turn from a rotating start: no evaluator id is first every time.
    std::vector<std::pair<const std::string*, Peer*>> order;
    for (auto& [id, p] : live_) order.emplace_back(&id, &p);
    if (!order.empty()) std::rotate(order.begin(), order.begin() + static_cast<long>(rotation_++ % order.size()), order.end());
    for (bool sent = true; sent && !queue.empty();) {
      sent = false;
      for (auto [id_ptr, peer_ptr] : order) {
        const std::string& id = *id_ptr;
        Peer& p = *peer_ptr;
        while (!queue.empty() && done[queue.front()]) queue.pop_front();
        if (queue.empty()) break;
        const std::size_t threads = total_threads(healthy_exist);
        const std::size_t size = chunk_size(mean_evaluation_s_, queue.size(), threads);
        if (p.in_flight >= chunks_per_thread(queue.size(), threads, size) * threads_of(p, healthy_exist)) continue;
        // Assignments are volatile: a new evaluator's reader must have matched first (one that
        // announces itself and never matches holds its share up once, by kMatchWait).
        if (!p.matched) p.matched = bus_.assignment_reader_matched(id) || Clock::now() - p.joined > kMatchWait;
        if (!p.matched) continue;
        std::vector<std::uint32_t> indices;
        while (!queue.empty() && indices.size() < size) {
          if (!done[queue.front()]) indices.push_back(queue.front());
          queue.pop_front();
        }
        const auto taken = indices;
        if (send(id, p, std::move(indices), false)) {
          sent = true;
        } else {  // its writer stayed blocked: a reader in its partition does not acknowledge
          queue.insert(queue.begin(), taken.begin(), taken.end());
          if (!p.tripped()) trip(id, p, Clock::now(), "cannot be written to (a reader of its partition does not acknowledge)");
        }
      }
    }
  };
  // A result is believed only from the participant the chunk was sent to (sender 0: unknown), for
  // this campaign, its problem and this coordinator (the owner nonce).
  const auto authentic = [&](const wire::ResultMessage& r, const Chunk& c) {
    return r.sender != 0 && r.sender == c.sender && r.evaluator == c.evaluator && r.campaign == campaign_ && r.problem_hash == hash &&
           r.owner == bus_.nonce();
  };
  const auto on_result = [&](wire::ResultMessage&& r) {
    if (r.campaign != campaign_ || r.batch != batch_ || r.chunk >= chunks.size()) {
      ++dropped_;  // late (an earlier batch) or stray
      if (dropped_ <= 20) spdlog::warn("campaign {}: dropped a result for batch {} chunk {} from {} (late or stray)", campaign_, r.batch, r.chunk, r.evaluator);
      return;
    }
    Chunk& c = chunks[r.chunk];
    if (!authentic(r, c)) {
      ++rejected_;  // forged (not from the participant the chunk was sent to), of another problem or coordinator
      if (rejected_ <= 20)
        spdlog::warn("campaign {}: rejected a result for chunk {} of batch {} claiming evaluator {}: {}", campaign_, r.chunk, r.batch, r.evaluator,
                     r.problem_hash != hash    ? "another problem hash"
                     : r.owner != bus_.nonce() ? "an assignment of another coordinator"
                                               : "not from the participant it was sent to");
      return;
    }
    auto peer = live_.find(r.evaluator);
    // A tripped evaluator that answers without an error (a probe, or a late answer) gets half its
    // capacity again, then all of it after a batch in time.
    const bool sound = std::all_of(r.outcomes.begin(), r.outcomes.end(), [](const wire::Outcome& o) { return o.error.empty(); });
    if (peer != live_.end() && peer->second.sender == c.sender && peer->second.tripped() && sound) {
      peer->second.weight = std::max(1u, peer->second.capacity / 2);
      peer->second.recovered_batch = batch_;
      spdlog::info("campaign {}: evaluator {} answered again: it gets work again", campaign_, r.evaluator);
    }
    close(c);
    std::vector<char> answered(c.indices.size(), 0);
    for (auto& o : r.outcomes) {
      const auto at = std::lower_bound(c.indices.begin(), c.indices.end(), o.index);
      if (at == c.indices.end() || *at != o.index) {
        ++rejected_;  // a candidate that was not sent in this chunk
        continue;
      }
      answered[static_cast<std::size_t>(at - c.indices.begin())] = 1;
      if (done[o.index]) {
        ++dropped_;  // answered already (by another chunk, or a duplicate)
        continue;
      }
      bool finite = o.objectives.size() == expected_objectives_ && std::isfinite(o.violation);  // the wrong size is malformed
      for (double v : o.objectives) finite = finite && std::isfinite(v);
      if (!o.error.empty() || !finite) {
        ++dropped_;  // failed or malformed: sent again (its evaluator tripped, so elsewhere when another lives)
        if (dropped_ <= 20)
          spdlog::warn("campaign {}: candidate {} of batch {} came back {} from {}: sent again", campaign_, o.index, batch_,
                       o.error.empty() ? "malformed" : "failed (" + o.error + ")", r.evaluator);
        // An evaluator that fails a candidate is tripped (its problem was refused, or it lies). The
        // candidate goes to an evaluator that has not failed it, and waits for one when every live
        // evaluator has (the campaign then ends after the evaluator wait, with this error); it stops
        // the campaign at once only when three evaluators failed it: one evaluator cannot stop a
        // campaign that others serve, nor one that spoke before the others joined.
        last_error = o.error.empty() ? "a non-finite fitness" : o.error;
        auto& failed = failed_by[o.index];
        failed.insert(r.evaluator);
        if (failed.size() >= 3)
          throw std::runtime_error(fmt::format("candidate {} of batch {} failed on {} evaluators: {}", o.index, batch_, failed.size(), last_error));
        if (peer != live_.end() && peer->second.sender == c.sender && !peer->second.tripped())
          trip(r.evaluator, peer->second, Clock::now(), "answered with an error (" + last_error + ")");
        if (!c.probe) held.push_back(o.index);
        continue;
      }
      out[o.index] = {o.objectives, o.violation};
      auto& e = last_[o.index];
      e.fitness = out[o.index];
      e.fitness_case = static_cast<problem::FitnessCase>(o.fitness_case);
      e.price_per_flight = o.price_per_flight;
      e.gtow_kg = o.gtow_kg;
      if (o.landing != wire::Landing::not_flown) e.landed = o.landing == wire::Landing::landed;
      done[o.index] = 1;
      --left;
      last_accepted = Clock::now();
      if (std::isfinite(o.seconds) && o.seconds >= 0)
        mean_evaluation_s_ = mean_evaluation_s_ > 0 ? 0.9 * mean_evaluation_s_ + 0.1 * o.seconds : std::max(o.seconds, 1e-9);
    }
    for (std::size_t k = 0; k < c.indices.size(); ++k)  // left out of the answer: wait again
      if (!answered[k] && !done[c.indices[k]] && !c.probe) queue.push_front(c.indices[k]);
  };

  dispatch();
  // Probes: one candidate, held by a healthy evaluator as well, for each tripped evaluator due one.
  for (auto& [id, p] : live_) {
    if (!p.tripped() || (batch_ - p.tripped_batch) % kProbeEvery != 0 || n == 0 || !any_healthy()) continue;
    send(id, p, {static_cast<std::uint32_t>(batch_ % n)}, true);
  }
  // The campaign gives up when it has had no evaluator for the whole evaluator wait, counted from
  // the moment the last one went: a long batch on a loaded machine, in which a lease lapses for a
  // moment, is not a campaign without evaluators.
  auto alone_since = Clock::now();
  while (left > 0 || (claiming && Clock::now() - created_ < kClaimWindow)) {
    if (claiming) check_ownership(true);
    bus_.wait(queue.empty() && !claiming ? 100 : 10);
    bus_.take_results(on_result);
    update_evaluators();
    const auto now = Clock::now();
    for (auto& c : chunks) {
      if (!c.open) continue;
      const auto peer = live_.find(c.evaluator);
      if (peer == live_.end() || peer->second.sender != c.sender) {  // gone: its chunks go elsewhere
        give_up(c);
      } else if (now - c.sent > settings_.result_deadline) {
        if (!peer->second.tripped() && !c.probe)
          trip(c.evaluator, peer->second, now, fmt::format("missed the {} ms deadline", settings_.result_deadline.count()));  // gives up all it holds
        else
          give_up(c);
      }
    }
    std::erase_if(held, [&](std::uint32_t i) {
      const bool someone = std::any_of(live_.begin(), live_.end(), [&](const auto& entry) { return !failed_by[i].count(entry.first); });
      if (someone && !done[i]) queue.push_front(i);
      return someone || done[i];
    });
    if (left > 0) dispatch();
    if (!live_.empty()) alone_since = now;
    if (live_.empty() && now - alone_since > settings_.evaluator_wait)
      throw std::runtime_error("every evaluator of campaign " + campaign_ + " is gone");
    // Evaluators that all miss their deadlines, fail or cannot be written to, for the whole evaluator
    // wait without one answer accepted: the campaign ends with the reason instead of retrying forever.
    if (!live_.empty() && !any_healthy() && now - last_accepted > settings_.evaluator_wait)
      throw std::runtime_error(fmt::format("no evaluator of campaign {} has answered for {} s: every one missed its deadline, failed or "
                                           "could not be written to{}", campaign_, settings_.evaluator_wait.count() / 1000,
                                           last_error.empty() ? "" : " (the last failure: " + last_error + ")"));
  }
  for (auto& [id, p] : live_)  // a batch answered in time: back to full capacity
    if (!p.tripped() && !late.count(id) && p.recovered_batch != batch_) p.weight = p.capacity;
  return out;
}

}  // namespace srlv::coordinator
