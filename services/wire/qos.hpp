#pragma once
// The QoS of each topic (notes/dds.md section 4.1), as owned objects: a bus that throws half-built
// frees them all. Reader and writer of a topic use the same profile, so they always match.

#include <dds/dds.h>

#include <memory>
#include <string>

namespace srlv::wire {

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using Qos = std::unique_ptr<dds_qos_t, QosDeleter>;

// The QoS of a publisher or subscriber in `partition` only.
Qos partition_qos(const std::string& partition);

struct QosProfiles {
  Qos durable;  // Problem, Progress: RELIABLE (blocking 200 ms), TRANSIENT_LOCAL, KEEP_LAST 1
  Qos status;   // EvaluatorStatus: `durable` with AUTOMATIC liveliness, lease 2 s
  Qos work;     // Assignment, Result: RELIABLE (blocking 200 ms), VOLATILE, KEEP_ALL
  // The Problem reader: `durable` with KEEP_LAST 8, since several writers may share the campaign's
  // instance (a foreign one among them) and a sample of each is kept.
  Qos problem_reader;
};

QosProfiles qos_profiles();

}  // namespace srlv::wire
