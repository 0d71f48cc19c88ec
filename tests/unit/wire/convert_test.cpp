// The conversion of every message to its idlc struct and back (services/wire/convert.hpp), with no DDS
// participant. Every field gets a value that no other field of its type has, so two fields swapped show
// as two failures; the expectation is the identity (what goes in comes out, field by field). The struct
// is checked field by name, then encoded as a writer encodes it (Cyclone DDS's CDR stream of the type)
// and decoded as a reader's sample, which owns its strings and buffers, before the conversion back.
#include <gtest/gtest.h>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <string>
#include <vector>

#include "convert.hpp"

namespace srlv::wire {
namespace {

// `sample` encoded and decoded into a sample of its own, as a reader receives it (freed at the end).
template <class T>
class Decoded {
 public:
  Decoded(const T& sample, const dds_topic_descriptor_t& type) : type_(type) {
    const uint32_t xcdr = dds_stream_minimum_xcdr_version(type.m_ops);
    dds_ostream_t os;
    dds_ostream_init(&os, 0, xcdr);
    dds_stream_write(&os, reinterpret_cast<const char*>(&sample), type.m_ops);
    dds_istream_t is;
    dds_istream_init(&is, os.m_index, os.m_buffer, xcdr);
    dds_stream_read(&is, reinterpret_cast<char*>(&value_), type.m_ops);
    dds_istream_fini(&is);
    dds_ostream_fini(&os);
  }
  ~Decoded() { dds_sample_free(&value_, &type_, DDS_FREE_CONTENTS); }
  Decoded(const Decoded&) = delete;
  Decoded& operator=(const Decoded&) = delete;

  const T& operator*() const { return value_; }

 private:
  const dds_topic_descriptor_t& type_;
  T value_{};
};

std::vector<double> values(const dds_sequence_double& s) {
  return std::vector<double>(s._buffer, s._buffer + s._length);
}

TEST(WireConvert, ProblemRoundTrip) {
  const ProblemMessage m{.campaign = "c-1", .config_text = "vehicle { stages: 2 }", .model_version = "model-7",
                         .config_hash = 0x1122334455667788u, .coordinator = "host:42:99"};
  const srlv_wire_Problem s = to_wire(m);
  EXPECT_STREQ(s.campaign, "c-1");
  EXPECT_STREQ(s.config_text, "vehicle { stages: 2 }");
  EXPECT_STREQ(s.model_version, "model-7");
  EXPECT_EQ(s.config_hash, 0x1122334455667788u);
  EXPECT_STREQ(s.coordinator, "host:42:99");

  const ProblemMessage out = from_wire(*Decoded(s, srlv_wire_Problem_desc));
  EXPECT_EQ(out.campaign, "c-1");
  EXPECT_EQ(out.config_text, "vehicle { stages: 2 }");
  EXPECT_EQ(out.model_version, "model-7");
  EXPECT_EQ(out.config_hash, 0x1122334455667788u);
  EXPECT_EQ(out.coordinator, "host:42:99");
}

TEST(WireConvert, ProblemKeyOnlyOfAnInvalidSample) {
  const ProblemMessage m{
      .campaign = "c-1", .config_text = "x", .model_version = "v", .config_hash = 5, .coordinator = "o"};
  const ProblemMessage key = problem_key(to_wire(m));
  EXPECT_EQ(key.campaign, "c-1");
  EXPECT_EQ(key.config_text, "");
  EXPECT_EQ(key.model_version, "");
  EXPECT_EQ(key.config_hash, 0u);
  EXPECT_EQ(key.coordinator, "");
}

TEST(WireConvert, AssignmentRoundTrip) {
  const AssignmentMessage m{.campaign = "c-2", .evaluator = "host:7", .batch = 11, .chunk = 3,
                            .candidates = {{.index = 5, .x = {0.5, 1.5, 2.5}}, {.index = 9, .x = {-4.0}}},
                            .problem_hash = 0xAABBCCDDu, .owner = 0x0102030405u};
  const WireAssignment s(m);
  EXPECT_STREQ(s.sample.campaign, "c-2");
  EXPECT_STREQ(s.sample.evaluator, "host:7");
  EXPECT_EQ(s.sample.batch, 11u);
  EXPECT_EQ(s.sample.chunk, 3u);
  EXPECT_EQ(s.sample.problem_hash, 0xAABBCCDDu);
  EXPECT_EQ(s.sample.owner, 0x0102030405u);
  ASSERT_EQ(s.sample.candidates._length, 2u);
  EXPECT_EQ(s.sample.candidates._buffer[0].index, 5u);
  EXPECT_EQ(values(s.sample.candidates._buffer[0].x), (std::vector<double>{0.5, 1.5, 2.5}));
  EXPECT_EQ(s.sample.candidates._buffer[1].index, 9u);
  EXPECT_EQ(values(s.sample.candidates._buffer[1].x), (std::vector<double>{-4.0}));

  const AssignmentMessage out = from_wire(*Decoded(s.sample, srlv_wire_Assignment_desc));
  EXPECT_EQ(out.campaign, "c-2");
  EXPECT_EQ(out.evaluator, "host:7");
  EXPECT_EQ(out.batch, 11u);
  EXPECT_EQ(out.chunk, 3u);
  EXPECT_EQ(out.problem_hash, 0xAABBCCDDu);
  EXPECT_EQ(out.owner, 0x0102030405u);
  ASSERT_EQ(out.candidates.size(), 2u);
  EXPECT_EQ(out.candidates[0].index, 5u);
  EXPECT_EQ(out.candidates[0].x, (std::vector<double>{0.5, 1.5, 2.5}));
  EXPECT_EQ(out.candidates[1].index, 9u);
  EXPECT_EQ(out.candidates[1].x, (std::vector<double>{-4.0}));
}

// Two outcomes whose fields all differ from each other's and from the other fields of their type.
ResultMessage result_message() {
  return {.campaign = "c-3", .evaluator = "host:8", .batch = 21, .chunk = 4,
          .outcomes = {{.index = 2, .objectives = {10.5, 20.5}, .violation = 0.125, .fitness_case = 3,
                        .price_per_flight = 4321.5, .gtow_kg = 98765.25, .landing = Landing::missed, .seconds = 1.75,
                        .error = ""},
                       {.index = 6, .objectives = {}, .violation = 7.5, .fitness_case = 4, .price_per_flight = 11.0,
                        .gtow_kg = 12.0, .landing = Landing::landed, .seconds = 13.0, .error = "no orbit"}},
          .problem_hash = 0x5566u, .owner = 0x7788u};
}

void expect_first_outcome(const srlv_wire_Outcome& o) {
  EXPECT_EQ(o.index, 2u);
  EXPECT_EQ(values(o.objectives), (std::vector<double>{10.5, 20.5}));
  EXPECT_EQ(o.violation, 0.125);
  EXPECT_EQ(o.fitness_case, 3);
  EXPECT_EQ(o.price_per_flight, 4321.5);
  EXPECT_EQ(o.gtow_kg, 98765.25);
  EXPECT_EQ(o.landing, 2u);
  EXPECT_EQ(o.seconds, 1.75);
  EXPECT_STREQ(o.error, "");
}

TEST(WireConvert, ResultRoundTrip) {
  const ResultMessage m = result_message();
  const WireResult s(m);
  EXPECT_STREQ(s.sample.campaign, "c-3");
  EXPECT_STREQ(s.sample.evaluator, "host:8");
  EXPECT_EQ(s.sample.batch, 21u);
  EXPECT_EQ(s.sample.chunk, 4u);
  EXPECT_EQ(s.sample.problem_hash, 0x5566u);
  EXPECT_EQ(s.sample.owner, 0x7788u);
  ASSERT_EQ(s.sample.outcomes._length, 2u);
  expect_first_outcome(s.sample.outcomes._buffer[0]);
  EXPECT_EQ(s.sample.outcomes._buffer[1].landing, 1u);
  EXPECT_STREQ(s.sample.outcomes._buffer[1].error, "no orbit");

  const ResultMessage out = from_wire(*Decoded(s.sample, srlv_wire_Result_desc));
  EXPECT_EQ(out.campaign, "c-3");
  EXPECT_EQ(out.evaluator, "host:8");
  EXPECT_EQ(out.batch, 21u);
  EXPECT_EQ(out.chunk, 4u);
  EXPECT_EQ(out.problem_hash, 0x5566u);
  EXPECT_EQ(out.owner, 0x7788u);
  ASSERT_EQ(out.outcomes.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    const Outcome &o = out.outcomes[i], &in = m.outcomes[i];
    EXPECT_EQ(o.index, in.index);
    EXPECT_EQ(o.objectives, in.objectives);
    EXPECT_EQ(o.violation, in.violation);
    EXPECT_EQ(o.fitness_case, in.fitness_case);
    EXPECT_EQ(o.price_per_flight, in.price_per_flight);
    EXPECT_EQ(o.gtow_kg, in.gtow_kg);
    EXPECT_EQ(o.landing, in.landing);
    EXPECT_EQ(o.seconds, in.seconds);
    EXPECT_EQ(o.error, in.error);
  }
}

TEST(WireConvert, UnknownLandingCodeReadsAsNotFlown) {
  const ResultMessage m = result_message();
  WireResult s(m);
  s.items[0].landing = 3;  // no Landing has it (a peer of another version)
  EXPECT_EQ(from_wire(s.sample).outcomes[0].landing, Landing::not_flown);
}

TEST(WireConvert, StatusRoundTrip) {
  const StatusMessage m{.evaluator = "host:9", .host = "node-a", .pid = 4242, .capacity = 6, .load = 2,
                        .model_version = "model-8", .campaign = "c-4"};
  const srlv_wire_EvaluatorStatus s = to_wire(m);
  EXPECT_STREQ(s.evaluator, "host:9");
  EXPECT_STREQ(s.host, "node-a");
  EXPECT_EQ(s.pid, 4242);
  EXPECT_EQ(s.capacity, 6u);
  EXPECT_EQ(s.load, 2u);
  EXPECT_STREQ(s.model_version, "model-8");
  EXPECT_STREQ(s.campaign, "c-4");

  const StatusMessage out = from_wire(*Decoded(s, srlv_wire_EvaluatorStatus_desc));
  EXPECT_EQ(out.evaluator, "host:9");
  EXPECT_EQ(out.host, "node-a");
  EXPECT_EQ(out.pid, 4242);
  EXPECT_EQ(out.capacity, 6u);
  EXPECT_EQ(out.load, 2u);
  EXPECT_EQ(out.model_version, "model-8");
  EXPECT_EQ(out.campaign, "c-4");
}

TEST(WireConvert, ProgressRoundTrip) {
  const ProgressMessage m{.campaign = "c-5", .state = "running", .generation = 31, .generations = 80,
                          .evaluations = 2480, .evaluations_per_s = 55.5, .best_fitness = -3.25,
                          .best_price_per_flight = 6543.5, .best_reaches_orbit = true, .feasible_fraction = 0.875,
                          .live_evaluators = 3,
                          .best_design = {0.1, 0.2, 0.3}, .island_best_fitness = {-3.25, -2.0, -1.5, -1.0}};
  const srlv_wire_Progress s = to_wire(m);
  EXPECT_STREQ(s.campaign, "c-5");
  EXPECT_STREQ(s.state, "running");
  EXPECT_EQ(s.generation, 31);
  EXPECT_EQ(s.generations, 80);
  EXPECT_EQ(s.evaluations, 2480);
  EXPECT_EQ(s.evaluations_per_s, 55.5);
  EXPECT_EQ(s.best_fitness, -3.25);
  EXPECT_EQ(s.best_price_per_flight, 6543.5);
  EXPECT_TRUE(s.best_reaches_orbit);
  EXPECT_EQ(s.feasible_fraction, 0.875);
  EXPECT_EQ(s.live_evaluators, 3u);
  EXPECT_EQ(values(s.best_design), m.best_design);
  EXPECT_EQ(values(s.island_best_fitness), m.island_best_fitness);

  const ProgressMessage out = from_wire(*Decoded(s, srlv_wire_Progress_desc));
  EXPECT_EQ(out.campaign, "c-5");
  EXPECT_EQ(out.state, "running");
  EXPECT_EQ(out.generation, 31);
  EXPECT_EQ(out.generations, 80);
  EXPECT_EQ(out.evaluations, 2480);
  EXPECT_EQ(out.evaluations_per_s, 55.5);
  EXPECT_EQ(out.best_fitness, -3.25);
  EXPECT_EQ(out.best_price_per_flight, 6543.5);
  EXPECT_TRUE(out.best_reaches_orbit);
  EXPECT_EQ(out.feasible_fraction, 0.875);
  EXPECT_EQ(out.live_evaluators, 3u);
  EXPECT_EQ(out.best_design, (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(out.island_best_fitness, (std::vector<double>{-3.25, -2.0, -1.5, -1.0}));
}

}  // namespace
}  // namespace srlv::wire
