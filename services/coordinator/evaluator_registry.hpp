#pragma once
// The evaluators a campaign's coordinator believes in: who is live (their status heartbeats), the DDS
// participant each evaluator id is bound to, how much work each gets (its circuit breaker), the
// evaluations' mean time, and the counts of the results dropped and refused. No DDS: the caller takes
// the statuses from the bus and passes them in, with the time.
//
// Liveness and binding: an evaluator id is bound to the participant whose status announced it first;
// a status for a bound id from another participant is not believed (the first keeps it), nor one of
// another campaign or model version (which forgets the id), nor an id that cannot name a partition
// of its own, the 1025th id, or a participant's fifth. A status that is not alive forgets the id when
// it comes from the bound participant or from no known one (sender 0: its writer is no longer matched).
//
// Circuit breaker: an evaluator that misses a deadline, fails a candidate or cannot be written to is
// tripped: no work (weight 0). Every kProbeEvery batches it is due a probe; when it answers without
// an error it gets half its capacity, then its full capacity at the end of a batch in which it was
// not tripped and did not recover. When every live evaluator is tripped, they all get work again, by
// capacity (threads_of).

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bus.hpp"

namespace srlv::coordinator {

// The most threads an evaluator's announced capacity counts for: a larger announcement (a bug, or a
// hostile 4294967295) is clamped, never allocated.
inline constexpr std::uint32_t kMaxEvaluatorCapacity = 256;
inline constexpr std::uint64_t kProbeEvery = 4;      // batches between probes of a tripped evaluator
inline constexpr std::size_t kMaxEvaluators = 1024;  // evaluator ids followed at once (a flood of statuses is not)
// Evaluator ids one participant may announce (srlv-evaluator: one per campaign).
inline constexpr std::size_t kMaxIdsPerParticipant = 4;

class EvaluatorRegistry {
 public:
  using Clock = std::chrono::steady_clock;

  struct Peer {
    wire::Sender sender = 0;     // the participant bound to this evaluator id
    std::uint32_t capacity = 1;  // clamped to kMaxEvaluatorCapacity
    std::uint32_t weight = 1;    // candidates per turn now (0: tripped; capacity and recovery are at least 1)
    bool tripped() const { return weight == 0; }
    bool matched = false;         // its assignment reader has matched (or was given the match wait)
    std::uint32_t in_flight = 0;  // chunks it holds in this batch
    std::uint64_t tripped_batch = 0, recovered_batch = 0;
    Clock::time_point joined{};
  };

  // What a status did.
  enum class Seen {
    ignored,  // nothing to do (an unknown id gone, a status of no participant, another campaign's new id)
    refused,  // not believed: a bound id claimed by another participant, or an id refused (warned)
    joined,   // a new evaluator
    updated,  // a live evaluator's capacity
    gone,     // an evaluator forgotten: the caller releases what the bus holds for it
  };

  // Counts over the campaign (also what throttles the warnings about them).
  struct Counts {
    long dropped = 0;     // results that are late, stray, duplicate, failed or malformed
    long rejected = 0;    // forged, of another problem or coordinator, or of a candidate not sent
    long reassigned = 0;  // candidates sent again after their chunk was given up
  };

  explicit EvaluatorRegistry(std::string campaign) : campaign_(std::move(campaign)) {}

  const std::string& campaign() const { return campaign_; }
  Seen on_status(const wire::StatusMessage& s, Clock::time_point now);
  const std::map<std::string, Peer>& live() const { return live_; }
  std::size_t size() const { return live_.size(); }
  bool empty() const { return live_.empty(); }
  // The live evaluator `id` when bound to `sender`, else null.
  Peer* bound(const std::string& id, wire::Sender sender);

  // A new batch: nothing in flight, nobody late yet. Its end: the evaluators that answered it in time
  // (not tripped in it, not recovered in it) are back to full capacity.
  void begin_batch(std::uint64_t batch);
  void end_batch();
  std::uint64_t batch() const { return batch_; }
  // The live evaluators, from a start that moves on at each call: no evaluator id is first every time.
  std::vector<std::pair<const std::string*, Peer*>> turn_order();

  bool any_healthy() const;
  // The threads an evaluator gets work for: its weight, or its capacity when no evaluator is healthy.
  static std::uint32_t threads_of(const Peer& p, bool healthy_exist) { return healthy_exist ? p.weight : p.capacity; }
  std::size_t total_threads(bool healthy_exist) const;  // at least 1
  // Opens the breaker of the live evaluator `id` (warned with `why`).
  void trip(const std::string& id, const std::string& why);
  // A tripped live evaluator that answered without an error: half its capacity. False when it was not tripped.
  bool recover(const std::string& id);
  bool probe_due(const Peer& p) const { return p.tripped() && (batch_ - p.tripped_batch) % kProbeEvery == 0; }
  long trips() const { return trips_; }

  // The evaluators' mean time per candidate (0: none yet), a moving average of the times they
  // report (one that is negative or not finite is not a time).
  double mean_evaluation_s() const { return mean_evaluation_s_; }
  void record_evaluation_time(double seconds);

  Counts& counts() { return counts_; }
  const Counts& counts() const { return counts_; }

 private:
  Seen refuse(const wire::StatusMessage& s, const char* why);
  std::string campaign_;
  std::map<std::string, Peer> live_;  // evaluator id -> its participant and health
  std::set<std::string> late_;        // evaluators tripped in this batch
  std::uint64_t batch_ = 0;
  std::size_t rotation_ = 0;  // where a turn starts
  double mean_evaluation_s_ = 0;
  long trips_ = 0, foreign_statuses_ = 0;
  Counts counts_;
};

}  // namespace srlv::coordinator
