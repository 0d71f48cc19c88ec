#include "campaign_evaluators.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

#include "batch_dispatch.hpp"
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
    : bus_(bus), campaign_(std::move(campaign)), settings_(settings), registry_(campaign_), created_(Clock::now()) {}

std::uint64_t DdsCampaignEvaluator::problem_hash() const {
  return settings_.problem_hash != 0 ? settings_.problem_hash : bus_.published_problem_hash();
}

void DdsCampaignEvaluator::check_ownership(bool claiming) {
  bus_.take_problems([&](wire::ProblemMessage&& p) {
    if (!p.alive || p.campaign != campaign_ || p.coordinator == bus_.coordinator_id()) return;
    if (claiming)
      throw InputError(
          "--campaign:0: --campaign: " +
          fmt::format("campaign {} is owned by a live coordinator ({}): choose another id, or stop that one", campaign_,
                      p.coordinator));
    if (++foreign_problems_ <= 5)
      spdlog::warn(
          "campaign {}: another participant ({}) published a problem for this campaign: ignored (evaluators serve the "
          "owner)",
          campaign_, p.coordinator);
  });
}

namespace {
constexpr auto kClaimWindow = std::chrono::milliseconds(1500);  // how long another owner's Problem may take to arrive
}  // namespace

void DdsCampaignEvaluator::update_evaluators() {
  bus_.take_statuses([&](wire::StatusMessage&& s) {
    const auto seen = registry_.on_status(s, Clock::now());
    if (seen == EvaluatorRegistry::Seen::gone) bus_.forget_evaluator(s.evaluator);  // its partition's writer deleted
  });
}

void DdsCampaignEvaluator::wait_for_evaluators(bool claiming) {
  const auto waiting_since = Clock::now();
  for (update_evaluators(); registry_.empty(); update_evaluators()) {
    if (Clock::now() - waiting_since > settings_.evaluator_wait)
      throw std::runtime_error("no evaluator joined the campaign " + campaign_);
    bus_.wait(std::chrono::milliseconds(100));
    check_ownership(claiming);
  }
}

std::vector<optim::Fitness> DdsCampaignEvaluator::evaluate(std::span<const optim::Vector> batch) {
  ++batch_;
  // The campaign id is ours alone: a live coordinator that already owns it makes this one refuse to
  // start (its durable Problem reaches us within discovery, kClaimWindow on loopback). The first batch
  // is evaluated meanwhile (an evaluator bound to the other owner drops our chunks; one bound to us
  // is released when we exit), and returns only once the window has passed.
  const bool claiming = batch_ == 1 && settings_.claim_id;
  check_ownership(claiming);
  wait_for_evaluators(claiming);
  BatchDispatch dispatch(registry_,
                         {.campaign = campaign_,
                          .batch = batch_,
                          .problem_hash = problem_hash(),
                          .owner = bus_.nonce(),
                          .objectives = expected_objectives_,
                          .result_deadline = settings_.result_deadline,
                          .evaluator_wait = settings_.evaluator_wait},
                         batch, Clock::now());
  const ChunkLink link{.matched = [&](const std::string& id) { return bus_.assignment_reader_matched(id); },
                       .publish = [&](const wire::AssignmentMessage& m) { return bus_.publish(m); }};
  dispatch.dispatch(link, Clock::now());
  dispatch.send_probes(link, Clock::now());
  while (!dispatch.complete() || (claiming && Clock::now() - created_ < kClaimWindow)) {
    if (claiming) check_ownership(true);
    bus_.wait(std::chrono::milliseconds(dispatch.queue_empty() && !claiming ? 100 : 10));
    bus_.take_results([&](wire::ResultMessage&& r) { dispatch.on_result(std::move(r), Clock::now()); });
    update_evaluators();
    const auto now = Clock::now();
    dispatch.expire(now);
    dispatch.release_held();
    if (!dispatch.complete()) dispatch.dispatch(link, now);
    dispatch.check_progress(now);
  }
  registry_.end_batch();
  auto fitness = dispatch.fitness();
  last_ = dispatch.take_evaluations();
  return fitness;
}

}  // namespace srlv::coordinator
