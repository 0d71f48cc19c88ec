#pragma once
// What `srlv sensitivity` and `srlv montecarlo` share: the uncertain parameters of a design
// (the config's `sensitivity` block, or the default set with the physical changes taken from the
// model's own validation errors) and the evaluation of a design with some of its config fields set
// (vehicle, cost and, when asked, the flight to orbit and back).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "srlv/config/document.hpp"
#include "srlv/cost/cers.hpp"
#include "srlv/cost/cost_model.hpp"
#include "srlv/uncertainty/uncertainty.hpp"
#include "srlv/vehicle/vehicle.hpp"

namespace srlv::uncertainty {

// The validation errors the default physical changes come from (srlv validate vehicle), as fractions.
struct ValidationErrors {
  double vacuum_thrust = 0;     // the largest |ours / actual - 1| of the engines (Table 3.4, 3.3 for solids)
  double isp = 0;               // the same for the vacuum Isp
  double stage_length = 0;      // the mean absolute error E (Eq. 3.36) of the stage lengths, Table 3.10
  double stage_inert_mass = 0;  // E of the stage inert masses, Table 3.10
};
ValidationErrors validation_errors(bool liquid, bool solid);

// A parameter with where it comes from (for errors: the line of its block, 0 for the default set).
struct ParameterSource {
  UncertainParameter parameter;
  int line = 0;
};

// The config's `sensitivity { parameter { ... } }` or, without one, the default set of issue 12 for
// this design; nominal values from the config or, where it leaves them unset, the model's defaults.
// Bad input (a path that names no number, a change that is not positive) is a ConfigError at its line.
std::vector<ParameterSource> uncertain_parameters(const config::Document& doc);

// The result of one evaluation; NaN and false where the design could not be built or flown.
struct DesignOutcome {
  bool built = false;
  std::string reason;  // why not built, or why the orbit or landing failed
  double gtow_kg = std::numeric_limits<double>::quiet_NaN();
  double price_per_flight = std::numeric_limits<double>::quiet_NaN();  // k of the config's currency
  bool flown = false;
  bool orbit_reached = false;
  std::optional<bool> landed;  // reusable designs only
  std::optional<Vehicle> vehicle;
  std::optional<CostBreakdown> cost;
};

// Builds, prices and (fly) flies the design of `doc` with the CERs given.
DesignOutcome evaluate_design(const config::Document& doc, const CerTable& cers, bool fly);

// The config with the parameters at `values` (ConfigError at the parameter's line when a value is
// refused by the reader, e.g. a fraction above 1).
config::Config with_values(const config::Config& base, const std::vector<ParameterSource>& parameters,
                           const std::vector<double>& values, const std::string& file);

// Does the vehicle depend on any of the parameters (anything outside the cost block)?
bool vehicle_depends_on(const std::vector<ParameterSource>& parameters);

}  // namespace srlv::uncertainty
