#pragma once
// `srlv optimize`: the arguments of a campaign, and its run through the campaign library
// (services/coordinator/campaign.hpp), printing its progress and summary.

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace srlv::cli {

struct OptimizeOptions {
  std::string config_path;
  std::string out_dir;
  int evaluators = -1;  // processes; 0: threads in this process; -1: one process per core
  int domain = 0;
  unsigned threads = 0;  // threads of the in-process evaluator and of the return search (0: one per core)
  std::optional<std::uint64_t> seed;
  std::optional<int> generations;
  std::string resume_dir;    // continue the campaign whose checkpoint is there
  std::string security_dir;  // DDS Security material (deploy/security/make-security.sh); empty: none
  bool quiet = false;
};

// Runs the campaign; returns the exit status. Bad input throws ConfigError.
int run_optimize(const OptimizeOptions& options);

// The --threads option of a command that runs campaigns (srlv optimize, study, sweep --reoptimize):
// 0 (one per core) to coordinator::kMaxCampaignThreads, a value outside refused with exit 2.
CLI::Option* add_threads_option(CLI::App& command, unsigned& threads);

// Stops campaigns after their current generation on SIGINT and SIGTERM (Ctrl-C).
const std::atomic<bool>& interrupt_on_signals();

}  // namespace srlv::cli
