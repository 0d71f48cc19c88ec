// srlv sweep --config DESIGN --out DIR [--json]: re-pricing sweeps of a fixed reusable design against
// its expendable twin (common/study/sweep.hpp), in this process: one CSV per sweep, the reuses x
// total launches grid, gnuplot plots (PNG and SVG) and sweep.json, which --json also prints.
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "load.hpp"
#include "srlv/config/read_cost.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/core/error.hpp"
#include "srlv/study/sweep.hpp"

namespace srlv::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string config_path, out_dir;
  bool json = false;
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
    sweeps.push_back({{"parameter", s.parameter}, {"axis_label", s.axis_label}, {"values", s.values}, {"series", series}});
  }
  nlohmann::json break_even = nlohmann::json::object();
  for (const auto& [total, n] : r.break_even_reuses) break_even[std::to_string(total)] = n ? nlohmann::json(*n) : nlohmann::json(nullptr);
  return {{"currency", r.currency},
          {"year", r.year},
          {"unit", fmt::format("k {} (FY{})", r.currency, r.year)},
          {"sweeps", sweeps},
          {"grid",
           {{"x_parameter", "cost.first_stage_reuses"},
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
      f << fmt::format(",price_per_flight_{0}_{1}_launches,expendable_price_per_flight_{0}_{1}_launches,reduction_pct_{1}_launches", money,
                       x.total_launches);
    f << '\n';
    for (std::size_t i = 0; i < s.values.size(); ++i) {
      f << fmt::format("{:.6g}", s.values[i]);
      for (const auto& x : s.series)
        f << fmt::format(",{:.6f},{:.6f},{:.4f}", x.price_per_flight[i], x.expendable_price_per_flight[i], x.reduction_pct[i]);
      f << '\n';
    }
  }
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
      gp += fmt::format("set output '{}.{}'\nset title 'Price per flight against {} ({})'\nset xlabel '{}'\nset ylabel 'price per flight [{}]'\n",
                        stem, ext, s.axis_label, s.parameter, s.axis_label, unit);
      std::string plot = "plot ";
      for (std::size_t k = 0; k < s.series.size(); ++k) {
        const auto c = 2 + 3 * k;
        plot += fmt::format("'{0}.csv' using 1:{1} skip 1 with linespoints lt {3} title 'reusable, {2}', "
                            "'{0}.csv' using 1:{4} skip 1 with lines lt {3} dt 2 title 'expendable twin, {2}'{5}",
                            stem, c, s.series[k].label, k + 1, c + 1, k + 1 < s.series.size() ? ", " : "\n");
      }
      gp += plot;
    }
    gp += fmt::format("set output 'reuses_x_total_launches.{}'\nset title 'Price per flight [{}]: first-stage reuses x total launches'\n", ext, unit);
    gp += "set xlabel 'flights of each first stage'\nset ylabel 'total launches'\nset key off\nset xrange [0.5:20.5]\nset ytics (";
    for (std::size_t k = 0; k < r.grid.total_launches.size(); ++k) gp += fmt::format("{}'{}' {}", k ? ", " : "", r.grid.total_launches[k], k);
    gp += fmt::format(")\nset cblabel 'price per flight [{}]'\n", unit);
    gp += "plot 'reuses_x_total_launches.dat' using 1:2:3 with image\nunset ytics\nset ytics\nset autoscale x\nset key outside right\n";
  }
  return gp;
}

int run_sweep(const SweepOptions& o) {
  const auto doc = load_config(o.config_path);
  const auto propellants = config::with_config_prices(*doc, PropellantCatalog::builtin());
  const auto design = config::read_vehicle_design(*doc, propellants);
  const auto parameters = config::read_cost_parameters(*doc);
  if (design.reuse.mode == ReuseMode::expendable)
    doc->fail({{"reuse"}, {"mode"}}, "is EXPENDABLE: a sweep compares a reusable design (RTLS or DRL) with its expendable twin");
  std::optional<study::Repricer> repricer;
  try {
    repricer.emplace(design, propellants, config::read_model_constants(*doc));
  } catch (const InputError& e) {
    std::cerr << "infeasible design: " << e.what() << '\n';
    return kExitFailure;
  }
  const auto report = study::run_sweeps(*repricer, parameters);
  const fs::path dir(o.out_dir);
  fs::create_directories(dir);
  const auto json = sweep_json(report);
  std::ofstream(dir / "sweep.json") << json.dump(2) << '\n';
  write_csvs(report, dir);
  {
    std::ofstream dat(dir / "reuses_x_total_launches.dat");  // the heat map's cells: reuses, row, price
    for (std::size_t k = 0; k < report.grid.total_launches.size(); ++k)
      for (std::size_t i = 0; i < report.grid.reuses.size(); ++i)
        dat << fmt::format("{},{},{:.6f}\n", report.grid.reuses[i], k, report.grid.price_per_flight[k][i]);
  }
  std::ofstream(dir / "sweep.gp") << gnuplot_script(report);
  const std::string command = fmt::format("cd '{}' && gnuplot sweep.gp", dir.string());
  if (std::system(command.c_str()) != 0) std::cerr << "warning: gnuplot failed: no plots (the CSVs and sweep.gp are there)\n";
  if (o.json) {
    std::cout << json.dump(2) << '\n';
  } else {
    std::cout << fmt::format("srlv sweep: {} re-pricings of {} and its expendable twin, money in k {} (FY{})\n", report.repricings, o.config_path,
                             report.currency, report.year);
    for (const auto& [total, n] : report.break_even_reuses)
      std::cout << fmt::format("  break-even over {:>3} launches: {}\n", total,
                               n ? fmt::format("{} flights of each first stage", *n) : std::string("never (reuse never pays)"));
    std::cout << "results in " << dir.string() << '\n';
  }
  return kExitOk;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepOptions>();
  auto* cmd = app.add_subcommand("sweep", "Re-price a fixed reusable design and its expendable twin over reuses, launch rate, learning, recovery, refurbishment");
  cmd->add_option("--config", o->config_path, "Config file of a fixed reusable design (e.g. a campaign's optimum.pbtxt)")->required();
  cmd->add_option("--out", o->out_dir, "Directory for sweep.json, the CSVs and the plots")->required();
  cmd->add_flag("--json", o->json, "Print sweep.json on stdout as well");
  cmd->callback([o] {
    const int status = run_sweep(*o);
    if (status != kExitOk) throw CLI::RuntimeError(status);
  });
}

}  // namespace srlv::cli
