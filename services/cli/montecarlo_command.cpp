// srlv montecarlo --config DESIGN --samples N --seed S --out DIR [--json] [--threads T]
// [--evaluators N --domain D --security DIR]: Monte Carlo
// of a fixed design's price per flight and GTOW over the parameters of its `sensitivity` block (or
// the default set), each drawn from its range (uniform unless the block says normal or triangular)
// and, with `sensitivity { cer_errors: true }`, every CER's estimate times exp(SE z), z standard
// normal (log-normal errors, each CER on its own). Sample i's draws depend only on the seed and i,
// so the statistics are the same whatever the number of threads or evaluator processes: with
// --evaluators N the samples go in batches to N srlv-evaluator processes over loopback DDS (the
// campaign machinery: the problem is the design with `sensitivity { sample_vector: true }`, each
// candidate vector a sample, each result its case, price, GTOW and landing). When only cost parameters (and
// CERs) are sampled the vehicle is built and flown once and each sample is re-priced; otherwise each
// sample's vehicle is built and flown. DIR receives montecarlo.json (which --json prints),
// samples.csv, the histograms with their fitted normal and the running means (gnuplot, PNG and SVG)
// and version.txt.
#include <fmt/format.h>

#include <google/protobuf/text_format.h>
#include <unistd.h>

#include <cmath>
#include <random>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "load.hpp"
#include "srlv/uncertainty/montecarlo.hpp"
#include "srlv/config/read_cost.hpp"
#include "campaign.hpp"
#include "campaign_evaluators.hpp"
#include "config_identity.hpp"
#include "service_arguments.hpp"
#include "srlv/core/error.hpp"
#include "version.hpp"
#include "srlv/optimization/thread_evaluator.hpp"
#include "plot.hpp"

namespace srlv::cli {
namespace {

// The sampled parameters as montecarlo.json lists them.
nlohmann::json parameters_json(const uncertainty::MonteCarloPlan& plan) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : plan.parameters()) {
    const char* distribution = p.distribution == uncertainty::Distribution::normal       ? "NORMAL"
                               : p.distribution == uncertainty::Distribution::triangular ? "TRIANGULAR"
                                                                                         : "UNIFORM";
    out.push_back({{"path", p.path},
                   {"nominal", p.nominal},
                   {"low", p.low()},
                   {"high", p.high()},
                   {"distribution", distribution}});
  }
  return out;
}

namespace fs = std::filesystem;

struct MonteCarloOptions {
  std::string config_path, out_dir;
  long samples = 1000;
  std::uint64_t seed = 1;
  unsigned threads = 0;  // 0: one per core
  int evaluators = 0;    // evaluator processes over DDS; 0: threads in this process
  int domain = 0;
  std::string security_dir;  // DDS Security of the pool's Bus and evaluator processes (empty: none)
  bool json = false;
};

nlohmann::json summary_json(const uncertainty::Summary& s, double nominal) {
  return {{"nominal", nominal}, {"mean", s.mean}, {"sd", s.sd}, {"p5", s.p5}, {"p50", s.p50}, {"p95", s.p95}};
}

// The histogram of one result with the normal of the same mean and sd scaled to the counts.
std::string histogram_script(const std::string& name, const std::string& label, const uncertainty::Summary& s,
                             const uncertainty::Histogram& h, std::size_t samples) {
  std::string gp = "set datafile separator ','\nset grid\nset style fill solid 0.5 border -1\n";
  for (const std::string ext : {"png", "svg"}) {
    gp += fmt::format(
        "set terminal {} size 900,600 font ',10'\nset termoption noenhanced\nset output '{}_histogram.{}'\n",
        ext == "png" ? "pngcairo" : "svg", name, ext);
    gp += fmt::format("set title '{}: {} samples, mean {:.6g}, sd {:.4g}'\nset xlabel '{}'\nset ylabel 'samples'\n",
                      label, samples, s.mean, s.sd, label);
    gp += fmt::format("mu = {:.17g}\nsigma = {:.17g}\nscale = {:.17g}\n", s.mean, s.sd > 0 ? s.sd : 1.0,
                      static_cast<double>(samples) * h.width);
    gp += fmt::format(
        "plot '{0}_histogram.csv' skip 1 using 1:2:({1:.17g}) with boxes lc rgb '#4477aa' title 'samples', "
        "scale / (sigma * sqrt(2 * pi)) * exp(-0.5 * ((x - mu) / sigma)**2) with lines lw 2 lc rgb '#cc6677' title "
        "'fitted normal'\n",
        name, h.width);
  }
  return gp;
}

std::string convergence_script(const std::string& unit) {
  std::string gp = "set datafile separator ','\nset grid\nset termoption noenhanced\nset xlabel 'samples'\n";
  for (const std::string ext : {"png", "svg"}) {
    gp += fmt::format(
        "set terminal {} size 900,700 font ',10'\nset termoption noenhanced\nset output 'convergence.{}'\nset "
        "multiplot layout 2,1\n",
        ext == "png" ? "pngcairo" : "svg", ext);
    gp += fmt::format("set title 'Running mean of the price per flight'\nset ylabel 'price per flight [{}]'\n", unit);
    gp += "plot 'convergence.csv' skip 1 using 1:2 with lines lw 2 notitle\n";
    gp +=
        "set title 'Running mean of the GTOW'\nset ylabel 'GTOW [kg]'\nplot 'convergence.csv' skip 1 using 1:3 with "
        "lines lw 2 notitle\nunset multiplot\n";
  }
  return gp;
}

void write_histogram(const fs::path& dir, const std::string& name, const uncertainty::Histogram& h) {
  std::ofstream f(dir / (name + "_histogram.csv"));
  f << "bin_centre,samples\n";
  for (std::size_t k = 0; k < h.counts.size(); ++k)
    f << fmt::format("{:.9g},{}\n", h.min + (static_cast<double>(k) + 0.5) * h.width, h.counts[k]);
}

// The samples over `o.evaluators` srlv-evaluator processes (DDS, loopback unless configured), in
// batches, each result put in its sample's place.
void evaluate_on_pool(const uncertainty::MonteCarloPlan& plan, const config::Document& doc, const MonteCarloOptions& o,
                      std::vector<uncertainty::SampleOutcome>& results) {
  config::Config published = doc.config();
  published.mutable_sensitivity()->set_sample_vector(true);
  std::string text;
  google::protobuf::TextFormat::PrintToString(published, &text);
  const std::uint64_t hash = wire::config_identity(text);
  std::random_device entropy;
  const std::string campaign = fmt::format("montecarlo-{}-{:08x}", getpid(), entropy());
  coordinator::use_loopback_dds_unless_configured();
  wire::Bus bus(o.domain, campaign, wire::Role::coordinator);
  bus.publish(wire::ProblemMessage{campaign, text, wire::model_version(), hash});
  coordinator::EvaluatorProcesses workers(coordinator::sibling_executable("srlv-evaluator"), o.evaluators, o.domain,
                                          campaign);
  coordinator::DdsCampaignEvaluator pool(bus, campaign, {.problem_hash = hash});
  constexpr std::size_t kBatch = 1000;
  for (std::size_t first = 0; first < results.size(); first += kBatch) {
    const std::size_t count = std::min(kBatch, results.size() - first);
    std::vector<optim::Vector> batch;
    for (std::size_t i = first; i < first + count; ++i) batch.push_back(plan.draw(o.seed, i));
    pool.evaluate(batch);
    for (std::size_t k = 0; k < count; ++k) results[first + k] = uncertainty::from_evaluation(pool.last()[k]);
  }
  workers.stop();
}

int run_montecarlo(const MonteCarloOptions& o) {
  const auto doc = report::load_config(o.config_path);
  if (o.samples < 1) throw CLI::ValidationError("--samples", "must be at least 1");
  const uncertainty::MonteCarloPlan plan(*doc);
  const auto cost_parameters = config::read_cost_parameters(*doc);
  const std::string unit = fmt::format("k {} (FY{})", cost_parameters.currency, cost_parameters.year);

  const auto n = static_cast<std::size_t>(o.samples);
  std::vector<uncertainty::SampleOutcome> results(n);
  if (o.evaluators == 0) {
    optim::ThreadPool pool(o.threads ? o.threads : std::max(1u, std::thread::hardware_concurrency()));
    pool.parallel_for(n, [&](std::size_t i) { results[i] = plan.evaluate(plan.draw(o.seed, i)); });
  } else {
    evaluate_on_pool(plan, *doc, o, results);
  }
  const auto report = plan.summarize(results, o.seed);

  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  report::write_version_file(dir);
  const nlohmann::json json = {
      {"config", o.config_path},
      {"samples", report.samples},
      {"seed", o.seed},
      {"currency", cost_parameters.currency},
      {"year", cost_parameters.year},
      {"unit", unit},
      {"cer_errors", plan.cer_errors()},
      {"cost_only", !plan.vehicle_sampled()},
      {"parameters", parameters_json(plan)},
      {"price_per_flight", summary_json(report.price, plan.nominal().price_per_flight)},
      {"gtow_kg", summary_json(report.gtow, plan.nominal().gtow_kg)},
      {"mean_parameter_values",
       {{"price_per_flight", report.mean_parameters.price_per_flight}, {"gtow_kg", report.mean_parameters.gtow_kg}}},
      {"built_share", report.built_share},
      {"orbit_share", report.orbit_share},
      {"landed_share", report.landed_share}};
  std::ofstream(dir / "montecarlo.json") << json.dump(2) << '\n';
  std::ofstream(dir / "samples.csv") << plan.samples_csv(results, o.seed);
  {
    std::ofstream c(dir / "convergence.csv");
    c << fmt::format("samples,running_mean_price_per_flight_k{}{},running_mean_gtow_kg\n", cost_parameters.currency,
                     cost_parameters.year);
    for (std::size_t k = 0; k < report.running_price.size(); ++k)
      c << fmt::format("{},{:.6f},{:.3f}\n", k + 1, report.running_price[k], report.running_gtow[k]);
  }
  write_histogram(dir, "price_per_flight", report.price_histogram);
  write_histogram(dir, "gtow", report.gtow_histogram);
  report::run_gnuplot(dir.string(), "price_per_flight_histogram",
                      histogram_script("price_per_flight", "price per flight [" + unit + "]", report.price,
                                       report.price_histogram, report.prices.size()));
  report::run_gnuplot(dir.string(), "gtow_histogram",
                      histogram_script("gtow", "GTOW [kg]", report.gtow, report.gtow_histogram, report.gtows.size()));
  report::run_gnuplot(dir.string(), "convergence", convergence_script(unit));

  if (o.json) {
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << fmt::format("srlv montecarlo of {}: {} samples, seed {}{}\n", o.config_path, report.samples, o.seed,
                             plan.cer_errors() ? ", CER errors" : "");
    std::cout << fmt::format(
        "  price per flight [{}]: nominal {:.1f}, mean {:.1f}, sd {:.1f}, p5 {:.1f}, p50 {:.1f}, p95 {:.1f}\n", unit,
        plan.nominal().price_per_flight, report.price.mean, report.price.sd, report.price.p5, report.price.p50,
        report.price.p95);
    std::cout << fmt::format("  GTOW [kg]: nominal {:.0f}, mean {:.0f}, sd {:.0f}, p5 {:.0f}, p50 {:.0f}, p95 {:.0f}\n",
                             plan.nominal().gtow_kg, report.gtow.mean, report.gtow.sd, report.gtow.p5, report.gtow.p50,
                             report.gtow.p95);
    std::cout << fmt::format("  reach orbit {:.1f} %, land {:.1f} % of the samples\nresults in {}\n",
                             100 * report.orbit_share, 100 * report.landed_share, dir.string());
  }
  return kExitOk;
}

}  // namespace

void add_montecarlo_command(CLI::App& app) {
  auto o = std::make_shared<MonteCarloOptions>();
  auto* cmd = app.add_subcommand(
      "montecarlo", "Monte Carlo of a fixed design's price per flight and GTOW over its uncertain parameters");
  cmd->add_option("--config", o->config_path,
                  "Config file of a fixed design (its `sensitivity` block, or the default set)")
      ->required();
  cmd->add_option("--samples", o->samples, "Number of samples")->required()->check(CLI::Range(1L, 10000000L));
  cmd->add_option("--seed", o->seed, "Seed: the same seed gives the same samples")
      ->required()
      ->check(wire::kWholeNumber);
  cmd->add_option("--out", o->out_dir, "Directory for montecarlo.json, samples.csv and the plots")->required();
  cmd->add_option("--threads", o->threads, "Threads in this process (default: one per core)")
      ->check(CLI::Range(1u, 1024u));
  cmd->add_option("--evaluators", o->evaluators,
                  "Evaluator processes on loopback DDS (default 0: threads in this process)")
      ->check(CLI::Range(0, 256));
  auto* evaluators = cmd->get_option("--evaluators");
  wire::add_domain_option(*cmd, o->domain, "DDS domain id of the evaluator pool");
  wire::add_security_option(*cmd, o->security_dir)->needs(evaluators);
  cmd->add_flag("--json", o->json, "Print montecarlo.json on stdout as well");
  cmd->callback([o] {
    wire::use_security_on_domain(o->security_dir, o->domain);
    const int status = run_montecarlo(*o);
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
