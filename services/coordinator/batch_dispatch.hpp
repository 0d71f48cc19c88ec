#pragma once
// One batch's candidates on their way to the evaluators and back: which chunk holds which candidates,
// which wait, which are done, which evaluators failed which, and the deadlines. No DDS: the caller
// passes in the time, the results it takes from the bus and a ChunkLink through which chunks are
// written, and drives the loop (DdsCampaignEvaluator::evaluate).
//
// Every candidate waits in the queue until a chunk takes it; a chunk that is answered, or given up
// (its evaluator gone, tripped or past the deadline: its candidates wait again), is closed. A closed
// chunk's late answer still counts for the candidates not yet done. Each evaluator holds at most
// chunks_per_thread() chunks per thread it gets work for (EvaluatorRegistry::threads_of), of
// chunk_size() candidates; a new evaluator gets work once its assignment reader has matched, or
// after kMatchWait.
//
// Who is believed: a Result counts only when it comes from the participant the chunk was sent to,
// answers this campaign's batch, carries its problem hash and this coordinator's owner nonce, and only
// for the chunk's candidates. Everything else is dropped or rejected and counted (EvaluatorRegistry::
// Counts). A failed or malformed outcome trips its evaluator, and its candidate waits for an evaluator
// that has not failed it; three evaluators failing one candidate end the campaign.

#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "bus.hpp"
#include "evaluator_registry.hpp"
#include "srlv/optimization/algorithm.hpp"
#include "srlv/problem/launcher_problem.hpp"

namespace srlv::coordinator {

// How long a new evaluator's assignment reader may take to match before it gets work anyway (one that
// announces itself and never matches holds its share up once, by this wait).
inline constexpr auto kMatchWait = std::chrono::milliseconds(2000);

// What a batch's chunks carry and what its Results must carry to count.
struct BatchTerms {
  std::string campaign;
  std::uint64_t batch = 0;
  std::uint64_t problem_hash = 0;  // the Problem's config_hash, in every Assignment and Result
  std::uint64_t owner = 0;         // this coordinator's nonce, in every Result (the bus stamps Assignments)
  std::size_t objectives = 1;      // per outcome: another count is malformed
  std::chrono::milliseconds result_deadline{10000};  // a chunk unanswered this long is sent again
  std::chrono::milliseconds evaluator_wait{60000};   // how long the batch goes on without an evaluator, or an answer
};

// How chunks reach the evaluators: the bus in the coordinator.
struct ChunkLink {
  std::function<bool(const std::string& evaluator)> matched;    // its assignment reader has matched the writer
  std::function<bool(const wire::AssignmentMessage&)> publish;  // false: the writer stayed blocked
};

class BatchDispatch {
 public:
  using Clock = std::chrono::steady_clock;

  struct Chunk {
    std::string evaluator;
    wire::Sender sender = 0;
    std::vector<std::uint32_t> indices;  // ascending
    Clock::time_point sent;
    bool open = true;
    bool probe = false;  // a tripped evaluator's test: its candidate is also held by a healthy one
  };

  // Begins `terms.batch` in the registry (EvaluatorRegistry::begin_batch); the caller ends it
  // (end_batch) once complete. `batch`, the candidates, outlives this.
  BatchDispatch(EvaluatorRegistry& registry, BatchTerms terms, std::span<const optim::Vector> batch,
                Clock::time_point now);

  // Chunks to every evaluator with room, one each in turn, while candidates wait. An evaluator whose
  // writer stays blocked (a reader of its partition does not acknowledge) is tripped.
  void dispatch(const ChunkLink& link, Clock::time_point now);
  // One candidate, held by a healthy evaluator as well, for each tripped evaluator due a probe.
  void send_probes(const ChunkLink& link, Clock::time_point now);
  void on_result(wire::ResultMessage&& r, Clock::time_point now);
  // The open chunks of evaluators gone (given up) or past the deadline (their evaluator tripped,
  // which gives up every chunk it holds; a tripped one's, or a probe, given up).
  void expire(Clock::time_point now);
  // Failed candidates back in the queue once an evaluator that has not failed them lives.
  void release_held();
  // Throws std::runtime_error when the batch cannot end: no evaluator for the whole evaluator wait
  // (counted from when the last one went), or live ones that are all tripped with no answer accepted
  // for as long.
  void check_progress(Clock::time_point now);

  bool complete() const { return left_ == 0; }
  bool queue_empty() const { return queue_.empty(); }
  const std::vector<Chunk>& chunks() const { return chunks_; }
  // What the evaluators found, by candidate index (a default Evaluation for one not done).
  std::vector<optim::Fitness> fitness() const;
  std::vector<problem::Evaluation> take_evaluations() { return std::move(evaluations_); }

 private:
  bool send(const ChunkLink& link, const std::string& id, wire::Sender sender, std::vector<std::uint32_t> indices,
            bool probe, Clock::time_point now);
  std::vector<std::uint32_t> take(std::size_t size);
  void close(Chunk& c);
  void give_up(Chunk& c);
  void trip(const std::string& id, const std::string& why);
  bool believed(const wire::ResultMessage& r);
  bool accept(const wire::Outcome& o, Clock::time_point now);
  void fail(const wire::Outcome& o, const Chunk& c, const std::string& evaluator);

  EvaluatorRegistry& registry_;
  BatchTerms terms_;
  std::span<const optim::Vector> batch_;
  std::vector<Chunk> chunks_;
  std::deque<std::uint32_t> queue_;  // may hold a candidate done since, or twice: skipped when taken
  std::vector<char> done_;
  std::vector<std::set<std::string>> failed_by_;  // the evaluators that answered a candidate with an error
  std::vector<std::uint32_t> held_;               // failed candidates, until one that has not failed them lives
  std::vector<problem::Evaluation> evaluations_;
  std::string last_error_;
  std::size_t left_ = 0;
  Clock::time_point last_accepted_, alone_since_;  // when a result was last accepted; an evaluator was last live
};

}  // namespace srlv::coordinator
