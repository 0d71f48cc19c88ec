// The reports of the uncertainty commands, against the contracts of the README: srlv sensitivity
// (sensitivity.json: a tornado chart of the price changes, every row, the CER bounds) and srlv
// montecarlo (montecarlo.json and the samples' CSV: histogram, running mean, percentiles).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include "report_builder.hpp"

namespace srlv::report {
namespace {

double number_or_nan(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j.at(key).is_number() ? j.at(key).get<double>() : NAN;
}

}  // namespace

void sensitivity_page(ReportBuilder& report) {
  auto& page = report.page();
  const auto s = read_json(report.dir() / "sensitivity.json").value();
  page.paragraph(
      "The results folder of srlv sensitivity: each parameter moved by + and - its change with everything else "
      "nominal, the design "
      "re-evaluated (vehicle, flight, cost).");
  page.heading("Nominal design");
  page.table(field_table(s, "sensitivity.json", "/nominal",
                         {{"GTOW [kg]", "gtow_kg", 1}, {"price per flight [k]", "price_per_flight", 1}}));
  const auto rows = s.value("rows", nlohmann::json::array());
  page.heading("One at a time");
  if (rows.empty()) {
    page.verdict(false, "sensitivity.json holds no rows: no parameter was moved.");
  } else {
    std::vector<std::string> broken;
    for (const auto& r : rows)
      if (!r.value("orbit_reached", true) || !r.value("landed", true))
        broken.push_back(
            fmt::format("{} {:+g}: {}", r.value("parameter", "?"), number_or_nan(r, "change"),
                        !r.value("orbit_reached", true) ? "no longer reaches the orbit" : "no longer lands"));
    std::string text;
    for (const auto& b : broken) text += (text.empty() ? "" : "; ") + b;
    page.verdict(broken.empty(), broken.empty() ? "Every changed design still reaches the orbit and lands."
                                                : "Changed designs that fail: " + text + ".");
    Table t({"parameter", "change", "relative", "GTOW [kg]", "price per flight [k]", "GTOW change [%]",
             "price change [%]", "orbit reached", "landed"},
            "sensitivity.json");
    for (std::size_t k = 0; k < rows.size(); ++k) {
      const std::string at = fmt::format("/rows/{}", k);
      t.add_row({Table::text(rows[k].value("parameter", "?")), Table::figure(s, at + "/change", 4),
                 Table::yes_no(s, at + "/relative"), Table::figure(s, at + "/gtow_kg", 1),
                 Table::figure(s, at + "/price_per_flight", 1), Table::figure(s, at + "/gtow_change_pct", 3),
                 Table::figure(s, at + "/price_change_pct", 3), Table::yes_no(s, at + "/orbit_reached"),
                 Table::yes_no(s, at + "/landed")});
    }
    page.table(t);
    // The tornado: one bar per parameter and sign, the widest swing on top.
    std::map<std::string, double> swing;
    for (const auto& r : rows) {
      const double v = number_or_nan(r, "price_change_pct");
      if (std::isfinite(v)) swing[r.value("parameter", "?")] = std::max(swing[r.value("parameter", "?")], std::abs(v));
    }
    std::vector<std::pair<std::string, double>> order(swing.begin(), swing.end());
    std::sort(order.begin(), order.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    Plot p;
    p.name = "sensitivity_tornado";
    p.title = "Tornado: change of the price per flight, each parameter moved alone";
    p.x_label = "price per flight change [%]";
    p.y_label = "";
    p.x_column = "price_change_center_pct";
    p.y_column = "price_change_pct";
    p.height_px = std::max(320, 60 + 34 * static_cast<int>(order.size()));
    p.lines.push_back({"nominal", 0, true});
    Boxes up{"parameter increased", {}, {}, {}, {}, {}, {}}, down{"parameter decreased", {}, {}, {}, {}, {}, {}};
    for (std::size_t k = 0; k < order.size(); ++k) {
      p.y_tics.push_back({static_cast<double>(k), order[k].first});
      for (const auto& r : rows) {
        if (r.value("parameter", "?") != order[k].first) continue;
        const double v = number_or_nan(r, "price_change_pct");
        if (!std::isfinite(v)) continue;
        auto& b = number_or_nan(r, "change") >= 0 ? up : down;
        b.add(fmt::format("{} {:+g}", order[k].first, number_or_nan(r, "change")), v, std::min(0.0, v),
              std::max(0.0, v), static_cast<double>(k) - 0.35, static_cast<double>(k) + 0.35);
      }
    }
    p.boxes = {up, down};
    report.plot(p);
  }
  if (s.contains("cer_bounds")) {
    page.heading("Cost estimating relations at their standard errors (Eq. 8.1-8.2)");
    for (const auto& [which, title] : std::vector<std::pair<std::string, std::string>>{
             {"engines", "the engines' CERs alone"}, {"all", "every CER at once"}}) {
      const std::string at = "/cer_bounds/" + which;
      if (!s.contains(nlohmann::json::json_pointer(at))) continue;
      page.subheading("Bounds with " + title);
      Table t = field_table(s, "sensitivity.json", at,
                            {{"vehicle TFU, low bound [%]", "vehicle_tfu_low_pct", 2},
                             {"vehicle TFU, high bound [%]", "vehicle_tfu_high_pct", 2},
                             {"price per flight at the low bound [k]", "price_low", 1},
                             {"price per flight at the high bound [k]", "price_high", 1}});
      const auto& stages = s.at(nlohmann::json::json_pointer(at)).value("stages", nlohmann::json::array());
      for (std::size_t k = 0; k < stages.size(); ++k) {
        t.add_row({Table::text(fmt::format("stage {} TFU, low bound [%]", k + 1)),
                   Table::figure(s, fmt::format("{}/stages/{}/tfu_low_pct", at, k), 2)});
        t.add_row({Table::text(fmt::format("stage {} TFU, high bound [%]", k + 1)),
                   Table::figure(s, fmt::format("{}/stages/{}/tfu_high_pct", at, k), 2)});
      }
      page.table(t);
    }
  }
}

void montecarlo_page(ReportBuilder& report) {
  auto& page = report.page();
  const auto& dir = report.dir();
  const auto m = read_json(dir / "montecarlo.json").value();
  page.paragraph(
      "The results folder of srlv montecarlo: the sensitivity block's parameters sampled, every sample evaluated.");
  page.heading("Statistics");
  page.table(field_table(m, "montecarlo.json", "",
                         {{"samples", "samples", 0},
                          {"seed", "seed", 0},
                          {"share reaching the orbit", "orbit_share", 4},
                          {"share landing", "landed_share", 4}}));
  Table stats({"quantity", "nominal", "mean", "standard deviation", "5 %", "50 %", "95 %"}, "montecarlo.json");
  for (const auto& [key, label] : std::vector<std::pair<std::string, std::string>>{
           {"price_per_flight", "price per flight [k]"}, {"gtow_kg", "GTOW [kg]"}}) {
    if (!m.contains(key)) continue;
    std::vector<Cell> row{Table::text(label)};
    for (const char* f : {"nominal", "mean", "sd", "p5", "p50", "p95"})
      row.push_back(Table::figure(m, "/" + key + "/" + f, 1));
    stats.add_row(std::move(row));
  }
  page.table(stats);
  const double share = number_or_nan(m, "orbit_share");
  if (std::isfinite(share) && share < 1)
    page.verdict(false, fmt::format("{:.1f} % of the samples do not reach the orbit.", 100 * (1 - share)));
  // The samples: the command's CSV, one row per sample.
  std::optional<CsvTable> samples;
  for (const char* name : {"samples.csv", "montecarlo.csv"})
    if (!samples) samples = read_csv(dir / name);
  const std::vector<double>* price = nullptr;
  if (samples)
    for (const auto& h : samples->header)
      if (!price && h.starts_with("price_per_flight")) price = samples->column(h);
  page.heading("Distribution of the price per flight");
  if (!price || price->empty()) {
    page.paragraph("No samples CSV (samples.csv) with a price_per_flight column: no histogram or running mean.");
    return;
  }
  std::vector<double> values;
  for (double v : *price)
    if (std::isfinite(v)) values.push_back(v);
  if (values.empty()) {
    page.paragraph("No sample has a finite price per flight.");
    return;
  }
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const int bins =
      std::clamp(static_cast<int>(std::sqrt(static_cast<double>(values.size()))), 5, 60);  // the square-root rule
  const double width = (*hi - *lo) / bins > 0 ? (*hi - *lo) / bins : 1.0;
  std::vector<int> counts(bins, 0);
  for (double v : values) counts[std::min(bins - 1, static_cast<int>((v - *lo) / width))] += 1;
  Plot h;
  h.name = "montecarlo_histogram";
  h.title = "Histogram of the price per flight, with the normal of the samples' mean and standard deviation";
  h.x_label = "price per flight [k]";
  h.y_label = "samples per bin";
  h.x_column = "price_per_flight_k";
  h.y_column = "samples";
  h.y_from_zero = true;
  Boxes b{"samples", {}, {}, {}, {}, {}, {}};
  for (int k = 0; k < bins; ++k)
    b.add(fmt::format("bin {}", k + 1), counts[k], *lo + k * width, *lo + (k + 1) * width, 0, counts[k]);
  h.boxes.push_back(std::move(b));
  const double n = static_cast<double>(values.size());
  const double mean = std::accumulate(values.begin(), values.end(), 0.0) / n;
  double var = 0;
  for (double v : values) var += (v - mean) * (v - mean);
  const double sd = std::sqrt(var / std::max(1.0, n - 1));
  if (sd > 0) {
    Series normal{"fitted normal", {}, {}, Series::Style::lines, false};
    for (int k = 0; k <= 200; ++k) {
      const double x = *lo - width + (*hi - *lo + 2 * width) * k / 200.0;
      normal.x.push_back(x);
      normal.y.push_back(n * width * std::exp(-0.5 * (x - mean) * (x - mean) / (sd * sd)) /
                         (sd * std::sqrt(2 * 3.14159265358979323846)));
    }
    h.series.push_back(std::move(normal));
  }
  if (m.contains("price_per_flight"))
    for (const char* f : {"p5", "p50", "p95"}) {
      const double v = number_or_nan(m.at("price_per_flight"), f);
      if (std::isfinite(v)) h.lines.push_back({fmt::format("{} percentile ({:.0f})", f, v), v, true});
    }
  report.plot(h);
  Plot r;
  r.name = "montecarlo_running_mean";
  r.title = "Running mean of the price per flight";
  r.x_label = "samples";
  r.y_label = "mean price per flight [k]";
  r.x_column = "samples";
  r.y_column = "running_mean_price_per_flight_k";
  Series s{"running mean", {}, {}, Series::Style::lines, false};
  double sum = 0;
  for (std::size_t k = 0; k < values.size(); ++k) {
    sum += values[k];
    s.x.push_back(static_cast<double>(k + 1));
    s.y.push_back(sum / static_cast<double>(k + 1));
  }
  r.series.push_back(thinned(std::move(s), 1000));
  report.plot(r);
}

}  // namespace srlv::report
