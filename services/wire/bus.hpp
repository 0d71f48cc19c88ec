#pragma once
// The DDS side of a campaign: participant, partitions, topics and the entities of each role. Nothing of
// DDS leaks out. Its parts: messages.hpp (the C++ messages), convert.hpp (those <-> the idlc C structs),
// qos.hpp (the QoS profiles), security.hpp (DDS Security, a setting of the process).
//
// QoS (notes/dds.md section 4.1, qos.hpp): Problem RELIABLE + TRANSIENT_LOCAL + KEEP_LAST 1; Assignment and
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

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "messages.hpp"
#include "security.hpp"

namespace srlv::wire {

// The version an evaluator must share with its coordinator.
std::string model_version();
// This machine's host name (for evaluator and campaign ids).
std::string host_name();

enum class Role { coordinator, evaluator, monitor };  // a monitor watches every campaign ("srlv/*")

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

  // Blocks until data arrives on a reader of this role, or `timeout` passes, or wake() is called.
  void wait(std::chrono::nanoseconds timeout);
  void wake();

 private:
  struct Entities;
  std::unique_ptr<Entities> e_;
};

}  // namespace srlv::wire
