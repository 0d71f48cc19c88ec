// The conversion of every message to its idlc struct and back (services/wire/convert.hpp), with no DDS
// participant. Every field gets a value that no other field of its type has, so two fields swapped show
// as two failures; the expectation is the identity (what goes in comes out, field by field). The struct
// is checked field by name against the values put in, then encoded as a writer encodes it (Cyclone
// DDS's CDR stream of the type) and decoded as a reader's sample, which owns its strings and buffers;
// the message converted back from it is checked against the same values.
#include <gtest/gtest.h>

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <cstddef>
#include <cstdint>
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

// A field read alike from the struct and from the message (the two share their field names), so that one
// check serves both.
std::string text(const char* s) { return s; }
std::string text(const std::string& s) { return s; }
std::vector<double> values(const dds_sequence_double& s) {
  return std::vector<double>(s._buffer, s._buffer + s._length);
}
std::vector<double> values(const std::vector<double>& v) { return v; }
template <class Sequence>
std::size_t count(const Sequence& s) {
  return s._length;
}
template <class T>
std::size_t count(const std::vector<T>& v) {
  return v.size();
}
template <class Sequence>
const auto& at(const Sequence& s, std::size_t i) {
  return s._buffer[i];
}
template <class T>
const T& at(const std::vector<T>& v, std::size_t i) {
  return v[i];
}

template <class P>
void expect_problem(const P& p) {
  EXPECT_EQ(text(p.campaign), "c-1");
  EXPECT_EQ(text(p.config_text), "vehicle { stages: 2 }");
  EXPECT_EQ(text(p.model_version), "model-7");
  EXPECT_EQ(p.config_hash, 0x1122334455667788u);
  EXPECT_EQ(text(p.coordinator), "host:42:99");
}

TEST(WireConvert, ProblemRoundTrip) {
  const ProblemMessage m{.campaign = "c-1",
                         .config_text = "vehicle { stages: 2 }",
                         .model_version = "model-7",
                         .config_hash = 0x1122334455667788u,
                         .coordinator = "host:42:99"};
  const srlv_wire_Problem s = to_wire(m);
  expect_problem(s);
  expect_problem(from_wire(*Decoded(s, srlv_wire_Problem_desc)));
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

// The fields an Assignment and a Result share.
struct ChunkHeader {
  std::string campaign, evaluator;
  std::uint64_t batch = 0;
  std::uint32_t chunk = 0;
  std::uint64_t problem_hash = 0, owner = 0;
};

template <class C>
void expect_header(const C& c, const ChunkHeader& expected) {
  EXPECT_EQ(text(c.campaign), expected.campaign);
  EXPECT_EQ(text(c.evaluator), expected.evaluator);
  EXPECT_EQ(c.batch, expected.batch);
  EXPECT_EQ(c.chunk, expected.chunk);
  EXPECT_EQ(c.problem_hash, expected.problem_hash);
  EXPECT_EQ(c.owner, expected.owner);
}

template <class A>
void expect_assignment(const A& a) {
  expect_header(a, {"c-2", "host:7", 11, 3, 0xAABBCCDDu, 0x0102030405u});
  ASSERT_EQ(count(a.candidates), 2u);
  EXPECT_EQ(at(a.candidates, 0).index, 5u);
  EXPECT_EQ(values(at(a.candidates, 0).x), (std::vector<double>{0.5, 1.5, 2.5}));
  EXPECT_EQ(at(a.candidates, 1).index, 9u);
  EXPECT_EQ(values(at(a.candidates, 1).x), (std::vector<double>{-4.0}));
}

TEST(WireConvert, AssignmentRoundTrip) {
  const AssignmentMessage m{.campaign = "c-2",
                            .evaluator = "host:7",
                            .batch = 11,
                            .chunk = 3,
                            .candidates = {{.index = 5, .x = {0.5, 1.5, 2.5}}, {.index = 9, .x = {-4.0}}},
                            .problem_hash = 0xAABBCCDDu,
                            .owner = 0x0102030405u};
  const WireAssignment s(m);
  expect_assignment(s.sample);
  expect_assignment(from_wire(*Decoded(s.sample, srlv_wire_Assignment_desc)));
}

// Two outcomes whose fields all differ from each other's and from the other fields of their type.
ResultMessage result_message() {
  return {.campaign = "c-3",
          .evaluator = "host:8",
          .batch = 21,
          .chunk = 4,
          .outcomes = {{.index = 2,
                        .objectives = {10.5, 20.5},
                        .violation = 0.125,
                        .fitness_case = 3,
                        .price_per_flight = 4321.5,
                        .gtow_kg = 98765.25,
                        .landing = Landing::missed,
                        .seconds = 1.75,
                        .error = ""},
                       {.index = 6,
                        .objectives = {},
                        .violation = 7.5,
                        .fitness_case = 4,
                        .price_per_flight = 11.0,
                        .gtow_kg = 12.0,
                        .landing = Landing::landed,
                        .seconds = 13.0,
                        .error = "no orbit"}},
          .problem_hash = 0x5566u,
          .owner = 0x7788u};
}

template <class O>
void expect_outcome(const O& o, const Outcome& expected) {
  EXPECT_EQ(o.index, expected.index);
  EXPECT_EQ(values(o.objectives), expected.objectives);
  EXPECT_EQ(o.violation, expected.violation);
  EXPECT_EQ(o.fitness_case, expected.fitness_case);
  EXPECT_EQ(o.price_per_flight, expected.price_per_flight);
  EXPECT_EQ(o.gtow_kg, expected.gtow_kg);
  EXPECT_EQ(static_cast<int>(o.landing), static_cast<int>(expected.landing));
  EXPECT_EQ(o.seconds, expected.seconds);
  EXPECT_EQ(text(o.error), expected.error);
}

template <class R>
void expect_result(const R& r) {
  expect_header(r, {"c-3", "host:8", 21, 4, 0x5566u, 0x7788u});
  ASSERT_EQ(count(r.outcomes), 2u);
  const ResultMessage in = result_message();
  expect_outcome(at(r.outcomes, 0), in.outcomes[0]);
  expect_outcome(at(r.outcomes, 1), in.outcomes[1]);
}

TEST(WireConvert, ResultRoundTrip) {
  const ResultMessage m = result_message();
  const WireResult s(m);
  expect_result(s.sample);
  expect_result(from_wire(*Decoded(s.sample, srlv_wire_Result_desc)));
}

TEST(WireConvert, UnknownLandingCodeReadsAsNotFlown) {
  const ResultMessage m = result_message();
  WireResult s(m);
  s.items[0].landing = 3;  // no Landing has it (a peer of another version)
  EXPECT_EQ(from_wire(s.sample).outcomes[0].landing, Landing::not_flown);
}

template <class S>
void expect_status(const S& s) {
  EXPECT_EQ(text(s.evaluator), "host:9");
  EXPECT_EQ(text(s.host), "node-a");
  EXPECT_EQ(s.pid, 4242);
  EXPECT_EQ(s.capacity, 6u);
  EXPECT_EQ(s.load, 2u);
  EXPECT_EQ(text(s.model_version), "model-8");
  EXPECT_EQ(text(s.campaign), "c-4");
}

TEST(WireConvert, StatusRoundTrip) {
  const StatusMessage m{.evaluator = "host:9",
                        .host = "node-a",
                        .pid = 4242,
                        .capacity = 6,
                        .load = 2,
                        .model_version = "model-8",
                        .campaign = "c-4"};
  const srlv_wire_EvaluatorStatus s = to_wire(m);
  expect_status(s);
  expect_status(from_wire(*Decoded(s, srlv_wire_EvaluatorStatus_desc)));
}

template <class P>
void expect_progress(const P& p) {
  EXPECT_EQ(text(p.campaign), "c-5");
  EXPECT_EQ(text(p.state), "running");
  EXPECT_EQ(p.generation, 31);
  EXPECT_EQ(p.generations, 80);
  EXPECT_EQ(p.evaluations, 2480);
  EXPECT_EQ(p.evaluations_per_s, 55.5);
  EXPECT_EQ(p.best_fitness, -3.25);
  EXPECT_EQ(p.best_price_per_flight, 6543.5);
  EXPECT_TRUE(p.best_reaches_orbit);
  EXPECT_EQ(p.feasible_fraction, 0.875);
  EXPECT_EQ(p.live_evaluators, 3u);
  EXPECT_EQ(values(p.best_design), (std::vector<double>{0.1, 0.2, 0.3}));
  EXPECT_EQ(values(p.island_best_fitness), (std::vector<double>{-3.25, -2.0, -1.5, -1.0}));
}

TEST(WireConvert, ProgressRoundTrip) {
  const ProgressMessage m{.campaign = "c-5",
                          .state = "running",
                          .generation = 31,
                          .generations = 80,
                          .evaluations = 2480,
                          .evaluations_per_s = 55.5,
                          .best_fitness = -3.25,
                          .best_price_per_flight = 6543.5,
                          .best_reaches_orbit = true,
                          .feasible_fraction = 0.875,
                          .live_evaluators = 3,
                          .best_design = {0.1, 0.2, 0.3},
                          .island_best_fitness = {-3.25, -2.0, -1.5, -1.0}};
  const srlv_wire_Progress s = to_wire(m);
  expect_progress(s);
  expect_progress(from_wire(*Decoded(s, srlv_wire_Progress_desc)));
}

}  // namespace
}  // namespace srlv::wire
