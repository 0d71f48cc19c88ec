#include "batch_dispatch.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "chunk_size.hpp"

namespace srlv::coordinator {

BatchDispatch::BatchDispatch(EvaluatorRegistry& registry, BatchTerms terms, std::span<const optim::Vector> batch,
                             Clock::time_point now)
    : registry_(registry),
      terms_(std::move(terms)),
      batch_(batch),
      done_(batch.size(), 0),
      failed_by_(batch.size()),
      evaluations_(batch.size()),
      left_(batch.size()),
      last_accepted_(now),
      alone_since_(now) {
  for (std::uint32_t i = 0; i < batch.size(); ++i) queue_.push_back(i);
  registry_.begin_batch(terms_.batch);
}

bool BatchDispatch::send(const ChunkLink& link, const std::string& id, wire::Sender sender,
                         std::vector<std::uint32_t> indices, bool probe, Clock::time_point now) {
  std::sort(indices.begin(), indices.end());
  const auto chunk = static_cast<std::uint32_t>(chunks_.size());
  wire::AssignmentMessage m{terms_.campaign, id, terms_.batch, chunk, {}, terms_.problem_hash};
  m.candidates.reserve(indices.size());
  for (auto i : indices) m.candidates.push_back({i, batch_[i]});
  if (!link.publish(m)) return false;  // the writer stayed blocked: tried again later
  chunks_.push_back({id, sender, std::move(indices), now, true, probe});
  return true;
}

std::vector<std::uint32_t> BatchDispatch::take(std::size_t size) {
  std::vector<std::uint32_t> indices;
  while (!queue_.empty() && indices.size() < size) {
    if (!done_[queue_.front()]) indices.push_back(queue_.front());
    queue_.pop_front();
  }
  return indices;
}

void BatchDispatch::dispatch(const ChunkLink& link, Clock::time_point now) {
  const bool healthy_exist = registry_.any_healthy();
  const auto order = registry_.turn_order();
  for (bool sent = true; sent && !queue_.empty();) {
    sent = false;
    for (auto [id_ptr, peer_ptr] : order) {
      const std::string& id = *id_ptr;
      EvaluatorRegistry::Peer& p = *peer_ptr;
      while (!queue_.empty() && done_[queue_.front()]) queue_.pop_front();
      if (queue_.empty()) break;
      const std::size_t threads = registry_.total_threads(healthy_exist);
      const std::size_t size = chunk_size(registry_.mean_evaluation_s(), queue_.size(), threads);
      const std::uint32_t depth = chunks_per_thread(queue_.size(), threads, size);  // the prefetch, while plenty waits
      if (p.in_flight >= depth * EvaluatorRegistry::threads_of(p, healthy_exist)) continue;
      // Assignments are volatile: a new evaluator's reader must have matched first.
      if (!p.matched) p.matched = link.matched(id) || now - p.joined > kMatchWait;
      if (!p.matched) continue;
      const auto taken = take(size);
      if (send(link, id, p.sender, taken, false, now)) {
        ++p.in_flight;
        sent = true;
      } else {  // its writer stayed blocked: a reader in its partition does not acknowledge
        queue_.insert(queue_.begin(), taken.begin(), taken.end());
        if (!p.tripped()) trip(id, "cannot be written to (a reader of its partition does not acknowledge)");
      }
    }
  }
}

void BatchDispatch::send_probes(const ChunkLink& link, Clock::time_point now) {
  const std::size_t n = batch_.size();
  for (const auto& [id, p] : registry_.live()) {
    if (!registry_.probe_due(p) || n == 0 || !registry_.any_healthy()) continue;
    send(link, id, p.sender, {static_cast<std::uint32_t>(terms_.batch % n)}, true, now);
  }
}

// Closes a chunk (answered or given up): its evaluator has room for another.
void BatchDispatch::close(Chunk& c) {
  if (!c.open) return;
  c.open = false;
  if (auto* p = registry_.bound(c.evaluator, c.sender); p && !c.probe && p->in_flight > 0) --p->in_flight;
}

// Gives a chunk up: closed, its candidates not done wait again.
void BatchDispatch::give_up(Chunk& c) {
  close(c);
  if (c.probe) return;
  for (auto i : c.indices)
    if (!done_[i]) {
      queue_.push_front(i);
      ++registry_.counts().reassigned;
    }
}

void BatchDispatch::trip(const std::string& id, const std::string& why) {
  registry_.trip(id, why);
  const wire::Sender sender = registry_.live().at(id).sender;
  for (auto& c : chunks_)  // a ghost costs one deadline, not one per chunk
    if (c.open && c.evaluator == id && c.sender == sender) give_up(c);
}

// A result is believed only for this campaign's batch and one of its chunks, from the participant the
// chunk was sent to (sender 0: unknown), for its problem and this coordinator (the owner nonce).
bool BatchDispatch::believed(const wire::ResultMessage& r) {
  auto& counts = registry_.counts();
  if (r.campaign != terms_.campaign || r.batch != terms_.batch || r.chunk >= chunks_.size()) {
    ++counts.dropped;  // late (an earlier batch) or stray
    if (counts.dropped <= 20)
      spdlog::warn("campaign {}: dropped a result for batch {} chunk {} from {} (late or stray)", terms_.campaign,
                   r.batch, r.chunk, r.evaluator);
    return false;
  }
  const Chunk& c = chunks_[r.chunk];
  if (r.sender != 0 && r.sender == c.sender && r.evaluator == c.evaluator && r.problem_hash == terms_.problem_hash &&
      r.owner == terms_.owner)
    return true;
  ++counts.rejected;  // forged (not from the participant the chunk was sent to), of another problem or coordinator
  if (counts.rejected <= 20)
    spdlog::warn("campaign {}: rejected a result for chunk {} of batch {} claiming evaluator {}: {}", terms_.campaign,
                 r.chunk, r.batch, r.evaluator,
                 r.problem_hash != terms_.problem_hash ? "another problem hash"
                 : r.owner != terms_.owner             ? "an assignment of another coordinator"
                                                       : "not from the participant it was sent to");
  return false;
}

void BatchDispatch::on_result(wire::ResultMessage&& r, Clock::time_point now) {
  if (!believed(r)) return;
  Chunk& c = chunks_[r.chunk];
  // A tripped evaluator that answers without an error (a probe, or a late answer) gets half its
  // capacity again, then all of it after a batch in time.
  const bool sound =
      std::all_of(r.outcomes.begin(), r.outcomes.end(), [](const wire::Outcome& o) { return o.error.empty(); });
  if (sound && registry_.bound(r.evaluator, c.sender)) registry_.recover(r.evaluator);
  close(c);
  auto& counts = registry_.counts();
  std::vector<char> answered(c.indices.size(), 0);
  for (const auto& o : r.outcomes) {
    const auto at = std::lower_bound(c.indices.begin(), c.indices.end(), o.index);
    if (at == c.indices.end() || *at != o.index) {
      ++counts.rejected;  // a candidate that was not sent in this chunk
      continue;
    }
    answered[static_cast<std::size_t>(at - c.indices.begin())] = 1;
    if (done_[o.index]) {
      ++counts.dropped;  // answered already (by another chunk, or a duplicate)
      continue;
    }
    if (!accept(o, now)) fail(o, c, r.evaluator);
  }
  for (std::size_t k = 0; k < c.indices.size(); ++k)  // left out of the answer: wait again
    if (!answered[k] && !done_[c.indices[k]] && !c.probe) queue_.push_front(c.indices[k]);
}

// Records a sound outcome; false when it failed or is malformed.
bool BatchDispatch::accept(const wire::Outcome& o, Clock::time_point now) {
  bool finite = o.objectives.size() == terms_.objectives && std::isfinite(o.violation);  // the wrong size is malformed
  for (double v : o.objectives) finite = finite && std::isfinite(v);
  if (!o.error.empty() || !finite) return false;
  auto& e = evaluations_[o.index];
  e.fitness = {o.objectives, o.violation};
  e.fitness_case = static_cast<problem::FitnessCase>(o.fitness_case);
  e.price_per_flight = o.price_per_flight;
  e.gtow_kg = o.gtow_kg;
  if (o.landing != wire::Landing::not_flown) e.landed = o.landing == wire::Landing::landed;
  done_[o.index] = 1;
  --left_;
  last_accepted_ = now;
  registry_.record_evaluation_time(o.seconds);
  return true;
}

// A failed or malformed outcome: sent again (its evaluator tripped, so elsewhere when another lives).
// An evaluator that fails a candidate is tripped (its problem was refused, or it lies). The candidate
// goes to an evaluator that has not failed it, and waits for one when every live evaluator has (the
// campaign then ends after the evaluator wait, with this error); it stops the campaign at once only
// when three evaluators failed it: one evaluator cannot stop a campaign that others serve, nor one
// that spoke before the others joined.
void BatchDispatch::fail(const wire::Outcome& o, const Chunk& c, const std::string& evaluator) {
  auto& counts = registry_.counts();
  ++counts.dropped;
  if (counts.dropped <= 20)
    spdlog::warn("campaign {}: candidate {} of batch {} came back {} from {}: sent again", terms_.campaign, o.index,
                 terms_.batch, o.error.empty() ? "malformed" : "failed (" + o.error + ")", evaluator);
  last_error_ = o.error.empty() ? "a non-finite fitness" : o.error;
  auto& failed = failed_by_[o.index];
  failed.insert(evaluator);
  if (failed.size() >= 3)
    throw std::runtime_error(fmt::format("candidate {} of batch {} failed on {} evaluators: {}", o.index, terms_.batch,
                                         failed.size(), last_error_));
  if (const auto* p = registry_.bound(evaluator, c.sender); p && !p->tripped())
    trip(evaluator, "answered with an error (" + last_error_ + ")");
  if (!c.probe) held_.push_back(o.index);
}

void BatchDispatch::expire(Clock::time_point now) {
  for (auto& c : chunks_) {
    if (!c.open) continue;
    const auto* peer = registry_.bound(c.evaluator, c.sender);
    if (!peer) {  // gone: its chunks go elsewhere
      give_up(c);
    } else if (now - c.sent > terms_.result_deadline) {
      if (!peer->tripped() && !c.probe)
        trip(c.evaluator, fmt::format("missed the {} ms deadline", terms_.result_deadline.count()));  // gives up all
      else
        give_up(c);
    }
  }
}

void BatchDispatch::release_held() {
  std::erase_if(held_, [&](std::uint32_t i) {
    const auto& live = registry_.live();
    const bool someone =
        std::any_of(live.begin(), live.end(), [&](const auto& entry) { return !failed_by_[i].count(entry.first); });
    if (someone && !done_[i]) queue_.push_front(i);
    return someone || done_[i];
  });
}

void BatchDispatch::check_progress(Clock::time_point now) {
  // The campaign gives up when it has had no evaluator for the whole evaluator wait, counted from the
  // moment the last one went: a long batch on a loaded machine, in which a lease lapses for a moment,
  // is not a campaign without evaluators.
  if (!registry_.empty()) alone_since_ = now;
  if (registry_.empty() && now - alone_since_ > terms_.evaluator_wait)
    throw std::runtime_error("every evaluator of campaign " + terms_.campaign + " is gone");
  // Evaluators that all miss their deadlines, fail or cannot be written to, for the whole evaluator
  // wait without one answer accepted: the campaign ends with the reason instead of retrying forever.
  if (!registry_.empty() && !registry_.any_healthy() && now - last_accepted_ > terms_.evaluator_wait)
    throw std::runtime_error(
        fmt::format("no evaluator of campaign {} has answered for {} s: every one missed its deadline, failed or "
                    "could not be written to{}",
                    terms_.campaign, terms_.evaluator_wait.count() / 1000,
                    last_error_.empty() ? "" : " (the last failure: " + last_error_ + ")"));
}

std::vector<optim::Fitness> BatchDispatch::fitness() const {
  std::vector<optim::Fitness> out;
  out.reserve(evaluations_.size());
  for (const auto& e : evaluations_) out.push_back(e.fitness);
  return out;
}

}  // namespace srlv::coordinator
