// The reports of a study (srlv study --out: study.json, one campaign folder per variant, each given
// its own report and linked) and of a sweep (srlv sweep --out: sweep.json, its curves).
#include <fmt/format.h>

#include <cmath>

#include "report.hpp"
#include "report_builder.hpp"

namespace srlv::report {

void study_page(ReportBuilder& report) {
  auto& page = report.page();
  const auto& dir = report.dir();
  const auto study = read_json(dir / "study.json").value();
  page.paragraph(fmt::format(
      "The results folder of srlv study{}: one campaign per variant, ranked (orbit reached and landed first, then "
      "orbit reached, each by price per "
      "flight). Each variant's name links to its own report. study.md is the text summary.",
      study.contains("study") && study.at("study").is_string() ? " '" + study.at("study").get<std::string>() + "'"
                                                               : ""));
  const auto variants = study.value("variants", nlohmann::json::array());
  page.heading("Variants");
  if (variants.empty()) {
    page.verdict(false,
                 "The study is empty: study.json lists no variant, so nothing was optimised (a study file needs "
                 "variant or axis blocks).");
    return;
  }
  int reaching = 0, failed = 0;
  for (const auto& v : variants) reaching += v.value("orbit_reached", false), failed += v.contains("error");
  page.verdict(
      reaching > 0 && failed == 0,
      fmt::format("{} of {} variants reach their orbit{}.", reaching, variants.size(),
                  failed
                      ? fmt::format("; {} failed (the reason is in the table and in variants/NAME/error.txt)", failed)
                      : std::string()));
  std::string unit = "k";
  for (const auto& v : variants)
    if (v.contains("currency")) {
      unit = fmt::format("k {} (FY{})", v.value("currency", ""), v.value("year", 0));
      break;
    }
  Table t({"rank", "variant", "price per flight [" + unit + "]", "price per kg [" + unit + "/kg]", "GTOW [kg]",
           "orbit reached", "landed", "landing distance [m]", "reuse price change against expendable [%]", "error"},
          "study.json");
  Plot p;
  p.name = "study_price_per_kg_against_gtow";
  p.title = "Price per kg of payload against GTOW, every variant";
  p.x_label = "GTOW [t]";
  p.y_label = "price per kg of payload [" + unit + "/kg]";
  p.x_column = "gtow_t";
  p.y_column = "price_per_kg";
  for (std::size_t k = 0; k < variants.size(); ++k) {
    const auto& v = variants[k];
    const std::string at = fmt::format("/variants/{}", k);
    const std::string name = v.value("name", "?");
    // Each variant's own report, written now from its campaign folder.
    Cell name_cell = Table::text(name);
    const fs::path variant_dir = dir / v.value("results_dir", "variants/" + name);
    if (detect_folder_kind(variant_dir)) {
      write_report(variant_dir);
      name_cell = Table::link(name, fs::relative(variant_dir / "report.html", dir).generic_string());
    }
    const auto& counterpart = v.contains("expendable_counterpart") && v.at("expendable_counterpart").is_object()
                                  ? v.at("expendable_counterpart")
                                  : nlohmann::json();
    t.add_row({Table::figure(study, at + "/rank", 0), name_cell, Table::figure(study, at + "/price_per_flight", 0),
               Table::figure(study, at + "/price_per_kg", 2), Table::figure(study, at + "/gtow_kg", 0),
               Table::yes_no(study, at + "/orbit_reached"), Table::yes_no(study, at + "/landed"),
               Table::figure(study, at + "/landing_distance_m", 0),
               counterpart.is_object() ? Table::figure(study, at + "/expendable_counterpart/reuse_price_change_pct", 1)
                                       : Table::text(""),
               Table::text(v.value("error", ""))});
    if (v.contains("gtow_kg") && v.at("gtow_kg").is_number() && v.contains("price_per_kg") &&
        v.at("price_per_kg").is_number())
      p.series.push_back({name + (v.value("orbit_reached", false) ? "" : " (orbit not reached)"),
                          {v.at("gtow_kg").get<double>() / 1e3},
                          {v.at("price_per_kg").get<double>()},
                          Series::Style::points,
                          false,
                          true});
  }
  page.table(t);
  report.plot(p);
}

void sweep_page(ReportBuilder& report) {
  auto& page = report.page();
  const auto sweep = read_json(report.dir() / "sweep.json").value();
  const std::string unit = sweep.value("unit", std::string("k"));
  page.paragraph(
      "The results folder of srlv sweep: a fixed reusable design and its expendable twin re-priced over the cost "
      "model's programme "
      "parameters (solid: the reusable design, dashed: its expendable twin).");
  page.heading("Break-even");
  Table be({"total launches", "break-even flights of each first stage"}, "sweep.json");
  if (sweep.contains("break_even_reuses"))
    for (const auto& [total, n] : sweep.at("break_even_reuses").items())
      be.add_row({Table::text(total), n.is_null()
                                          ? Table::text("never")
                                          : Table::figure(sweep, "/break_even_reuses/" + pointer_token(total), 0)});
  if (be.empty())
    page.paragraph("sweep.json holds no break-even figures.");
  else
    page.table(be);
  page.heading("Sweeps");
  const auto sweeps = sweep.value("sweeps", nlohmann::json::array());
  for (const auto& s : sweeps) {
    const std::string parameter = s.value("parameter", "?");
    const std::string axis = s.value("axis_label", parameter);
    Plot p;
    p.name = "sweep_" + parameter.substr(parameter.find('.') + 1);
    p.title = "Price per flight against " + axis;
    p.x_label = axis;
    p.y_label = "price per flight [" + unit + "]";
    p.x_column = parameter;
    p.y_column = "price_per_flight";
    const auto values = s.value("values", std::vector<double>{});
    for (const auto& x : s.value("series", nlohmann::json::array())) {
      const std::string label = x.value("label", "");
      p.series.push_back({"reusable, " + label, values, x.value("price_per_flight", std::vector<double>{}),
                          Series::Style::linespoints, false});
      p.series.push_back({"expendable twin, " + label, values,
                          x.value("expendable_price_per_flight", std::vector<double>{}), Series::Style::lines, true});
    }
    report.plot(p);
  }
  if (sweep.contains("grid")) {
    const auto& g = sweep.at("grid");
    Plot p;
    p.name = "sweep_reuses_x_total_launches";
    p.title = "Price per flight against first-stage reuses, per programme size";
    p.x_label = "flights of each first stage";
    p.y_label = "price per flight [" + unit + "]";
    p.x_column = "first_stage_reuses";
    p.y_column = "price_per_flight";
    const auto x = g.value("x_values", std::vector<double>{});
    const auto y = g.value("y_values", std::vector<double>{});
    const auto prices = g.value("price_per_flight", std::vector<std::vector<double>>{});
    for (std::size_t k = 0; k < std::min(y.size(), prices.size()); ++k)
      p.series.push_back({fmt::format("{:g} launches", y[k]), x, prices[k], Series::Style::lines, false});
    report.plot(p);
  }
}

}  // namespace srlv::report
