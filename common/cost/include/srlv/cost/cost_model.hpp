#pragma once
// The life-cycle cost of a launch vehicle (thesis chapter 5, Appendix C; Drenthe's small-launcher
// model with TransCost factors, extended for reuse). All money in k EUR of 2015, the model's own
// unit; MoneyConverter turns it into the currency and year the user chose.
//
// Data flow: Vehicle -> cost items (element masses, Tables 5.1-5.2) -> theoretical first unit per
// item (CERs, Table 5.3) -> development (Eq. 5.4, C.1-C.5) and manufacturing with learning (Eq.
// 5.5-5.7; a reusable first stage's averaged over its flights) -> operations (Tables 5.5-5.6),
// recovery and refurbishment -> cost and price per flight (Eq. 5.9-5.10).

#include <vector>

#include "srlv/cost/cers.hpp"
#include "srlv/cost/cost_items.hpp"
#include "srlv/cost/cost_parameters.hpp"

namespace srlv {

// A cost and its bounds from the CERs' standard errors: every element at exp(-SE) and exp(+SE)
// of its estimate (fully correlated errors, the widest reading; thesis chapter 8's Eq. 8.1-8.2 are
// not in the specification). Elements without a standard error count at their estimate.
struct CostRange {
  double value = 0;
  double low = 0;
  double high = 0;
  CostRange& operator+=(const CostRange& o) {
    value += o.value;
    low += o.low;
    high += o.high;
    return *this;
  }
};

struct ItemCost {
  CostItem item;
  CostRange tfu;            // all units of the item on one vehicle, each at its first-unit cost
  CostRange development;    // with f0, without management and product assurance
  CostRange manufacturing;  // per flight, without management and product assurance
};

struct StageCost {
  CostRange tfu, development, manufacturing;
};

struct OperationsCost {  // per flight, Table 5.6
  double ground = 0;
  double propellant = 0;
  double flight_and_mission = 0;
  double transport = 0;
  double fees_and_insurance = 0;
  double indirect = 0;
  double total() const { return ground + propellant + flight_and_mission + transport + fees_and_insurance + indirect; }
};

struct CostBreakdown {
  CostConvention convention = CostConvention::corrected;  // which arithmetic priced it
  std::vector<ItemCost> items;
  std::vector<StageCost> stages;
  CostRange tfu;
  CostRange development;             // all of it, with management and product assurance
  double development_mpa = 0;        // of which M&PA
  double development_amortized = 0;  // per flight: development / total launches
  CostRange manufacturing;           // per flight, with M&PA
  double manufacturing_mpa = 0;
  OperationsCost operations;
  double recovery = 0;          // per flight
  double refurbishment = 0;     // per flight
  double cost_per_flight = 0;   // Eq. 5.9
  double price_per_flight = 0;  // Eq. 5.10
  double price_per_kg = 0;      // of payload
};

// One element's cost on one vehicle from its first-unit cost: the arithmetic price_vehicle applies to
// each cost item (development Eq. 5.4 and C.1-C.5; manufacturing Eq. 5.5-5.7, learning over the units
// built, a reusable first stage's averaged over its flights; refurbishment, section 5.1.4), k EUR of
// 2015, before the CERs' ranges.
struct ElementCost {
  double tfu = 0;          // all units of the element on one vehicle, each at its first-unit cost
  double development = 0;  // with the development factor, without M&PA
  double development_mpa = 0;
  double manufacturing = 0;  // per flight, without M&PA
  double manufacturing_mpa = 0;
  double refurbishment = 0;  // per flight, with M&PA (reusable elements)
};

class ElementPricer {
 public:
  // The elements of a vehicle of `stages` stages flown as `mode`; throws InputError for parameters
  // out of range (cost_parameter_problems). Keeps a reference to `parameters`.
  ElementPricer(const CostParameters& parameters, ReuseMode mode, std::size_t stages);
  // `units` identical units a vehicle, each of first-unit cost tfu_unit_keur; reusable: the units
  // are built for first_stage_reuses flights each (a reusable first stage's element).
  ElementCost operator()(double tfu_unit_keur, int units, bool reusable);

 private:
  double learning_of(int units, long vehicles);
  struct Series {
    int units;
    long vehicles;
    double learning;
  };
  const CostParameters& p_;
  ReuseMode mode_;
  double development_factor_, manufacturing_factor_;
  std::vector<Series>
      series_;  // most elements share a learning series (one unit a vehicle, one production run): each computed once
};

// What the operations cost of a flight depends on (Tables 5.5-5.6).
struct OperationsInputs {
  double gtow_kg = 0;     // M0
  double payload_kg = 0;  // P
  double stages = 0;      // N
  ReuseMode mode = ReuseMode::expendable;
  double propellant_keur = 0;  // the liquid propellants' cost per flight
};

// Operations per flight, k EUR of 2015 (under operations_not_converted: so that the output shows the
// k EUR figure in the output currency).
OperationsCost operations_per_flight(const OperationsInputs& inputs, const CostParameters& parameters);

// Throws InputError for parameters out of range (see check_cost_parameters).
CostBreakdown price_vehicle(const Vehicle& vehicle, const CostParameters& parameters, const CerTable& cers,
                            const PropellantCatalog& propellants);

// The reasons the parameters are out of range, empty when they are fine.
std::vector<std::string> cost_parameter_problems(const CostParameters& parameters);

// The expendable twin of a design: no reuse hardware, no reserved propellant (for the comparison of
// the thesis's Figure 7.10); the cost parameters stay the same.
VehicleDesign expendable_twin(const VehicleDesign& design);

}  // namespace srlv
