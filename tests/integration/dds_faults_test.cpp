// Fault injection over real Cyclone DDS (two participants in this process, loopback config, the
// test's own domain, SRLV_TEST_DOMAIN from tests/CMakeLists.txt): a peer that answers the
// coordinator's assignments with strays (another campaign, another batch, a candidate not in the
// chunk, another problem hash, another owner nonce), duplicates and non-finite values before the true
// result. The coordinator drops all of them and returns the true fitness, in order.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <thread>

#include "bus.hpp"
#include "campaign_evaluators.hpp"

namespace srlv::coordinator {
namespace {

// The first domain of SRLV_TEST_DOMAIN (FIRST or FIRST-LAST), which CTest sets for this test alone.
int test_domain() {
  const char* value = std::getenv("SRLV_TEST_DOMAIN");
  if (value == nullptr || *value == '\0') throw std::runtime_error("SRLV_TEST_DOMAIN is not set: run it through ctest");
  return std::stoi(value);
}

TEST(DdsFaults, StrayDuplicateAndMalformedResultsAreDropped) {
  setenv("CYCLONEDDS_URI", "file://" SRLV_DEPLOY_DIR "/cyclonedds/loopback.xml", 1);
  const int domain = test_domain();
  const std::string campaign = "faults-" + std::to_string(getpid());
  wire::Bus coordinator_bus(domain, campaign, wire::Role::coordinator);
  const std::string id = "faulty:1";
  wire::Bus peer(domain, campaign, wire::Role::evaluator, id);
  std::atomic<bool> stop{false};
  std::thread evaluator([&] {
    wire::StatusMessage status{id, "faulty", 1, 1, 0, wire::model_version(), campaign, true};
    peer.publish(status);
    while (!stop) {
      peer.wait(std::chrono::milliseconds(50));
      peer.take_assignments([&](wire::AssignmentMessage&& a) {
        if (a.evaluator != id) return;
        wire::ResultMessage r{campaign, id, a.batch, a.chunk, {}, a.problem_hash, a.owner};
        for (const auto& c : a.candidates)
          r.outcomes.push_back({c.index, {c.x[0] * c.x[0]}, 0, 4});  // the "true" fitness
        auto other_problem = r;
        other_problem.problem_hash ^= 1;
        peer.publish(other_problem);  // of another problem: rejected
        auto other_owner = r;
        other_owner.owner ^= 1;
        peer.publish(other_owner);  // an assignment of another coordinator of the id: rejected
        auto stray = r;
        stray.campaign = "another";
        peer.publish(stray);
        auto wrong_batch = r;
        wrong_batch.batch += 100;
        peer.publish(wrong_batch);
        auto unknown = r;
        for (auto& o : unknown.outcomes) o.index += 1000;
        peer.publish(unknown);  // candidates not in the chunk: rejected
        auto nan = r;
        for (auto& o : nan.outcomes) o.objectives = {std::nan("")};
        peer.publish(nan);  // malformed: dropped and sent again
        peer.publish(r);
        peer.publish(r);  // a duplicate
      });
      peer.publish(status);
    }
  });
  DdsCampaignEvaluator dds(
      coordinator_bus, campaign,
      {.result_deadline = std::chrono::milliseconds(5000), .evaluator_wait = std::chrono::milliseconds(20000)});
  const std::vector<optim::Vector> batch{{1.0}, {2.0}, {3.0}};
  const auto f = dds.evaluate(batch);
  stop = true;
  evaluator.join();
  ASSERT_EQ(f.size(), 3u);
  EXPECT_EQ(f[0].objectives.front(), 1.0);
  EXPECT_EQ(f[1].objectives.front(), 4.0);
  EXPECT_EQ(f[2].objectives.front(), 9.0);
  EXPECT_GE(dds.dropped_results(), 3 * 4);   // at least the strays, the non-finite ones and the duplicates
  EXPECT_GE(dds.rejected_results(), 3 * 3);  // another problem hash, another owner, candidates not sent
}

}  // namespace
}  // namespace srlv::coordinator
