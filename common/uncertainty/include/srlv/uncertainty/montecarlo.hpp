#pragma once
// The Monte Carlo of `srlv montecarlo` as a plan: its parameters and nominal design read
// once, then any sample drawn and evaluated on its own (thread-safe, const), and the results
// summarised. A sample is a vector: the parameters' values, then (with CER errors) one standard
// normal per CER of the table, so that whoever evaluates it gets the same outcome.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "srlv/problem/launcher_problem.hpp"
#include "srlv/uncertainty/design_uncertainty.hpp"

namespace srlv::uncertainty {

struct SampleOutcome {
  bool built = false;
  double price_per_flight = std::numeric_limits<double>::quiet_NaN();  // k of the config's currency
  double gtow_kg = std::numeric_limits<double>::quiet_NaN();
  bool orbit_reached = false;
  std::optional<bool> landed;  // reusable designs
};

struct MonteCarloReport {
  std::size_t samples = 0;
  std::vector<double> prices, gtows;  // of the samples built, in sample order
  Summary price, gtow;
  std::vector<double> running_price, running_gtow;
  Histogram price_histogram, gtow_histogram;
  SampleOutcome mean_parameters;  // the design at the mean of the sampled values (CERs at their estimate)
  double built_share = 0, orbit_share = 0;
  double landed_share = std::numeric_limits<double>::quiet_NaN();  // NaN (null) for an expendable design
};

// Over the evaluator pool (srlv-evaluator serves a problem whose `sensitivity { sample_vector: true }`
// with MonteCarloPlan::evaluate), a sample's outcome travels in the launcher result's fields: the
// case (1 not built, 3 built without the orbit, 4 the orbit reached), price and GTOW (0 when not
// built), and the landing in its own field (unset: expendable or not built).
problem::Evaluation to_evaluation(const SampleOutcome& outcome);
SampleOutcome from_evaluation(const problem::Evaluation& evaluation);
bool is_sample_problem(const config::Config& config);

class MonteCarloPlan {
 public:
  // Reads the parameters and evaluates the nominal design (ConfigError for bad input; InputError
  // when the nominal design cannot be built).
  explicit MonteCarloPlan(const config::Document& doc);

  std::vector<double> draw(std::uint64_t seed, std::uint64_t index) const;  // the sample's vector
  std::size_t vector_size() const;
  SampleOutcome evaluate(const std::vector<double>& sample) const;
  MonteCarloReport summarize(const std::vector<SampleOutcome>& results, std::uint64_t seed) const;

  const DesignOutcome& nominal() const { return nominal_; }
  bool cer_errors() const { return cer_errors_; }
  bool vehicle_sampled() const { return vehicle_sampled_; }
  const std::vector<UncertainParameter>& parameters() const { return plain_; }
  // samples.csv: every sample's drawn values and outcome, money in `money_label()` (e.g. kUSD2018).
  std::string samples_csv(const std::vector<SampleOutcome>& results, std::uint64_t seed) const;
  const std::string& money_label() const { return money_label_; }

 private:
  SampleOutcome evaluate_values(const std::vector<double>& values, const CerTable& cers) const;
  std::string file_, money_label_;  // money_label_: e.g. kUSD2018
  config::Config base_;
  std::vector<ParameterSource> parameters_;
  std::vector<UncertainParameter> plain_;
  bool cer_errors_ = false;
  bool vehicle_sampled_ = false;
  CerTable cers_;
  PropellantCatalog propellants_;
  DesignOutcome nominal_;
};

}  // namespace srlv::uncertainty
