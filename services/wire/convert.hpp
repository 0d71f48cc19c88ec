#pragma once
// The idlc C structs of idl/srlv/evaluation.idl <-> the C++ messages (messages.hpp), field by name
// (designated initialisers): a field renamed or moved in the IDL fails to compile here instead of
// taking another's value. Struct and message share their field names and order, so one mapping per
// type serves both ways.
//
// to_wire: a struct that borrows the message's strings and vectors (idlc types hold char* and bare
// buffers; dds_write serialises the struct at once, so nothing is copied). It is valid while the
// message lives and is not changed. from_wire: a message that owns copies of everything, so the
// sample can go back to the reader. Neither sets what is not on the wire (sender, alive).

#include <vector>

#include "evaluation.h"
#include "messages.hpp"

namespace srlv::wire {

srlv_wire_Problem to_wire(const ProblemMessage& m);
srlv_wire_EvaluatorStatus to_wire(const StatusMessage& m);
srlv_wire_Progress to_wire(const ProgressMessage& m);

// A struct with a sequence of structs: `items`, the sequence's elements, live beside it. Neither
// copied nor moved, since `sample` points into `items`.
template <class Sample, class Item>
struct WireSample {
  Sample sample{};
  std::vector<Item> items;

  WireSample() = default;
  WireSample(const WireSample&) = delete;
  WireSample& operator=(const WireSample&) = delete;
};

struct WireAssignment : WireSample<srlv_wire_Assignment, srlv_wire_Candidate> {
  explicit WireAssignment(const AssignmentMessage& m);
};
struct WireResult : WireSample<srlv_wire_Result, srlv_wire_Outcome> {
  explicit WireResult(const ResultMessage& m);
};

ProblemMessage from_wire(const srlv_wire_Problem& s);
// What a sample without valid data (its instance disposed, or no writer alive) carries: the key.
ProblemMessage problem_key(const srlv_wire_Problem& s);
AssignmentMessage from_wire(const srlv_wire_Assignment& s);
ResultMessage from_wire(const srlv_wire_Result& s);
StatusMessage from_wire(const srlv_wire_EvaluatorStatus& s);
ProgressMessage from_wire(const srlv_wire_Progress& s);

}  // namespace srlv::wire
