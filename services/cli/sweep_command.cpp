// srlv sweep --config DESIGN --out DIR [--json]: re-pricing sweeps of a fixed reusable design against
// its expendable twin (common/study/sweep.hpp), in this process: one CSV per sweep, the reuses x
// total launches grid, gnuplot plots (PNG and SVG), sweep.json, which --json also prints, and
// version.txt.
//
// srlv sweep --config PROBLEM --out DIR --reoptimize [--parameter P] [--values V,...] [--security DIR]: the problem
// re-optimised at each point of one swept cost parameter, and its expendable twin re-optimised too,
// as a study over the evaluator pool (services/coordinator/study_runner.hpp, the runner of `srlv study`): the
// study's tables in DIR, the sweep's CSV, plot and sweep.json from the points' optima.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "commands.hpp"
#include "load.hpp"
#include "optimize.hpp"
#include "plot.hpp"
#include "service_arguments.hpp"
#include "srlv/config/read_cost.hpp"
#include "srlv/core/error.hpp"
#include "srlv/problem/evaluate.hpp"
#include "srlv/study/sweep.hpp"
#include "study_runner.hpp"
#include "version.hpp"

namespace srlv::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string config_path, out_dir;
  bool json = false;
  // --reoptimize: a study of the problem at each point (its options are the study's).
  bool reoptimize = false, resume = false;
  std::string parameter = "cost.first_stage_reuses";
  std::vector<double> values;  // empty: the in-process sweep's values of the parameter
  coordinator::StudyOptions study;
  std::string security_dir;  // DDS Security of the study's Buses and evaluator processes (empty: none)
};

std::string file_stem(const std::string& parameter) { return parameter.substr(parameter.find('.') + 1); }

nlohmann::json sweep_json(const study::SweepReport& r) {
  nlohmann::json sweeps = nlohmann::json::array();
  for (const auto& s : r.sweeps) {
    nlohmann::json series = nlohmann::json::array();
    for (const auto& x : s.series)
      series.push_back({{"label", x.label},
                        {"total_launches", x.total_launches},
                        {"price_per_flight", x.price_per_flight},
                        {"expendable_price_per_flight", x.expendable_price_per_flight},
                        {"reduction_pct", x.reduction_pct}});
    sweeps.push_back(
        {{"parameter", s.parameter}, {"axis_label", s.axis_label}, {"values", s.values}, {"series", series}});
  }
  nlohmann::json break_even = nlohmann::json::object();
  for (const auto& [total, n] : r.break_even_reuses)
    break_even[std::to_string(total)] = n ? nlohmann::json(*n) : nlohmann::json(nullptr);
  return {{"currency", r.currency},
          {"year", r.year},
          {"unit", fmt::format("k {} (FY{})", r.currency, r.year)},
          {"sweeps", sweeps},
          {"grid", r.grid.reuses.empty()
                       ? nlohmann::json(nullptr)
                       : nlohmann::json{{"x_parameter", "cost.first_stage_reuses"},
                                        {"y_parameter", "cost.total_launches"},
                                        {"x_values", r.grid.reuses},
                                        {"y_values", r.grid.total_launches},
                                        {"price_per_flight", r.grid.price_per_flight},
                                        {"expendable_price_per_flight", r.grid.expendable_price_per_flight}}},
          {"break_even_reuses", break_even},
          {"repricings", r.repricings}};
}

void write_csvs(const study::SweepReport& r, const fs::path& dir) {
  const std::string money = fmt::format("k{}{}", r.currency, r.year);
  for (const auto& s : r.sweeps) {
    std::ofstream f(dir / (file_stem(s.parameter) + ".csv"));
    f << file_stem(s.parameter);
    for (const auto& x : s.series)
      f << fmt::format(
          ",price_per_flight_{0}_{1}_launches,expendable_price_per_flight_{0}_{1}_launches,reduction_pct_{1}_launches",
          money, x.total_launches);
    f << '\n';
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      f << fmt::format("{:.6g}", s.values[i]);
      for (const auto& x : s.series)
        f << fmt::format(",{:.6f},{:.6f},{:.4f}", x.price_per_flight[i], x.expendable_price_per_flight[i],
                         x.reduction_pct[i]);
      f << '\n';
    }
  }
  if (r.grid.reuses.empty()) return;
  std::ofstream g(dir / "reuses_x_total_launches.csv");
  g << "total_launches";
  for (int n : r.grid.reuses) g << fmt::format(",price_per_flight_{}_reuses_{}", money, n);
  g << fmt::format(",expendable_price_per_flight_{}\n", money);
  for (std::size_t k = 0; k < r.grid.total_launches.size(); ++k) {
    g << r.grid.total_launches[k];
    for (double v : r.grid.price_per_flight[k]) g << fmt::format(",{:.6f}", v);
    g << fmt::format(",{:.6f}\n", r.grid.expendable_price_per_flight[k]);
  }
}

// A gnuplot script drawing every sweep (reusable solid, twin dashed, one colour per programme) and
// the grid's heat map, each as PNG and SVG.
std::string gnuplot_script(const study::SweepReport& r) {
  const std::string unit = fmt::format("k {} (FY{})", r.currency, r.year);
  std::string gp = "set datafile separator ','\nset grid\nset key outside right\n";
  for (const std::string terminal : {"pngcairo size 1000,600 font ',10'", "svg size 1000,600 font ',10'"}) {
    const std::string ext = terminal.starts_with("png") ? "png" : "svg";
    gp += "set terminal " + terminal + "\nset termoption noenhanced\n";
    for (const auto& s : r.sweeps) {
      const std::string stem = file_stem(s.parameter);
      gp += fmt::format(
          "set output '{}.{}'\nset title 'Price per flight against {} ({})'\nset xlabel '{}'\nset ylabel 'price per "
          "flight [{}]'\n",
          stem, ext, s.axis_label, s.parameter, s.axis_label, unit);
      std::string plot = "plot ";
      for (std::size_t k = 0; k < s.series.size(); ++k) {
        const auto c = 2 + 3 * k;
        plot += fmt::format(
            "'{0}.csv' using 1:{1} skip 1 with linespoints lt {3} title 'reusable, {2}', "
            "'{0}.csv' using 1:{4} skip 1 with lines lt {3} dt 2 title 'expendable twin, {2}'{5}",
            stem, c, s.series[k].label, k + 1, c + 1, k + 1 < s.series.size() ? ", " : "\n");
      }
      gp += plot;
    }
    if (r.grid.reuses.empty()) continue;
    gp += fmt::format(
        "set output 'reuses_x_total_launches.{}'\nset title 'Price per flight [{}]: first-stage reuses x total "
        "launches'\n",
        ext, unit);
    gp +=
        "set xlabel 'flights of each first stage'\nset ylabel 'total launches'\nset key off\nset xrange "
        "[0.5:20.5]\nset ytics (";
    for (std::size_t k = 0; k < r.grid.total_launches.size(); ++k)
      gp += fmt::format("{}'{}' {}", k ? ", " : "", r.grid.total_launches[k], k);
    gp += fmt::format(")\nset cblabel 'price per flight [{}]'\n", unit);
    gp +=
        "plot 'reuses_x_total_launches.dat' using 1:2:3 with image\nunset ytics\nset ytics\nset autoscale x\nset key "
        "outside right\n";
  }
  return gp;
}

// sweep.json, the CSVs, the grid's heat-map cells, the gnuplot script and its plots, in `dir`.
nlohmann::json write_outputs(const study::SweepReport& report, const fs::path& dir) {
  fs::create_directories(dir);
  report::write_version_file(dir);
  const auto json = sweep_json(report);
  std::ofstream(dir / "sweep.json") << json.dump(2) << '\n';
  write_csvs(report, dir);
  if (!report.grid.reuses.empty()) {
    std::ofstream dat(dir / "reuses_x_total_launches.dat");  // the heat map's cells: reuses, row, price
    for (std::size_t k = 0; k < report.grid.total_launches.size(); ++k)
      for (std::size_t i = 0; i < report.grid.reuses.size(); ++i)
        dat << fmt::format("{},{},{:.6f}\n", report.grid.reuses[i], k, report.grid.price_per_flight[k][i]);
  }
  report::run_gnuplot(dir.string(), "sweep", gnuplot_script(report));
  return json;
}

void print_break_even(const study::SweepReport& report) {
  for (const auto& [total, n] : report.break_even_reuses)
    std::cout << fmt::format(
        "  break-even over {:>3} launches: {}\n", total,
        n ? fmt::format("{} flights of each first stage", *n) : std::string("never (reuse never pays)"));
}

int run_sweep(const SweepOptions& o) {
  const auto doc = report::load_config(o.config_path);
  const auto inputs =
      problem::read_problem_inputs(*doc, config::FreeParameters::refused, problem::FlightInputsOf::none);
  const auto& design = inputs.design.vehicle;
  const auto& parameters = inputs.models.cost;
  if (design.reuse.mode == ReuseMode::expendable)
    doc->fail({{"reuse"}, {"mode"}},
              "is EXPENDABLE: a sweep compares a reusable design (RTLS or DRL) with its expendable twin");
  std::optional<study::Repricer> repricer;
  try {
    repricer.emplace(design, inputs.models.propellants, inputs.models.vehicle);
  } catch (const InputError& e) {
    std::cerr << "infeasible design: " << e.what() << '\n';
    return kExitFailure;
  }
  const auto report = study::run_sweeps(*repricer, parameters);
  const fs::path dir(o.out_dir);
  const auto json = write_outputs(report, dir);
  if (o.json) {
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << fmt::format("srlv sweep: {} re-pricings of {} and its expendable twin, money in k {} (FY{})\n",
                             report.repricings, o.config_path, report.currency, report.year);
    print_break_even(report);
    std::cout << "results in " << dir.string() << '\n';
  }
  return kExitOk;
}

// A re-optimised point's variant name: the parameter's field and the value ("first_stage_reuses-5").
std::string point_name(const std::string& parameter, double value) {
  return fmt::format("{}-{:g}", file_stem(parameter), value);
}

// The study of a re-optimised sweep: a variant per point, and the expendable twin re-optimised at each
// point when its price depends on the parameter, else once (`expendable`).
std::string reoptimize_study(const SweepOptions& o, const study::SweptParameter& swept,
                             const std::vector<double>& values) {
  std::string text = fmt::format(
      "# Generated by srlv sweep --reoptimize: {} re-optimised at each point of {}, and its expendable twin.\n"
      "name: \"{} re-optimised over {}\"\nbase: \"{}\"\n",
      o.config_path, swept.path, o.config_path, swept.path, fs::absolute(o.config_path).string());
  const auto point = [&](double v, const std::string& suffix, const std::string& more) {
    return fmt::format("variant {{ name: \"{}{}\" set {{ path: \"{}\" value: \"{:.12g}\" }}{} }}\n",
                       point_name(swept.path, v), suffix, swept.path, v, more);
  };
  const std::string expendable = " set { path: \"reuse.mode\" value: \"EXPENDABLE\" }";
  for (double v : values) text += point(v, "", "");
  if (swept.expendable_depends)
    for (double v : values) text += point(v, "_expendable", expendable);
  else
    text += "variant { name: \"expendable\"" + expendable + " }\n";
  return text;
}

int run_reoptimized_sweep(const SweepOptions& o) {
  const auto* swept = study::find_swept_parameter(o.parameter);  // --parameter is checked to be one
  if (!swept) throw InputError("--parameter " + o.parameter + " is not a swept cost parameter");
  const auto doc = report::load_config(o.config_path);
  if (doc->config().reuse().mode() == config::EXPENDABLE)
    doc->fail({{"reuse"}, {"mode"}},
              "is EXPENDABLE: a sweep compares a reusable design (RTLS or DRL) with its expendable twin");
  const auto parameters = config::read_cost_parameters(*doc);
  const MoneyConverter money(parameters.currency, parameters.year);
  const auto values = o.values.empty() ? swept->values : o.values;

  const fs::path dir(o.out_dir);
  coordinator::StudySource source{
      .text = reoptimize_study(o, *swept, values),
      .file = (dir / "study.pbtxt").string(),
      .base_dir = {},
      .resume_command = fmt::format("srlv sweep --config {} --out {} --reoptimize --parameter {}", o.config_path,
                                    o.out_dir, o.parameter)};
  coordinator::StudyOptions s = o.study;
  (o.resume ? s.resume_dir : s.out_dir) = o.out_dir;
  s.print_tables = false;
  if (!o.resume) {
    fs::create_directories(dir);
    std::ofstream(dir / "study.pbtxt") << source.text;  // so that an error names a file there is
  }
  const int status = coordinator::run_study(s, source, interrupt_on_signals());
  if (interrupt_on_signals() || s.dry_run) return status;

  // The sweep from the points' optima: a point's price only where its optimum reaches the orbit
  // and, for the reusable design, lands its first stage (null otherwise: no design there).
  const auto document = nlohmann::json::parse(std::ifstream(dir / "study.json"));
  std::map<std::string, nlohmann::json> rows;
  for (const auto& row : document["variants"]) rows[row["name"].get<std::string>()] = row;
  const auto price = [&](const std::string& name, bool reusable) {
    const auto& row = rows[name];
    const bool valid = row.is_object() && row["orbit_reached"] == true && (!reusable || row["landed"] == true) &&
                       row["price_per_flight"].is_number();
    return valid ? row["price_per_flight"].get<double>() : std::numeric_limits<double>::quiet_NaN();
  };
  study::SweepReport report;
  report.currency = money.currency();
  report.year = money.year();
  study::SweepSeries series{
      fmt::format("{} launches, re-optimised", parameters.total_launches), parameters.total_launches, {}, {}, {}};
  std::optional<int> break_even;
  for (double v : values) {
    const double reusable = price(point_name(swept->path, v), true);
    const double twin =
        price(swept->expendable_depends ? point_name(swept->path, v) + "_expendable" : "expendable", false);
    series.price_per_flight.push_back(reusable);
    series.expendable_price_per_flight.push_back(twin);
    series.reduction_pct.push_back(100.0 * (1.0 - reusable / twin));
    if (!break_even && reusable <= twin) break_even = static_cast<int>(std::lround(v));  // false when either is NaN
  }
  report.sweeps.push_back({swept->path, swept->axis_label, values, {series}});
  if (swept->path == "cost.first_stage_reuses") report.break_even_reuses[parameters.total_launches] = break_even;
  auto json = write_outputs(report, dir);
  json["reoptimized"] = true;
  json["campaigns"] = rows.size();
  std::ofstream(dir / "sweep.json") << json.dump(2) << '\n';
  if (o.json) {
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << fmt::format("srlv sweep --reoptimize: {} re-optimised over {} ({} campaigns), money in k {} (FY{})\n",
                             o.config_path, swept->path, rows.size(), report.currency, report.year);
    const auto money_text = [](double v) { return std::isnan(v) ? std::string("-") : fmt::format("{:.0f}", v); };
    for (std::size_t i = 0; i < values.size(); ++i)
      std::cout << fmt::format(
          "  {:>8g}: {:>10} (expendable twin {:>10}{})\n", values[i], money_text(series.price_per_flight[i]),
          money_text(series.expendable_price_per_flight[i]),
          std::isnan(series.reduction_pct[i]) ? std::string() : fmt::format(", {:+.1f} %", -series.reduction_pct[i]));
    std::cout << "  (-: that point's optimum does not reach the orbit or, reusable, does not land: see study.md)\n";
    print_break_even(report);
    std::cout << "results in " << dir.string() << " (the study's tables: study.md, study.csv, study.json)\n";
  }
  return status;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep",
                                 "Re-price a fixed reusable design and its expendable twin over reuses, launch rate, "
                                 "learning, recovery, refurbishment");
  cmd->add_option("--config", o->config_path,
                  "Config file of a fixed reusable design (e.g. a campaign's optimum.pbtxt); with --reoptimize, a "
                  "problem with free parameters")
      ->required();
  cmd->add_option("--out", o->out_dir, "Directory for sweep.json, the CSVs and the plots")->required();
  cmd->add_flag("--json", o->json, "Print sweep.json on stdout as well");
  auto* reoptimize =
      cmd->add_flag("--reoptimize", o->reoptimize,
                    "Re-optimise the problem (and its expendable twin) at each point: a study over the evaluator pool");
  // The study's options: only with --reoptimize (a fixed design is re-priced in this process).
  std::vector<std::string> swept;
  for (const auto& s : study::swept_parameters()) swept.push_back(s.path);
  cmd->add_option("--parameter", o->parameter,
                  "--reoptimize: the swept cost parameter (default cost.first_stage_reuses)")
      ->check(CLI::IsMember(swept))
      ->needs(reoptimize);
  cmd->add_option("--values", o->values, "--reoptimize: its values, comma-separated (default: the in-process sweep's)")
      ->delimiter(',')
      ->needs(reoptimize);
  cmd->add_flag("--resume", o->resume,
                "--reoptimize: continue the sweep in --out after an interruption (same arguments)")
      ->needs(reoptimize);
  cmd->add_option("--evaluators", o->study.evaluators,
                  "--reoptimize: evaluator processes on loopback DDS shared by the campaigns (default: one per core; "
                  "0: threads)")
      ->check(CLI::Range(0, 256))
      ->needs(reoptimize);
  wire::add_domain_option(*cmd, o->study.domain, "--reoptimize: DDS domain id")->needs(reoptimize);
  wire::add_security_option(*cmd, o->security_dir)->needs(reoptimize);
  add_threads_option(*cmd, o->study.threads)->needs(reoptimize);
  cmd->add_option("--generations", o->study.generations,
                  "--reoptimize: generations of every campaign (overrides the config's)")
      ->check(wire::kGenerations)
      ->needs(reoptimize);
  cmd->add_flag("--quiet", o->study.quiet, "--reoptimize: no progress view")->needs(reoptimize);
  cmd->callback([o] {
    wire::use_security_on_domain(o->security_dir, o->study.domain);
    const int status = o->reoptimize ? run_reoptimized_sweep(*o) : run_sweep(*o);
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
