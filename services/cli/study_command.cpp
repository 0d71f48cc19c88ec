// srlv study --config STUDY --out DIR [--evaluators N] [--generations G] [--resume DIR] [--security DIR] [--json]: the
// campaigns of a study file (idl/srlv/study.proto, common/study/study.hpp), several at once over one
// pool of evaluator processes (each campaign in its own DDS partition) or over threads, each with
// its checkpoint, then the comparison tables: study.csv, study.json, study.md. DIR/variants/NAME
// holds every variant's problem and its full results folder, as `srlv optimize` writes it; DIR's
// version.txt names the build. --security: every Bus of the study and its evaluator processes use
// DDS Security.
#include "commands.hpp"
#include "optimize.hpp"
#include "service_arguments.hpp"
#include "srlv/core/error.hpp"
#include "study_runner.hpp"

namespace srlv::cli {

void add_study_command(CLI::App& app) {
  auto o = std::make_shared<coordinator::StudyOptions>();
  auto config_path = std::make_shared<std::string>();
  auto security_dir = std::make_shared<std::string>();
  auto* cmd = app.add_subcommand(
      "study", "Run a study's campaigns (a base problem and its variants) over one evaluator pool, and compare them");
  cmd->add_option("--config", *config_path, "Study file (Protobuf text format, idl/srlv/study.proto)")->required();
  cmd->add_option("--out", o->out_dir, "Directory for study.csv, study.json, study.md and every variant's results");
  cmd->add_option("--resume", o->resume_dir, "Continue the study in DIR after an interruption (same study file)");
  cmd->add_option("--evaluators", o->evaluators,
                  "Evaluator processes on loopback DDS shared by the campaigns (default: one per core; 0: threads)")
      ->check(CLI::Range(0, 256));
  wire::add_domain_option(*cmd, o->domain);
  wire::add_security_option(*cmd, *security_dir);
  add_threads_option(*cmd, o->threads);
  cmd->add_option("--generations", o->generations,
                  "Generations of every campaign (overrides the study's and the configs')")
      ->check(wire::kGenerations);
  cmd->add_flag("--json", o->json_output, "Print study.json on stdout");
  cmd->add_flag("--quiet", o->quiet, "No progress view");
  cmd->add_flag("--dry-run", o->dry_run,
                "Check the study and every variant's problem, write them, list the variants; run nothing");
  cmd->callback([o, config_path, security_dir] {
    wire::use_security_on_domain(*security_dir, o->domain);  // every Bus of the study and its evaluator processes
    const int status = coordinator::run_study(*o, coordinator::read_study_file(*config_path), interrupt_on_signals());
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
