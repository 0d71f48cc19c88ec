#include "bus.hpp"

#include <dds/dds.h>

#include <cstring>
#include <map>
#include <random>
#include <stdexcept>
#include <unistd.h>

#include "convert.hpp"
#include "dds_check.hpp"
#include "qos.hpp"

namespace srlv::wire {
namespace {

constexpr int kMaxTake = 256;

// Takes every available sample of `reader`, calling on(sample, info) for each.
template <class T, class F>
void take_all(dds_entity_t reader, F&& on) {
  void* samples[kMaxTake] = {};
  dds_sample_info_t infos[kMaxTake];
  while (true) {
    const dds_return_t n = dds_take(reader, samples, infos, kMaxTake, kMaxTake);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) on(*static_cast<const T*>(samples[i]), infos[i]);
    dds_return_loan(reader, samples, n);
    if (n < kMaxTake) return;
  }
}

const char* role_name(Role role) {
  return role == Role::coordinator ? "coordinator" : role == Role::evaluator ? "evaluator" : "monitor";
}

}  // namespace

std::string model_version() { return "srlv-model-1"; }

std::string assignment_partition(const std::string& campaign, const std::string& evaluator) {
  return "srlv/" + campaign + "/" + evaluator;
}

bool addressable_evaluator_id(const std::string& evaluator) {
  return !evaluator.empty() && evaluator.find_first_of("*?[]\\") == std::string::npos;
}

std::string host_name() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

struct Bus::Entities {
  dds_entity_t participant = 0, publisher = 0, subscriber = 0, waitset = 0, guard = 0;
  dds_entity_t problem_topic = 0, assignment_topic = 0, result_topic = 0, status_topic = 0, progress_topic = 0;
  dds_entity_t progress_writer = 0, progress_reader = 0;
  dds_entity_t problem_writer = 0, result_writer = 0, status_writer = 0;
  dds_entity_t problem_reader = 0, assignment_reader = 0, result_reader = 0, status_reader = 0;
  QosProfiles qos;  // work: also for the writers made per evaluator
  struct Addressed {
    dds_entity_t publisher = 0, writer = 0;
  };
  std::map<std::string, Addressed> assignment_writers;  // coordinator: one per evaluator, in its partition
  std::string campaign, coordinator_id;
  std::uint64_t nonce = 0, problem_hash = 0;
  std::map<dds_instance_handle_t, Sender> senders;  // writer -> its participant, while matched

  // Deletes every entity, a half-built bus's too: peers see our writers go at once (notes/dds.md section 4.4).
  ~Entities() {
    if (participant > 0) dds_delete(participant);
  }

  // Only the topics this role writes or reads: with DDS Security a participant may create a topic
  // only where its permissions grant it (make-security.sh grants each role its own topics).
  void make_topics(Role role) {
    if (role != Role::monitor) {
      problem_topic = make_topic(srlv_wire_Problem_desc, "srlv_Problem", qos.durable, "create_topic Problem");
      assignment_topic = make_topic(srlv_wire_Assignment_desc, "srlv_Assignment", qos.work, "create_topic Assignment");
      result_topic = make_topic(srlv_wire_Result_desc, "srlv_Result", qos.work, "create_topic Result");
    }
    if (role != Role::evaluator)
      progress_topic = make_topic(srlv_wire_Progress_desc, "srlv_Progress", qos.durable, "create_topic Progress");
    status_topic =
        make_topic(srlv_wire_EvaluatorStatus_desc, "srlv_EvaluatorStatus", qos.status, "create_topic EvaluatorStatus");
  }

  dds_entity_t make_topic(const dds_topic_descriptor_t& type, const char* name, const Qos& topic_qos,
                          const char* what) {
    return check(dds_create_topic(participant, &type, name, topic_qos.get(), nullptr), what);
  }

  // Only readers that this role takes from are on the wait set: a reader whose data is never taken
  // keeps DATA_AVAILABLE set and the wait set would never sleep (an idle evaluator spun at 99 %).
  dds_entity_t make_reader(dds_entity_t topic, const Qos& reader_qos, bool on_waitset = true) {
    const dds_entity_t r = check(dds_create_reader(subscriber, topic, reader_qos.get(), nullptr), "create_reader");
    if (on_waitset) {
      dds_set_status_mask(r, DDS_DATA_AVAILABLE_STATUS);
      dds_waitset_attach(waitset, r, r);
    }
    return r;
  }

  dds_entity_t make_writer(dds_entity_t topic, const Qos& writer_qos, const char* what) {
    return check(dds_create_writer(publisher, topic, writer_qos.get(), nullptr), what);
  }

  void make_monitor() {
    status_reader = make_reader(status_topic, qos.status);
    progress_reader = make_reader(progress_topic, qos.durable);
  }

  void make_coordinator() {
    status_reader = make_reader(status_topic, qos.status);
    progress_writer = make_writer(progress_topic, qos.durable, "create_writer Progress");
    problem_writer = make_writer(problem_topic, qos.durable, "create_writer Problem");
    result_reader = make_reader(result_topic, qos.work);
    problem_reader = make_reader(problem_topic, qos.problem_reader, false);  // polled: another owner of the id
  }

  void make_evaluator(const std::string& evaluator) {
    result_writer = make_writer(result_topic, qos.work, "create_writer Result");
    status_writer = make_writer(status_topic, qos.status, "create_writer EvaluatorStatus");
    problem_reader = make_reader(problem_topic, qos.problem_reader);
    // The assignments addressed to this evaluator: a subscriber of its own partition.
    if (evaluator.empty()) throw std::invalid_argument("an evaluator's bus needs the evaluator's id");
    const Qos partition = partition_qos(assignment_partition(campaign, evaluator));
    const dds_entity_t addressed =
        check(dds_create_subscriber(participant, partition.get(), nullptr), "create_subscriber (assignments)");
    assignment_reader =
        check(dds_create_reader(addressed, assignment_topic, qos.work.get(), nullptr), "create_reader Assignment");
    dds_set_status_mask(assignment_reader, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset, assignment_reader, assignment_reader);
  }

  // The participant of the writer of a sample that `reader` took.
  Sender sender_of(dds_entity_t reader, dds_instance_handle_t writer) {
    if (const auto it = senders.find(writer); it != senders.end()) return it->second;
    dds_builtintopic_endpoint_t* endpoint = dds_get_matched_publication_data(reader, writer);
    if (!endpoint) return 0;  // gone (its last samples: dispose, unregister)
    Sender id = endpoint->participant_instance_handle;
    if (id == 0) {  // not known locally: the participant's GUID prefix
      std::memcpy(&id, endpoint->participant_key.v, sizeof id);
      id ^= 1;  // never 0 in practice; 0 means unknown
    }
    dds_builtintopic_free_endpoint(endpoint);
    if (senders.size() > 4096) senders.clear();  // bounded: a peer that creates writers without end
    senders[writer] = id;
    return id;
  }

  // The writer of `evaluator`'s partition, made on first use.
  dds_entity_t addressed_writer(const std::string& evaluator) {
    auto& a = assignment_writers[evaluator];
    if (a.writer > 0) return a.writer;
    const Qos partition = partition_qos(assignment_partition(campaign, evaluator));
    a.publisher = check(dds_create_publisher(participant, partition.get(), nullptr), "create_publisher (assignments)");
    a.writer =
        check(dds_create_writer(a.publisher, assignment_topic, qos.work.get(), nullptr), "create_writer Assignment");
    return a.writer;
  }

  std::vector<Sender> matched_senders(dds_entity_t reader) {
    std::vector<Sender> out;
    if (reader <= 0) return out;
    dds_instance_handle_t writers[64];
    const dds_return_t n = dds_get_matched_publications(reader, writers, 64);
    for (dds_return_t i = 0; i < n && i < 64; ++i)
      if (const Sender s = sender_of(reader, writers[i]); s != 0) out.push_back(s);
    return out;
  }
};

Bus::Bus(int domain, const std::string& campaign, Role role, const std::string& evaluator)
    : e_(std::make_unique<Entities>()) {
  auto& e = *e_;
  e.campaign = campaign;
  std::random_device random;
  e.nonce = (static_cast<std::uint64_t>(random()) << 32) ^ random();
  e.coordinator_id = host_name() + ":" + std::to_string(getpid()) + ":" + std::to_string(e.nonce);
  // The domain made with the Security block, once per process and domain (with the identity of the
  // role of its first Bus); the later Buses of the domain join it.
  if (!security_dir().empty()) join_secured_domain(domain, role_name(role));
  e.participant =
      check(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr), "create_participant");
  const Qos partition = partition_qos(role == Role::monitor ? std::string("srlv/*") : "srlv/" + campaign);
  e.publisher = check(dds_create_publisher(e.participant, partition.get(), nullptr), "create_publisher");
  e.subscriber = check(dds_create_subscriber(e.participant, partition.get(), nullptr), "create_subscriber");
  e.qos = qos_profiles();
  e.make_topics(role);
  e.waitset = check(dds_create_waitset(e.participant), "create_waitset");
  e.guard = check(dds_create_guardcondition(e.participant), "create_guardcondition");
  dds_waitset_attach(e.waitset, e.guard, 0);
  switch (role) {
    case Role::monitor: e.make_monitor(); break;
    case Role::coordinator: e.make_coordinator(); break;
    case Role::evaluator: e.make_evaluator(evaluator); break;
  }
}

Bus::~Bus() = default;

std::uint64_t Bus::nonce() const { return e_->nonce; }
const std::string& Bus::coordinator_id() const { return e_->coordinator_id; }
std::uint64_t Bus::published_problem_hash() const { return e_->problem_hash; }

void Bus::publish(const ProblemMessage& m) {
  srlv_wire_Problem s = to_wire(m);
  if (m.coordinator.empty()) s.coordinator = const_cast<char*>(e_->coordinator_id.c_str());  // only read
  check(dds_write(e_->problem_writer, &s), "write Problem");
  e_->problem_hash = m.config_hash;
}

bool Bus::publish(const AssignmentMessage& m) {
  if (!addressable_evaluator_id(m.evaluator))
    throw std::invalid_argument("not an evaluator id of a partition: " + m.evaluator);
  WireAssignment s(m);
  s.sample.owner = e_->nonce;
  const dds_return_t rc = dds_write(e_->addressed_writer(m.evaluator), &s.sample);
  if (rc == DDS_RETCODE_TIMEOUT) return false;
  check(rc, "write Assignment");
  return true;
}

bool Bus::assignment_reader_matched(const std::string& evaluator) {
  dds_publication_matched_status_t status{};
  dds_get_publication_matched_status(e_->addressed_writer(evaluator), &status);
  return status.current_count > 0;
}

void Bus::forget_evaluator(const std::string& evaluator) {
  const auto it = e_->assignment_writers.find(evaluator);
  if (it == e_->assignment_writers.end()) return;
  dds_delete(it->second.publisher);  // and its writer
  e_->assignment_writers.erase(it);
}

void Bus::publish(const ResultMessage& m) {
  const WireResult s(m);
  check(dds_write(e_->result_writer, &s.sample), "write Result");
}

void Bus::publish(const StatusMessage& m) {
  const srlv_wire_EvaluatorStatus s = to_wire(m);
  check(dds_write(e_->status_writer, &s), "write EvaluatorStatus");
}

void Bus::publish(const ProgressMessage& m) {
  const srlv_wire_Progress s = to_wire(m);
  check(dds_write(e_->progress_writer, &s), "write Progress");
}

void Bus::take_progress(const std::function<void(ProgressMessage&&)>& on) {
  take_all<srlv_wire_Progress>(e_->progress_reader, [&](const auto& s, const dds_sample_info_t& info) {
    if (info.valid_data) on(from_wire(s));
  });
}

void Bus::take_results(const std::function<void(ResultMessage&&)>& on) {
  take_all<srlv_wire_Result>(e_->result_reader, [&](const auto& s, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    ResultMessage m = from_wire(s);
    m.sender = e_->sender_of(e_->result_reader, info.publication_handle);
    on(std::move(m));
  });
}

void Bus::take_statuses(const std::function<void(StatusMessage&&)>& on) {
  if (e_->status_reader <= 0) return;
  take_all<srlv_wire_EvaluatorStatus>(e_->status_reader, [&](const auto& s, const dds_sample_info_t& info) {
    StatusMessage m = from_wire(s);
    // An invalid sample carries only the key: the instance is gone (disposed or no writer alive).
    m.alive = info.valid_data && info.instance_state == DDS_IST_ALIVE;
    m.sender = e_->sender_of(e_->status_reader, info.publication_handle);
    on(std::move(m));
  });
}

void Bus::take_problems(const std::function<void(ProblemMessage&&)>& on) {
  take_all<srlv_wire_Problem>(e_->problem_reader, [&](const auto& s, const dds_sample_info_t& info) {
    ProblemMessage m = info.valid_data ? from_wire(s) : problem_key(s);
    m.alive = info.valid_data && info.instance_state == DDS_IST_ALIVE;
    m.sender = e_->sender_of(e_->problem_reader, info.publication_handle);
    on(std::move(m));
  });
}

std::vector<Sender> Bus::problem_senders() { return e_->matched_senders(e_->problem_reader); }
std::vector<Sender> Bus::assignment_senders() { return e_->matched_senders(e_->assignment_reader); }

void Bus::take_assignments(const std::function<void(AssignmentMessage&&)>& on) {
  take_all<srlv_wire_Assignment>(e_->assignment_reader, [&](const auto& s, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    AssignmentMessage m = from_wire(s);
    m.sender = e_->sender_of(e_->assignment_reader, info.publication_handle);
    on(std::move(m));
  });
}

void Bus::wait(std::chrono::nanoseconds timeout) {
  dds_attach_t triggered[8];
  dds_waitset_wait(e_->waitset, triggered, 8, timeout.count());  // dds_duration_t: nanoseconds
  dds_set_guardcondition(e_->guard, false);
}

void Bus::wake() { dds_set_guardcondition(e_->guard, true); }

}  // namespace srlv::wire
