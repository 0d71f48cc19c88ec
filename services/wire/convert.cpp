#include "convert.hpp"

#include <string>

namespace srlv::wire {
namespace {

char* c_str(const std::string& s) { return const_cast<char*>(s.c_str()); }  // only read: dds_write copies

std::string str(const char* s) { return s ? std::string(s) : std::string(); }

dds_sequence_double sequence_of(const std::vector<double>& v) {
  const auto n = static_cast<uint32_t>(v.size());
  return {._maximum = n, ._length = n, ._buffer = const_cast<double*>(v.data()), ._release = false};
}

std::vector<double> vector_of(const dds_sequence_double& s) {
  return std::vector<double>(s._buffer, s._buffer + s._length);
}

// A sequence of idlc structs over `items`, which must outlive it.
template <class Sequence, class Item>
Sequence sequence_over(std::vector<Item>& items) {
  const auto n = static_cast<uint32_t>(items.size());
  return {._maximum = n, ._length = n, ._buffer = items.data(), ._release = false};
}

// A landing code from another version or a foreign peer reads as no return flown.
Landing landing_of(uint8_t code) { return code <= 2 ? static_cast<Landing>(code) : Landing::not_flown; }

}  // namespace

srlv_wire_Problem to_wire(const ProblemMessage& m) {
  return {.campaign = c_str(m.campaign),
          .config_text = c_str(m.config_text),
          .model_version = c_str(m.model_version),
          .config_hash = m.config_hash,
          .coordinator = c_str(m.coordinator)};
}

srlv_wire_EvaluatorStatus to_wire(const StatusMessage& m) {
  return {.evaluator = c_str(m.evaluator),
          .host = c_str(m.host),
          .pid = m.pid,
          .capacity = m.capacity,
          .load = m.load,
          .model_version = c_str(m.model_version),
          .campaign = c_str(m.campaign)};
}

srlv_wire_Progress to_wire(const ProgressMessage& m) {
  return {.campaign = c_str(m.campaign),
          .state = c_str(m.state),
          .generation = m.generation,
          .generations = m.generations,
          .evaluations = m.evaluations,
          .evaluations_per_s = m.evaluations_per_s,
          .best_fitness = m.best_fitness,
          .best_price_per_flight = m.best_price_per_flight,
          .best_reaches_orbit = m.best_reaches_orbit,
          .feasible_fraction = m.feasible_fraction,
          .live_evaluators = m.live_evaluators,
          .best_design = sequence_of(m.best_design),
          .island_best_fitness = sequence_of(m.island_best_fitness)};
}

WireAssignment::WireAssignment(const AssignmentMessage& m) {
  items.reserve(m.candidates.size());
  for (const auto& c : m.candidates) items.push_back({.index = c.index, .x = sequence_of(c.x)});
  sample = {.campaign = c_str(m.campaign),
            .evaluator = c_str(m.evaluator),
            .batch = m.batch,
            .chunk = m.chunk,
            .problem_hash = m.problem_hash,
            .owner = m.owner,
            .candidates = sequence_over<dds_sequence_srlv_wire_Candidate>(items)};
}

WireResult::WireResult(const ResultMessage& m) {
  items.reserve(m.outcomes.size());
  for (const auto& o : m.outcomes)
    items.push_back({.index = o.index,
                     .objectives = sequence_of(o.objectives),
                     .violation = o.violation,
                     .fitness_case = o.fitness_case,
                     .price_per_flight = o.price_per_flight,
                     .gtow_kg = o.gtow_kg,
                     .landing = static_cast<uint8_t>(o.landing),
                     .seconds = o.seconds,
                     .error = c_str(o.error)});
  sample = {.campaign = c_str(m.campaign),
            .evaluator = c_str(m.evaluator),
            .batch = m.batch,
            .chunk = m.chunk,
            .problem_hash = m.problem_hash,
            .owner = m.owner,
            .outcomes = sequence_over<dds_sequence_srlv_wire_Outcome>(items)};
}

ProblemMessage from_wire(const srlv_wire_Problem& s) {
  return {.campaign = str(s.campaign),
          .config_text = str(s.config_text),
          .model_version = str(s.model_version),
          .config_hash = s.config_hash,
          .coordinator = str(s.coordinator)};
}

ProblemMessage problem_key(const srlv_wire_Problem& s) { return {.campaign = str(s.campaign)}; }

AssignmentMessage from_wire(const srlv_wire_Assignment& s) {
  AssignmentMessage m{.campaign = str(s.campaign),
                      .evaluator = str(s.evaluator),
                      .batch = s.batch,
                      .chunk = s.chunk,
                      .problem_hash = s.problem_hash,
                      .owner = s.owner};
  m.candidates.reserve(s.candidates._length);
  for (uint32_t i = 0; i < s.candidates._length; ++i) {
    const auto& c = s.candidates._buffer[i];
    m.candidates.push_back({.index = c.index, .x = vector_of(c.x)});
  }
  return m;
}

ResultMessage from_wire(const srlv_wire_Result& s) {
  ResultMessage m{.campaign = str(s.campaign),
                  .evaluator = str(s.evaluator),
                  .batch = s.batch,
                  .chunk = s.chunk,
                  .problem_hash = s.problem_hash,
                  .owner = s.owner};
  m.outcomes.reserve(s.outcomes._length);
  for (uint32_t i = 0; i < s.outcomes._length; ++i) {
    const auto& o = s.outcomes._buffer[i];
    m.outcomes.push_back({.index = o.index,
                          .objectives = vector_of(o.objectives),
                          .violation = o.violation,
                          .fitness_case = o.fitness_case,
                          .price_per_flight = o.price_per_flight,
                          .gtow_kg = o.gtow_kg,
                          .landing = landing_of(o.landing),
                          .seconds = o.seconds,
                          .error = str(o.error)});
  }
  return m;
}

StatusMessage from_wire(const srlv_wire_EvaluatorStatus& s) {
  return {.evaluator = str(s.evaluator),
          .host = str(s.host),
          .pid = s.pid,
          .capacity = s.capacity,
          .load = s.load,
          .model_version = str(s.model_version),
          .campaign = str(s.campaign)};
}

ProgressMessage from_wire(const srlv_wire_Progress& s) {
  return {.campaign = str(s.campaign),
          .state = str(s.state),
          .generation = s.generation,
          .generations = s.generations,
          .evaluations = s.evaluations,
          .evaluations_per_s = s.evaluations_per_s,
          .best_fitness = s.best_fitness,
          .best_price_per_flight = s.best_price_per_flight,
          .best_reaches_orbit = s.best_reaches_orbit,
          .feasible_fraction = s.feasible_fraction,
          .live_evaluators = s.live_evaluators,
          .best_design = vector_of(s.best_design),
          .island_best_fitness = vector_of(s.island_best_fitness)};
}

}  // namespace srlv::wire
