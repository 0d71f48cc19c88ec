#pragma once
// The DDS side of a campaign, in one place: participant, partition, topics, QoS, and the
// conversions between the idlc C types and the project's value types. Nothing of DDS leaks out.
//
// QoS (notes/dds.md section 4.1): Problem RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1; Assignment and
// Result RELIABLE + KEEP_ALL; EvaluatorStatus RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1 with
// AUTOMATIC liveliness (lease 2 s): a killed evaluator's instance goes NOT_ALIVE, and its candidates
// are assigned again. Every entity lives in the partition "srlv/<campaign>", but the assignments:
// they go to "srlv/<campaign>/<evaluator>", where only that evaluator reads. Each role creates only
// the topics it writes or reads (DDS Security grants each role its own, deploy/security).
//
// Who sent what: every message taken carries `sender`, the DDS participant of the writer that wrote it
// (from the sample's publication handle, not from anything in the payload, which any peer can claim).
// The coordinator accepts a Result only from the participant whose EvaluatorStatus announced the
// assignee; an evaluator serves an Assignment only with the Problem of the same participant and hash.
// Without DDS Security a participant is not authenticated: these rules stop a foreign process from
// steering a campaign by claiming others' names or problems, not one that joins as an evaluator of
// its own and lies, nor one that impersonates a GUID on the wire. Only DDS Security keeps those out.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace srlv::wire {

// The version an evaluator must share with its coordinator.
std::string model_version();
// This machine's host name (for evaluator and campaign ids).
std::string host_name();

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

enum class Role { coordinator, evaluator, monitor };  // a monitor watches every campaign ("srlv/*")

// DDS Security (deploy/security/make-security.sh): every Bus this process creates from now on
// authenticates with the identity of its role in `dir` (ca.pem, <role>.pem, <role>_key.pem,
// governance.p7s, permissions.p7s): its domain is created with CYCLONEDDS_URI plus a Security block.
// Throws InputError when a file is missing. security_dir() is "" until then; evaluator
// processes started by a campaign get it as their --security.
void use_security(const std::string& dir);
const std::string& security_dir();

// The partition of the assignments addressed to one evaluator: only its reader is in it, so an
// evaluator receives its own chunks and no other's (a wildcard id, "*", reads them all: refused by
// the coordinator as an evaluator id, used by the tests' hostile peer).
std::string assignment_partition(const std::string& campaign, const std::string& evaluator);
// Whether an evaluator id can name a partition of its own (no DDS partition wildcard: * ? [ ] \\).
bool addressable_evaluator_id(const std::string& evaluator);

class Bus {
 public:
  // An evaluator's bus reads the assignments of `evaluator` (its id) only. Throws std::runtime_error
  // naming the failed call.
  Bus(int domain, const std::string& campaign, Role role, const std::string& evaluator = {});
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  // This participant's random nonce, and the coordinator id "host:pid:nonce" a Problem carries.
  std::uint64_t nonce() const;
  const std::string& coordinator_id() const;

  // Coordinator. A Problem without a coordinator id gets this bus's; its hash is remembered.
  void publish(const ProblemMessage& m);
  std::uint64_t published_problem_hash() const;  // 0: none published yet
  // Written in the evaluator's partition, with this bus's nonce as its owner. False when the writer
  // stayed blocked (a dead reader's unacknowledged data fills its history until the reader's lease
  // ends): the caller tries again later.
  bool publish(const AssignmentMessage& m);
  // Whether `evaluator`'s assignment reader has matched its partition's writer (made on first use):
  // assignments are volatile, so they are written once it has.
  bool assignment_reader_matched(const std::string& evaluator);
  // The writer of a gone evaluator's partition is deleted.
  void forget_evaluator(const std::string& evaluator);
  void take_results(const std::function<void(ResultMessage&&)>& on_result);
  void publish(const ProgressMessage& m);
  // Monitor.
  void take_progress(const std::function<void(ProgressMessage&&)>& on_progress);
  // Problems of this campaign written by any participant (this one's own included); not on the wait
  // set, so the coordinator polls it (another live owner of the campaign id).
  void take_problems(const std::function<void(ProblemMessage&&)>& on_problem);
  // Both.
  void take_statuses(const std::function<void(StatusMessage&&)>& on_status);
  // Evaluator: every problem (a live one, or one whose writer went: alive false) and assignment.
  // take_problems (above)
  void take_assignments(const std::function<void(AssignmentMessage&&)>& on_assignment);
  // The participants that have a Problem / an Assignment writer matched now (the live owners).
  std::vector<Sender> problem_senders();
  std::vector<Sender> assignment_senders();
  void publish(const ResultMessage& m);
  void publish(const StatusMessage& m);

  // Blocks until data arrives on a reader of this role, or the timeout (ms) passes, or wake() is called.
  void wait(int timeout_ms);
  void wake();

 private:
  struct Entities;
  Entities* e_;
};

}  // namespace srlv::wire
