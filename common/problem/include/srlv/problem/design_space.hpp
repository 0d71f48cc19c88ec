#pragma once
// The design vector of a config: its free parameters (`{ min: .. max: .. }`), in the order they stand
// in the schema: stage by stage (chamber_pressure_bar, exit_pressure_bar, stage_diameter_m,
// exit_diameter_m, burn_time_s, coast_time_s, mixture_ratio, the pitch points), then the reuse
// block's (boostback_time_s, boostback_pitch_deg, yaw_deg, reentry_start_altitude_m,
// reentry_end_altitude_m, landing_burn_start_altitude_m, landing_downrange_m). `apply` sets the
// vector's values into the designs read once from the config (in SI units, as the readers convert
// them); `fill` writes them into a copy of the config as fixed parameters, for the results.

#include <string>
#include <vector>

#include "srlv/config/document.hpp"
#include "srlv/config/read_flight.hpp"
#include "srlv/optimization/algorithm.hpp"

namespace srlv::problem {

// What a candidate sets: the vehicle design and its flight inputs (mission, return plan, settings).
struct DesignInputs {
  VehicleDesign vehicle;
  config::FlightInputs flight;
  std::vector<bool> diameter_of_stage_below;  // per stage: no stage_diameter_m of its own (DESIGN.md)
};

enum class Scope {
  vehicle_and_ascent,  // the stages' parameters (loop 1 of section 6.2)
  return_trajectory,   // the reuse block's (loop 2)
  everything,          // both (the coupled mode)
};

class DesignSpace {
 public:
  // Throws ConfigError (file, line, field) for a free parameter without both bounds or with min > max.
  // Fields named in `solved` stay free (the flight model solves them, e.g. the landing-burn start).
  DesignSpace(const config::Document& doc, Scope scope, std::vector<std::string> solved = {});

  std::size_t size() const { return entries_.size(); }
  const optim::Bounds& bounds() const { return bounds_; }
  const std::vector<std::string>& names() const { return names_; }  // e.g. "stage[1].chamber_pressure_bar"

  // The config with the vector's values fixed in place of the free parameters it covers.
  config::Config fill(const config::Config& base, std::span<const double> x) const;

  // The vector's values set into a design read from the same config with its free parameters as
  // placeholders (FreeParameters::mid_range), converted as the readers convert them (bar to Pa, deg to
  // rad), so that the result equals reading `fill(base, x)`. An upper stage without a diameter of its
  // own takes the diameter of the stage below, as the reader gives it.
  void apply(std::span<const double> x, DesignInputs& design) const;

 private:
  // What a free parameter sets (the Stage and Reuse fields of config.proto that are Parameters).
  enum class Variable {
    chamber_pressure,
    exit_pressure,
    stage_diameter,
    exit_diameter,
    burn_time,
    coast_time,
    mixture_ratio,
    pitch,
    boostback_time,
    boostback_pitch,
    yaw,
    reentry_start_altitude,
    reentry_end_altitude,
    landing_burn_start_altitude,
    landing_downrange,
    velocity_reduction_time,
  };
  struct Entry {
    int stage;  // -1: the reuse block
    int field;  // field number in Stage or Reuse
    int index;  // repeated index, -1 for singular fields
    Variable variable;
  };
  static Variable variable_of(std::string_view field);
  std::vector<Entry> entries_;
  std::vector<std::string> names_;
  optim::Bounds bounds_;
};

}  // namespace srlv::problem
