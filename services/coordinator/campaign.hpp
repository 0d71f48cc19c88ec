#pragma once
// A campaign as a value: the two optimisation loops of the thesis's section 6.2 over one problem
// (island-model differential evolution over the vehicle and its ascent, then the improved harmony
// search over the first stage's return), its evaluators, its checkpoint after every generation,
// progress events, and its results folder. `srlv optimize`, `srlv-coordinator` and `srlv study`
// run campaigns through this one type; they only parse arguments and print.
//
// The result depends on the config and the seed only: not on how many evaluators served the
// campaign, nor of which kind, nor on an interruption resumed from the checkpoint.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace srlv::coordinator {

// Who evaluates the candidates of the first loop.
enum class EvaluatorSource {
  threads,          // a pool of threads of this process
  local_processes,  // evaluator processes on loopback DDS, started and stopped with the campaign
  pool,             // evaluator processes already serving this campaign's id (a study's shared pool)
  external,         // evaluators started elsewhere (a cluster's scheduler): waits up to 10 min for them
};

// The most threads a campaign's in-process evaluation and return search take (CampaignOptions::threads):
// more is a typing error, refused by the commands (exit 2) before the threads are made.
inline constexpr unsigned kMaxCampaignThreads = 1024;

struct CampaignOptions {
  std::string config_path;  // the problem, Protobuf text format (a config with free parameters)
  std::string out_dir;      // the results folder
  bool resume = false;      // continue from out_dir/checkpoint.pb (same config and seed)
  EvaluatorSource source = EvaluatorSource::local_processes;
  int processes = -1;    // local_processes: how many (-1: one per core)
  int domain = 0;        // DDS domain id
  unsigned threads = 0;  // threads of the in-process evaluation and of the return search (0: one per core; at most
                         // kMaxCampaignThreads)
  std::string campaign;  // DDS campaign id (its partition); empty: host-pid-seed
  std::optional<std::uint64_t> seed;      // overrides optimizer.seed
  std::optional<int> generations;         // overrides optimizer.generations
  std::string command = "srlv optimize";  // named in optimum.pbtxt's header
};

// What a campaign reports while it runs.
struct ProgressEvent {
  enum class Kind {
    waiting_for_evaluators,  // external evaluators: the campaign id and domain to start them with
    resumed,                 // continuing at `generation`
    generation,              // a generation of the first loop is done (and checkpointed)
    return_search,           // the second loop: `evaluations` improvisations so far
    interrupted,             // stopped by the caller: the results are those of the last generation
    finished,                // the results folder is written
  };
  Kind kind = Kind::generation;
  std::string campaign;
  long generation = 0, generations = 0, evaluations = 0;
  double evaluations_per_s = 0, best_fitness = 0, best_price_per_flight = 0, feasible_fraction = 0, seconds_left = 0;
  bool best_reaches_orbit = false;
  int domain = 0;
};
using ProgressHandler = std::function<void(const ProgressEvent&)>;

// The one-line view of a campaign's progress (the terminal's progress line, without \r).
std::string progress_line(const ProgressEvent& e);

// Prints a campaign's events on a terminal: the generations and the return search each on one line
// rewritten in place (\r), the other events on lines of their own.
class TerminalProgress {
 public:
  // On a terminal the progress line is rewritten in place ('\r'); elsewhere (a log file, a pipe) a
  // full line is printed every `every` instead, so that a log never holds one line of megabytes.
  explicit TerminalProgress(std::ostream& out, std::chrono::seconds every = std::chrono::seconds(10));
  ~TerminalProgress() { close(); }
  void operator()(const ProgressEvent& e);
  void close();  // ends the line being rewritten

 private:
  std::ostream& out_;
  bool open_ = false;
  bool terminal_ = false;
  std::chrono::seconds every_;
  std::chrono::steady_clock::time_point last_line_{};
  ProgressEvent::Kind kind_ = ProgressEvent::Kind::generation;
};

struct CampaignResult {
  nlohmann::json optimum;  // optimum.json
  std::string summary;     // summary.txt
  bool interrupted = false;
};

// The loopback-only Cyclone DDS configuration of a local campaign (deploy/cyclonedds/loopback.xml),
// set as CYCLONEDDS_URI when that is unset (the evaluator processes inherit it).
void use_loopback_dds_unless_configured();

// The executable `name` installed beside this one (build/bin).
std::string sibling_executable(const std::string& name);

class Campaign {
 public:
  // Reads and checks the problem to its end (bad input throws InputError; config::ConfigError for the
  // config): nothing runs yet.
  explicit Campaign(CampaignOptions options);
  ~Campaign();
  Campaign(const Campaign&) = delete;
  Campaign& operator=(const Campaign&) = delete;

  const CampaignOptions& options() const;
  std::uint64_t seed() const;
  long generations() const;
  const std::string& campaign_id() const;  // the DDS partition's campaign id

  // Runs both loops (from the checkpoint when resuming) and writes the results folder. `stop`, when
  // set, ends the first loop after the current generation with the results so far.
  CampaignResult run(const ProgressHandler& on_progress = {}, const std::atomic<bool>* stop = nullptr);

 private:
  struct State;
  struct Run;
  std::unique_ptr<State> s_;
};

}  // namespace srlv::coordinator
