#pragma once
// The campaign's second loop (thesis section 6.2.2): for the first loop's optimum, the improved
// harmony search over the first stage's return parameters that the config leaves free, and the
// landing chosen from its Pareto front. An optimum without a return to optimise flies with those
// parameters at the middle of their ranges.

#include <functional>
#include <string>
#include <vector>

#include "srlv/config/document.hpp"
#include "srlv/optimization/harmony_search.hpp"
#include "srlv/problem/launcher_problem.hpp"

namespace srlv::coordinator {

struct ReturnSearchInputs {
  const config::Document* problem = nullptr;  // the campaign's config (the reuse_optimizer block, file name)
  bool coupled = false;                       // the first loop's vector held the return already
  bool vehicle_feasible = false;              // the optimum's vehicle could be built
  std::uint64_t seed = 1;                     // reuse_optimizer.seed, when unset
  unsigned threads = 1;
};

struct ReturnSearchResult {
  config::Config optimum;            // the first loop's optimum with the return's parameters fixed
  std::vector<double> reuse_vector;  // the landing chosen (empty: no search ran)
  std::vector<std::string> names;    // of the return's free parameters
  std::vector<double> values;        // the values chosen (empty: no search ran; they are then at mid-range)
  std::vector<optim::Member> front;  // the search's Pareto front (empty: no search ran)
  std::string note;                  // why no search ran, when it did not
};

// IHS settings of the config's reuse_optimizer block (bad input throws config::ConfigError).
optim::IhsSettings harmony_settings(const config::Document& doc, std::uint64_t seed);

// `on_improvisations` is told the search's evaluations so far.
ReturnSearchResult search_return(config::Config optimum, const ReturnSearchInputs& inputs,
                                 const std::function<void(long)>& on_improvisations);

// reuse_front.csv: the front's three objectives and parameters.
std::string front_csv(const ReturnSearchResult& search);

}  // namespace srlv::coordinator
