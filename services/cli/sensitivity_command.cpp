// srlv sensitivity --config DESIGN --out DIR [--json]: one-at-a-time sensitivity of a fixed design's
// GTOW and price per flight (issue 12, the thesis's section 8.1) and the CER bounds (Eq. 8.1-8.2:
// every CER estimate at exp(+-SE), the engines' alone, then all at once). DIR receives
// sensitivity.json (which --json prints too), sensitivity.csv, the tornado chart (PNG, SVG) and
// version.txt.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "load.hpp"
#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/cost/money.hpp"
#include "plot.hpp"
#include "srlv/uncertainty/design_uncertainty.hpp"
#include "version.hpp"

namespace srlv::cli {
namespace {

namespace fs = std::filesystem;
using uncertainty::change_pct;

struct SensitivityOptions {
  std::string config_path, out_dir;
  bool json = false;
};

struct Row {
  std::string parameter;
  double change = 0;  // signed, as given
  bool relative = false;
  double nominal_value = 0, value = 0;
  uncertainty::DesignOutcome outcome;
};

// The CERs at their bounds: those `selected` at exp(-SE) and exp(+SE), the others at their estimate.
struct CerBound {
  std::vector<std::pair<double, double>> stage_tfu_pct;  // (low, high) per stage
  double vehicle_tfu_low_pct = 0, vehicle_tfu_high_pct = 0;
  double price_low = 0, price_high = 0;  // output money
};

CerBound cer_bound(const Vehicle& vehicle, const CostParameters& parameters, const PropellantCatalog& propellants,
                   const CostBreakdown& nominal, const std::function<bool(const Cer&)>& selected) {
  const auto base = CerTable::builtin();
  const MoneyConverter money(parameters.currency, parameters.year);
  const auto at = [&](double sigmas) {
    return price_vehicle(vehicle, parameters,
                         base.with_errors([&](const Cer& c) { return selected(c) ? sigmas : 0.0; }), propellants);
  };
  const auto low = at(-1), high = at(+1);
  CerBound b;
  for (std::size_t k = 0; k < nominal.stages.size(); ++k)
    b.stage_tfu_pct.emplace_back(change_pct(low.stages[k].tfu.value, nominal.stages[k].tfu.value),
                                 change_pct(high.stages[k].tfu.value, nominal.stages[k].tfu.value));
  b.vehicle_tfu_low_pct = change_pct(low.tfu.value, nominal.tfu.value);
  b.vehicle_tfu_high_pct = change_pct(high.tfu.value, nominal.tfu.value);
  b.price_low = money.from_keur2015(low.price_per_flight);
  b.price_high = money.from_keur2015(high.price_per_flight);
  return b;
}

nlohmann::json bound_json(const CerBound& b) {
  nlohmann::json stages = nlohmann::json::array();
  for (const auto& [lo, hi] : b.stage_tfu_pct) stages.push_back({{"tfu_low_pct", lo}, {"tfu_high_pct", hi}});
  return {{"stages", stages},
          {"vehicle_tfu_low_pct", b.vehicle_tfu_low_pct},
          {"vehicle_tfu_high_pct", b.vehicle_tfu_high_pct},
          {"price_low", b.price_low},
          {"price_high", b.price_high}};
}

nlohmann::json optional_bool(const std::optional<bool>& b) { return b ? nlohmann::json(*b) : nlohmann::json(nullptr); }

// (parameter change %) / (price change %): how many percent the parameter moves per percent of price.
double ratio_of(const Row& r, double nominal_price) {
  const double price_pct = change_pct(r.outcome.price_per_flight, nominal_price);
  const double parameter_pct = change_pct(r.value, r.nominal_value);
  return price_pct == 0 ? std::nan("") : parameter_pct / price_pct;
}

std::string tornado_script(const std::string& unit, std::size_t bars) {
  std::string gp = "set datafile separator ','\nset grid x\nset key outside bottom center horizontal\n";
  const double height = std::max(400.0, 60.0 + 28.0 * static_cast<double>(bars));
  for (const std::string ext : {"png", "svg"}) {
    gp +=
        fmt::format("set terminal {} size 1000,{:.0f} font ',10'\nset termoption noenhanced\nset output 'tornado.{}'\n",
                    ext == "png" ? "pngcairo" : "svg", height, ext);
    gp += fmt::format("set title 'Price per flight, one at a time ({})'\nset xlabel 'price per flight change [%]'\n",
                      unit);
    gp += "set yrange [-1:*] reverse\nset style fill solid 0.7 border -1\n";
    gp +=
        "plot 'tornado.csv' skip 1 using (0):0:($3<0?$3:0):($3<0?0:$3):($0-0.35):($0+0.35):ytic(1) with boxxyerror lc "
        "rgb '#4477aa' title 'minus', "
        "'' skip 1 using (0):0:($2<0?$2:0):($2<0?0:$2):($0-0.35):($0+0.35) with boxxyerror lc rgb '#cc6677' title "
        "'plus'\n";
  }
  return gp;
}

// The design evaluated again at each one-at-a-time change of its uncertain parameters.
std::vector<Row> one_at_a_time_rows(const config::Document& doc,
                                    const std::vector<uncertainty::ParameterSource>& parameters, const CerTable& cers,
                                    const uncertainty::DesignOutcome& nominal) {
  std::vector<Row> rows;
  std::vector<double> values;
  for (const auto& p : parameters) values.push_back(p.parameter.nominal);
  std::vector<uncertainty::UncertainParameter> plain;
  for (const auto& p : parameters) plain.push_back(p.parameter);
  for (const auto& c : uncertainty::one_at_a_time(plain)) {
    const auto& p = parameters[c.parameter];
    auto v = values;
    v[c.parameter] = c.value;
    const auto changed = config::Document::from_config(
        uncertainty::with_values(doc.config(), parameters, v, doc.file_name()), doc.file_name());
    // A cost parameter leaves the vehicle and its flight as they are: only the price is computed again.
    const bool cost_only = p.parameter.path.starts_with("cost.");
    Row r{p.parameter.path, c.change, p.parameter.relative, p.parameter.nominal, c.value, {}};
    try {
      r.outcome = uncertainty::evaluate_design(*changed, cers, !cost_only);
    } catch (const config::ConfigError& e) {
      throw config::ConfigError(doc.file_name(), p.line, p.parameter.path,
                                fmt::format("at {:.6g}: {}", c.value, e.what()));
    }
    if (cost_only) {
      r.outcome.flown = nominal.flown;
      r.outcome.orbit_reached = nominal.orbit_reached;
      r.outcome.landed = nominal.landed;
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

// What the sensitivity found: the nominal design, a row per change and the CER bounds, in the
// config's money.
struct Findings {
  uncertainty::DesignOutcome nominal;
  CostParameters cost_parameters;
  std::string unit;  // of the prices, e.g. "k USD (FY2018)"
  std::vector<Row> rows;
  CerBound engines, all;
};

// sensitivity.json: the nominal design, the rows and the CER bounds.
nlohmann::json sensitivity_json(const std::string& config_path, const Findings& f) {
  const auto& nominal = f.nominal;
  nlohmann::json json_rows = nlohmann::json::array();
  for (const auto& r : f.rows)
    json_rows.push_back({{"parameter", r.parameter},
                         {"change", r.change},
                         {"relative", r.relative},
                         {"nominal_value", r.nominal_value},
                         {"value", r.value},
                         {"gtow_kg", r.outcome.gtow_kg},
                         {"price_per_flight", r.outcome.price_per_flight},
                         {"gtow_change_pct", change_pct(r.outcome.gtow_kg, nominal.gtow_kg)},
                         {"price_change_pct", change_pct(r.outcome.price_per_flight, nominal.price_per_flight)},
                         {"parameter_to_price_change_ratio", ratio_of(r, nominal.price_per_flight)},
                         {"built", r.outcome.built},
                         {"orbit_reached", r.outcome.orbit_reached},
                         {"landed", optional_bool(r.outcome.landed)},
                         {"reason", r.outcome.reason}});
  return {{"config", config_path},
          {"currency", f.cost_parameters.currency},
          {"year", f.cost_parameters.year},
          {"unit", f.unit},
          {"nominal",
           {{"gtow_kg", nominal.gtow_kg},
            {"price_per_flight", nominal.price_per_flight},
            {"orbit_reached", nominal.orbit_reached},
            {"landed", optional_bool(nominal.landed)}}},
          {"rows", json_rows},
          {"cer_bounds", {{"engines", bound_json(f.engines)}, {"all", bound_json(f.all)}}}};
}

// sensitivity.csv: a line per row.
void write_rows_csv(const fs::path& dir, const Findings& f) {
  const auto& nominal = f.nominal;
  std::ofstream csv(dir / "sensitivity.csv");
  csv << fmt::format(
      "parameter,change,relative,nominal_value,value,gtow_kg,price_per_flight_k{0}{1},"
      "gtow_change_pct,price_change_pct,parameter_to_price_change_ratio,built,orbit_reached,landed\n",
      f.cost_parameters.currency, f.cost_parameters.year);
  for (const auto& r : f.rows)
    csv << fmt::format("{},{:.6g},{},{:.9g},{:.9g},{:.3f},{:.4f},{:.4f},{:.4f},{:.4f},{},{},{}\n", r.parameter,
                       r.change, r.relative, r.nominal_value, r.value, r.outcome.gtow_kg, r.outcome.price_per_flight,
                       change_pct(r.outcome.gtow_kg, nominal.gtow_kg),
                       change_pct(r.outcome.price_per_flight, nominal.price_per_flight),
                       ratio_of(r, nominal.price_per_flight), r.outcome.built, r.outcome.orbit_reached,
                       r.outcome.landed ? (*r.outcome.landed ? "true" : "false") : "");
}

// The tornado (tornado.csv and its chart): per parameter its + and - price changes, the largest swing
// first, then the CER bounds.
void write_tornado(const fs::path& dir, const Findings& f) {
  const double nominal_price = f.nominal.price_per_flight;
  struct Bar {
    std::string label;
    double plus = 0, minus = 0;
  };
  std::vector<Bar> bars;
  for (const auto& r : f.rows) {
    auto it = std::find_if(bars.begin(), bars.end(), [&](const Bar& b) { return b.label == r.parameter; });
    if (it == bars.end()) it = bars.insert(bars.end(), Bar{r.parameter});
    (r.change >= 0 ? it->plus : it->minus) = change_pct(r.outcome.price_per_flight, nominal_price);
  }
  const auto swing = [](const Bar& b) {
    return std::max(std::abs(std::isfinite(b.plus) ? b.plus : 0), std::abs(std::isfinite(b.minus) ? b.minus : 0));
  };
  std::stable_sort(bars.begin(), bars.end(), [&](const Bar& a, const Bar& b) { return swing(a) > swing(b); });
  bars.push_back({"CERs: engines at exp(+-SE)", change_pct(f.engines.price_high, nominal_price),
                  change_pct(f.engines.price_low, nominal_price)});
  bars.push_back({"CERs: all at exp(+-SE)", change_pct(f.all.price_high, nominal_price),
                  change_pct(f.all.price_low, nominal_price)});
  std::ofstream t(dir / "tornado.csv");
  t << "parameter,plus_price_change_pct,minus_price_change_pct\n";
  for (const auto& b : bars)
    t << fmt::format("{},{:.4f},{:.4f}\n", b.label, std::isfinite(b.plus) ? b.plus : 0.0,
                     std::isfinite(b.minus) ? b.minus : 0.0);
  t.close();
  report::run_gnuplot(dir.string(), "tornado", tornado_script(f.unit, bars.size()));
}

// What a row's design failed to do, for its line of the summary (nothing when it did it all).
std::string shortfall(const uncertainty::DesignOutcome& outcome) {
  if (!outcome.built) return "  (not built: " + outcome.reason + ")";
  if (outcome.flown && !outcome.orbit_reached) return "  (no orbit)";
  if (outcome.landed && !*outcome.landed) return "  (no landing)";
  return "";
}

// The summary on stdout: the nominal design, a line per row, the CER bounds and where the files are.
void print_summary(const std::string& config_path, const Findings& f, const fs::path& dir) {
  const auto& nominal = f.nominal;
  std::cout << fmt::format("srlv sensitivity of {}: nominal GTOW {:.0f} kg, price per flight {:.1f} {}\n", config_path,
                           nominal.gtow_kg, nominal.price_per_flight, f.unit);
  for (const auto& r : f.rows)
    std::cout << fmt::format("  {:<48} {:>+9.4g}{} GTOW {:>+7.2f} %  price {:>+7.2f} %{}\n", r.parameter, r.change,
                             r.relative ? " (rel)" : "      ", change_pct(r.outcome.gtow_kg, nominal.gtow_kg),
                             change_pct(r.outcome.price_per_flight, nominal.price_per_flight), shortfall(r.outcome));
  std::cout << fmt::format(
      "  CER bounds, vehicle TFU: engines {:+.1f} % / {:+.1f} %, all {:+.1f} % / {:+.1f} %; "
      "price at the bounds (all) {:.1f} .. {:.1f}\n",
      f.engines.vehicle_tfu_low_pct, f.engines.vehicle_tfu_high_pct, f.all.vehicle_tfu_low_pct,
      f.all.vehicle_tfu_high_pct, f.all.price_low, f.all.price_high);
  std::cout << "results in " << dir.string() << '\n';
}

int run_sensitivity(const SensitivityOptions& o) {
  const auto doc = report::load_config(o.config_path);
  const auto parameters = uncertainty::uncertain_parameters(*doc);
  const auto cers = CerTable::builtin();
  Findings f{.nominal = uncertainty::evaluate_design(*doc, cers, true)};
  if (!f.nominal.built) {
    std::cerr << "infeasible design: " << f.nominal.reason << '\n';
    return kExitFailure;
  }
  f.cost_parameters = config::read_cost_parameters(*doc);
  f.unit = fmt::format("k {} (FY{})", f.cost_parameters.currency, f.cost_parameters.year);
  f.rows = one_at_a_time_rows(*doc, parameters, cers, f.nominal);
  const auto& v = *f.nominal.vehicle;
  const auto propellants = config::with_config_prices(*doc, PropellantCatalog::builtin());
  f.engines =
      cer_bound(v, f.cost_parameters, propellants, *f.nominal.cost, [](const Cer& c) { return c.name == "engine"; });
  f.all = cer_bound(v, f.cost_parameters, propellants, *f.nominal.cost, [](const Cer&) { return true; });

  const nlohmann::json json = sensitivity_json(o.config_path, f);
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  report::write_version_file(dir);
  std::ofstream(dir / "sensitivity.json") << json.dump(2) << '\n';
  write_rows_csv(dir, f);
  write_tornado(dir, f);
  if (o.json)
    std::cout << json.dump(2) << '\n';
  else
    print_summary(o.config_path, f, dir);
  return kExitOk;
}

}  // namespace

void add_sensitivity_command(CLI::App& app) {
  auto o = std::make_shared<SensitivityOptions>();
  auto* cmd = app.add_subcommand(
      "sensitivity", "One-at-a-time sensitivity of a fixed design's GTOW and price per flight, and the CER bounds");
  cmd->add_option("--config", o->config_path,
                  "Config file of a fixed design (its `sensitivity` block, or the default set)")
      ->required();
  cmd->add_option("--out", o->out_dir, "Directory for sensitivity.json, sensitivity.csv and the tornado chart")
      ->required();
  cmd->add_flag("--json", o->json, "Print sensitivity.json on stdout as well");
  cmd->callback([o] {
    const int status = run_sensitivity(*o);
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
