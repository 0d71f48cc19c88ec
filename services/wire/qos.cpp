#include "qos.hpp"

namespace srlv::wire {
namespace {

Qos copy_of(const Qos& from) {
  Qos qos(dds_create_qos());
  dds_copy_qos(qos.get(), from.get());
  return qos;
}

}  // namespace

Qos partition_qos(const std::string& partition) {
  Qos qos(dds_create_qos());
  dds_qset_partition1(qos.get(), partition.c_str());
  return qos;
}

QosProfiles qos_profiles() {
  QosProfiles p;
  p.durable.reset(dds_create_qos());
  dds_qset_reliability(p.durable.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
  dds_qset_durability(p.durable.get(), DDS_DURABILITY_TRANSIENT_LOCAL);
  dds_qset_history(p.durable.get(), DDS_HISTORY_KEEP_LAST, 1);

  p.status = copy_of(p.durable);
  dds_qset_liveliness(p.status.get(), DDS_LIVELINESS_AUTOMATIC, DDS_SECS(2));

  p.work.reset(dds_create_qos());
  dds_qset_reliability(p.work.get(), DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
  dds_qset_history(p.work.get(), DDS_HISTORY_KEEP_ALL, 0);

  p.problem_reader = copy_of(p.durable);
  dds_qset_history(p.problem_reader.get(), DDS_HISTORY_KEEP_LAST, 8);
  return p;
}

}  // namespace srlv::wire
