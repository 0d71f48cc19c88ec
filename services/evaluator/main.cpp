// srlv-evaluator: a stateless worker of the distributed service. It joins a campaign's partition,
// receives the campaign's problem (durable: a late evaluator gets it too), evaluates the chunks of
// candidates addressed to it (its own partition) on its threads and publishes their fitness, with a
// heartbeat that tells the coordinator its capacity and load. Killing it loses nothing: the
// coordinator sends its candidates elsewhere.
//   srlv-evaluator --campaign ID [--campaign ID2 ...] [--domain D] [--threads T] [--null]
// --null answers every candidate at once with a stand-in fitness (the sum of the squares of its
// design vector) instead of building and flying it: the coordinator's throughput benchmark.
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <deque>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "bus.hpp"
#include "exit_status.hpp"
#include "service_arguments.hpp"
#include "srlv/uncertainty/montecarlo.hpp"
#include "srlv/config/document.hpp"
#include "srlv/problem/launcher_problem.hpp"

namespace {

std::atomic<bool> stop_requested{false};
void on_signal(int) { stop_requested = true; }

using Clock = std::chrono::steady_clock;

struct Options {
  std::vector<std::string> campaigns;
  int domain = 0;
  unsigned threads = 1;
  bool null_evaluation = false;
};

// What a campaign's candidates are evaluated with: its problem, read once when the campaign binds,
// shared by the chunks in hand (a chunk keeps it while the campaign moves on).
struct Work {
  std::unique_ptr<srlv::config::Document> doc;
  std::unique_ptr<srlv::problem::LauncherProblem> launcher;
  std::unique_ptr<srlv::uncertainty::MonteCarloPlan>
      samples;  // a Monte Carlo's problem (srlv montecarlo --evaluators): samples, not designs
  bool null_evaluation = false;
  std::uint64_t hash = 0;

  srlv::wire::Outcome evaluate(const srlv::wire::Candidate& c, std::uint64_t problem_hash) const {
    using namespace srlv;
    wire::Outcome o;
    o.index = c.index;
    const auto started = Clock::now();
    const std::size_t size = samples ? samples->vector_size() : launcher ? launcher->space().size() : c.x.size();
    if (!launcher && !samples && !null_evaluation) {
      o.error = "the campaign's problem was refused (see the evaluator's log)";
    } else if (problem_hash != hash) {
      o.error = fmt::format("an assignment of problem {:x}, the campaign's is {:x}", problem_hash, hash);
    } else if (c.x.size() != size) {  // malformed (wrong length, oversized): refused
      o.error = fmt::format("a design vector of {} values for {} free parameters", c.x.size(), size);
    } else if (null_evaluation) {
      double f = 0;
      for (double v : c.x) f += v * v;
      o.objectives = {f};
      o.fitness_case = static_cast<int>(problem::FitnessCase::orbit_reached);
      o.price_per_flight = f;
    } else {
      // A candidate that cannot be evaluated is answered with why (its chunk's other candidates are
      // answered too), so that the coordinator sends it elsewhere at once instead of at its deadline.
      try {
        const auto e = samples ? uncertainty::to_evaluation(samples->evaluate(c.x)) : launcher->evaluate(c.x);
        o.objectives = e.fitness.objectives;
        o.violation = e.fitness.violation;
        o.fitness_case = static_cast<int>(e.fitness_case);
        o.price_per_flight = e.price_per_flight;
        o.gtow_kg = e.gtow_kg;
        o.landing = !e.landed ? wire::Landing::not_flown : *e.landed ? wire::Landing::landed : wire::Landing::missed;
      } catch (const std::exception& e) {
        o = wire::Outcome{.index = c.index, .error = fmt::format("the evaluation failed: {}", e.what())};
      }
    }
    o.seconds = std::chrono::duration<double>(Clock::now() - started).count();
    return o;
  }
};

// The evaluator's threads. Each takes the next chunk in hand, evaluates it and publishes its result
// at once, then takes the next: the coordinator keeps more chunks in flight than there are threads,
// so a thread that frees finds work waiting instead of a round trip.
class Workers {
 public:
  explicit Workers(unsigned threads) {
    for (unsigned k = 0; k < threads; ++k) threads_.emplace_back([this] { work(); });
  }
  ~Workers() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    for (auto& t : threads_) t.join();
  }
  void push(std::function<void()> job) {
    {
      std::lock_guard lock(mutex_);
      jobs_.push_back(std::move(job));
      ++in_hand_;
    }
    wake_.notify_one();
  }
  std::uint32_t in_hand() const { return in_hand_; }  // waiting or running

 private:
  void work() {
    while (true) {
      std::function<void()> job;
      {
        std::unique_lock lock(mutex_);
        wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
        if (stopping_) return;
        job = std::move(jobs_.front());
        jobs_.pop_front();
      }
      try {
        job();
      } catch (const std::exception& e) {
        spdlog::error("srlv-evaluator: a chunk failed: {}", e.what());
      }
      --in_hand_;
    }
  }
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  std::atomic<std::uint32_t> in_hand_{0};
  bool stopping_ = false;
};

// One campaign this evaluator serves: its own partition, its own problem.
//
// Whose problem: any participant can publish a Problem in the partition. The evaluator keeps the
// live ones by participant and serves each assignment with the problem of the participant that sent
// it, of the same hash: the coordinator's candidates are always evaluated with the coordinator's
// problem, whatever another participant publishes (it cannot bind the evaluator to itself either: an
// earlier version bound one owner and dropped the rest, which let a participant that spoke first
// hang a campaign). A participant never switches problems: a second hash from it is refused. Its
// problem is forgotten when its writers are gone (its exit, or its lease), so a resumed coordinator
// is served again.
struct Served {
  std::unique_ptr<srlv::wire::Bus> bus;
  std::string campaign;
  srlv::wire::StatusMessage status;
  std::map<srlv::wire::Sender, srlv::wire::ProblemMessage> problems;  // live problems, by participant
  std::map<srlv::wire::Sender, std::shared_ptr<const Work>> works;    // the problems read, by participant
  std::vector<srlv::wire::AssignmentMessage> waiting;                 // assignments that overtook their problem
  std::size_t waiting_bytes = 0;
  long ignored = 0;  // assignments and problems not believed
};

constexpr std::size_t kMaxProblems = 16;             // live problems kept per campaign (a flood is not)
constexpr std::size_t kMaxWaitingBytes = 64u << 20;  // design vectors kept until their problem arrives
constexpr std::size_t kMaxChunkCandidates = 4096;    // a larger chunk is malformed (the coordinator sends at most 512)

void take_problems(Served& c, const std::string& id) {
  using namespace srlv;
  c.bus->take_problems([&](wire::ProblemMessage&& p) {
    if (!p.alive || p.sender == 0) {
      if (p.sender != 0) c.problems.erase(p.sender);
      return;
    }
    if (p.campaign != c.campaign) return;
    if (const auto w = c.works.find(p.sender); w != c.works.end() && w->second->hash != p.config_hash) {
      if (++c.ignored <= 5)
        spdlog::error(
            "srlv-evaluator {}: campaign {}: its coordinator published another problem (hash {:x}, serving {:x}): "
            "refused, a "
            "campaign never changes its problem",
            id, c.campaign, p.config_hash, w->second->hash);
      return;
    }
    if (c.problems.size() >= kMaxProblems && !c.problems.count(p.sender)) {
      if (++c.ignored <= 5)
        spdlog::warn("srlv-evaluator {}: campaign {}: more than {} problems published: ignored", id, c.campaign,
                     kMaxProblems);
      return;
    }
    if (!c.problems.count(p.sender) && !c.problems.empty() && ++c.ignored <= 5)
      spdlog::warn(
          "srlv-evaluator {}: campaign {}: a second participant publishes a problem for it (claiming coordinator {}): "
          "kept apart, "
          "served only with that participant's own assignments",
          id, c.campaign, p.coordinator);
    c.problems[p.sender] = std::move(p);
  });
}

// The participants still on the bus: the problems of the gone are forgotten.
void prune(Served& c, const std::string& id) {
  const auto problem_senders = c.bus->problem_senders();
  const auto assignment_senders = c.bus->assignment_senders();
  const auto has = [](const std::vector<srlv::wire::Sender>& v, srlv::wire::Sender s) {
    return std::find(v.begin(), v.end(), s) != v.end();
  };
  std::erase_if(c.problems, [&](const auto& entry) { return !has(problem_senders, entry.first); });
  std::erase_if(c.works, [&](const auto& entry) {
    const bool gone = !has(problem_senders, entry.first) && !has(assignment_senders, entry.first);
    if (gone)
      spdlog::info("srlv-evaluator {}: campaign {}: a coordinator is gone; waiting for the next", id, c.campaign);
    return gone;
  });
}

// The problem that assignment `a` is served with: its sender's, read once (null while it has not
// arrived, or when `a` carries another hash than the sender's problem).
std::shared_ptr<const Work> work_for(Served& c, const std::string& id, const srlv::wire::AssignmentMessage& a,
                                     bool null_evaluation) {
  using namespace srlv;
  if (const auto w = c.works.find(a.sender); w != c.works.end())
    return w->second->hash == a.problem_hash ? w->second : nullptr;
  const auto p = c.problems.find(a.sender);
  if (p == c.problems.end() || p->second.config_hash != a.problem_hash || c.works.size() >= kMaxProblems)
    return nullptr;
  auto work = std::make_shared<Work>();
  work->hash = a.problem_hash;
  work->null_evaluation = null_evaluation;
  c.works[a.sender] = work;
  if (p->second.model_version != wire::model_version()) {
    spdlog::error("srlv-evaluator {}: refusing campaign {}: its model version is {}, ours {}", id, c.campaign,
                  p->second.model_version, wire::model_version());
    work->null_evaluation = false;
    return work;
  }
  if (null_evaluation) return work;
  try {
    work->doc = config::Document::parse(p->second.config_text, "campaign " + c.campaign);
    if (uncertainty::is_sample_problem(work->doc->config()))
      work->samples = std::make_unique<uncertainty::MonteCarloPlan>(*work->doc);
    else
      work->launcher =
          std::make_unique<problem::LauncherProblem>(*work->doc, problem::launcher_settings_of(*work->doc));
  } catch (const std::exception& e) {
    spdlog::error("srlv-evaluator {}: cannot read the problem of campaign {}: {}", id, c.campaign, e.what());
  }
  return work;
}

std::size_t bytes_of(const srlv::wire::AssignmentMessage& a) {
  std::size_t bytes = sizeof a;
  for (const auto& x : a.candidates) bytes += sizeof x + x.x.size() * sizeof(double);
  return bytes;
}

void serve_assignments(Served& c, const std::string& id, Workers& workers, bool null_evaluation) {
  using namespace srlv;
  // Assignments can overtake the problem (another topic): they wait until it is here, within a
  // bound of memory (a flood of assignments without a problem is dropped).
  c.bus->take_assignments([&](wire::AssignmentMessage&& a) {
    if (a.evaluator != id || a.campaign != c.campaign) return;
    const std::size_t bytes = bytes_of(a);
    if (a.candidates.size() > kMaxChunkCandidates || c.waiting_bytes + bytes > kMaxWaitingBytes) {
      if (++c.ignored <= 5)
        spdlog::warn(
            "srlv-evaluator {}: campaign {}: dropped an assignment ({} candidates; {} MB waiting for their problem)",
            id, c.campaign, a.candidates.size(), c.waiting_bytes >> 20);
      return;
    }
    c.waiting_bytes += bytes;
    c.waiting.push_back(std::move(a));
  });
  if (c.waiting.empty()) return;
  std::vector<wire::AssignmentMessage> later;
  std::size_t later_bytes = 0;
  for (auto& a : c.waiting) {
    auto work = work_for(c, id, a, null_evaluation);
    if (!work) {
      if (const auto w = c.works.find(a.sender); w != c.works.end()) {  // another hash than its sender's problem
        if (++c.ignored <= 5)
          spdlog::warn("srlv-evaluator {}: campaign {}: dropped an assignment of another problem than its sender's", id,
                       c.campaign);
        continue;
      }
      later_bytes += bytes_of(a);
      later.push_back(std::move(a));
      continue;
    }
    workers.push([bus = c.bus.get(), work = std::move(work), a = std::move(a), &id] {
      wire::ResultMessage r{a.campaign, id, a.batch, a.chunk, {}, a.problem_hash, a.owner};
      r.outcomes.reserve(a.candidates.size());
      for (const auto& candidate : a.candidates) r.outcomes.push_back(work->evaluate(candidate, a.problem_hash));
      if (!r.outcomes.empty() && !r.outcomes.front().error.empty())
        spdlog::warn("srlv-evaluator {}: campaign {}: {}", id, a.campaign, r.outcomes.front().error);
      bus->publish(r);
    });
  }
  c.waiting.swap(later);
  c.waiting_bytes = later_bytes;
}

int serve(const Options& o) {
  using namespace srlv;
  const std::string id = fmt::format("{}:{}", wire::host_name(), getpid());
  std::vector<Served> served;
  for (const auto& campaign : o.campaigns) {
    Served c;
    c.bus = std::make_unique<wire::Bus>(o.domain, campaign, wire::Role::evaluator, id);
    c.campaign = campaign;
    c.status = {id, wire::host_name(), getpid(), o.threads, 0, wire::model_version(), campaign, true};
    c.bus->publish(c.status);
    served.push_back(std::move(c));
  }
  Workers workers(o.threads);  // after `served`: stopped (running chunks finish) before the buses go
  auto heartbeat = Clock::now();
  const int slice_ms = std::max(10, 200 / static_cast<int>(served.size()));
  while (!stop_requested) {
    for (auto& c : served) {
      c.bus->wait(std::chrono::milliseconds(slice_ms));
      take_problems(c, id);
      serve_assignments(c, id, workers, o.null_evaluation);
    }
    if (Clock::now() - heartbeat > std::chrono::milliseconds(500)) {
      for (auto& c : served) {
        prune(c, id);
        c.status.load = workers.in_hand();
        c.bus->publish(c.status);  // a heartbeat: capacity and load, and proof of progress
      }
      heartbeat = Clock::now();
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"srlv-evaluator: evaluates a campaign's candidates over Cyclone DDS"};
  Options o;
  app.add_option("--campaign", o.campaigns, "Campaign id (its partition); repeat to serve several")->required();
  srlv::wire::add_domain_option(app, o.domain);
  app.add_option("--threads", o.threads, "Evaluating threads (1 to 1024)")->check(CLI::Range(1u, 1024u));
  app.add_flag("--null", o.null_evaluation,
               "Answer at once with a stand-in fitness (sum of squares), for throughput benchmarks");
  std::string security;
  srlv::wire::add_security_option(app, security);
  if (const auto status = srlv::wire::parse_service_arguments(app, argc, argv, security, "srlv-evaluator"))
    return *status;
  std::signal(SIGTERM, on_signal);
  std::signal(SIGINT, on_signal);
  return srlv::wire::run_main([&] { return serve(o); }, {.bad_input = "srlv-evaluator", .internal = "srlv-evaluator"});
}
