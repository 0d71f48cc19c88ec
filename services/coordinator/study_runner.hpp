#pragma once
// `srlv study` as a function: a study's campaigns over one evaluator pool (or threads), each with
// its checkpoint, then its tables (study.csv, study.json, study.md). `srlv study` runs a study file
// through it; `srlv sweep --reoptimize` runs the study it generates from its points.

#include <atomic>
#include <filesystem>
#include <optional>
#include <string>

namespace srlv::coordinator {

struct StudyOptions {
  std::string out_dir, resume_dir;  // one of them: a new study's folder, or the one to continue
  int evaluators = -1;              // processes shared by the campaigns; 0: threads; -1: one per core
  int domain = 0;
  unsigned threads = 0;            // threads of each campaign's in-process work (0: one per core)
  std::optional<int> generations;  // every campaign's budget (over the study's and the configs')
  bool json_output = false;        // print study.json on stdout (else study.md)
  bool print_tables = true;        // print either at all
  bool quiet = false;              // no progress view
  bool dry_run = false;            // check and list the variants, run nothing
};

// A study's text and where it comes from.
struct StudySource {
  std::string text;                // Protobuf text format, idl/srlv/study.proto
  std::string file;                // named in errors (FILE:LINE: PATH: why) and in study.md
  std::filesystem::path base_dir;  // `base: "FILE"` is relative to it
  std::string resume_command;      // how to continue after an interruption (printed), without --resume DIR
};

// The study file at `path` (its base relative to its folder).
StudySource read_study_file(const std::string& path);

// Runs the study until it ends or `stop` is set (the campaigns then checkpoint and stop); returns
// wire::kExitOk, or wire::kExitFailure when a variant failed. Bad input throws ConfigError.
int run_study(const StudyOptions& options, const StudySource& study, const std::atomic<bool>& stop);

}  // namespace srlv::coordinator
