#include "srlv/uncertainty/montecarlo.hpp"

#include <fmt/format.h>

#include "srlv/config/read_cost.hpp"
#include "srlv/core/error.hpp"
#include "srlv/cost/money.hpp"

namespace srlv::uncertainty {

problem::Evaluation to_evaluation(const SampleOutcome& o) {
  problem::Evaluation e;
  e.fitness_case = !o.built          ? problem::FitnessCase::infeasible_vehicle
                   : o.orbit_reached ? problem::FitnessCase::orbit_reached
                                     : problem::FitnessCase::orbit_not_reached;
  e.price_per_flight = o.built ? o.price_per_flight : 0.0;
  e.gtow_kg = o.built ? o.gtow_kg : 0.0;
  e.fitness = {{e.price_per_flight}, 0.0};
  e.landed = o.landed;
  return e;
}

SampleOutcome from_evaluation(const problem::Evaluation& e) {
  SampleOutcome o;
  if (e.fitness_case == problem::FitnessCase::infeasible_vehicle) return o;
  o.built = true;
  o.price_per_flight = e.price_per_flight;
  o.gtow_kg = e.gtow_kg;
  o.orbit_reached = e.fitness_case == problem::FitnessCase::orbit_reached;
  o.landed = e.landed;
  return o;
}

bool is_sample_problem(const config::Config& config) { return config.sensitivity().sample_vector(); }

MonteCarloPlan::MonteCarloPlan(const config::Document& doc)
    : file_(doc.file_name()),
      base_(doc.config()),
      parameters_(uncertain_parameters(doc)),
      cer_errors_(doc.config().sensitivity().cer_errors()),
      vehicle_sampled_(vehicle_depends_on(parameters_)),
      cers_(CerTable::builtin()),
      propellants_(config::with_config_prices(doc, PropellantCatalog::builtin())) {
  for (const auto& p : parameters_) plain_.push_back(p.parameter);
  const auto cost = config::read_cost_parameters(doc);
  money_label_ = fmt::format("k{}{}", cost.currency, cost.year);
  nominal_ = evaluate_design(doc, cers_, true);
  if (!nominal_.built) throw InputError("the nominal design cannot be built: " + nominal_.reason);
}

std::size_t MonteCarloPlan::vector_size() const { return plain_.size() + (cer_errors_ ? cers_.all().size() : 0); }

std::vector<double> MonteCarloPlan::draw(std::uint64_t seed, std::uint64_t index) const {
  auto d = draw_sample(plain_, cer_errors_ ? cers_.all().size() : 0, seed, index);
  d.values.insert(d.values.end(), d.normals.begin(), d.normals.end());
  return d.values;
}

SampleOutcome MonteCarloPlan::evaluate_values(const std::vector<double>& values, const CerTable& cers) const {
  SampleOutcome out;
  try {
    const auto doc = config::Document::from_config(with_values(base_, parameters_, values, file_), file_);
    if (!vehicle_sampled_) {
      // The vehicle and its flight are the nominal's: only the price changes.
      const auto p = config::read_cost_parameters(*doc);
      const auto cost = price_vehicle(*nominal_.vehicle, p, cers, propellants_);
      out = {true, MoneyConverter(p.currency, p.year).from_keur2015(cost.price_per_flight), nominal_.gtow_kg,
             nominal_.orbit_reached, nominal_.landed};
      return out;
    }
    const auto e = evaluate_design(*doc, cers, true);
    out = {e.built, e.price_per_flight, e.gtow_kg, e.orbit_reached, e.landed};
  } catch (const InputError&) {
    // A drawn value the model refuses (a normal draw beyond a fraction's range, a ConfigError): not built.
  }
  return out;
}

SampleOutcome MonteCarloPlan::evaluate(const std::vector<double>& sample) const {
  if (sample.size() != vector_size())
    throw InputError(fmt::format("a Monte Carlo sample of {} values, not {}", sample.size(), vector_size()));
  const std::vector<double> values(sample.begin(), sample.begin() + static_cast<std::ptrdiff_t>(plain_.size()));
  if (!cer_errors_) return evaluate_values(values, cers_);
  const auto& all = cers_.all();
  const auto sampled = cers_.with_errors([&](const Cer& c) {
    for (std::size_t k = 0; k < all.size(); ++k)
      if (all[k].name == c.name) return sample[plain_.size() + k];
    return 0.0;
  });
  return evaluate_values(values, sampled);
}

MonteCarloReport MonteCarloPlan::summarize(const std::vector<SampleOutcome>& results, std::uint64_t seed) const {
  MonteCarloReport r;
  r.samples = results.size();
  std::size_t built = 0, orbit = 0, landed = 0;
  for (const auto& s : results) {
    if (!s.built) continue;
    ++built;
    r.prices.push_back(s.price_per_flight);
    r.gtows.push_back(s.gtow_kg);
    orbit += s.orbit_reached;
    landed += s.landed.value_or(false);
  }
  const double n = static_cast<double>(results.size());
  r.built_share = static_cast<double>(built) / n;
  r.orbit_share = static_cast<double>(orbit) / n;
  if (nominal_.landed) r.landed_share = static_cast<double>(landed) / n;
  r.price = uncertainty::summarize(r.prices);
  r.gtow = uncertainty::summarize(r.gtows);
  r.running_price = running_mean(r.prices);
  r.running_gtow = running_mean(r.gtows);
  r.price_histogram = histogram(r.prices, 40);
  r.gtow_histogram = histogram(r.gtows, 40);
  // The mean of every sampled value (drawn again: the draws are a function of seed and index).
  std::vector<double> mean(plain_.size(), 0.0);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto d = draw_sample(plain_, 0, seed, i);
    for (std::size_t k = 0; k < mean.size(); ++k) mean[k] += d.values[k] / n;
  }
  r.mean_parameters = evaluate_values(mean, cers_);
  return r;
}

std::string MonteCarloPlan::samples_csv(const std::vector<SampleOutcome>& results, std::uint64_t seed) const {
  std::string f = "sample";
  for (const auto& p : plain_) f += ',' + p.path;
  f += fmt::format(",built,gtow_kg,price_per_flight_{},orbit_reached,landed\n", money_label_);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const auto d = draw_sample(plain_, 0, seed, i);
    f += std::to_string(i);
    for (double v : d.values) f += fmt::format(",{:.9g}", v);
    const auto& s = results[i];
    f += fmt::format(",{},{:.3f},{:.4f},{},{}\n", s.built, s.gtow_kg, s.price_per_flight, s.orbit_reached,
                     s.landed ? (*s.landed ? "true" : "false") : "");
  }
  return f;
}

}  // namespace srlv::uncertainty
