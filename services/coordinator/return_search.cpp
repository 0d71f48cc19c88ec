#include "return_search.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "srlv/optimization/thread_evaluator.hpp"
#include "srlv/problem/reuse_problem.hpp"

namespace srlv::coordinator {

optim::IhsSettings harmony_settings(const config::Document& doc, std::uint64_t seed) {
  const auto& c = doc.config().reuse_optimizer();
  if (c.has_algorithm() && c.algorithm() != "IHS")
    doc.fail({{"reuse_optimizer"}, {"algorithm"}}, "only IHS (improved harmony search) drives the second loop");
  optim::IhsSettings s;
  if (c.has_memory_size()) s.memory_size = c.memory_size();
  s.improvisations = c.has_improvisations() ? c.improvisations() : 2000;
  if (c.has_batch()) s.batch = c.batch();
  if (c.has_hmcr()) s.hmcr = c.hmcr();
  if (c.has_par_min()) s.par_min = c.par_min();
  if (c.has_par_max()) s.par_max = c.par_max();
  if (c.has_bw_min()) s.bw_min = c.bw_min();
  if (c.has_bw_max()) s.bw_max = c.bw_max();
  s.seed = c.has_seed() ? c.seed() : seed;
  return s;
}

ReturnSearchResult search_return(config::Config optimum, const ReturnSearchInputs& in,
                                 const std::function<void(long)>& on_improvisations) {
  ReturnSearchResult r;
  const auto filled_doc = config::Document::from_config(optimum, in.problem->file_name());
  const problem::DesignSpace space(*filled_doc, problem::Scope::return_trajectory, {"landing_burn_start_altitude_m"});
  r.names = space.names();
  const bool reusable = optimum.has_reuse() && optimum.reuse().mode() != config::EXPENDABLE;
  if (!in.coupled && reusable && space.size() > 0 && in.vehicle_feasible) {
    const problem::ReuseProblem reuse(*filled_doc);
    if (reuse.ascent_flown()) {
      optim::HarmonySearch ihs(space.bounds(), harmony_settings(*in.problem, in.seed));
      optim::ThreadEvaluator evaluator([&](const optim::Vector& x) { return reuse.evaluate(x).fitness; }, in.threads);
      optim::run(ihs, evaluator, [&](const optim::Algorithm& a) { on_improvisations(a.evaluations()); });
      // From the front, the landing closest to the requirements: altitude (m) + speed (m/s) + distance (km).
      r.front = ihs.best();
      const auto score = [](const optim::Member& m) {
        return m.f.objectives[0] + m.f.objectives[1] + m.f.objectives[2] / 1000;
      };
      const auto chosen = *std::min_element(r.front.begin(), r.front.end(),
                                            [&](const auto& a, const auto& b) { return score(a) < score(b); });
      r.reuse_vector = chosen.x;
      r.values = chosen.x;
      r.optimum = reuse.filled(chosen.x);
      return r;
    }
    r.note = "the optimum's first stage did not separate: no return to optimise";
  }
  r.optimum = std::move(optimum);
  if (in.coupled || space.size() == 0) return r;  // nothing left free (the coupled vector held the return)
  // No second loop: the return's free parameters at the middle of their bounds, to fly the optimum.
  std::vector<double> middle;
  for (std::size_t i = 0; i < space.size(); ++i)
    middle.push_back((space.bounds().lower[i] + space.bounds().upper[i]) / 2);
  r.optimum = space.fill(r.optimum, middle);
  if (r.note.empty())
    r.note = "no return optimised (an expendable or infeasible optimum): its free parameters are at mid-range";
  return r;
}

std::string front_csv(const ReturnSearchResult& search) {
  std::string csv = "f1_altitude,f2_speed,f3_distance";
  for (const auto& n : search.names) csv += ',' + n;
  csv += '\n';
  for (const auto& m : search.front) {
    csv += fmt::format("{:.8g},{:.8g},{:.8g}", m.f.objectives[0], m.f.objectives[1], m.f.objectives[2]);
    for (double v : m.x) csv += fmt::format(",{:.10g}", v);
    csv += '\n';
  }
  return csv;
}

}  // namespace srlv::coordinator
