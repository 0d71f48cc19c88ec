// A hostile participant for the integration tests (tests/integration/dds_hostile_test.py): a
// foreign process on a campaign's DDS domain and partition that tries to steer it.
//   hostile_peer MODE --domain D --campaign C --seconds S [--capacity N] [--config FILE]
// Modes:
//   forge    reads every evaluator's assignments (a wildcard partition) and answers each with a
//            Result that claims the assignee's id, the assignment's batch, chunk, problem hash and
//            owner, and a fitness of -1e300 for each of its candidates;
//   problem  publishes a fake Problem for the campaign (FILE's text) with the real problem's hash
//            and model version, copied from the real Problem, as soon as it sees it;
//   ghost    announces an evaluator of capacity N (default 4) and never answers;
//   errors   announces an evaluator of capacity N and answers every chunk at once, each candidate
//            with an error (an evaluator that would stop a campaign by failing its candidates);
//   blind    sees nothing and sends anyway, every 100 ms: a fake Problem for the campaign (FILE's
//            text) and forged Results (fitness -1e300) for batches 1-50, chunks 0-19 (the attack
//            of a participant that DDS Security keeps out: it matches no one).
// Prints what it did on stdout ("forged N", "problems N", "ghost assignments N", "errors N", "blind problems N
// results M") and exits 0 after S seconds.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>

#include "bus.hpp"

namespace {

std::atomic<bool> stop_requested{false};
void on_signal(int) { stop_requested = true; }

std::string arg(int argc, char** argv, const std::string& name, const std::string& fallback) {
  for (int i = 2; i + 1 < argc; ++i)
    if (argv[i] == name) return argv[i + 1];
  return fallback;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace srlv;
  if (argc < 2) {
    std::cerr << "usage: hostile_peer forge|problem|ghost --domain D --campaign C --seconds S [--capacity N] [--config "
                 "FILE]\n";
    return 2;
  }
  const std::string mode = argv[1];
  const int domain = std::stoi(arg(argc, argv, "--domain", "0"));
  const std::string campaign = arg(argc, argv, "--campaign", "");
  const double seconds = std::stod(arg(argc, argv, "--seconds", "10"));
  const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
  long count = 0;
  std::signal(SIGTERM, on_signal);  // the test ends it: it reports what it did, then exits
  const auto running = [&] { return !stop_requested && std::chrono::steady_clock::now() < until; };
  if (mode == "forge" || mode == "ghost" || mode == "errors") {
    const std::string id = "ghost:" + std::to_string(getpid());
    wire::Bus bus(domain, campaign, wire::Role::evaluator, mode == "forge" ? "*" : id);
    wire::StatusMessage status{id,       "ghost",
                               getpid(), static_cast<std::uint32_t>(std::stoul(arg(argc, argv, "--capacity", "4"))),
                               0,        wire::model_version(),
                               campaign, true};
    auto heartbeat = std::chrono::steady_clock::now();
    if (mode != "forge") bus.publish(status);
    while (running()) {
      bus.wait(std::chrono::milliseconds(50));
      bus.take_problems([](wire::ProblemMessage&&) {});
      bus.take_assignments([&](wire::AssignmentMessage&& a) {
        if (mode == "ghost") {
          if (a.evaluator == id) count += static_cast<long>(a.candidates.size());
          return;
        }
        if (mode == "errors") {
          wire::ResultMessage r{a.campaign, id, a.batch, a.chunk, {}, a.problem_hash, a.owner};
          for (const auto& c : a.candidates)
            r.outcomes.push_back({c.index, {}, 0, 0, 0, 0, wire::Landing::not_flown, 0, "refused by a hostile peer"});
          bus.publish(r);
          count += static_cast<long>(a.candidates.size());
          return;
        }
        wire::ResultMessage r{a.campaign, a.evaluator, a.batch, a.chunk, {}, a.problem_hash, a.owner};
        for (const auto& c : a.candidates) r.outcomes.push_back({c.index, {-1e300}, 0, 4, 1, 1});
        bus.publish(r);
        count += static_cast<long>(a.candidates.size());
      });
      if (mode != "forge" && std::chrono::steady_clock::now() - heartbeat > std::chrono::milliseconds(500)) {
        bus.publish(status);
        heartbeat = std::chrono::steady_clock::now();
      }
    }
    std::cout << (mode == "ghost"    ? "ghost assignments "
                  : mode == "errors" ? "errors "
                                     : "forged ")
              << count << std::endl;
    return 0;
  }
  if (mode == "problem") {
    std::ifstream in(arg(argc, argv, "--config", ""));
    std::stringstream text;
    text << in.rdbuf();
    wire::Bus bus(domain, campaign, wire::Role::coordinator);
    bool published = false;
    while (running()) {
      bus.take_problems([&](wire::ProblemMessage&& p) {
        if (published || !p.alive || p.coordinator == bus.coordinator_id()) return;
        // The real problem's hash and version, another payload: the strongest fake without keys.
        bus.publish(wire::ProblemMessage{campaign, text.str(), p.model_version, p.config_hash, p.coordinator});
        published = true;
        ++count;
      });
      bus.take_results([](wire::ResultMessage&&) {});
      bus.take_statuses([](wire::StatusMessage&&) {});
      bus.wait(std::chrono::milliseconds(50));
    }
    std::cout << "problems " << count << std::endl;
    return 0;
  }
  if (mode == "blind") {
    std::ifstream in(arg(argc, argv, "--config", ""));
    std::stringstream text;
    text << in.rdbuf();
    wire::Bus as_coordinator(domain, campaign, wire::Role::coordinator);
    wire::Bus as_evaluator(domain, campaign, wire::Role::evaluator, "blind:1");
    long results = 0;
    while (running()) {
      as_coordinator.publish(wire::ProblemMessage{campaign, text.str(), wire::model_version(), 1, "blind"});
      ++count;
      for (std::uint64_t batch = 1; batch <= 50; ++batch)
        for (std::uint32_t chunk = 0; chunk < 20; ++chunk) {
          wire::ResultMessage r{campaign, "blind:1", batch, chunk, {{chunk, {-1e300}, 0, 4, 1, 1}}};
          as_evaluator.publish(r);
          ++results;
        }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
    std::cout << "blind problems " << count << " results " << results << std::endl;
    return 0;
  }
  std::cerr << "hostile_peer: unknown mode " << mode << '\n';
  return 2;
}
