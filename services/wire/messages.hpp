#pragma once
// The messages of a campaign as C++ values (idl/srlv/evaluation.idl is their wire form; convert.hpp
// maps one to the other). `sender` and `alive` are not on the wire: the bus sets them on what it takes.

#include <cstdint>
#include <string>
#include <vector>

namespace srlv::wire {

// A participant on the bus (0: unknown, its writer is no longer matched).
using Sender = std::uint64_t;

struct ProblemMessage {
  std::string campaign, config_text, model_version;
  std::uint64_t config_hash = 0;
  std::string coordinator;  // the owner's id (host:pid:nonce)
  Sender sender = 0;        // taken: the participant that wrote it
  bool alive = true;        // taken: false when its writer disposed it or went away
};

// A design vector of a batch, by its index in the batch.
struct Candidate {
  std::uint32_t index = 0;
  std::vector<double> x;
};

// A chunk of a batch's candidates for one evaluator, written in that evaluator's own partition.
struct AssignmentMessage {
  std::string campaign, evaluator;
  std::uint64_t batch = 0;
  std::uint32_t chunk = 0;
  std::vector<Candidate> candidates;
  std::uint64_t problem_hash = 0;  // the Problem's config_hash
  std::uint64_t owner = 0;         // the coordinator's nonce (set by publish)
  Sender sender = 0;               // taken: the participant that wrote it
};

// Whether a candidate's first stage landed (a return flown in the evaluation).
enum class Landing : std::uint8_t { not_flown = 0, landed = 1, missed = 2 };

// What an evaluator found for one candidate.
struct Outcome {
  std::uint32_t index = 0;
  std::vector<double> objectives;
  double violation = 0;
  int fitness_case = 0;
  double price_per_flight = 0, gtow_kg = 0;
  Landing landing = Landing::not_flown;
  double seconds = 0;
  std::string error;  // empty, or why the candidate could not be evaluated
};

// The outcomes of one chunk.
struct ResultMessage {
  std::string campaign, evaluator;
  std::uint64_t batch = 0;
  std::uint32_t chunk = 0;
  std::vector<Outcome> outcomes;
  std::uint64_t problem_hash = 0;  // the hash of the Assignment it answers
  std::uint64_t owner = 0;         // the Assignment's owner nonce
  Sender sender = 0;               // taken: the participant that wrote it
};

struct StatusMessage {
  std::string evaluator, host;
  int pid = 0;
  std::uint32_t capacity = 0, load = 0;
  std::string model_version, campaign;
  bool alive = true;  // false: the evaluator is gone (disposed, or its liveliness lost)
  Sender sender = 0;  // taken: the participant that wrote it
};

struct ProgressMessage {
  std::string campaign, state;
  std::int64_t generation = 0, generations = 0, evaluations = 0;
  double evaluations_per_s = 0, best_fitness = 0, best_price_per_flight = 0;
  bool best_reaches_orbit = false;
  double feasible_fraction = 0;
  std::uint32_t live_evaluators = 0;
  std::vector<double> best_design;
  std::vector<double> island_best_fitness;
};

}  // namespace srlv::wire
