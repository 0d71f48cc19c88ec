// BatchDispatch without DDS: the tests play the bus (a ChunkLink that records the assignments) and the
// evaluators (answers from the participant each chunk went to), with the time passed in. Candidate i
// is x = {i}, its "true" fitness x0 squared; the expected chunks follow from the rules of
// chunk_size.hpp and batch_dispatch.hpp, worked in the comments.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "batch_dispatch.hpp"
#include "statuses.hpp"

namespace srlv::coordinator {
namespace {

using testing::kCampaign;
using testing::status;
using Clock = BatchDispatch::Clock;
using namespace std::chrono_literals;

const auto t0 = Clock::time_point{} + std::chrono::hours(1);
constexpr std::uint64_t kHash = 0x5eed, kOwner = 0x0c0ffee;
constexpr wire::Sender kA = 11, kB = 22, kC = 33;

// The bus as the dispatch sees it: assignments written (unless an evaluator's writer stays blocked),
// readers matched (unless not yet).
struct Recorder {
  std::vector<wire::AssignmentMessage> sent;
  std::set<std::string> blocked, unmatched;
  std::size_t answered = 0;  // the assignments answered so far (serve)
  ChunkLink link() {
    return {.matched = [this](const std::string& id) { return !unmatched.count(id); },
            .publish =
                [this](const wire::AssignmentMessage& m) {
                  if (blocked.count(m.evaluator)) return false;
                  sent.push_back(m);
                  return true;
                }};
  }
};

std::vector<optim::Vector> candidates(std::size_t n) {
  std::vector<optim::Vector> batch;
  for (std::size_t i = 0; i < n; ++i) batch.push_back({static_cast<double>(i)});
  return batch;
}

BatchTerms terms(std::uint64_t batch = 1) {
  return {.campaign = kCampaign,
          .batch = batch,
          .problem_hash = kHash,
          .owner = kOwner,
          .objectives = 1,
          .result_deadline = 10s,
          .evaluator_wait = 60s};
}

// What an honest evaluator answers: every candidate of the chunk, each taking `seconds`.
wire::ResultMessage answer(const wire::AssignmentMessage& a, wire::Sender sender, double seconds = 0.001) {
  wire::ResultMessage r{a.campaign, a.evaluator, a.batch, a.chunk, {}, a.problem_hash, kOwner, sender};
  for (const auto& c : a.candidates)
    r.outcomes.push_back(
        {.index = c.index, .objectives = {c.x[0] * c.x[0]}, .violation = 0, .fitness_case = 4, .seconds = seconds});
  return r;
}

// What an evaluator that cannot evaluate answers: `error` for every candidate of the chunk.
wire::ResultMessage failure(const wire::AssignmentMessage& a, wire::Sender sender, const std::string& error) {
  auto r = answer(a, sender);
  for (auto& o : r.outcomes) o.error = error;
  return r;
}

std::vector<std::uint32_t> indices_of(const wire::AssignmentMessage& a) {
  std::vector<std::uint32_t> out;
  for (const auto& c : a.candidates) out.push_back(c.index);
  return out;
}

// Every assignment not yet answered, answered by its evaluator when `senders` knows it.
void serve(Recorder& bus, BatchDispatch& d, const std::map<std::string, wire::Sender>& senders, Clock::time_point now) {
  for (; bus.answered < bus.sent.size(); ++bus.answered) {
    const auto& a = bus.sent[bus.answered];
    if (const auto s = senders.find(a.evaluator); s != senders.end()) d.on_result(answer(a, s->second), now);
  }
}

struct Evaluator {
  std::string id;
  wire::Sender sender = 0;
  std::uint32_t capacity = 1;
};

// A batch of `n` candidates, batch `number` of the campaign, for evaluators live since t0, its
// dispatch and the bus it goes through.
struct Scene {
  Scene(const std::vector<Evaluator>& evaluators, std::size_t n, std::uint64_t number = 1)
      : batch(candidates(n)), dispatch(registry, terms(number), batch, t0) {
    for (const auto& e : evaluators) registry.on_status(status(e.id, e.sender, e.capacity), t0);
  }
  EvaluatorRegistry registry{kCampaign};
  std::vector<optim::Vector> batch;
  Recorder bus;
  BatchDispatch dispatch;
};

void expect_true_fitness(const BatchDispatch& d, std::size_t n) {
  const auto f = d.fitness();
  ASSERT_EQ(f.size(), n);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(f[i].objectives.size(), 1u) << i;
    EXPECT_EQ(f[i].objectives[0], static_cast<double>(i * i)) << i;
  }
}

TEST(BatchDispatch, TheFirstChunksOfABatchGoInTurnWithAPrefetch) {
  Scene scene({{"a", kA}, {"b", kB}}, 10);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  // No mean yet: one candidate a chunk. 2 threads, 10 waiting > 2: two chunks each, in turn from a;
  // a third would exceed 2 per thread.
  ASSERT_EQ(bus.sent.size(), 4u);
  const std::vector<std::pair<std::string, std::uint32_t>> expected{{"a", 0}, {"b", 1}, {"a", 2}, {"b", 3}};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& m = bus.sent[k];
    EXPECT_EQ(m.evaluator, expected[k].first);
    EXPECT_EQ(indices_of(m), std::vector<std::uint32_t>{expected[k].second});
    EXPECT_EQ(m.chunk, k);
    EXPECT_EQ(m.campaign, kCampaign);
    EXPECT_EQ(m.batch, 1u);
    EXPECT_EQ(m.problem_hash, kHash);
    EXPECT_EQ(m.candidates[0].x, batch[expected[k].second]);
  }
  EXPECT_EQ(registry.live().at("a").in_flight, 2u);
}

TEST(BatchDispatch, ABatchHandedToTwoEvaluatorsCompletesWithEveryCandidateOnce) {
  const std::size_t n = 200;
  Scene scene({{"a", kA, 2}, {"b", kB, 1}}, n);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  for (int round = 0; round < 1000 && !d.complete(); ++round) {
    serve(bus, d, {{"a", kA}, {"b", kB}}, t0 + 1ms * round);
    d.expire(t0 + 1ms * round);
    d.release_held();
    if (!d.complete()) d.dispatch(bus.link(), t0 + 1ms * round);
  }
  ASSERT_TRUE(d.complete());
  std::vector<int> sent(n, 0);
  std::map<std::string, int> chunks_of;
  for (const auto& m : bus.sent) {
    ++chunks_of[m.evaluator];
    for (auto i : indices_of(m)) ++sent[i];
  }
  for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(sent[i], 1) << i;
  EXPECT_GT(chunks_of["a"], 0);
  EXPECT_GT(chunks_of["b"], 0);
  EXPECT_GT(bus.sent.size(), 4u);
  EXPECT_LT(bus.sent.size(), n);  // a mean of 1 ms makes chunks of several candidates (10 ms of work)
  expect_true_fitness(d, n);
  EXPECT_EQ(registry.counts().dropped, 0);
  EXPECT_EQ(registry.counts().rejected, 0);
  EXPECT_EQ(registry.counts().reassigned, 0);
  EXPECT_NEAR(registry.mean_evaluation_s(), 0.001, 1e-15);
  const auto records = d.take_evaluations();
  EXPECT_EQ(records.size(), n);
  EXPECT_EQ(records[7].fitness_case, problem::FitnessCase::orbit_reached);
}

TEST(BatchDispatch, AChunkPastItsDeadlineIsSentElsewhere) {
  Scene scene({{"a", kA}, {"b", kB}}, 6);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  // 6 waiting on 2 threads: a gets 0 and 2, b gets 1 and 3 (two each while more than 2 wait).
  ASSERT_EQ(bus.sent.size(), 4u);
  EXPECT_EQ(indices_of(bus.sent[2]), std::vector<std::uint32_t>{2});
  // a never answers; b answers all it gets, until the deadline passes.
  for (auto now = t0; now <= t0 + 10s; now += 1s) {
    serve(bus, d, {{"b", kB}}, now);
    d.expire(now);
    d.dispatch(bus.link(), now);
  }
  EXPECT_FALSE(d.complete());
  EXPECT_FALSE(registry.live().at("a").tripped());  // 10 s is not past a 10 s deadline
  d.expire(t0 + 10s + 1ms);
  EXPECT_TRUE(registry.live().at("a").tripped());
  EXPECT_EQ(registry.trips(), 1);
  EXPECT_EQ(registry.counts().reassigned, 2);  // both of a's chunks given up at once
  const std::size_t before = bus.sent.size();
  for (auto now = t0 + 10s + 1ms; now < t0 + 20s && !d.complete(); now += 1s) {
    d.dispatch(bus.link(), now);
    serve(bus, d, {{"b", kB}}, now);
  }
  std::vector<std::uint32_t> resent;
  for (std::size_t k = before; k < bus.sent.size(); ++k) {
    EXPECT_EQ(bus.sent[k].evaluator, "b");
    for (auto i : indices_of(bus.sent[k])) resent.push_back(i);
  }
  std::sort(resent.begin(), resent.end());
  EXPECT_EQ(resent, (std::vector<std::uint32_t>{0, 2}));
  ASSERT_TRUE(d.complete());
  expect_true_fitness(d, 6);
  registry.end_batch();
  EXPECT_TRUE(registry.live().at("a").tripped());
}

TEST(BatchDispatch, DuplicateLateStrayAndForgedAnswersAreHarmless) {
  Scene scene({{"a", kA}}, 1, 2);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  ASSERT_EQ(bus.sent.size(), 1u);
  const auto& a = bus.sent[0];
  auto forged = answer(a, kB);  // not from the participant the chunk went to
  auto anonymous = answer(a, 0);
  auto other_problem = answer(a, kA);
  other_problem.problem_hash ^= 1;
  auto other_owner = answer(a, kA);
  other_owner.owner ^= 1;
  auto other_evaluator = answer(a, kA);
  other_evaluator.evaluator = "b";
  for (auto* r : {&forged, &anonymous, &other_problem, &other_owner, &other_evaluator}) d.on_result(std::move(*r), t0);
  EXPECT_EQ(registry.counts().rejected, 5);
  EXPECT_FALSE(d.complete());
  auto stray = answer(a, kA);
  stray.campaign = "another";
  auto late = answer(a, kA);
  late.batch = 1;  // an earlier batch
  auto unknown_chunk = answer(a, kA);
  unknown_chunk.chunk = 7;
  for (auto* r : {&stray, &late, &unknown_chunk}) d.on_result(std::move(*r), t0);
  EXPECT_EQ(registry.counts().dropped, 3);
  auto not_sent = answer(a, kA);
  not_sent.outcomes.push_back({.index = 5, .objectives = {1.0}});  // a candidate not in the chunk
  d.on_result(std::move(not_sent), t0);
  EXPECT_EQ(registry.counts().rejected, 6);
  ASSERT_TRUE(d.complete());
  auto duplicate = answer(a, kA);
  duplicate.outcomes[0].objectives = {42.0};
  d.on_result(std::move(duplicate), t0);
  EXPECT_EQ(registry.counts().dropped, 4);
  expect_true_fitness(d, 1);  // the first believed answer stands
  EXPECT_EQ(registry.trips(), 0);
}

TEST(BatchDispatch, MalformedOutcomesAreSentAgain) {
  Scene scene({{"a", kA}, {"b", kB}}, 2);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);  // 2 waiting on 2 threads: one chunk each
  ASSERT_EQ(bus.sent.size(), 2u);
  ASSERT_EQ(bus.sent[0].evaluator, "a");
  auto nan = answer(bus.sent[0], kA);
  nan.outcomes[0].objectives = {std::nan("")};
  d.on_result(std::move(nan), t0);
  auto two_objectives = answer(bus.sent[1], kB);
  two_objectives.outcomes[0].objectives = {1.0, 2.0};
  d.on_result(std::move(two_objectives), t0);
  EXPECT_EQ(registry.counts().dropped, 2);
  EXPECT_TRUE(registry.live().at("a").tripped());
  EXPECT_TRUE(registry.live().at("b").tripped());
  // Each candidate has an evaluator that has not failed it: both wait again. Every evaluator tripped:
  // they all get work, and an answer without an error closes their breakers.
  d.release_held();
  d.dispatch(bus.link(), t0);
  ASSERT_EQ(bus.sent.size(), 4u);
  std::vector<std::uint32_t> resent{indices_of(bus.sent[2])[0], indices_of(bus.sent[3])[0]};
  std::sort(resent.begin(), resent.end());
  EXPECT_EQ(resent, (std::vector<std::uint32_t>{0, 1}));
  bus.answered = 2;
  serve(bus, d, {{"a", kA}, {"b", kB}}, t0);
  ASSERT_TRUE(d.complete());
  expect_true_fitness(d, 2);
  EXPECT_FALSE(registry.live().at("a").tripped());
  EXPECT_FALSE(registry.live().at("b").tripped());
}

TEST(BatchDispatch, ALateAnswerOfAChunkGivenUpStillCounts) {
  Scene scene({{"a", kA, 2}, {"b", kB, 1}}, 2);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);  // 2 waiting on 3 threads: a gets 0, b gets 1
  ASSERT_EQ(bus.sent.size(), 2u);
  d.on_result(answer(bus.sent[1], kB), t0 + 1s);
  d.expire(t0 + 11s);
  ASSERT_TRUE(registry.live().at("a").tripped());
  EXPECT_EQ(registry.counts().reassigned, 1);
  d.on_result(answer(bus.sent[0], kA), t0 + 11s);  // before candidate 0 goes out again
  ASSERT_TRUE(d.complete());
  expect_true_fitness(d, 2);
  EXPECT_EQ(registry.live().at("a").weight, 1u);  // recovered: half its capacity
  EXPECT_EQ(registry.counts().dropped, 0);
}

TEST(BatchDispatch, ACandidateFailedByEveryLiveEvaluatorWaitsForAnother) {
  Scene scene({{"a", kA}}, 1);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  d.on_result(failure(bus.sent[0], kA, "the problem was refused"), t0);
  EXPECT_TRUE(registry.live().at("a").tripped());
  for (auto now = t0; now < t0 + 30s; now += 1s) {  // a alone: the candidate waits, not sent to a again
    d.expire(now);
    d.release_held();
    d.dispatch(bus.link(), now);
    d.check_progress(now);
  }
  EXPECT_EQ(bus.sent.size(), 1u);
  EXPECT_TRUE(d.queue_empty());
  registry.on_status(status("b", kB), t0 + 30s);
  d.release_held();
  d.dispatch(bus.link(), t0 + 30s);
  ASSERT_EQ(bus.sent.size(), 2u);
  EXPECT_EQ(bus.sent[1].evaluator, "b");
  serve(bus, d, {{"b", kB}}, t0 + 31s);
  ASSERT_TRUE(d.complete());
  expect_true_fitness(d, 1);
}

TEST(BatchDispatch, TheLastFailureEndsABatchNoEvaluatorCanAnswer) {
  Scene scene({{"a", kA}}, 1);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  d.on_result(failure(bus.sent[0], kA, "the problem was refused"), t0);
  d.check_progress(t0 + 60s);  // the evaluator wait, not more
  try {
    d.check_progress(t0 + 60s + 1ms);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("has answered for 60 s"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("(the last failure: the problem was refused)"), std::string::npos) << e.what();
  }
}

TEST(BatchDispatch, ThreeEvaluatorsFailingACandidateEndTheCampaign) {
  const std::map<std::string, wire::Sender> senders{{"a", kA}, {"b", kB}, {"c", kC}};
  Scene scene({{"a", kA}, {"b", kB}, {"c", kC}}, 1);
  auto& [registry, batch, bus, d] = scene;
  std::set<std::string> failed_on;
  for (int k = 0; k < 3; ++k) {
    d.release_held();
    d.dispatch(bus.link(), t0);
    ASSERT_EQ(bus.sent.size(), static_cast<std::size_t>(k + 1));
    const auto& a = bus.sent.back();
    EXPECT_FALSE(failed_on.count(a.evaluator)) << "sent again to " << a.evaluator;
    failed_on.insert(a.evaluator);
    auto failed = failure(a, senders.at(a.evaluator), "no such propellant");
    if (k < 2) {
      d.on_result(std::move(failed), t0);
    } else {
      EXPECT_THROW(d.on_result(std::move(failed), t0), std::runtime_error);
    }
  }
}

TEST(BatchDispatch, AGoneEvaluatorsChunksGoElsewhere) {
  Scene scene({{"a", kA}, {"b", kB}}, 2);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  ASSERT_EQ(bus.sent.size(), 2u);
  ASSERT_EQ(bus.sent[0].evaluator, "a");
  ASSERT_EQ(registry.on_status(status("a", kA, 1, false), t0 + 1s), EvaluatorRegistry::Seen::gone);
  d.expire(t0 + 1s);
  EXPECT_EQ(registry.counts().reassigned, 1);
  EXPECT_EQ(registry.trips(), 0);
  d.dispatch(bus.link(), t0 + 1s);  // b holds one chunk: 1 waiting on 1 thread, no prefetch
  serve(bus, d, {{"b", kB}}, t0 + 2s);
  d.dispatch(bus.link(), t0 + 2s);
  serve(bus, d, {{"b", kB}}, t0 + 3s);
  ASSERT_TRUE(d.complete());
  EXPECT_EQ(bus.sent.size(), 3u);
  EXPECT_EQ(bus.sent[2].evaluator, "b");
  EXPECT_EQ(indices_of(bus.sent[2]), std::vector<std::uint32_t>{0});
  EXPECT_NO_THROW(d.check_progress(t0 + 3s));
}

TEST(BatchDispatch, ABatchWithoutEvaluatorsEndsAfterTheEvaluatorWait) {
  Scene scene({{"a", kA}}, 1);
  auto& [registry, batch, bus, d] = scene;
  d.dispatch(bus.link(), t0);
  d.check_progress(t0 + 50s);  // live until 50 s: the wait counts from when the last one went
  registry.on_status(status("a", kA, 1, false), t0 + 50s);
  d.check_progress(t0 + 110s);
  EXPECT_THROW(d.check_progress(t0 + 110s + 1ms), std::runtime_error);
}

TEST(BatchDispatch, AWriterThatStaysBlockedTripsItsEvaluator) {
  Scene scene({{"a", kA}, {"b", kB}}, 2);
  auto& [registry, batch, bus, d] = scene;
  bus.blocked.insert("a");
  d.dispatch(bus.link(), t0);
  EXPECT_TRUE(registry.live().at("a").tripped());
  // a's chunk back at the queue's front, for b, the one healthy thread; then 1 waiting on 1 thread: no prefetch.
  ASSERT_EQ(bus.sent.size(), 1u);
  EXPECT_EQ(bus.sent[0].evaluator, "b");
  EXPECT_EQ(indices_of(bus.sent[0]), std::vector<std::uint32_t>{0});
  EXPECT_EQ(bus.sent[0].chunk, 0u);  // the chunk number of the unwritten one is used by the next
}

TEST(BatchDispatch, ANewEvaluatorGetsWorkOnceItsReaderMatchedOrAfterTheMatchWait) {
  Scene scene({{"a", kA}}, 1);
  auto& [registry, batch, bus, d] = scene;
  bus.unmatched.insert("a");
  d.dispatch(bus.link(), t0 + kMatchWait);
  EXPECT_TRUE(bus.sent.empty());
  d.dispatch(bus.link(), t0 + kMatchWait + 1ms);
  EXPECT_EQ(bus.sent.size(), 1u);
}

TEST(BatchDispatch, CandidatesLeftOutOfAnAnswerWaitAgain) {
  Scene scene({{"a", kA}}, 4);
  auto& [registry, batch, bus, d] = scene;
  registry.record_evaluation_time(3e-4);
  d.dispatch(bus.link(), t0);
  // Mean 0.3 ms: 34 by time, at least 1; 4 waiting on 1 thread: a share of 2, then of 1 for the 2 left
  // (the prefetch: 4 > 2, then 2 > 1; then 1 waiting holds it).
  ASSERT_EQ(bus.sent.size(), 2u);
  EXPECT_EQ(indices_of(bus.sent[0]), (std::vector<std::uint32_t>{0, 1}));
  EXPECT_EQ(indices_of(bus.sent[1]), std::vector<std::uint32_t>{2});
  auto partial = answer(bus.sent[0], kA, 3e-4);
  partial.outcomes.pop_back();  // 1 left out
  d.on_result(std::move(partial), t0);
  d.dispatch(bus.link(), t0);
  ASSERT_EQ(bus.sent.size(), 3u);
  EXPECT_EQ(indices_of(bus.sent[2]), std::vector<std::uint32_t>{1});
  bus.answered = 1;
  serve(bus, d, {{"a", kA}}, t0);
  d.dispatch(bus.link(), t0);
  serve(bus, d, {{"a", kA}}, t0);
  ASSERT_TRUE(d.complete());
  expect_true_fitness(d, 4);
}

TEST(BatchDispatch, ATrippedEvaluatorIsProbedWithACandidateAHealthyOneHolds) {
  EvaluatorRegistry registry(kCampaign);
  registry.on_status(status("a", kA, 4), t0);
  registry.on_status(status("b", kB), t0);
  registry.begin_batch(1);
  registry.trip("a", "missed a deadline");
  registry.end_batch();
  const auto batch = candidates(3);
  for (std::uint64_t number = 2; number <= 5; ++number) {
    BatchDispatch d(registry, terms(number), batch, t0);
    Recorder bus;
    d.dispatch(bus.link(), t0);
    for (const auto& m : bus.sent) EXPECT_EQ(m.evaluator, "b");
    d.send_probes(bus.link(), t0);
    const bool probed = std::any_of(bus.sent.begin(), bus.sent.end(), [](const auto& m) { return m.evaluator == "a"; });
    EXPECT_EQ(probed, number == 5) << number;
    if (number < 5) continue;
    const auto& probe = bus.sent.back();
    EXPECT_EQ(indices_of(probe), std::vector<std::uint32_t>{2});  // 5 % 3
    EXPECT_TRUE(d.chunks().back().probe);
    EXPECT_EQ(registry.live().at("a").in_flight, 0u);  // a probe takes no room
    d.on_result(answer(probe, kA), t0 + 1s);
    EXPECT_EQ(registry.live().at("a").weight, 2u);  // answered: half its capacity
    serve(bus, d, {{"b", kB}}, t0 + 1s);
    for (int k = 0; k < 10 && !d.complete(); ++k) {
      d.dispatch(bus.link(), t0 + 1s);
      serve(bus, d, {{"a", kA}, {"b", kB}}, t0 + 1s);
    }
    ASSERT_TRUE(d.complete());
    expect_true_fitness(d, 3);
    registry.end_batch();
    EXPECT_EQ(registry.live().at("a").weight, 2u);  // recovered in this batch: half until a batch in time
  }
}

}  // namespace
}  // namespace srlv::coordinator
