#pragma once
// A campaign's results folder, written from the campaign's answer (a value): optimum.pbtxt (the
// optimum as a config of fixed values), its vehicle, cost and flight reports as the commands print
// them (vehicle.txt, cost.txt, cost.json, flight.txt, flight.json, flight/), optimum.json,
// reuse_front.csv and summary.txt. The first loop's files (generations.csv, the journal, the
// checkpoint, results.pb) are the run loop's.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "return_search.hpp"
#include "srlv/optimization/algorithm.hpp"
#include "srlv/problem/launcher_problem.hpp"

namespace srlv::coordinator {

struct CampaignAnswer {
  std::string command, config_path;  // named in optimum.pbtxt's header and the summary
  optim::Member best;                // the first loop's best member
  std::vector<std::string> names;    // of the first loop's design vector
  problem::Evaluation evaluation;    // the coordinator's own evaluation of `best`
  ReturnSearchResult search;         // the return, and the optimum with every parameter fixed
  long evaluations = 0, generations = 0;
  std::uint64_t seed = 0;
  unsigned threads = 0;
  int evaluator_processes = 0;
  long reassigned_candidates = 0, dropped_results = 0;
  double wall_time_s = 0;
};

struct WrittenResults {
  nlohmann::json optimum;  // optimum.json
  std::string summary;     // summary.txt
};

// Writes the files above into `out` (throws std::runtime_error when one cannot be written).
WrittenResults write_results_folder(const std::filesystem::path& out, const CampaignAnswer& answer);

// Writes `text` to `path` (throws std::runtime_error naming the path when it cannot).
void write_text(const std::filesystem::path& path, const std::string& text);

}  // namespace srlv::coordinator
