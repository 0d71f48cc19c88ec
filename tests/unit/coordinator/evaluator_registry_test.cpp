// EvaluatorRegistry without DDS: the binding of an evaluator id to the participant that announced it
// first, the statuses that are not believed, the capacity clamp, and the circuit breaker's states
// (evaluator_registry.hpp), each against the rule it states.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "evaluator_registry.hpp"
#include "statuses.hpp"

namespace srlv::coordinator {
namespace {

using testing::kCampaign;
using testing::status;
using Seen = EvaluatorRegistry::Seen;
const auto t0 = EvaluatorRegistry::Clock::time_point{} + std::chrono::hours(1);

TEST(EvaluatorRegistry, AnIdIsBoundToTheFirstParticipantThatAnnouncedIt) {
  EvaluatorRegistry r(kCampaign);
  EXPECT_EQ(r.on_status(status("host:1", 11, 4), t0), Seen::joined);
  EXPECT_EQ(r.on_status(status("host:1", 22, 8), t0), Seen::refused);  // another participant claims it
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r.live().at("host:1").sender, 11u);
  EXPECT_EQ(r.live().at("host:1").capacity, 4u);  // the claim changed nothing
  EXPECT_EQ(r.bound("host:1", 22), nullptr);
  ASSERT_NE(r.bound("host:1", 11), nullptr);
  EXPECT_EQ(r.on_status(status("host:1", 22, 8, false), t0), Seen::ignored);  // nor can it end the first's
  EXPECT_EQ(r.size(), 1u);
  EXPECT_EQ(r.on_status(status("host:1", 11, 4), t0), Seen::updated);
  EXPECT_EQ(r.on_status(status("host:1", 11, 4, false), t0), Seen::gone);
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.on_status(status("host:1", 22, 8), t0), Seen::joined);  // free again: the next one binds it
  EXPECT_EQ(r.live().at("host:1").sender, 22u);
}

TEST(EvaluatorRegistry, AStatusOfNoParticipant) {
  EvaluatorRegistry r(kCampaign);
  EXPECT_EQ(r.on_status(status("host:1", 0), t0), Seen::ignored);  // alive, but of no participant: not believed
  EXPECT_TRUE(r.empty());
  r.on_status(status("host:1", 11), t0);
  EXPECT_EQ(r.on_status(status("host:1", 0, 1, false), t0), Seen::gone);  // its writer no longer matched
  EXPECT_TRUE(r.empty());
  EXPECT_EQ(r.on_status(status("host:2", 0, 1, false), t0), Seen::ignored);
}

TEST(EvaluatorRegistry, AnotherCampaignOrModelForgetsTheId) {
  EvaluatorRegistry r(kCampaign);
  auto other_campaign = status("host:1", 11);
  other_campaign.campaign = "another";
  EXPECT_EQ(r.on_status(other_campaign, t0), Seen::ignored);
  r.on_status(status("host:1", 11), t0);
  EXPECT_EQ(r.on_status(other_campaign, t0), Seen::gone);
  auto other_model = status("host:2", 12);
  r.on_status(other_model, t0);
  other_model.model_version = "0.0.0-another";
  EXPECT_EQ(r.on_status(other_model, t0), Seen::gone);
  EXPECT_TRUE(r.empty());
}

TEST(EvaluatorRegistry, CapacityIsClampedAndLowersTheWeight) {
  EvaluatorRegistry r(kCampaign);
  r.on_status(status("a", 11, 0), t0);
  r.on_status(status("b", 12, std::numeric_limits<std::uint32_t>::max()), t0);
  EXPECT_EQ(r.live().at("a").capacity, 1u);
  EXPECT_EQ(r.live().at("b").capacity, kMaxEvaluatorCapacity);
  EXPECT_EQ(r.live().at("b").weight, 256u);
  r.on_status(status("b", 12, 2), t0);
  EXPECT_EQ(r.live().at("b").weight, 2u);
  r.on_status(status("b", 12, 6), t0);  // a larger capacity: the weight follows at the end of a batch
  EXPECT_EQ(r.live().at("b").capacity, 6u);
  EXPECT_EQ(r.live().at("b").weight, 2u);
  r.begin_batch(1);
  r.end_batch();
  EXPECT_EQ(r.live().at("b").weight, 6u);
}

TEST(EvaluatorRegistry, RefusesIdsWithoutAPartitionAndFloods) {
  EvaluatorRegistry r(kCampaign);
  EXPECT_EQ(r.on_status(status("*", 11), t0), Seen::refused);
  EXPECT_EQ(r.on_status(status("host:[1]", 11), t0), Seen::refused);
  for (const char* id : {"id0", "id1", "id2", "id3"}) EXPECT_EQ(r.on_status(status(id, 11), t0), Seen::joined);
  EXPECT_EQ(r.on_status(status("id4", 11), t0), Seen::refused);  // a fifth id of one participant
  EvaluatorRegistry full(kCampaign);
  for (std::size_t k = 0; k < kMaxEvaluators; ++k)
    ASSERT_EQ(full.on_status(status(std::to_string(k), 100 + k / 4), t0), Seen::joined);
  EXPECT_EQ(full.on_status(status("one-more", 99), t0), Seen::refused);
  EXPECT_EQ(full.size(), 1024u);
}

TEST(EvaluatorRegistry, ATrippedEvaluatorGetsNoWorkWhileAnotherIsHealthy) {
  EvaluatorRegistry r(kCampaign);
  r.on_status(status("a", 11, 4), t0);
  r.on_status(status("b", 12, 2), t0);
  r.begin_batch(1);
  EXPECT_EQ(r.total_threads(true), 6u);
  r.trip("a", "missed a deadline");
  const auto& a = r.live().at("a");
  EXPECT_TRUE(a.tripped());
  EXPECT_EQ(r.trips(), 1);
  EXPECT_TRUE(r.any_healthy());
  EXPECT_EQ(EvaluatorRegistry::threads_of(a, true), 0u);
  EXPECT_EQ(r.total_threads(r.any_healthy()), 2u);
  r.trip("b", "missed a deadline");  // every one tripped: they all get work, by capacity
  EXPECT_FALSE(r.any_healthy());
  EXPECT_EQ(EvaluatorRegistry::threads_of(a, false), 4u);
  EXPECT_EQ(r.total_threads(false), 6u);
  EXPECT_EQ(EvaluatorRegistry(kCampaign).total_threads(true), 1u);  // never 0
}

TEST(EvaluatorRegistry, ATrippedEvaluatorIsDueAProbeEveryFourBatches) {
  EvaluatorRegistry r(kCampaign);
  r.on_status(status("a", 11, 4), t0);
  r.begin_batch(3);
  EXPECT_FALSE(r.probe_due(r.live().at("a")));  // healthy
  r.trip("a", "missed a deadline");
  for (std::uint64_t batch = 3; batch <= 12; ++batch) {
    r.begin_batch(batch);
    EXPECT_EQ(r.probe_due(r.live().at("a")), batch == 3 || batch == 7 || batch == 11) << batch;
  }
}

TEST(EvaluatorRegistry, RecoversToHalfThenFullCapacity) {
  EvaluatorRegistry r(kCampaign);
  r.on_status(status("a", 11, 5), t0);
  r.on_status(status("b", 12, 1), t0);
  r.begin_batch(1);
  EXPECT_FALSE(r.recover("a"));  // not tripped: nothing to recover
  r.trip("a", "missed a deadline");
  r.trip("b", "missed a deadline");
  r.end_batch();
  EXPECT_TRUE(r.live().at("a").tripped());  // a batch's end does not close a breaker
  r.begin_batch(5);
  EXPECT_TRUE(r.recover("a"));
  EXPECT_TRUE(r.recover("b"));
  EXPECT_EQ(r.live().at("a").weight, 2u);  // 5 / 2
  EXPECT_EQ(r.live().at("b").weight, 1u);  // at least 1
  r.end_batch();                           // recovered in this batch: still half
  EXPECT_EQ(r.live().at("a").weight, 2u);
  r.begin_batch(6);
  r.end_batch();  // a batch in time
  EXPECT_EQ(r.live().at("a").weight, 5u);
  EXPECT_EQ(r.trips(), 2);
}

TEST(EvaluatorRegistry, TurnsStartFromTheNextEvaluatorEachTime) {
  EvaluatorRegistry r(kCampaign);
  for (const char* id : {"a", "b", "c"}) r.on_status(status(id, 11), t0);
  for (const char* first : {"a", "b", "c", "a"}) {
    const auto order = r.turn_order();
    ASSERT_EQ(order.size(), 3u);
    EXPECT_EQ(*order.front().first, first);
  }
}

TEST(EvaluatorRegistry, MeanEvaluationTimeIsAMovingAverage) {
  EvaluatorRegistry r(kCampaign);
  EXPECT_EQ(r.mean_evaluation_s(), 0);
  r.record_evaluation_time(std::nan(""));
  r.record_evaluation_time(-1);
  EXPECT_EQ(r.mean_evaluation_s(), 0);  // not times
  r.record_evaluation_time(0.002);
  EXPECT_DOUBLE_EQ(r.mean_evaluation_s(), 0.002);  // the first, as is
  r.record_evaluation_time(0.004);
  EXPECT_DOUBLE_EQ(r.mean_evaluation_s(), 0.9 * 0.002 + 0.1 * 0.004);
  EvaluatorRegistry instant(kCampaign);
  instant.record_evaluation_time(0);
  EXPECT_DOUBLE_EQ(instant.mean_evaluation_s(), 1e-9);  // a known mean, however short
}

}  // namespace
}  // namespace srlv::coordinator
