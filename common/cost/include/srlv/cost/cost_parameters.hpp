#pragma once
// Every factor, rate and price of the cost model (thesis chapter 5), with its default and source.
// The config's `cost` block overrides any of them. Factors whose default depends on the reuse mode
// are optional: unset, they take the mode's default (f1, vehicle complexity, recovery, refurbishment).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "srlv/vehicle/design.hpp"

namespace srlv {

enum class LearningMode {
  average,  // manufacturing per flight is the mean over the units built (Tables 5.10-5.11 "average unit cost")
  nth,      // the cost of the last unit built (Eq. 5.9's C_man,n)
};

// Which arithmetic prices a design. Both share one model; they differ only in the switches of
// ConventionSwitches (README, "The cost conventions", lists them side by side).
enum class CostConvention {
  corrected,  // the default: the thesis's model with its arithmetic slips removed
  thesis,     // the thesis's published arithmetic, to reproduce and compare its tables
};

std::string_view convention_name(CostConvention c);  // "CORRECTED", "THESIS"

// The points on which the conventions differ, each a fact about the thesis's published numbers
// (issue 9, reconstructed from its chapter-7 results and Table 5.11). THESIS turns all of them on.
struct ConventionSwitches {
  // Avionics, electrical power, payload adapter, fairing and the equipment-bay structure priced with
  // the first stage (and, when it is reusable, amortised over its flights with it). Off: priced as
  // the expendable hardware of the top stage, built for every flight.
  bool vehicle_items_with_first_stage = false;
  // A reusable first stage's manufacturing divided by its flights twice (Table 5.11: 26 448 k EUR over
  // 25 units, / 4^2 gives its 2 074). Off: divided once.
  bool reused_stage_divided_twice = false;
  // Refurbishment of the last first stage built (its unit cost, not the mean over the units built)
  // per flight: what the thesis's results show. Off: of the average unit cost (section 5.1.4).
  bool refurbishment_of_last_unit = false;
  // f0 = 1.04^2 whatever the number of stages, as the thesis's development/TFU ratios imply (its
  // three-stage Pegasus XL; two-stage vehicles are the same either way). Off: 1.04^N, section 5.1.2.
  bool f0_of_two_stages = false;
  // Flight and mission operations with Q_N = 0.4 for the whole vehicle, not 0.4 per stage (Table
  // 5.5 prints 0.4N; the thesis's chapter-7 operations totals come out with 0.4).
  bool vehicle_complexity_not_per_stage = false;
  // Operations published in k EUR of 2015 under a k$ (FY2018) label: the operations cost is taken to
  // be in the output currency already, not converted (the thesis's chapter-7 totals).
  bool operations_not_converted = false;
};

ConventionSwitches switches_for(CostConvention c);

// The switches with what each does under THESIS and under CORRECTED, for reports.
struct ConventionDifference {
  std::string_view name;       // e.g. "reused_stage_divided_twice"
  std::string_view thesis;     // what THESIS does
  std::string_view corrected;  // what CORRECTED does
  bool ConventionSwitches::*flag;
};
const std::vector<ConventionDifference>& convention_differences();

struct TransCostFactors {
  std::optional<double> f1;  // technical development: 1.0 expendable, 1.2 reusable (section 5.1.2)
  double f3 = 1.0;           // team experience (section 5.1.2)
  double f8 = 1.0;           // country productivity, Table 5.5
  double fc = 0.7;           // assembly and integration: Table 5.5's range 0.7-0.85; 0.7 is the thesis's nominal (its
                             // sensitivity analysis varies "f_c 0.7 + 0.3"; its chapter-7 operations come out with it)
  double fv = 0.8;           // launch vehicle type, Table 5.5
  double f10_development = 0.8;     // cost engineering, section 5.1.2
  double f10_manufacturing = 0.8;   // section 5.1.3
  double f11_development = 0.5;     // commercial venture, section 5.1.2
  double f11_manufacturing = 0.55;  // section 5.1.3
  double f11_operations = 0.5;      // Table 5.5
};

struct CostParameters {
  double launches_per_year = 20;             // thesis section 6.4 (nominal)
  int total_launches = 100;                  // section 6.4; development is amortised over them
  int first_stage_reuses = 10;               // flights of each reusable first stage, section 6.4
  double learning_factor = 0.9;              // p of Eq. 5.5 (Drenthe), manufacturing and operations
  double development_learning_factor = 0.9;  // L_d of Eq. C.5 over a stage's identical units (Drenthe)
  LearningMode learning_mode = LearningMode::average;
  TransCostFactors transcost;

  // Development (Table 5.4, Appendix C)
  double management_product_assurance = 0.0525;  // M/PA %, Table 5.4
  double profit_retention_factor = 0.9695;       // c_p, Table 5.4 (Koelle)
  double design_development_t1 = 3.0;            // DD of Eq. C.3
  double system_test_hardware_t1 = 3.1;          // STH of Eq. C.5

  // Operations (Tables 5.5, 5.6)
  double work_year_eur = 301200;                       // W, EUR per work-year of 2015 (Table 5.5, DESIGN.md errata)
  std::optional<double> vehicle_complexity_per_stage;  // Q_N / N: 0.4 expendable, 0.7 reusable (Table 5.5)
  double public_damage_insurance_keur = 100;           // I, Table 5.5
  double launch_site_fee_keur = 1220;                  // F, Table 5.5
  double payload_charge_eur_per_kg = 5.51;             // c_PL, Table 5.5
  double transport_eur_per_kg = 5.365;                 // T_S, Table 5.5
  double subcontracted_share = 0.2;                    // S, Table 5.5

  // Reuse (section 5.1.4)
  std::optional<double> recovery_fraction;       // of operations cost: DRL 0.5, RTLS 0 (chapter 7)
  std::optional<double> refurbishment_fraction;  // of the average manufacturing cost: 0.5 (section 5.1.4)

  double profit_margin = 0.08;  // Eq. 5.10

  // Avionics mass split over its cost elements (Table 5.2: comms, data handling, GNC, harness). The
  // thesis's avionics relation (Eq. 3.32) gives one mass; no source splits it, so equal shares.
  double avionics_share_comms = 0.25;
  double avionics_share_data_handling = 0.25;
  double avionics_share_gnc = 0.25;
  double avionics_share_harness = 0.25;

  std::string currency = "USD";  // output currency and year (default: as the thesis's tables)
  int year = 2018;

  CostConvention convention = CostConvention::corrected;
  std::optional<ConventionSwitches>
      switches_override;  // one switch at a time (tests, studies); unset: the convention's
  ConventionSwitches switches() const { return switches_override.value_or(switches_for(convention)); }

  double f1_for(ReuseMode mode) const { return transcost.f1.value_or(mode == ReuseMode::expendable ? 1.0 : 1.2); }
  double complexity_per_stage_for(ReuseMode mode) const {
    return vehicle_complexity_per_stage.value_or(mode == ReuseMode::expendable ? 0.4 : 0.7);
  }
  double recovery_fraction_for(ReuseMode mode) const {
    return recovery_fraction.value_or(mode == ReuseMode::drl ? 0.5 : 0.0);
  }
  double refurbishment_fraction_for(ReuseMode mode) const {
    return refurbishment_fraction.value_or(mode == ReuseMode::expendable ? 0.0 : 0.5);
  }
  // Reusable first stages built over the programme.
  int first_stages_built(ReuseMode mode) const {
    return mode == ReuseMode::expendable ? total_launches
                                         : (total_launches + first_stage_reuses - 1) / first_stage_reuses;
  }
};

}  // namespace srlv
