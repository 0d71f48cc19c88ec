// srlv optimize --config FILE --out DIR [--evaluators N] [--seed S] [--generations G] [--resume DIR]:
// a campaign (services/coordinator/campaign.hpp) with its evaluators started here: N evaluator
// processes on loopback DDS (default one per core; 0: a pool of threads in this process). This file
// parses the arguments and prints; the campaign library does the rest.
#include <fmt/format.h>

#include <csignal>
#include <iostream>

#include "bus.hpp"
#include "campaign.hpp"
#include "commands.hpp"
#include "optimize.hpp"
#include "service_arguments.hpp"
#include "srlv/core/error.hpp"

namespace srlv::cli {
namespace {

std::atomic<bool> interrupted{false};
void on_interrupt(int) { interrupted = true; }

}  // namespace

const std::atomic<bool>& interrupt_on_signals() {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  return interrupted;
}

int run_optimize(const OptimizeOptions& o) {
  const auto& stop = interrupt_on_signals();
  wire::use_security_on_domain(o.security_dir, o.domain);  // this process's Bus and its evaluator processes'
  coordinator::CampaignOptions c;
  c.config_path = o.config_path;
  c.out_dir = o.resume_dir.empty() ? o.out_dir : o.resume_dir;
  c.resume = !o.resume_dir.empty();
  c.source = o.evaluators == 0 ? coordinator::EvaluatorSource::threads : coordinator::EvaluatorSource::local_processes;
  c.processes = o.evaluators;
  c.domain = o.domain;
  c.threads = o.threads;
  c.seed = o.seed;
  c.generations = o.generations;
  coordinator::Campaign campaign(std::move(c));
  coordinator::TerminalProgress terminal(std::cerr);
  const auto result = campaign.run(
      [&](const coordinator::ProgressEvent& e) {
        if (!o.quiet || e.kind == coordinator::ProgressEvent::Kind::interrupted) terminal(e);
      },
      &stop);
  terminal.close();
  std::cout << result.summary;
  return kExitOk;
}

CLI::Option* add_threads_option(CLI::App& command, unsigned& threads) {
  return command
      .add_option(
          "--threads", threads,
          fmt::format(
              "Threads of each campaign's in-process evaluation and return search (default: one per core; at most {})",
              coordinator::kMaxCampaignThreads))
      ->check(CLI::Range(0u, coordinator::kMaxCampaignThreads));
}

void add_optimize_command(CLI::App& app) {
  auto o = std::make_shared<OptimizeOptions>();
  auto* cmd = app.add_subcommand(
      "optimize", "Optimise a design: island-model differential evolution, then the return by harmony search");
  cmd->add_option("--config", o->config_path, "Config file with free parameters (Protobuf text format)")->required();
  cmd->add_option("--out", o->out_dir, "Directory for the results");
  cmd->add_option("--resume", o->resume_dir, "Continue the campaign checkpointed in DIR (same config and seed)");
  cmd->add_option("--evaluators", o->evaluators,
                  "Evaluator processes on loopback DDS (default: one per core; 0: threads in this process)")
      ->check(CLI::Range(0, 256));
  wire::add_domain_option(*cmd, o->domain, "DDS domain id of the campaign");
  add_threads_option(*cmd, o->threads);
  cmd->add_option("--seed", o->seed, "Random seed (overrides optimizer.seed)")->check(wire::kWholeNumber);
  cmd->add_option("--generations", o->generations, "Generations (overrides optimizer.generations)")
      ->check(wire::kGenerations);
  cmd->add_flag("--quiet", o->quiet, "No progress line");
  wire::add_security_option(*cmd, o->security_dir);
  cmd->callback([o] {
    const int status = run_optimize(*o);
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
