#include "campaign_evaluators.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <thread>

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
constexpr std::uint64_t kProbeEvery = 4;                             // batches between probes of a tripped evaluator
constexpr auto kMatchWait = std::chrono::milliseconds(2000);         // how long a new evaluator's reader may take to match
constexpr auto kClaimWindow = std::chrono::milliseconds(1500);       // how long another owner's Problem may take to arrive
}  // namespace

void DdsCampaignEvaluator::update_evaluators() {
  bus_.take_statuses([&](wire::StatusMessage&& s) {
    const auto it = live_.find(s.evaluator);
    const bool bound_elsewhere = it != live_.end() && s.sender != it->second.sender;
    if (!s.alive) {
      if (it != live_.end() && (s.sender == 0 || !bound_elsewhere)) live_.erase(it);  // gone (0: its writer is no longer matched)
      return;
    }
    if (s.sender == 0) return;
    if (bound_elsewhere) {  // another participant claims a bound id: not believed
      if (++foreign_statuses_ <= 5)
        spdlog::warn("campaign {}: ignored a status for evaluator {} from another participant", campaign_, s.evaluator);
      return;
    }
    if (s.campaign != campaign_ || s.model_version != wire::model_version()) {
      if (it != live_.end()) live_.erase(it);
      return;
    }
    const std::uint32_t capacity = std::clamp<std::uint32_t>(s.capacity, 1, kMaxEvaluatorCapacity);
    if (it == live_.end()) {
      Peer p;
      p.sender = s.sender;
      p.capacity = p.weight = capacity;
      p.joined = Clock::now();
      live_.emplace(s.evaluator, p);
    } else {
      it->second.capacity = capacity;
      it->second.weight = std::min(it->second.weight, capacity);
    }
  });
}

const std::string* DdsCampaignEvaluator::pick() {
  bool any_healthy = false;
  for (const auto& [id, p] : live_) any_healthy = any_healthy || !p.tripped();
  std::uint64_t total = 0;
  const auto weight = [&](const Peer& p) -> std::uint64_t { return any_healthy ? p.weight : p.capacity; };
  for (const auto& [id, p] : live_) total += weight(p);
  if (total == 0) return nullptr;
  std::uint64_t slot = next_++ % total;
  for (const auto& [id, p] : live_) {
    if (slot < weight(p)) return &id;
    slot -= weight(p);
  }
  return nullptr;
}

std::vector<optim::Fitness> DdsCampaignEvaluator::evaluate(std::span<const optim::Vector> batch) {
  ++batch_;
  // The campaign id is ours alone: a live coordinator that already owns it makes this one refuse to
  // start (its durable Problem reaches us within discovery, kClaimWindow on loopback).
  if (batch_ == 1)
    while (Clock::now() - created_ < kClaimWindow) {
      check_ownership(true);
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  check_ownership(batch_ == 1);
  const auto waiting_since = Clock::now();
  for (update_evaluators(); live_.empty(); update_evaluators()) {
    if (Clock::now() - waiting_since > settings_.evaluator_wait) throw std::runtime_error("no evaluator joined the campaign " + campaign_);
    bus_.wait(100);
  }
  // Assignments are volatile: let discovery match a new evaluator's reader before writing (a peer
  // that announces itself and never matches holds this up once, by kMatchWait).
  const auto newest_join = [&] {
    Clock::time_point t{};
    for (const auto& [id, p] : live_) t = std::max(t, p.joined);
    return t;
  };
  while (bus_.matched_assignment_readers() < live_.size() && Clock::now() - newest_join() < kMatchWait) {
    bus_.wait(20);
    update_evaluators();
  }
  struct Assignee {
    std::string id;
    wire::Sender sender = 0;
  };
  struct Outstanding {
    Assignee primary;                 // the one whose deadline counts (empty: not sent, due at once)
    std::vector<Assignee> assigned;   // every evaluator given this candidate (a result from any counts)
    Clock::time_point sent;
    int errors = 0;
  };
  std::map<std::uint32_t, Outstanding> outstanding;
  const std::uint64_t hash = problem_hash();
  const auto send_to = [&](std::uint32_t index, const std::string& evaluator) {
    wire::AssignmentMessage m{campaign_, batch_, index, evaluator, batch[index]};
    m.problem_hash = hash;
    return bus_.publish(m);
  };
  const auto assign = [&](std::uint32_t index) {
    auto& o = outstanding[index];
    o.primary = {};
    o.sent = Clock::now();
    const std::string* evaluator = pick();
    // Not sent (no evaluator, or the writer was blocked): no evaluator holds it, so the loop below sends it again.
    if (!evaluator || !send_to(index, *evaluator)) return;
    o.primary = {*evaluator, live_.at(*evaluator).sender};
    o.assigned.push_back(o.primary);
  };
  for (std::uint32_t i = 0; i < batch.size(); ++i) assign(i);
  // Probes: one candidate, held by a healthy evaluator as well, for each tripped evaluator due one.
  for (auto& [id, p] : live_) {
    if (!p.tripped() || (batch_ - p.tripped_batch) % kProbeEvery != 0 || batch.empty()) continue;
    const auto index = static_cast<std::uint32_t>(batch_ % batch.size());
    auto& o = outstanding[index];
    if (o.primary.id.empty() || o.primary.id == id || !send_to(index, id)) continue;
    o.assigned.push_back({id, p.sender});
  }

  std::vector<optim::Fitness> out(batch.size());
  last_.assign(batch.size(), {});
  // The campaign gives up when it has had no evaluator for the whole evaluator wait, counted from
  // the moment the last one went: a long batch on a loaded machine, in which a lease lapses for a
  // moment, is not a campaign without evaluators.
  auto alone_since = Clock::now();
  std::set<std::string> late;  // evaluators that missed this batch's deadline
  // A result is believed only from the participant bound to the evaluator id it names (sender 0:
  // unknown), for this campaign, its problem and this coordinator (the owner nonce).
  const auto authentic = [&](const wire::ResultMessage& r, wire::Sender bound) {
    return r.sender != 0 && r.sender == bound && r.campaign == campaign_ && r.problem_hash == hash && r.owner == bus_.nonce();
  };
  while (!outstanding.empty()) {
    bus_.wait(100);
    bus_.take_results([&](wire::ResultMessage&& r) {
      // A tripped evaluator that answers (a probe, or a late answer; a duplicate counts too) gets half
      // its capacity again, then all of it after a batch in time.
      if (auto peer = live_.find(r.evaluator); peer != live_.end() && peer->second.tripped() && authentic(r, peer->second.sender)) {
        peer->second.weight = std::max(1u, peer->second.capacity / 2);
        peer->second.recovered_batch = batch_;
        spdlog::info("campaign {}: evaluator {} answered again: it gets work again", campaign_, r.evaluator);
      }
      const auto it = outstanding.find(r.index);
      if (r.campaign != campaign_ || r.batch != batch_ || it == outstanding.end() || r.index >= batch.size()) {
        ++dropped_;  // duplicate, late or stray
        if (dropped_ <= 20) spdlog::warn("campaign {}: dropped a result for batch {} index {} from {} (duplicate, late or stray)", campaign_, r.batch, r.index, r.evaluator);
        return;
      }
      const auto& assigned = it->second.assigned;
      const bool from_assignee = std::any_of(assigned.begin(), assigned.end(), [&](const Assignee& a) {
        return a.id == r.evaluator && authentic(r, a.sender);
      });
      if (!from_assignee) {
        ++rejected_;  // forged (not from the participant the candidate was assigned to), of another problem or coordinator
        if (rejected_ <= 20)
          spdlog::warn("campaign {}: rejected a result for candidate {} of batch {} claiming evaluator {}: {}", campaign_, r.index, r.batch,
                       r.evaluator,
                       r.problem_hash != hash        ? "another problem hash"
                       : r.owner != bus_.nonce()     ? "an assignment of another coordinator"
                                                     : "not from the participant it was assigned to");
        return;
      }
      bool finite = r.objectives.size() == expected_objectives_ && std::isfinite(r.violation);  // the wrong size is malformed
      for (double v : r.objectives) finite = finite && std::isfinite(v);
      if (!r.error.empty() || !finite) {
        ++dropped_;  // failed or malformed: sent again, elsewhere if possible, three times at most
        spdlog::warn("campaign {}: candidate {} of batch {} came back {} from {}: sent again", campaign_, r.index, batch_,
                     r.error.empty() ? "malformed" : "failed (" + r.error + ")", r.evaluator);
        if (++it->second.errors >= 3)
          throw std::runtime_error(fmt::format("candidate {} of batch {} failed three times: {}", r.index, batch_,
                                               r.error.empty() ? "a non-finite fitness" : r.error));
        it->second.sent = Clock::time_point{};  // due at once
        return;
      }
      out[r.index] = {r.objectives, r.violation};
      auto& e = last_[r.index];
      e.fitness = out[r.index];
      e.fitness_case = static_cast<problem::FitnessCase>(r.fitness_case);
      e.price_per_flight = r.price_per_flight;
      e.gtow_kg = r.gtow_kg;
      outstanding.erase(it);
    });
    update_evaluators();
    const auto now = Clock::now();
    // A missed deadline trips the evaluator: all it holds goes elsewhere now.
    for (auto& [index, o] : outstanding) {
      if (o.primary.id.empty() || now - o.sent <= settings_.result_deadline) continue;
      auto peer = live_.find(o.primary.id);
      if (peer == live_.end() || peer->second.sender != o.primary.sender || peer->second.tripped()) continue;
      peer->second.weight = 0;
      peer->second.tripped_batch = batch_;
      peer->second.tripped_at = now;
      ++trips_;
      late.insert(o.primary.id);
      spdlog::warn("campaign {}: evaluator {} missed the {} ms deadline: its candidates go elsewhere, it gets no work until it answers a probe",
                   campaign_, o.primary.id, settings_.result_deadline.count());
    }
    for (auto& [index, o] : outstanding) {
      const auto peer = live_.find(o.primary.id);
      const bool gone = o.primary.id.empty() || peer == live_.end() || peer->second.sender != o.primary.sender;
      const bool tripped_since = !gone && peer->second.tripped() && peer->second.tripped_at >= o.sent;
      const bool overdue = now - o.sent > settings_.result_deadline;  // also when every evaluator is tripped
      if ((gone || tripped_since || overdue) && !live_.empty()) {
        ++reassigned_;
        if (!o.primary.id.empty())
          spdlog::info("campaign {}: candidate {} of batch {} sent again ({} {})", campaign_, index, batch_, o.primary.id,
                       gone ? "is gone" : "missed the deadline");
        assign(index);
      }
    }
    if (!live_.empty()) alone_since = now;
    if (live_.empty() && now - alone_since > settings_.evaluator_wait)
      throw std::runtime_error("every evaluator of campaign " + campaign_ + " is gone");
  }
  for (auto& [id, p] : live_)  // a batch answered in time: back to full capacity
    if (!p.tripped() && !late.count(id) && p.recovered_batch != batch_) p.weight = p.capacity;
  return out;
}

EvaluatorProcesses::EvaluatorProcesses(const std::string& executable, int count, int domain, const std::vector<std::string>& campaigns) {
  const pid_t parent = getpid();
  const std::string d = std::to_string(domain);
  // The command line, made before fork (the child only execs).
  std::vector<std::string> words{executable};
  for (const auto& c : campaigns) words.insert(words.end(), {"--campaign", c});
  words.insert(words.end(), {"--domain", d, "--threads", "1"});
  if (!wire::security_dir().empty()) words.insert(words.end(), {"--security", wire::security_dir()});  // with the evaluator's identity
  std::vector<char*> argv;
  for (auto& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  // SIGTERM/SIGINT blocked across fork: the child resets the parent's handlers to the default, then
  // unblocks, so a signal sent before its exec still ends it.
  sigset_t block, previous;
  sigemptyset(&block);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGINT);
  pthread_sigmask(SIG_BLOCK, &block, &previous);
  for (int k = 0; k < count; ++k) {
    const pid_t pid = fork();
    if (pid < 0) {
      pthread_sigmask(SIG_SETMASK, &previous, nullptr);
      stop();
      throw std::runtime_error("cannot start an evaluator process");
    }
    if (pid == 0) {
      signal(SIGTERM, SIG_DFL);
      signal(SIGINT, SIG_DFL);
      prctl(PR_SET_PDEATHSIG, SIGTERM);
      if (getppid() != parent) _exit(1);  // the parent died before the prctl
      pthread_sigmask(SIG_SETMASK, &previous, nullptr);
      dup2(STDERR_FILENO, STDOUT_FILENO);  // the evaluator's log on stderr: stdout is the command's (its --json)
      execv(executable.c_str(), argv.data());
      _exit(127);
    }
    pids_.push_back(pid);
  }
  pthread_sigmask(SIG_SETMASK, &previous, nullptr);
}

void EvaluatorProcesses::stop(std::chrono::milliseconds grace) {
  for (pid_t pid : pids_) kill(pid, SIGTERM);
  const auto until = Clock::now() + grace;
  std::vector<pid_t> left = pids_;
  while (!left.empty()) {
    std::erase_if(left, [](pid_t pid) { return waitpid(pid, nullptr, WNOHANG) != 0; });  // reaped, or not ours
    if (left.empty()) break;
    if (Clock::now() >= until) {
      for (pid_t pid : left) {
        spdlog::warn("evaluator process {} did not stop within {} ms: killed", pid, grace.count());
        kill(pid, SIGKILL);  // also ends a stopped (SIGSTOP) process
      }
      for (pid_t pid : left) waitpid(pid, nullptr, 0);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  pids_.clear();
}

EvaluatorProcesses::~EvaluatorProcesses() { stop(); }

}  // namespace srlv::coordinator
