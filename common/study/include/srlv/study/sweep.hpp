#pragma once
// Re-pricing sweeps of a fixed design against its expendable twin (issue 11, `srlv sweep`): the price
// per flight as the cost parameters the vehicle does not depend on vary (first-stage reuses, launch
// rate, total launches, learning, recovery, refurbishment). The vehicles are built once; every
// point is one cost-model evaluation (microseconds). Pure: no files, no threads.
//
// The expendable twin is the same design with reuse mode EXPENDABLE (expendable_twin of
// srlv/cost): the same stages and propellant loads, no reuse hardware, no reserved propellant. It is
// priced with the reusable point's cost parameters except recovery and refurbishment, which an
// expendable vehicle does not have (its recovery_fraction and refurbishment_fraction cleared, so the
// mode's defaults, zero, apply); f1 and the vehicle complexity take the expendable mode's defaults
// unless the config sets them.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "srlv/cost/cers.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/cost/money.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv::study {

// One design and its twin, built once, re-priced at will. Money in k EUR of 2015 (the cost model's unit).
class Repricer {
 public:
  // Throws InputError when the design is expendable (no twin to compare with) or cannot be built.
  Repricer(const VehicleDesign& design, const PropellantCatalog& propellants, const VehicleModelConstants& constants);
  CostBreakdown price(const CostParameters& parameters) const;
  CostBreakdown twin_price(const CostParameters& parameters) const;  // recovery and refurbishment cleared
  const Vehicle& vehicle() const { return vehicle_; }
  const Vehicle& twin() const { return twin_; }

 private:
  PropellantCatalog propellants_;
  CerTable cers_;
  Vehicle vehicle_, twin_;
};

struct SweepSeries {
  std::string label;
  int total_launches = 0;
  std::vector<double> price_per_flight;             // the reusable design, output currency
  std::vector<double> expendable_price_per_flight;  // its twin
  std::vector<double> reduction_pct;                // 100 (1 - reusable / twin)
};

struct Sweep {
  std::string parameter;   // the config field swept, e.g. "cost.first_stage_reuses"
  std::string axis_label;  // with its unit, for plots
  std::vector<double> values;
  std::vector<SweepSeries> series;
};

// The price per flight over first-stage reuses (columns) and total launches (rows).
struct ReuseGrid {
  std::vector<int> reuses, total_launches;
  std::vector<std::vector<double>> price_per_flight;  // [total launches][reuses]
  std::vector<double> expendable_price_per_flight;    // per total launches
};

struct SweepReport {
  std::string currency;
  int year = 0;
  std::vector<Sweep> sweeps;
  ReuseGrid grid;
  // Per total launches: the fewest flights of each first stage (1 .. total launches) at which the
  // reusable design's price per flight is at most its twin's; empty when none is.
  std::map<int, std::optional<int>> break_even_reuses;
  long repricings = 0;  // cost-model evaluations made
};

// A cost parameter the sweeps vary: its config path, its axis label (with its unit), the values
// the in-process sweep takes, whether it is swept for each of 50, 100 and 200 total launches (or at
// the design's own), and whether an expendable vehicle's price depends on it (the flights of each
// first stage, recovery and refurbishment do not: an expendable has none of them).
struct SweptParameter {
  std::string path;
  std::string axis_label;
  std::vector<double> values;
  bool per_programme = false;
  bool expendable_depends = true;
};

// The one-parameter sweeps of run_sweeps, in its order: first-stage reuses 1-20, launches per year
// 1-50, learning factor 0.75-0.95, recovery and refurbishment 0-50 %.
const std::vector<SweptParameter>& swept_parameters();

// The swept parameter named `path` (e.g. "cost.first_stage_reuses"), or null.
const SweptParameter* find_swept_parameter(const std::string& path);

// The sweeps around `base` (the design's own cost parameters): reuses 1-20 and launches per
// year 1-50 for 50/100/200 total launches, learning factor 0.75-0.95, recovery 0-50 % of
// operations, refurbishment 0-50 % of manufacturing, and the reuses x total launches grid.
SweepReport run_sweeps(const Repricer& repricer, const CostParameters& base);

// The fewest reuses (1 .. base.total_launches) at which the reusable price is at most the twin's.
std::optional<int> break_even_reuses(const Repricer& repricer, CostParameters base);

}  // namespace srlv::study
