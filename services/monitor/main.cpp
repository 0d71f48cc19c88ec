// srlv-monitor: a live view of every campaign and evaluator on a DDS domain (all partitions):
// progress bars, best price, evaluations per second, evaluators alive and busy.
//   srlv-monitor [--domain D] [--once [--json]] [--interval S]
#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "bus.hpp"
#include "exit_status.hpp"
#include "service_arguments.hpp"

namespace {

std::atomic<bool> stop_requested{false};
void on_signal(int) { stop_requested = true; }

struct View {
  std::map<std::string, srlv::wire::ProgressMessage> campaigns;
  std::map<std::string, srlv::wire::StatusMessage> evaluators;
};

void gather(srlv::wire::Bus& bus, View& view) {
  bus.take_progress([&](srlv::wire::ProgressMessage&& p) { view.campaigns[p.campaign] = std::move(p); });
  bus.take_statuses([&](srlv::wire::StatusMessage&& s) {
    if (s.alive)
      view.evaluators[s.evaluator] = std::move(s);
    else
      view.evaluators.erase(s.evaluator);
  });
}

nlohmann::json snapshot_json(const View& v) {
  nlohmann::json campaigns = nlohmann::json::array(), evaluators = nlohmann::json::array();
  for (const auto& [id, p] : v.campaigns)
    campaigns.push_back({{"campaign", id},
                         {"state", p.state},
                         {"generation", p.generation},
                         {"generations", p.generations},
                         {"evaluations", p.evaluations},
                         {"evaluations_per_s", p.evaluations_per_s},
                         {"best_fitness", p.best_fitness},
                         {"best_price_per_flight", p.best_price_per_flight},
                         {"best_reaches_orbit", p.best_reaches_orbit},
                         {"feasible_fraction", p.feasible_fraction},
                         {"live_evaluators", p.live_evaluators},
                         {"island_best_fitness", p.island_best_fitness}});
  for (const auto& [id, s] : v.evaluators)
    evaluators.push_back({{"evaluator", id},
                          {"host", s.host},
                          {"pid", s.pid},
                          {"campaign", s.campaign},
                          {"capacity", s.capacity},
                          {"load", s.load},
                          {"busy", s.load > 0},
                          {"model_version", s.model_version}});
  return {{"campaigns", campaigns}, {"evaluators", evaluators}};
}

std::string snapshot_text(const View& v) {
  std::string out =
      fmt::format("srlv-monitor: {} campaign(s), {} evaluator(s) alive\n\n", v.campaigns.size(), v.evaluators.size());
  for (const auto& [id, p] : v.campaigns) {
    const double done =
        p.generations > 0 ? static_cast<double>(p.generation) / static_cast<double>(p.generations) : 0.0;
    const int filled = static_cast<int>(done * 30);
    out += fmt::format(
        "{:<28} [{}{}] {:>5.1f}%  gen {}/{}  {:>8.0f} ev/s  best price {:>10.0f}  {}  feasible {:>3.0f}%  evaluators "
        "{}  {}\n",
        id, std::string(filled, '#'), std::string(30 - filled, '.'), 100 * done, p.generation, p.generations,
        p.evaluations_per_s, p.best_price_per_flight, p.best_reaches_orbit ? "orbit" : "     ",
        100 * p.feasible_fraction, p.live_evaluators, p.state);
  }
  if (!v.evaluators.empty()) out += "\n";
  for (const auto& [id, s] : v.evaluators)
    out += fmt::format("  {:<28} {:<28} threads {:>3}  {}\n", id, s.campaign.empty() ? "(idle)" : s.campaign,
                       s.capacity, s.load > 0 ? fmt::format("busy ({})", s.load) : "idle");
  return out;
}

struct Options {
  int domain = 0;
  bool once = false;  // one snapshot, not the live view
  bool json = false;  // the snapshot as JSON
  double interval_s = 1.0;
};

// The live view until SIGINT or SIGTERM, or one snapshot.
int watch(const Options& o) {
  srlv::wire::Bus bus(o.domain, "", srlv::wire::Role::monitor);
  View view;
  if (o.once) {
    // Discovery and the durable topics' history take a moment to arrive.
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(2500);
    while (std::chrono::steady_clock::now() < until) {
      bus.wait(std::chrono::milliseconds(100));
      gather(bus, view);
    }
    std::cout << (o.json ? snapshot_json(view).dump(2) + "\n" : snapshot_text(view));
    return 0;
  }
  while (!stop_requested) {
    const auto refresh = std::chrono::milliseconds(static_cast<int>(o.interval_s * 1000));
    const auto until = std::chrono::steady_clock::now() + refresh;
    while (std::chrono::steady_clock::now() < until && !stop_requested) {
      bus.wait(std::chrono::milliseconds(100));
      gather(bus, view);
    }
    std::cout << "\x1b[2J\x1b[H" << snapshot_text(view) << std::flush;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"srlv-monitor: watches the campaigns and evaluators of a DDS domain"};
  Options o;
  srlv::wire::add_domain_option(app, o.domain);
  app.add_flag("--once", o.once, "Print one snapshot and exit");
  app.add_flag("--json", o.json, "With --once: the snapshot as JSON");
  app.add_option("--interval", o.interval_s, "Seconds between refreshes (0.1 to 3600)")->check(CLI::Range(0.1, 3600.0));
  std::string security;
  srlv::wire::add_security_option(app, security);
  if (const auto status = srlv::wire::parse_service_arguments(app, argc, argv, security, "srlv-monitor"))
    return *status;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  return srlv::wire::run_main([&] { return watch(o); }, {.bad_input = "srlv-monitor", .internal = "srlv-monitor"});
}
