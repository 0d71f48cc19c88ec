// srlv-coordinator: the campaign owner for a cluster. It runs a campaign of the campaign library
// (checkpoints, results, --resume) but starts no evaluator: they are started by the cluster's
// scheduler (deploy/slurm) or a standing pool (deploy/systemd) with the same campaign and domain.
//   srlv-coordinator --config FILE --out DIR --campaign ID [--domain D] [--seed S] [--generations G] [--resume DIR]
#include <CLI/CLI.hpp>

#include <csignal>
#include <iostream>

#include "bus.hpp"
#include "campaign.hpp"
#include "exit_status.hpp"
#include "service_arguments.hpp"

namespace {

std::atomic<bool> interrupted{false};
void on_interrupt(int) { interrupted = true; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"srlv-coordinator: runs a campaign served by evaluators started elsewhere (Cyclone DDS)"};
  srlv::coordinator::CampaignOptions o;
  o.source = srlv::coordinator::EvaluatorSource::external;
  std::string resume_dir;
  bool quiet = false;
  app.add_option("--config", o.config_path, "Config file with free parameters")->required();
  app.add_option("--out", o.out_dir, "Directory for the results");
  app.add_option("--resume", resume_dir, "Continue the campaign checkpointed in DIR");
  app.add_option("--campaign", o.campaign, "Campaign id: the evaluators' --campaign")->required();
  srlv::wire::add_domain_option(app, o.domain);
  app.add_option("--seed", o.seed, "Random seed")->check(srlv::wire::kWholeNumber);
  app.add_option("--generations", o.generations, "Generations")->check(srlv::wire::kGenerations);
  app.add_flag("--quiet", quiet, "No progress line");
  std::string security;
  srlv::wire::add_security_option(app, security);
  if (const auto status = srlv::wire::parse_service_arguments(app, argc, argv, security, "error")) return *status;
  if (!resume_dir.empty()) {
    o.out_dir = resume_dir;
    o.resume = true;
  }
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  return srlv::wire::run_main(
      [&] {
        srlv::coordinator::Campaign campaign(std::move(o));
        srlv::coordinator::TerminalProgress terminal(std::cerr);
        const auto result = campaign.run(
            [&](const srlv::coordinator::ProgressEvent& e) {
              if (!quiet || e.kind == srlv::coordinator::ProgressEvent::Kind::interrupted) terminal(e);
            },
            &interrupted);
        terminal.close();
        std::cout << result.summary;
        return srlv::wire::kExitOk;
      },
      {.bad_input = "error", .internal = "srlv-coordinator"});  // bad input: a config line, or an option (--out a file)
}
