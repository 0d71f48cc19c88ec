// The report of a campaign's results folder (srlv optimize --out, a study's variant): the optimum
// (verdict, parameters, vehicle, cost breakdown), the convergence, the flight and the return's
// Pareto front.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "report_builder.hpp"

namespace srlv::report {
namespace {

// generations.csv's `case` column (problem::launcher_case_of): 4 is a design that reaches the orbit.
constexpr double kOrbitReachedCase = 4;

void optimum_section(ReportBuilder& report, const std::optional<nlohmann::json>& optimum) {
  auto& page = report.page();
  page.heading("Optimum");
  if (!optimum) {
    page.verdict(false,
                 "The campaign did not finish: there is no optimum.json (it was stopped before its results were "
                 "written, or is still running). "
                 "generations.csv holds what it did.");
    return;
  }
  const auto& o = *optimum;
  const bool feasible = o.value("feasible", false);
  const std::string unit =
      o.contains("currency") ? fmt::format("k {} (FY{})", o.value("currency", ""), o.value("year", 0)) : "k";
  if (feasible)
    page.verdict(
        true, fmt::format("A feasible design: it reaches the target orbit; price per flight {:.0f} {}, GTOW {:.0f} kg.",
                          o.value("price_per_flight", NAN), unit, o.value("gtow_kg", NAN)));
  else
    page.verdict(false, "No feasible design: the best design found does not reach the target orbit (" +
                            o.value("reason", std::string("no reason given")) +
                            "). The figures below are those of the best infeasible design; a larger budget "
                            "(--generations) or wider bounds may help.");
  if (o.contains("reuse_note")) page.paragraph(o.at("reuse_note").get<std::string>() + ".");
  Table summary = field_table(o, "optimum.json", "",
                              {{"price per flight [" + unit + "]", "price_per_flight", 1},
                               {"GTOW [kg]", "gtow_kg", 1},
                               {"reaches the target orbit", "feasible"},
                               {"first stage lands", "landed"},
                               {"evaluations", "evaluations", 0},
                               {"generations", "generations", 0},
                               {"seed", "seed", 0},
                               {"wall time [s]", "wall_time_s", 1}});
  summary.add_row({Table::text("fitness (Eq. 6.1-6.7)"), Table::figure(o, "/fitness/0", 1)});
  page.table(summary);
  if (o.contains("parameters") && o.at("parameters").is_object() && !o.at("parameters").empty()) {
    page.subheading("Parameters");
    Table params({"parameter", "value"}, "optimum.json");
    for (const auto& [name, value] : o.at("parameters").items())
      params.add_row({Table::text(name), Table::figure(o, "/parameters/" + pointer_token(name), 4)});
    page.table(params);
  }
}

void vehicle_and_cost_section(ReportBuilder& report, const std::optional<nlohmann::json>& costs) {
  auto& page = report.page();
  page.heading("Vehicle and cost");
  if (!costs) {
    page.verdict(false, "No cost.json: the optimum's vehicle could not be built and priced.");
    return;
  }
  const auto& c = *costs;
  const std::string unit = c.contains("/cost/unit"_json_pointer) ? c.at("/cost/unit"_json_pointer).get<std::string>()
                                                                 : c.value("cost_unit", "k");
  Table stages({"stage", "propellant", "engines", "vacuum thrust [N]", "vacuum Isp [s]", "propellant [kg]",
                "inert mass [kg]", "length [m]", "diameter [m]", "TFU [" + unit + "]"},
               "cost.json");
  const auto& list = c.at("stages");
  for (std::size_t k = 0; k < list.size(); ++k) {
    const std::string p = fmt::format("/stages/{}", k);
    stages.add_row({Table::text(std::to_string(k + 1)), Table::text(list[k].value("propellant", "")),
                    Table::figure(c, p + "/engines", 0), Table::figure(c, p + "/thrust_vac_N", 0),
                    Table::figure(c, p + "/isp_vac_s", 1), Table::figure(c, p + "/propellant_mass_kg", 0),
                    Table::figure(c, p + "/inert_mass_kg", 0), Table::figure(c, p + "/length_m", 2),
                    Table::figure(c, p + "/diameter_m", 2), Table::figure(c, p + "/tfu_cost", 0)});
  }
  page.table(stages);
  page.table(field_table(c, "cost.json", "/vehicle",
                         {{"GTOW [kg]", "gtow_kg", 1},
                          {"inert mass [kg]", "inert_mass_kg", 1},
                          {"fairing mass [kg]", "fairing_mass_kg", 1},
                          {"payload [kg]", "payload_mass_kg", 1},
                          {"length [m]", "length_m", 2}}));
  if (!c.contains("cost")) return;
  page.subheading("Cost per flight [" + unit + "]");
  page.table(field_table(c, "cost.json", "/cost",
                         {{"development, amortised per flight", "development_amortized", 0},
                          {"manufacturing per flight", "manufacturing", 0},
                          {"operations per flight", "operations", 0},
                          {"recovery per flight", "recovery", 0},
                          {"refurbishment per flight", "refurbishment", 0},
                          {"cost per flight", "cost_per_flight", 0},
                          {"price per flight", "price_per_flight", 0},
                          {"price per kg of payload", "price_per_kg", 2},
                          {"development, whole programme", "development", 0},
                          {"theoretical first unit (TFU)", "tfu", 0}}));
  // The price per flight by category: one stacked bar, operations split into its parts.
  const auto& cost = c.at("cost");
  const auto money = [&](const char* key) {
    return cost.contains(key) && cost.at(key).is_number() ? cost.at(key).get<double>() : 0.0;
  };
  std::vector<std::pair<std::string, double>> categories = {{"development (amortised)", money("development_amortized")},
                                                            {"manufacturing", money("manufacturing")}};
  if (cost.contains("operations_breakdown"))
    for (const auto& [name, value] : cost.at("operations_breakdown").items()) {
      std::string label = "operations: " + name;
      std::replace(label.begin(), label.end(), '_', ' ');
      categories.emplace_back(label, value.get<double>());
    }
  categories.emplace_back("recovery", money("recovery"));
  categories.emplace_back("refurbishment", money("refurbishment"));
  Plot category;
  category.name = "cost_categories";
  category.title = "Cost per flight by category";
  category.x_label = "";
  category.y_label = "cost per flight [" + unit + "]";
  category.x_column = "bar";
  category.y_column = "cost_per_flight_" + unit;
  category.x_tics = {{0, "cost per flight"}};
  category.y_from_zero = true;
  category.width_px = 700;
  double base = 0;
  for (const auto& [name, value] : categories) {
    if (!(value > 0)) continue;
    Boxes b{name, {}, {}, {}, {}, {}, {}};
    b.add("cost per flight", value, -0.3, 0.3, base, base + value);
    base += value;
    category.boxes.push_back(std::move(b));
  }
  report.plot(category);
  // Each stage's TFU and development by element: stacked bars per stage.
  if (cost.contains("items") && cost.contains("stages")) {
    for (const auto& [key, title] :
         std::vector<std::pair<std::string, std::string>>{{"tfu", "Theoretical first unit cost per stage by element"},
                                                          {"development", "Development cost per stage by element"}}) {
      Plot p;
      p.name = "cost_stage_" + key;
      p.title = title;
      p.x_label = "stage";
      p.y_label = (key == "tfu" ? "TFU [" : "development [") + unit + "]";
      p.x_column = "stage";
      p.y_column = key + "_" + unit;
      p.y_from_zero = true;
      std::map<std::string, Boxes> by_element;
      std::vector<double> top(cost.at("stages").size() + 1, 0.0);
      for (const auto& item : cost.at("items")) {
        const int stage = item.value("stage", 0);
        const double v = item.value(key, 0.0);
        if (stage < 1 || stage >= static_cast<int>(top.size()) || !(v > 0)) continue;
        const std::string element = item.value("element", "?");
        auto& b = by_element.try_emplace(element, Boxes{element, {}, {}, {}, {}, {}, {}}).first->second;
        b.add(fmt::format("stage {}", stage), v, stage - 0.3, stage + 0.3, top[stage], top[stage] + v);
        top[stage] += v;
      }
      for (std::size_t k = 1; k < top.size(); ++k)
        p.x_tics.push_back({static_cast<double>(k), fmt::format("stage {}", k)});
      for (auto& [name, b] : by_element) p.boxes.push_back(std::move(b));
      report.plot(p);
    }
  }
}

void convergence_section(ReportBuilder& report) {
  auto& page = report.page();
  page.heading("Convergence");
  const auto g = read_csv(report.dir() / "generations.csv");
  const auto* generation = g ? g->column("generation") : nullptr;
  const auto* island = g ? g->column("island") : nullptr;
  const auto* fitness = g ? g->column("fitness") : nullptr;
  const auto* kase = g ? g->column("case") : nullptr;
  if (!generation || !island || !fitness || !kase || g->rows() == 0) {
    page.paragraph("No generations.csv (or an empty one): no convergence to show.");
    return;
  }
  // Per island and generation, the best (lowest) fitness; per generation, the share of members that reach the orbit.
  std::map<int, std::map<int, double>> best;    // island -> generation -> fitness
  std::map<int, std::pair<int, int>> feasible;  // generation -> (reaching orbit, members)
  for (std::size_t i = 0; i < g->rows(); ++i) {
    const int gen = static_cast<int>((*generation)[i]), isl = static_cast<int>((*island)[i]);
    auto [it, fresh] = best[isl].try_emplace(gen, (*fitness)[i]);
    if (!fresh) it->second = std::min(it->second, (*fitness)[i]);
    auto& f = feasible[gen];
    f.first += (*kase)[i] == kOrbitReachedCase;
    f.second += 1;
  }
  // The fitness spans ten orders of magnitude (Eq. 6.1-6.7: +1e6 for a vehicle that cannot be
  // built, down to -1e10 + 10 x price for one that reaches the orbit): drawn on a signed log scale.
  Plot fit;
  fit.name = "convergence_fitness";
  fit.title = "Best fitness per island against generation";
  fit.x_label = "generation";
  fit.y_label = "sign(f) log10(1 + |f|) of the best fitness f [-]";
  fit.x_column = "generation";
  fit.y_column = "signed_log10_fitness";
  Plot price;
  price.name = "convergence_price";
  price.title = "Best price per flight per island, designs that reach the orbit";
  price.x_label = "generation";
  price.y_label = "price per flight [k, the config's currency]";
  price.x_column = "generation";
  price.y_column = "price_per_flight_k";
  for (const auto& [isl, per_gen] : best) {
    Series s{fmt::format("island {}", isl), {}, {}, Series::Style::lines, false};
    Series p{fmt::format("island {}", isl), {}, {}, Series::Style::lines, false};
    for (const auto& [gen, f] : per_gen) {
      s.x.push_back(gen);
      s.y.push_back(std::copysign(std::log10(1 + std::abs(f)), f));
      // Eq. 6.7 with the price objective: f = -1e10 + 10 x price (launcher_problem.cpp).
      if (f < -2e9) p.x.push_back(gen), p.y.push_back((f + 1e10) / 10);
    }
    fit.series.push_back(std::move(s));
    price.series.push_back(std::move(p));
  }
  report.plot(fit);
  report.plot(price);
  Plot share;
  share.name = "convergence_feasible_share";
  share.title = "Share of the population that reaches the orbit";
  share.x_label = "generation";
  share.y_label = "members reaching the orbit [%]";
  share.x_column = "generation";
  share.y_column = "feasible_pct";
  share.y_from_zero = true;
  Series s{"all islands", {}, {}, Series::Style::lines, false};
  for (const auto& [gen, f] : feasible) s.x.push_back(gen), s.y.push_back(100.0 * f.first / std::max(1, f.second));
  share.series.push_back(std::move(s));
  report.plot(share);
}

void return_front_section(ReportBuilder& report, const std::optional<nlohmann::json>& flight) {
  const auto front = read_csv(report.dir() / "reuse_front.csv");
  if (!front || front->rows() == 0) return;
  report.page().heading("The return's Pareto front");
  report.page().paragraph(
      "The non-dominated returns of the harmony search (Eq. 6.8-6.11): altitude error, speed and distance at the "
      "landing; "
      "the one flown is the closest to the requirements.");
  Plot p;
  p.name = "return_pareto_front";
  p.title = "Return: landing speed against distance to the landing site";
  p.x_label = "distance to the landing site [m]";
  p.y_label = "landing speed [m/s]";
  p.x_column = "f3_distance_m";
  p.y_column = "f2_speed_mps";
  const auto* distance = front->column("f3_distance");
  const auto* speed = front->column("f2_speed");
  if (distance && speed) p.series.push_back({"Pareto front", *distance, *speed, Series::Style::points, false});
  if (flight && flight->contains("/descent/landing_distance_m"_json_pointer) &&
      flight->at("/descent/landing_distance_m"_json_pointer).is_number())
    p.series.push_back({"flown",
                        {flight->at("/descent/landing_distance_m"_json_pointer).get<double>()},
                        {flight->at("/descent/landing_speed_mps"_json_pointer).get<double>()},
                        Series::Style::points,
                        false});
  report.plot(p);
}

}  // namespace

void campaign_page(ReportBuilder& report) {
  const auto& dir = report.dir();
  const auto optimum = read_json(dir / "optimum.json");
  const auto flight = read_json(dir / "flight.json");
  report.page().paragraph(
      "The results folder of a campaign (srlv optimize): the optimiser's best design, how the search converged, and "
      "the "
      "optimum's flight. report.md is the text summary; the figures of the tables come from the JSON files beside this "
      "page.");
  optimum_section(report, optimum);
  vehicle_and_cost_section(report, read_json(dir / "cost.json"));
  convergence_section(report);
  if (optimum || flight) flight_section(report, {dir / "flight", flight, "flight.json", dir / "optimum.pbtxt"});
  return_front_section(report, flight);
}

}  // namespace srlv::report
