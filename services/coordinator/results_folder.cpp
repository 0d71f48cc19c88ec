#include "results_folder.hpp"

#include <fmt/format.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <optional>

#include "evaluation.hpp"
#include "flight_report.hpp"
#include "vehicle_report.hpp"

namespace srlv::coordinator {
namespace {

namespace fs = std::filesystem;

nlohmann::json optimum_json(const CampaignAnswer& a, const nlohmann::json& parameters) {
  const auto& e = a.evaluation;
  return {{"fitness", a.best.f.objectives},
          {"violation", a.best.f.violation},
          {"fitness_case", static_cast<int>(e.fitness_case)},
          {"design_vector", a.best.x},
          {"reuse_vector", a.search.reuse_vector},
          {"parameters", parameters},
          {"price_per_flight", e.price_per_flight},
          {"gtow_kg", e.gtow_kg},
          {"feasible", e.fitness_case == problem::FitnessCase::orbit_reached},
          {"reason", e.reason},
          {"evaluations", a.evaluations},
          {"generations", a.generations},
          {"seed", a.seed},
          {"threads", a.threads},
          {"evaluator_processes", a.evaluator_processes},
          {"reassigned_candidates", a.reassigned_candidates},
          {"dropped_results", a.dropped_results},
          {"wall_time_s", a.wall_time_s}};
}

std::string summary_text(const CampaignAnswer& a, const nlohmann::json& parameters,
                         const std::optional<report::PricedDesign>& priced) {
  const auto& e = a.evaluation;
  std::string summary = fmt::format("{}: {} evaluations, {} generations, seed {}, {} threads, {:.1f} s\n\n", a.command,
                                    a.evaluations, a.generations, a.seed, a.threads, a.wall_time_s);
  summary += fmt::format("fitness {:.10g} (case {}: {})\n", a.best.f.objectives.front(),
                         static_cast<int>(e.fitness_case), e.reason);
  if (priced)
    summary += fmt::format("price per flight {:.0f} {}, GTOW {:.0f} kg\n", e.price_per_flight, priced->money.unit(),
                           e.gtow_kg);
  summary += "\nparameters:\n";
  for (const auto& [name, value] : parameters.items())
    summary += fmt::format("  {:<45} {:.6g}\n", name, value.get<double>());
  return summary;
}

}  // namespace

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path.string());
  f << text;
}

WrittenResults write_results_folder(const fs::path& out, const CampaignAnswer& a) {
  nlohmann::json parameters = nlohmann::json::object();
  for (std::size_t i = 0; i < a.names.size(); ++i) parameters[a.names[i]] = a.best.x[i];
  for (std::size_t i = 0; i < a.search.values.size(); ++i) parameters[a.search.names[i]] = a.search.values[i];
  if (!a.search.front.empty()) write_text(out / "reuse_front.csv", front_csv(a.search));

  // The optimum as a config of fixed values, and its reports as the commands print them (read from the
  // text written, so that an error names its line in optimum.pbtxt).
  std::string text;
  google::protobuf::TextFormat::PrintToString(a.search.optimum, &text);
  text = "# The optimum of " + a.command + " --config " + a.config_path + ", every parameter fixed.\n" + text;
  write_text(out / "optimum.pbtxt", text);
  const auto optimum_doc = config::Document::parse(text, (out / "optimum.pbtxt").string());
  // The optimum of a campaign without a buildable design (every candidate infeasible) may break a
  // rule of a fixed design (a nozzle wider than its interstage, say): that is the campaign's result,
  // reported with its reason, not an error in the user's config.
  std::string unbuildable;
  const auto unless_unbuildable = [&](const auto& read) -> decltype(read()) {
    try {
      return read();
    } catch (const config::ConfigError& e) {
      unbuildable = fmt::format("the optimum is not a buildable design: {}", e.what());
      return {};
    }
  };
  const auto priced = unless_unbuildable([&] { return report::price_design(*optimum_doc); });
  auto result = optimum_json(a, parameters);
  if (priced.priced) {
    result["currency"] = priced.priced->money.currency();
    result["year"] = priced.priced->money.year();
    write_text(out / "vehicle.txt", report::vehicle_text(*priced.priced));
    write_text(out / "cost.txt", report::cost_text(*priced.priced));
    auto json = report::vehicle_json(*priced.priced);
    json["cost"] = report::cost_json(*priced.priced);
    write_text(out / "cost.json", json.dump(2));
  }
  std::string reason;
  const auto flight =
      unbuildable.empty()
          ? unless_unbuildable([&] { return report::fly_design(*optimum_doc, (out / "flight").string(), &reason); })
          : std::nullopt;
  if (!unbuildable.empty())
    result["reason"] = a.evaluation.reason.empty() ? unbuildable : a.evaluation.reason + "; " + unbuildable;
  if (flight) {
    write_text(out / "flight.txt", report::flight_text(*flight));
    write_text(out / "flight.json", report::flight_json(*flight).dump(2));
    if (flight->descent) result["landed"] = flight->descent->landed;
  }
  if (!a.search.note.empty()) result["reuse_note"] = a.search.note;
  write_text(out / "optimum.json", result.dump(2));
  WrittenResults written{result, summary_text(a, parameters, priced.priced)};
  write_text(out / "summary.txt", written.summary);
  return written;
}

}  // namespace srlv::coordinator
