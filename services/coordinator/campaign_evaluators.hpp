#pragma once
// The two ways a campaign's batches are evaluated, behind the algorithms' one seam (BatchEvaluator):
// on threads of this process, or by evaluator processes over DDS. Both keep each candidate's
// evaluation (case, price, mass) for the campaign's records, and give the same fitness for the same
// candidates: the result of a campaign does not depend on which evaluated it.

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "bus.hpp"
#include "evaluator_processes.hpp"
#include "evaluator_registry.hpp"
#include "srlv/optimization/thread_evaluator.hpp"
#include "srlv/problem/launcher_problem.hpp"

namespace srlv::coordinator {

class CampaignEvaluator : public optim::BatchEvaluator {
 public:
  const std::vector<problem::Evaluation>& last() const { return last_; }

 protected:
  std::vector<problem::Evaluation> last_;
};

class ThreadCampaignEvaluator final : public CampaignEvaluator {
 public:
  ThreadCampaignEvaluator(const problem::LauncherProblem& problem, unsigned threads)
      : problem_(problem), pool_(threads) {}
  std::vector<optim::Fitness> evaluate(std::span<const optim::Vector> batch) override;

 private:
  const problem::LauncherProblem& problem_;
  optim::ThreadPool pool_;
};

struct DdsSettings {
  std::chrono::milliseconds result_deadline{10000};  // an assignment unanswered this long is sent again
  std::chrono::milliseconds evaluator_wait{60000};   // how long to wait for a first evaluator
  std::uint64_t problem_hash = 0;  // the Problem's config_hash: in every Assignment, checked in every Result
  bool claim_id = true;            // watch for another owner of the id (a generated id, with its nonce, needs not)
};

// Sends each batch's candidates to the live evaluators in chunks, each chunk in the evaluator's own
// partition (only it receives it): a few chunks in flight per evaluator thread, the next chunk to
// whoever has room, so the work follows each evaluator's speed and the capacity its status heartbeat
// announces. A chunk carries several candidates when evaluations are short (at least kChunkWork_s of
// work by their mean time), one when they are long. The results are collected by candidate index;
// the candidates of an evaluator that dies (its status instance goes NOT_ALIVE: liveliness lease or
// exit) or misses a deadline are sent elsewhere.
//
// Who is believed: an evaluator id is bound to the DDS participant whose status announced it first;
// a Result counts only when it comes from that participant, answers a chunk sent to it (and only for
// the chunk's candidates), and carries the campaign's problem hash. Everything else is dropped and
// counted (duplicate, late, stray: dropped_results; forged or of another problem: rejected_results).
//
// Campaign ids: an id given by the user is claimed: the first batch returns only once the
// DdsCampaignEvaluator is 1.5 s old, watching meanwhile for a live Problem of the same campaign from
// another coordinator: then it throws InputError (exit 2) instead of mixing two campaigns.
// A generated id carries a random nonce and is not claimed. Results also carry the owner nonce of the Assignment.
//
// Circuit breaker: an evaluator that misses a deadline is tripped: every chunk it holds goes
// elsewhere at once (a ghost costs one deadline, not one per chunk) and it gets no work. Every few
// batches it is sent one probe, a candidate also held by a healthy evaluator (so the probe never
// stalls the batch); when it answers, it gets half its capacity, then its full capacity after a
// batch answered in time. When every live evaluator is tripped, they all get work again.
//
// The rules are in units without DDS: the chunks of a batch in BatchDispatch (batch_dispatch.hpp,
// sized by chunk_size.hpp), the evaluators' liveness, binding and breaker in EvaluatorRegistry
// (evaluator_registry.hpp); this class carries them over the bus.
class DdsCampaignEvaluator final : public CampaignEvaluator {
 public:
  DdsCampaignEvaluator(wire::Bus& bus, std::string campaign, DdsSettings settings = {});
  std::vector<optim::Fitness> evaluate(std::span<const optim::Vector> batch) override;
  std::size_t live_evaluators() const { return registry_.size(); }
  long dropped_results() const { return registry_.counts().dropped; }
  long rejected_results() const { return registry_.counts().rejected; }
  long reassigned() const { return registry_.counts().reassigned; }
  long tripped() const { return registry_.trips(); }  // times an evaluator's breaker opened

 private:
  void update_evaluators();
  // Waits for a first live evaluator (at most the evaluator wait), watching for another owner.
  void wait_for_evaluators(bool claiming);
  std::uint64_t problem_hash() const;
  // Problems of this campaign from another coordinator: an InputError when claiming (the first
  // batch), a warning afterwards.
  void check_ownership(bool claiming);
  wire::Bus& bus_;
  std::string campaign_;
  DdsSettings settings_;
  EvaluatorRegistry registry_;
  std::uint64_t batch_ = 0;
  std::size_t expected_objectives_ = 1;  // the launcher problem's single objective
  long foreign_problems_ = 0;
  std::chrono::steady_clock::time_point created_;
};

}  // namespace srlv::coordinator
