#include "srlv/study/sweep.hpp"

#include <cmath>

#include "srlv/core/error.hpp"

namespace srlv::study {
namespace {

Vehicle built(const VehicleDesign& design, const PropellantCatalog& propellants, const VehicleModelConstants& constants,
              const char* what) {
  auto v = build_vehicle(design, propellants, constants);
  if (!v.feasible()) throw InputError(std::string(what) + " cannot be built: " + v.reason());
  return std::move(v.value());
}

const VehicleDesign& reusable(const VehicleDesign& design) {
  if (design.reuse.mode == ReuseMode::expendable)
    throw InputError(
        "the design is expendable: a sweep compares a reusable design (reuse.mode RTLS or DRL) with its expendable "
        "twin");
  return design;
}

// The values lo, lo + step, ..., hi (inclusive, rounded to the step's grid).
std::vector<double> range(double lo, double hi, double step) {
  std::vector<double> out;
  const long n = std::lround((hi - lo) / step);
  for (long k = 0; k <= n; ++k) out.push_back(lo + step * static_cast<double>(k));
  return out;
}

// Sets the swept parameter `path` of the cost parameters to `v`.
void set_swept(CostParameters& p, const std::string& path, double v) {
  if (path == "cost.first_stage_reuses")
    p.first_stage_reuses = static_cast<int>(std::lround(v));
  else if (path == "cost.launches_per_year")
    p.launches_per_year = v;
  else if (path == "cost.learning_factor")
    p.learning_factor = v;
  else if (path == "cost.recovery_fraction")
    p.recovery_fraction = v;
  else if (path == "cost.refurbishment_fraction")
    p.refurbishment_fraction = v;
  else
    throw InputError("no swept cost parameter is named " + path);
}

}  // namespace

const std::vector<SweptParameter>& swept_parameters() {
  static const std::vector<SweptParameter> parameters{{.path = "cost.first_stage_reuses",
                                                       .axis_label = "flights of each first stage",
                                                       .values = range(1, 20, 1),
                                                       .per_programme = true,
                                                       .expendable_depends = false},
                                                      {.path = "cost.launches_per_year",
                                                       .axis_label = "launches per year",
                                                       .values = range(1, 50, 1),
                                                       .per_programme = true,
                                                       .expendable_depends = true},
                                                      {.path = "cost.learning_factor",
                                                       .axis_label = "learning factor",
                                                       .values = range(0.75, 0.95, 0.01),
                                                       .per_programme = false,
                                                       .expendable_depends = true},
                                                      {.path = "cost.recovery_fraction",
                                                       .axis_label = "recovery [fraction of operations]",
                                                       .values = range(0, 0.5, 0.025),
                                                       .per_programme = false,
                                                       .expendable_depends = false},
                                                      {.path = "cost.refurbishment_fraction",
                                                       .axis_label = "refurbishment [fraction of manufacturing]",
                                                       .values = range(0, 0.5, 0.025),
                                                       .per_programme = false,
                                                       .expendable_depends = false}};
  return parameters;
}

const SweptParameter* find_swept_parameter(const std::string& path) {
  for (const auto& s : swept_parameters())
    if (s.path == path) return &s;
  return nullptr;
}

Repricer::Repricer(const VehicleDesign& design, const PropellantCatalog& propellants,
                   const VehicleModelConstants& constants)
    : propellants_(propellants),
      cers_(CerTable::builtin()),
      vehicle_(built(reusable(design), propellants, constants, "the design")),
      twin_(built(expendable_twin(design), propellants, constants, "the expendable twin")) {}

CostBreakdown Repricer::price(const CostParameters& parameters) const {
  return price_vehicle(vehicle_, parameters, cers_, propellants_);
}

CostBreakdown Repricer::twin_price(const CostParameters& parameters) const {
  auto p = parameters;
  p.recovery_fraction.reset();
  p.refurbishment_fraction.reset();
  return price_vehicle(twin_, p, cers_, propellants_);
}

std::optional<int> break_even_reuses(const Repricer& repricer, CostParameters base) {
  const double twin = repricer.twin_price(base).price_per_flight;
  for (int n = 1; n <= base.total_launches; ++n) {
    base.first_stage_reuses = n;
    if (repricer.price(base).price_per_flight <= twin) return n;
  }
  return std::nullopt;
}

SweepReport run_sweeps(const Repricer& repricer, const CostParameters& base) {
  const MoneyConverter money(base.currency, base.year);
  SweepReport report;
  report.currency = money.currency();
  report.year = money.year();
  const auto out = [&](double keur2015) { return money.from_keur2015(keur2015); };
  // One series: the reusable design and its twin at each value of a parameter.
  const auto series = [&](const std::string& label, CostParameters p, const std::vector<double>& values, auto set) {
    SweepSeries s{label, p.total_launches, {}, {}, {}};
    for (double v : values) {
      set(p, v);
      const double reusable = repricer.price(p).price_per_flight, twin = repricer.twin_price(p).price_per_flight;
      report.repricings += 2;
      s.price_per_flight.push_back(out(reusable));
      s.expendable_price_per_flight.push_back(out(twin));
      s.reduction_pct.push_back(100.0 * (1.0 - reusable / twin));
    }
    return s;
  };
  const std::vector<int> programmes{50, 100, 200};
  for (const auto& swept : swept_parameters()) {
    Sweep sweep{swept.path, swept.axis_label, swept.values, {}};
    const auto set = [&](CostParameters& p, double v) { set_swept(p, swept.path, v); };
    if (swept.per_programme) {
      for (int total : programmes) {
        auto p = base;
        p.total_launches = total;
        sweep.series.push_back(series(std::to_string(total) + " launches", p, sweep.values, set));
      }
    } else {
      sweep.series.push_back(series(std::to_string(base.total_launches) + " launches", base, sweep.values, set));
    }
    report.sweeps.push_back(std::move(sweep));
  }

  auto& grid = report.grid;
  for (int n = 1; n <= 20; ++n) grid.reuses.push_back(n);
  grid.total_launches = {25, 50, 75, 100, 150, 200, 300, 400};
  for (int total : grid.total_launches) {
    auto p = base;
    p.total_launches = total;
    std::vector<double> row;
    for (int n : grid.reuses) {
      p.first_stage_reuses = n;
      row.push_back(out(repricer.price(p).price_per_flight));
      ++report.repricings;
    }
    grid.price_per_flight.push_back(std::move(row));
    grid.expendable_price_per_flight.push_back(out(repricer.twin_price(p).price_per_flight));
    ++report.repricings;
  }
  for (int total : programmes) {
    auto p = base;
    p.total_launches = total;
    report.break_even_reuses[total] = break_even_reuses(repricer, p);
  }
  return report;
}

}  // namespace srlv::study
