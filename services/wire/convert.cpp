#include "convert.hpp"

#include <string>

namespace srlv::wire {
namespace {

// Each field either way between its C++ and its idlc form, by overload.
char* text(const std::string& s) { return const_cast<char*>(s.c_str()); }  // only read: dds_write copies
std::string text(const char* s) { return s ? std::string(s) : std::string(); }

dds_sequence_double values(const std::vector<double>& v) {
  const auto n = static_cast<uint32_t>(v.size());
  return {._maximum = n, ._length = n, ._buffer = const_cast<double*>(v.data()), ._release = false};
}
std::vector<double> values(const dds_sequence_double& s) {
  return std::vector<double>(s._buffer, s._buffer + s._length);
}

uint8_t landing(Landing l) { return static_cast<uint8_t>(l); }
// A code from another version or a foreign peer reads as no return flown.
Landing landing(uint8_t code) { return code <= 2 ? static_cast<Landing>(code) : Landing::not_flown; }

// A sequence of idlc structs over `items`, which must outlive it.
template <class Sequence, class Item>
Sequence sequence_over(std::vector<Item>& items) {
  const auto n = static_cast<uint32_t>(items.size());
  return {._maximum = n, ._length = n, ._buffer = items.data(), ._release = false};
}

// The idlc struct of a topic and its C++ message have the same field names in the same order: each
// function below maps either one to the other (To from From), field by name.
template <class To, class From>
To problem(const From& f) {
  return {.campaign = text(f.campaign),
          .config_text = text(f.config_text),
          .model_version = text(f.model_version),
          .config_hash = f.config_hash,
          .coordinator = text(f.coordinator)};
}

template <class To, class From>
To status(const From& f) {
  return {.evaluator = text(f.evaluator),
          .host = text(f.host),
          .pid = f.pid,
          .capacity = f.capacity,
          .load = f.load,
          .model_version = text(f.model_version),
          .campaign = text(f.campaign)};
}

template <class To, class From>
To progress(const From& f) {
  return {.campaign = text(f.campaign),
          .state = text(f.state),
          .generation = f.generation,
          .generations = f.generations,
          .evaluations = f.evaluations,
          .evaluations_per_s = f.evaluations_per_s,
          .best_fitness = f.best_fitness,
          .best_price_per_flight = f.best_price_per_flight,
          .best_reaches_orbit = f.best_reaches_orbit,
          .feasible_fraction = f.feasible_fraction,
          .live_evaluators = f.live_evaluators,
          .best_design = values(f.best_design),
          .island_best_fitness = values(f.island_best_fitness)};
}

template <class To, class From>
To candidate(const From& f) {
  return {.index = f.index, .x = values(f.x)};
}

template <class To, class From>
To outcome(const From& f) {
  return {.index = f.index,
          .objectives = values(f.objectives),
          .violation = f.violation,
          .fitness_case = f.fitness_case,
          .price_per_flight = f.price_per_flight,
          .gtow_kg = f.gtow_kg,
          .landing = landing(f.landing),
          .seconds = f.seconds,
          .error = text(f.error)};
}

// An Assignment's or a Result's fields but its sequence (candidates, outcomes): the two share them.
template <class To, class From>
To chunk_header(const From& f) {
  return {.campaign = text(f.campaign),
          .evaluator = text(f.evaluator),
          .batch = f.batch,
          .chunk = f.chunk,
          .problem_hash = f.problem_hash,
          .owner = f.owner};
}

}  // namespace

srlv_wire_Problem to_wire(const ProblemMessage& m) { return problem<srlv_wire_Problem>(m); }
srlv_wire_EvaluatorStatus to_wire(const StatusMessage& m) { return status<srlv_wire_EvaluatorStatus>(m); }
srlv_wire_Progress to_wire(const ProgressMessage& m) { return progress<srlv_wire_Progress>(m); }

WireAssignment::WireAssignment(const AssignmentMessage& m) {
  items.reserve(m.candidates.size());
  for (const auto& c : m.candidates) items.push_back(candidate<srlv_wire_Candidate>(c));
  sample = chunk_header<srlv_wire_Assignment>(m);
  sample.candidates = sequence_over<dds_sequence_srlv_wire_Candidate>(items);
}

WireResult::WireResult(const ResultMessage& m) {
  items.reserve(m.outcomes.size());
  for (const auto& o : m.outcomes) items.push_back(outcome<srlv_wire_Outcome>(o));
  sample = chunk_header<srlv_wire_Result>(m);
  sample.outcomes = sequence_over<dds_sequence_srlv_wire_Outcome>(items);
}

ProblemMessage from_wire(const srlv_wire_Problem& s) { return problem<ProblemMessage>(s); }
ProblemMessage problem_key(const srlv_wire_Problem& s) { return {.campaign = text(s.campaign)}; }
StatusMessage from_wire(const srlv_wire_EvaluatorStatus& s) { return status<StatusMessage>(s); }
ProgressMessage from_wire(const srlv_wire_Progress& s) { return progress<ProgressMessage>(s); }

AssignmentMessage from_wire(const srlv_wire_Assignment& s) {
  auto m = chunk_header<AssignmentMessage>(s);
  m.candidates.reserve(s.candidates._length);
  for (uint32_t i = 0; i < s.candidates._length; ++i)
    m.candidates.push_back(candidate<Candidate>(s.candidates._buffer[i]));
  return m;
}

ResultMessage from_wire(const srlv_wire_Result& s) {
  auto m = chunk_header<ResultMessage>(s);
  m.outcomes.reserve(s.outcomes._length);
  for (uint32_t i = 0; i < s.outcomes._length; ++i) m.outcomes.push_back(outcome<Outcome>(s.outcomes._buffer[i]));
  return m;
}

}  // namespace srlv::wire
