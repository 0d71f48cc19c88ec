#include "bus.hpp"

#include <dds/dds.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <unistd.h>

#include "evaluation.h"
#include "srlv/core/error.hpp"

namespace srlv::wire {
namespace {

constexpr int kMaxTake = 256;

dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("DDS: ") + what + " failed: " + dds_strretcode(e));
  return e;
}

char* c_str(const std::string& s) { return const_cast<char*>(s.c_str()); }  // idlc types hold char*; dds_write copies

std::string str(const char* s) { return s ? std::string(s) : std::string(); }

dds_sequence_double sequence_of(const std::vector<double>& v) {
  dds_sequence_double s{};
  s._length = s._maximum = static_cast<uint32_t>(v.size());
  s._buffer = const_cast<double*>(v.data());
  s._release = false;
  return s;
}

std::vector<double> vector_of(const dds_sequence_double& s) { return std::vector<double>(s._buffer, s._buffer + s._length); }

// A sequence of idlc structs over `items`, which must outlive it (dds_write copies).
template <class Sequence, class Item>
Sequence sequence_over(std::vector<Item>& items) {
  Sequence s{};
  s._length = s._maximum = static_cast<uint32_t>(items.size());
  s._buffer = items.data();
  s._release = false;
  return s;
}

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

}  // namespace

std::string model_version() { return "srlv-model-1"; }

std::string assignment_partition(const std::string& campaign, const std::string& evaluator) { return "srlv/" + campaign + "/" + evaluator; }

bool addressable_evaluator_id(const std::string& evaluator) {
  return !evaluator.empty() && evaluator.find_first_of("*?[]\\") == std::string::npos;
}

std::string host_name() {
  char name[256] = {};
  gethostname(name, sizeof name - 1);
  return name;
}

namespace {

std::string& security_directory() {
  static std::string dir;
  return dir;
}

const char* role_name(Role role) { return role == Role::coordinator ? "coordinator" : role == Role::evaluator ? "evaluator" : "monitor"; }

// "file:/absolute/path" of a file of the security folder, which must exist.
std::string security_file(const std::string& dir, const std::string& leaf) {
  std::error_code error;
  const auto path = std::filesystem::absolute(std::filesystem::path(dir) / leaf, error);
  if (error || !std::filesystem::is_regular_file(path))
    throw InputError("--security " + dir + ": no " + leaf + " (deploy/security/make-security.sh makes it)");
  return "file:" + path.string();
}

// The Cyclone DDS configuration of a secured participant of `role`: CYCLONEDDS_URI (a
// comma-separated list of files and XML fragments, merged in order) and the Security block.
std::string secure_config(Role role) {
  const std::string& dir = security_directory();
  const std::string name = role_name(role);
  const std::string ca = security_file(dir, "ca.pem");
  const std::string block = "<CycloneDDS><Domain id=\"any\"><Security><Authentication><IdentityCA>" + ca +
                            "</IdentityCA><IdentityCertificate>" + security_file(dir, name + ".pem") + "</IdentityCertificate><PrivateKey>" +
                            security_file(dir, name + "_key.pem") + "</PrivateKey></Authentication><AccessControl><PermissionsCA>" + ca +
                            "</PermissionsCA><Governance>" + security_file(dir, "governance.p7s") + "</Governance><Permissions>" +
                            security_file(dir, "permissions.p7s") + "</Permissions></AccessControl><Cryptographic/></Security></Domain></CycloneDDS>";
  const char* uri = std::getenv("CYCLONEDDS_URI");
  return uri && *uri ? std::string(uri) + "," + block : block;
}

}  // namespace

namespace {

// The secured domains of this process, made once, each with a participant of its own that keeps it
// to the process's exit (then deleted, before the library's own teardown). Cyclone 0.10.2 needs both:
// a domain deleted with a Bus takes the other Buses' participants along (a study's first campaign to
// end cut the others off), and once the last participant of a secured domain is gone, a new one
// fails in the security plugin ("get_identity_token: Invalid handle": a sweep's second campaign).
std::mutex secured_domains_mutex;
std::map<int, dds_entity_t>& secured_domains() {
  static std::map<int, dds_entity_t> domains;
  return domains;
}

void delete_secured_domains() {
  std::lock_guard lock(secured_domains_mutex);
  for (const auto& [id, domain] : secured_domains()) dds_delete(domain);
  secured_domains().clear();
}

void join_secured_domain(int domain, Role role) {
  std::lock_guard lock(secured_domains_mutex);
  auto& domains = secured_domains();
  if (domains.count(domain)) return;
  const dds_entity_t d = check(dds_create_domain(static_cast<dds_domainid_t>(domain), secure_config(role).c_str()), "create_domain (DDS Security)");
  if (const dds_entity_t keeper = dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr); keeper < 0) {
    dds_delete(d);
    check(keeper, "create_participant (DDS Security)");
  }
  if (domains.empty()) std::atexit(delete_secured_domains);
  domains[domain] = d;
}

}  // namespace

void use_security(const std::string& dir) {
  for (const char* leaf : {"ca.pem", "governance.p7s", "permissions.p7s"}) security_file(dir, leaf);
  security_directory() = dir;
}

const std::string& security_dir() { return security_directory(); }

struct Bus::Entities {
  dds_entity_t participant = 0, publisher = 0, subscriber = 0, waitset = 0, guard = 0;
  dds_entity_t problem_topic = 0, assignment_topic = 0, result_topic = 0, status_topic = 0, progress_topic = 0;
  dds_entity_t progress_writer = 0, progress_reader = 0;
  dds_entity_t problem_writer = 0, result_writer = 0, status_writer = 0;
  dds_entity_t problem_reader = 0, assignment_reader = 0, result_reader = 0, status_reader = 0;
  dds_qos_t* work_qos = nullptr;  // Assignment, Result: for the writers made per evaluator
  struct Addressed {
    dds_entity_t publisher = 0, writer = 0;
  };
  std::map<std::string, Addressed> assignment_writers;  // coordinator: one per evaluator, in its partition
  std::string campaign, coordinator_id;
  std::uint64_t nonce = 0, problem_hash = 0;
  std::map<dds_instance_handle_t, Sender> senders;  // writer -> its participant, while matched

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
    dds_qos_t* pq = dds_create_qos();
    dds_qset_partition1(pq, assignment_partition(campaign, evaluator).c_str());
    a.publisher = check(dds_create_publisher(participant, pq, nullptr), "create_publisher (assignments)");
    dds_delete_qos(pq);
    a.writer = check(dds_create_writer(a.publisher, assignment_topic, work_qos, nullptr), "create_writer Assignment");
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

Bus::Bus(int domain, const std::string& campaign, Role role, const std::string& evaluator) : e_(new Entities) {
  auto& e = *e_;
  e.campaign = campaign;
  std::random_device random;
  e.nonce = (static_cast<std::uint64_t>(random()) << 32) ^ random();
  e.coordinator_id = host_name() + ":" + std::to_string(getpid()) + ":" + std::to_string(e.nonce);
  try {
    if (!security_dir().empty()) {
      // The domain made with the Security block, once per process and domain (with the identity of
      // the role of its first Bus); the later Buses of the domain join it.
      join_secured_domain(domain, role);
    }
    e.participant = check(dds_create_participant(static_cast<dds_domainid_t>(domain), nullptr, nullptr), "create_participant");
    const std::string partition = role == Role::monitor ? std::string("srlv/*") : "srlv/" + campaign;
    dds_qos_t* pq = dds_create_qos();
    dds_qset_partition1(pq, partition.c_str());
    e.publisher = check(dds_create_publisher(e.participant, pq, nullptr), "create_publisher");
    e.subscriber = check(dds_create_subscriber(e.participant, pq, nullptr), "create_subscriber");
    dds_delete_qos(pq);

    dds_qos_t* durable = dds_create_qos();  // Problem, EvaluatorStatus
    dds_qset_reliability(durable, DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
    dds_qset_durability(durable, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(durable, DDS_HISTORY_KEEP_LAST, 1);
    dds_qos_t* status_qos = dds_create_qos();
    dds_copy_qos(status_qos, durable);
    dds_qset_liveliness(status_qos, DDS_LIVELINESS_AUTOMATIC, DDS_SECS(2));
    dds_qos_t* work = dds_create_qos();  // Assignment, Result
    dds_qset_reliability(work, DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
    dds_qset_history(work, DDS_HISTORY_KEEP_ALL, 0);
    e.work_qos = dds_create_qos();
    dds_copy_qos(e.work_qos, work);

    // Only the topics this role writes or reads: with DDS Security a participant may create a topic
    // only where its permissions grant it (make-security.sh grants each role its own topics).
    const bool monitor = role == Role::monitor;
    if (!monitor) {
      e.problem_topic = check(dds_create_topic(e.participant, &srlv_wire_Problem_desc, "srlv_Problem", durable, nullptr), "create_topic Problem");
      e.assignment_topic = check(dds_create_topic(e.participant, &srlv_wire_Assignment_desc, "srlv_Assignment", work, nullptr), "create_topic Assignment");
      e.result_topic = check(dds_create_topic(e.participant, &srlv_wire_Result_desc, "srlv_Result", work, nullptr), "create_topic Result");
    }
    if (role != Role::evaluator)
      e.progress_topic = check(dds_create_topic(e.participant, &srlv_wire_Progress_desc, "srlv_Progress", durable, nullptr), "create_topic Progress");
    e.status_topic = check(dds_create_topic(e.participant, &srlv_wire_EvaluatorStatus_desc, "srlv_EvaluatorStatus", status_qos, nullptr),
                           "create_topic EvaluatorStatus");

    e.waitset = check(dds_create_waitset(e.participant), "create_waitset");
    e.guard = check(dds_create_guardcondition(e.participant), "create_guardcondition");
    dds_waitset_attach(e.waitset, e.guard, 0);
    // Only readers that this role takes from are on the wait set: a reader whose data is never taken
    // keeps DATA_AVAILABLE set and the wait set would never sleep (an idle evaluator spun at 99 %).
    const auto reader = [&](dds_entity_t topic, dds_qos_t* qos, bool on_waitset = true) {
      const dds_entity_t r = check(dds_create_reader(e.subscriber, topic, qos, nullptr), "create_reader");
      if (on_waitset) {
        dds_set_status_mask(r, DDS_DATA_AVAILABLE_STATUS);
        dds_waitset_attach(e.waitset, r, r);
      }
      return r;
    };
    // Problems: several writers may share the campaign's instance (a foreign one among them): keep
    // a sample of each.
    dds_qos_t* problem_qos = dds_create_qos();
    dds_copy_qos(problem_qos, durable);
    dds_qset_history(problem_qos, DDS_HISTORY_KEEP_LAST, 8);
    if (role == Role::monitor) {
      e.status_reader = reader(e.status_topic, status_qos);
      e.progress_reader = reader(e.progress_topic, durable);
    } else if (role == Role::coordinator) {
      e.status_reader = reader(e.status_topic, status_qos);
      e.progress_writer = check(dds_create_writer(e.publisher, e.progress_topic, durable, nullptr), "create_writer Progress");
      e.problem_writer = check(dds_create_writer(e.publisher, e.problem_topic, durable, nullptr), "create_writer Problem");
      e.result_reader = reader(e.result_topic, work);
      e.problem_reader = reader(e.problem_topic, problem_qos, false);  // polled: another owner of the id
    } else {
      e.result_writer = check(dds_create_writer(e.publisher, e.result_topic, work, nullptr), "create_writer Result");
      e.status_writer = check(dds_create_writer(e.publisher, e.status_topic, status_qos, nullptr), "create_writer EvaluatorStatus");
      e.problem_reader = reader(e.problem_topic, problem_qos);
      // The assignments addressed to this evaluator: a subscriber of its own partition.
      if (evaluator.empty()) throw std::invalid_argument("an evaluator's bus needs the evaluator's id");
      dds_qos_t* aq = dds_create_qos();
      dds_qset_partition1(aq, assignment_partition(campaign, evaluator).c_str());
      const dds_entity_t addressed = check(dds_create_subscriber(e.participant, aq, nullptr), "create_subscriber (assignments)");
      dds_delete_qos(aq);
      e.assignment_reader = check(dds_create_reader(addressed, e.assignment_topic, work, nullptr), "create_reader Assignment");
      dds_set_status_mask(e.assignment_reader, DDS_DATA_AVAILABLE_STATUS);
      dds_waitset_attach(e.waitset, e.assignment_reader, e.assignment_reader);
    }
    dds_delete_qos(problem_qos);
    dds_delete_qos(durable);
    dds_delete_qos(status_qos);
    dds_delete_qos(work);
  } catch (...) {
    if (e.participant > 0) dds_delete(e.participant);
    if (e.work_qos) dds_delete_qos(e.work_qos);
    delete e_;
    throw;
  }
}

Bus::~Bus() {
  dds_delete(e_->participant);  // peers see our writers go at once (notes/dds.md section 4.4)
  dds_delete_qos(e_->work_qos);
  delete e_;
}

std::uint64_t Bus::nonce() const { return e_->nonce; }
const std::string& Bus::coordinator_id() const { return e_->coordinator_id; }
std::uint64_t Bus::published_problem_hash() const { return e_->problem_hash; }

void Bus::publish(const ProblemMessage& m) {
  const std::string& coordinator = m.coordinator.empty() ? e_->coordinator_id : m.coordinator;
  srlv_wire_Problem s{c_str(m.campaign), c_str(m.config_text), c_str(m.model_version), m.config_hash, c_str(coordinator)};
  check(dds_write(e_->problem_writer, &s), "write Problem");
  e_->problem_hash = m.config_hash;
}

bool Bus::publish(const AssignmentMessage& m) {
  if (!addressable_evaluator_id(m.evaluator)) throw std::invalid_argument("not an evaluator id of a partition: " + m.evaluator);
  std::vector<srlv_wire_Candidate> candidates;
  candidates.reserve(m.candidates.size());
  for (const auto& c : m.candidates) candidates.push_back({c.index, sequence_of(c.x)});
  srlv_wire_Assignment s{c_str(m.campaign), c_str(m.evaluator), m.batch, m.chunk, m.problem_hash, e_->nonce,
                         sequence_over<dds_sequence_srlv_wire_Candidate>(candidates)};
  const dds_return_t rc = dds_write(e_->addressed_writer(m.evaluator), &s);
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
  std::vector<srlv_wire_Outcome> outcomes;
  outcomes.reserve(m.outcomes.size());
  for (const auto& o : m.outcomes)
    outcomes.push_back({o.index, sequence_of(o.objectives), o.violation, o.fitness_case, o.price_per_flight, o.gtow_kg,
                        static_cast<uint8_t>(o.landing), o.seconds, c_str(o.error)});
  srlv_wire_Result s{c_str(m.campaign), c_str(m.evaluator), m.batch, m.chunk, m.problem_hash, m.owner,
                     sequence_over<dds_sequence_srlv_wire_Outcome>(outcomes)};
  check(dds_write(e_->result_writer, &s), "write Result");
}

void Bus::publish(const StatusMessage& m) {
  srlv_wire_EvaluatorStatus s{c_str(m.evaluator), c_str(m.host), m.pid, m.capacity, m.load, c_str(m.model_version), c_str(m.campaign)};
  check(dds_write(e_->status_writer, &s), "write EvaluatorStatus");
}

void Bus::publish(const ProgressMessage& m) {
  srlv_wire_Progress s{c_str(m.campaign),      c_str(m.state),     m.generation,         m.generations,
                       m.evaluations,          m.evaluations_per_s, m.best_fitness,      m.best_price_per_flight,
                       m.best_reaches_orbit,   m.feasible_fraction, m.live_evaluators,   sequence_of(m.best_design),
                       sequence_of(m.island_best_fitness)};
  check(dds_write(e_->progress_writer, &s), "write Progress");
}

void Bus::take_progress(const std::function<void(ProgressMessage&&)>& on) {
  take_all<srlv_wire_Progress>(e_->progress_reader, [&](const srlv_wire_Progress& s, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    on({str(s.campaign), str(s.state), s.generation, s.generations, s.evaluations, s.evaluations_per_s, s.best_fitness,
        s.best_price_per_flight, s.best_reaches_orbit, s.feasible_fraction, s.live_evaluators, vector_of(s.best_design),
        vector_of(s.island_best_fitness)});
  });
}

void Bus::take_results(const std::function<void(ResultMessage&&)>& on) {
  take_all<srlv_wire_Result>(e_->result_reader, [&](const srlv_wire_Result& s, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    ResultMessage m{str(s.campaign), str(s.evaluator), s.batch, s.chunk, {}, s.problem_hash, s.owner};
    m.outcomes.reserve(s.outcomes._length);
    for (uint32_t i = 0; i < s.outcomes._length; ++i) {
      const auto& o = s.outcomes._buffer[i];
      const auto landing = o.landing <= 2 ? static_cast<Landing>(o.landing) : Landing::not_flown;
      m.outcomes.push_back({o.index, vector_of(o.objectives), o.violation, o.fitness_case, o.price_per_flight, o.gtow_kg, landing, o.seconds,
                            str(o.error)});
    }
    m.sender = e_->sender_of(e_->result_reader, info.publication_handle);
    on(std::move(m));
  });
}

void Bus::take_statuses(const std::function<void(StatusMessage&&)>& on) {
  if (e_->status_reader <= 0) return;
  take_all<srlv_wire_EvaluatorStatus>(e_->status_reader, [&](const srlv_wire_EvaluatorStatus& s, const dds_sample_info_t& info) {
    StatusMessage m{str(s.evaluator), str(s.host), s.pid, s.capacity, s.load, str(s.model_version), str(s.campaign), true};
    // An invalid sample carries only the key: the instance is gone (disposed or no writer alive).
    m.alive = info.valid_data && info.instance_state == DDS_IST_ALIVE;
    m.sender = e_->sender_of(e_->status_reader, info.publication_handle);
    on(std::move(m));
  });
}

void Bus::take_problems(const std::function<void(ProblemMessage&&)>& on) {
  take_all<srlv_wire_Problem>(e_->problem_reader, [&](const srlv_wire_Problem& s, const dds_sample_info_t& info) {
    ProblemMessage m{str(s.campaign), {}, {}, 0, {}};  // an invalid sample carries only the key
    if (info.valid_data) {
      m.config_text = str(s.config_text);
      m.model_version = str(s.model_version);
      m.config_hash = s.config_hash;
      m.coordinator = str(s.coordinator);
    }
    m.alive = info.valid_data && info.instance_state == DDS_IST_ALIVE;
    m.sender = e_->sender_of(e_->problem_reader, info.publication_handle);
    on(std::move(m));
  });
}

std::vector<Sender> Bus::problem_senders() { return e_->matched_senders(e_->problem_reader); }
std::vector<Sender> Bus::assignment_senders() { return e_->matched_senders(e_->assignment_reader); }

void Bus::take_assignments(const std::function<void(AssignmentMessage&&)>& on) {
  take_all<srlv_wire_Assignment>(e_->assignment_reader, [&](const srlv_wire_Assignment& s, const dds_sample_info_t& info) {
    if (!info.valid_data) return;
    AssignmentMessage m{str(s.campaign), str(s.evaluator), s.batch, s.chunk, {}, s.problem_hash, s.owner};
    m.candidates.reserve(s.candidates._length);
    for (uint32_t i = 0; i < s.candidates._length; ++i) m.candidates.push_back({s.candidates._buffer[i].index, vector_of(s.candidates._buffer[i].x)});
    m.sender = e_->sender_of(e_->assignment_reader, info.publication_handle);
    on(std::move(m));
  });
}

void Bus::wait(int timeout_ms) {
  dds_attach_t triggered[8];
  dds_waitset_wait(e_->waitset, triggered, 8, DDS_MSECS(timeout_ms));
  dds_set_guardcondition(e_->guard, false);
}

void Bus::wake() { dds_set_guardcondition(e_->guard, true); }

}  // namespace srlv::wire
