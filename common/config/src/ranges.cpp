#include "srlv/config/ranges.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "srlv/config/document.hpp"

namespace srlv::config {
namespace {

using google::protobuf::FieldDescriptor;
using google::protobuf::Message;
using google::protobuf::Reflection;

constexpr double kInt32Max = std::numeric_limits<std::int32_t>::max();
constexpr double kUint64Max = 18446744073709551615.0;  // 2^64 - 1 rounds to 2^64 as a double: every uint64 fits
constexpr bool kOpen = true;

// Bounds are of three kinds (the `why` column): physical (a latitude, a fraction, an angle), the
// validity of a model (a nozzle that expands, a positive density), or a sane limit that keeps a
// budget or a programme finite and its arithmetic exact (a campaign's generations, a programme's
// launches: products of them stay far below 2^53 and 2^31). A quantity the models divide by has a
// small positive minimum rather than an open 0 (a 4.9e-324 m nozzle passes `> 0` and prices at
// NaN). The defaults of the models (with their sources, in the C++ structs) all lie inside.
constexpr FieldRange kRanges[] = {
    // Parameter: a design variable, fixed or free; the range of the field that holds it applies.
    {"Parameter.value", -1e9, 1e9, false, false, "finite design values"},
    {"Parameter.min", -1e9, 1e9, false, false, "finite design bounds"},
    {"Parameter.max", -1e9, 1e9, false, false, "finite design bounds"},

    {"LaunchSite.latitude_deg", -90, 90, false, false, "a latitude"},
    {"LaunchSite.longitude_deg", -360, 360, false, false, "a longitude, either sign"},
    {"LaunchSite.altitude_m", -1000, 10000, false, false, "above the Dead Sea shore, below any mountain"},
    {"Throttle.fraction", 0.01, 1, false, false, "of full thrust"},
    {"Throttle.from_altitude_m", -1000, 1e6, false, false, "within the ascent"},
    {"Throttle.to_altitude_m", -1000, 1e6, false, false, "within the ascent"},
    {"TargetOrbit.altitude_m", 1000, 1e8, false, false, "an Earth orbit (GEO is 3.6e7 m)"},
    {"TargetOrbit.inclination_deg", 0, 180, false, false, "an inclination"},
    {"TargetOrbit.max_eccentricity", 0, 1, false, kOpen, "a closed orbit"},
    {"TargetOrbit.altitude_tolerance", 1e-6, 1, false, kOpen, "a fraction of altitude_m"},
    {"TargetOrbit.inclination_tolerance_deg", 1e-6, 180, false, false, "an angle between inclinations"},
    {"Mission.payload_mass_kg", 0.001, 1e6, false, false, "a payload (small launchers: hundreds of kg)"},
    {"Mission.launch_azimuth_deg", -360, 360, false, false, "a heading, either sign"},
    {"Mission.initial_flight_path_angle_deg", 0.01, 90, false, false, "upwards, at most vertical"},
    {"Mission.initial_speed_mps", 0, 1000, false, false, "the speed at lift-off"},
    {"Mission.fairing_jettison_time_s", 0, 1e5, false, false, "a time of the flight"},

    {"Stage.engines", 1, 64, false, false, "engines of a stage (Electron: 9)"},
    {"Stage.chamber_pressure_bar", 0.1, 1000, false, false, "a pressure (the propellant's data narrows it)"},
    {"Stage.exit_pressure_bar", 1e-6, 1000, false, false, "a pressure (below the chamber's)"},
    {"Stage.stage_diameter_m", 0.01, 100, false, false, "a length"},
    {"Stage.exit_diameter_m", 0.001, 100, false, false, "a length"},
    {"Stage.burn_time_s", 0.01, 1e5, false, false, "a burn"},
    {"Stage.coast_time_s", 0, 1e5, false, false, "a coast"},
    {"Stage.mixture_ratio", 0.01, 100, false, false, "O/F (the propellant's data narrows it)"},
    {"Stage.pitch_deg", -360, 360, false, false, "an angle"},

    {"Reuse.reserved_propellant_fraction", 0, 1, false, kOpen, "of the first stage's propellant"},
    {"Reuse.hardware_mass_fraction", 0, 1, false, kOpen, "of the first stage's inert mass"},
    {"Reuse.boostback_engines", 1, 64, false, false, "engines of a stage"},
    {"Reuse.reentry_engines", 1, 64, false, false, "engines of a stage"},
    {"Reuse.landing_engines", 1, 64, false, false, "engines of a stage"},
    {"Reuse.min_throttle", 0, 1, false, false, "of full thrust"},
    {"Reuse.max_throttle", 0.01, 1, false, false, "of full thrust"},
    {"Reuse.boostback_time_s", 0, 1e4, false, false, "a burn"},
    {"Reuse.boostback_pitch_deg", -360, 360, false, false, "an angle"},
    {"Reuse.yaw_deg", -360, 360, false, false, "an angle"},
    {"Reuse.reentry_start_altitude_m", 0, 1e6, false, false, "within the return"},
    {"Reuse.reentry_end_altitude_m", 0, 1e6, false, false, "within the return"},
    {"Reuse.landing_burn_start_altitude_m", 0, 1e6, false, false, "within the return"},
    {"Reuse.landing_downrange_m", -1e7, 1e7, false, false, "a distance on the Earth (a quarter meridian is 1e7 m)"},
    {"Reuse.velocity_reduction_time_s", 0, 1e4, false, false, "a burn"},
    {"Reuse.reentry_target_speed_mps", 0.01, 1e4, false, false, "a speed below orbital"},

    {"TransCost.f1", 0.001, 100, false, false, "a TransCost factor (Koelle: about 0.3 to 2)"},
    {"TransCost.f3", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.f8", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.fc", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.fv", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.f10_development", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.f10_manufacturing", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.f11_development", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.f11_manufacturing", 0.001, 100, false, false, "a TransCost factor"},
    {"TransCost.f11_operations", 0.001, 100, false, false, "a TransCost factor"},
    {"PropellantPrice.fuel_eur_per_kg", 0, 1e6, false, false, "a price"},
    {"PropellantPrice.oxidizer_eur_per_kg", 0, 1e6, false, false, "a price"},
    {"Cost.launches_per_year", 0.01, 1000, false, false, "a launch rate"},
    {"Cost.total_launches", 1, 1e6, false, false, "a programme (sane maximum: sums over launches stay exact)"},
    {"Cost.first_stage_reuses", 1, 1e6, false, false, "flights of a stage (at most total_launches)"},
    {"Cost.learning_factor", 0.01, 1, false, false, "a Wright learning factor"},
    {"Cost.year", 1, 9999, false, false, "a calendar year (the money tables narrow it)"},
    {"Cost.recovery_fraction", 0, 100, false, false, "of operations cost"},
    {"Cost.refurbishment_fraction", 0, 100, false, false, "of the average manufacturing cost"},
    {"Cost.development_learning_factor", 0.01, 1, false, false, "a Wright learning factor"},
    {"Cost.management_product_assurance", 0, 1, false, false, "a share"},
    {"Cost.profit_retention_factor", 0.01, 10, false, false, "a factor (Koelle: 0.9695)"},
    {"Cost.design_development_t1", 0, 1e6, false, false, "work-years of a first unit"},
    {"Cost.system_test_hardware_t1", 0, 1e6, false, false, "units of a first unit"},
    {"Cost.work_year_eur", 1, 1e9, false, false, "a work-year's cost"},
    {"Cost.vehicle_complexity_per_stage", 0.01, 100, false, false, "a complexity factor"},
    {"Cost.public_damage_insurance_keur", 0, 1e9, false, false, "money per launch"},
    {"Cost.launch_site_fee_keur", 0, 1e9, false, false, "money per launch"},
    {"Cost.payload_charge_eur_per_kg", 0, 1e9, false, false, "a price"},
    {"Cost.transport_eur_per_kg", 0, 1e9, false, false, "a price"},
    {"Cost.subcontracted_share", 0, 1, false, false, "a share"},
    {"Cost.profit_margin", 0, 100, false, false, "a margin"},
    {"Cost.avionics_share_comms", 0, 1, false, false, "a share"},
    {"Cost.avionics_share_data_handling", 0, 1, false, false, "a share"},
    {"Cost.avionics_share_gnc", 0, 1, false, false, "a share"},
    {"Cost.avionics_share_harness", 0, 1, false, false, "a share"},

    {"PathConstraints.max_dynamic_pressure_Pa", 0, 1e8, false, false, "a pressure (0: no limit)"},
    {"PathConstraints.max_axial_acceleration_g", 0, 1000, false, false, "an acceleration (0: no limit)"},
    {"PathConstraints.max_angle_of_attack_deg", 0, 180, false, false, "an angle (0: no limit)"},
    {"PathConstraints.max_heat_flux_W_per_m2", 0, 1e9, false, false, "a heat flux (0: no limit)"},
    {"Flight.relative_tolerance", 1e-14, 1e-2, false, kOpen, "an integrator tolerance"},
    {"Flight.grid_fin_axial_coefficient", 0, 10, false, false, "a force coefficient (Falcon 9's fins: about 1)"},
    {"Flight.retro_propulsion_drag_floor", 0, 1, false, false, "a fraction of the drag"},
    {"Flight.separation_pressure_ratio", 0, 1, kOpen, kOpen,
     "a ratio of pressures (Summerfield: 0.4; Sutton and Biblarz: 0.25 to 0.4)"},

    {"Optimizer.islands", 1, 256, false, false, "a campaign budget"},
    {"Optimizer.population", 5, 10000, false, false, "DE needs 5 members; a campaign budget"},
    {"Optimizer.generations", 1, 1e7, false, false, "a campaign budget"},
    {"Optimizer.seed", 0, kUint64Max, false, false, "any seed"},
    {"Optimizer.migration_interval", 1, 1e7, false, false, "generations"},
    {"Optimizer.F", 0, 2, kOpen, false, "DE's scale factor (Storn and Price: (0, 2])"},
    {"Optimizer.CR", 0, 1, false, false, "DE's crossover probability"},
    {"Optimizer.max_evaluations", 0, 1e12, false, false, "a campaign budget (0: none)"},
    {"Optimizer.stagnation_generations", 0, 1e7, false, false, "generations (0: none)"},
    {"Optimizer.target_fitness", -1e15, 1e15, false, false, "a price or a mass"},
    {"Optimizer.max_lh2_expansion_ratio", 1, 1e6, false, false, "an area ratio"},
    {"ReuseOptimizer.memory_size", 2, 100000, false, false, "a harmony memory"},
    {"ReuseOptimizer.improvisations", 1, 1e8, false, false, "a campaign budget"},
    {"ReuseOptimizer.batch", 1, 100000, false, false, "improvisations per step"},
    {"ReuseOptimizer.hmcr", 0, 1, false, false, "a probability"},
    {"ReuseOptimizer.par_min", 0, 1, false, false, "a probability"},
    {"ReuseOptimizer.par_max", 0, 1, false, false, "a probability"},
    {"ReuseOptimizer.bw_min", 0, 1e6, kOpen, false, "a bandwidth"},
    {"ReuseOptimizer.bw_max", 0, 1e6, kOpen, false, "a bandwidth"},
    {"ReuseOptimizer.seed", 0, kUint64Max, false, false, "any seed"},
    {"Service.result_deadline_s", 0.01, 86400, false, false, "a deadline, at most a day"},
    {"Service.evaluator_wait_s", 0.1, 7 * 86400.0, false, false, "a wait, at most a week"},

    {"PropulsionConstants.xi_liquid", 0.01, 2, false, false, "a thrust correction (thesis section 3.5: about 0.95)"},
    {"PropulsionConstants.xi_solid", 0.01, 2, false, false, "a thrust correction"},
    {"PropulsionConstants.unused_propellant_fraction", 0, 1, false, kOpen, "a fraction"},
    {"PropulsionConstants.sliver_fraction", 0, 1, false, kOpen, "a fraction"},
    {"SolidStageConstants.fill_factor", 0.01, 1, false, false, "a fraction"},
    {"SolidStageConstants.propellant_diameter_fraction", 0.01, 1, false, false, "a fraction"},
    {"SolidStageConstants.insulation_thickness_m", 1e-6, 1, false, false, "a thickness"},
    {"SolidStageConstants.insulation_density_kg_per_m3", 1, 1e5, false, false, "a density (osmium: 22 590)"},
    {"SolidStageConstants.wall_safety_factor", 0.1, 100, false, false, "a safety factor"},
    {"SolidStageConstants.case_density_kg_per_m3", 1, 1e5, false, false, "a density"},
    {"SolidStageConstants.case_allowable_stress_Pa", 1e3, 1e11, false, false, "a stress (steels: about 1e9)"},
    {"SolidStageConstants.convergent_half_angle_deg", 0.1, 90, false, kOpen, "a cone's half angle"},
    {"SolidStageConstants.divergent_half_angle_deg", 0.1, 90, false, kOpen, "a cone's half angle"},
    {"SolidStageConstants.throat_curvature_radius_ratio", 0.01, 100, false, false, "a ratio"},
    {"SolidStageConstants.bell_length_fraction", 0.01, 10, false, false, "a fraction of a cone's length"},
    {"SolidStageConstants.nozzle_areal_density_kg_per_m2", 1e-3, 1e5, false, false, "an areal density"},
    {"SolidStageConstants.igniter_mass_fraction", 1e-6, 1, false, kOpen, "a fraction"},
    {"SolidStageConstants.inert_mass_correction", 0.01, 100, false, false, "a factor"},
    {"LiquidStageConstants.ullage_fraction", 0, 1, false, kOpen, "a fraction"},
    {"LiquidStageConstants.wall_safety_factor", 0.1, 100, false, false, "a safety factor"},
    {"LiquidStageConstants.tank_pressure_Pa", 1, 1e9, false, false, "a pressure"},
    {"LiquidStageConstants.injector_pressure_drop_fraction", 0, 1, false, kOpen, "a fraction"},
    {"LiquidStageConstants.tank_density_kg_per_m3", 1, 1e5, false, false, "a density"},
    {"LiquidStageConstants.tank_allowable_stress_Pa", 1e3, 1e11, false, false, "a stress"},
    {"LiquidStageConstants.intertank_length_per_diameter", 0.01, 100, false, false, "a ratio"},
    {"LiquidStageConstants.thrust_structure_kg_per_N", 1e-9, 1, false, false, "a mass per thrust"},
    {"LiquidStageConstants.inert_mass_correction", 0.01, 100, false, false, "a factor"},
    {"ModelFactors.vacuum_thrust", 0.01, 10, false, false, "a model factor (1: the model)"},
    {"ModelFactors.isp", 0.01, 10, false, false, "a model factor (1: the model)"},
    {"ModelFactors.stage_length", 0.01, 10, false, false, "a model factor (1: the model)"},
    {"ModelFactors.stage_inert_mass", 0.01, 10, false, false, "a model factor (1: the model)"},
    {"SensitivityParameter.change", 0, 1e9, kOpen, false, "a change of a value"},
    {"SensitivityParameter.change_down", 0, 1e9, kOpen, false, "a change of a value"},
};

bool is_numeric(const FieldDescriptor& f) {
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE:
    case FieldDescriptor::CPPTYPE_FLOAT:
    case FieldDescriptor::CPPTYPE_INT32:
    case FieldDescriptor::CPPTYPE_INT64:
    case FieldDescriptor::CPPTYPE_UINT32:
    case FieldDescriptor::CPPTYPE_UINT64: return true;
    default: return false;
  }
}

// The value of a numeric field (index -1: singular) as a double, and as the text the user wrote
// (integers exactly).
struct Number {
  double value;
  std::string text;
};

Number number_of(const Message& m, const FieldDescriptor& f, int index) {
  const Reflection& r = *m.GetReflection();
  const bool rep = index >= 0;
  switch (f.cpp_type()) {
    case FieldDescriptor::CPPTYPE_DOUBLE: {
      const double v = rep ? r.GetRepeatedDouble(m, &f, index) : r.GetDouble(m, &f);
      return {v, fmt::format("{}", v)};
    }
    case FieldDescriptor::CPPTYPE_FLOAT: {
      const double v = rep ? r.GetRepeatedFloat(m, &f, index) : r.GetFloat(m, &f);
      return {v, fmt::format("{}", v)};
    }
    case FieldDescriptor::CPPTYPE_INT32: {
      const auto v = rep ? r.GetRepeatedInt32(m, &f, index) : r.GetInt32(m, &f);
      return {static_cast<double>(v), fmt::format("{}", v)};
    }
    case FieldDescriptor::CPPTYPE_INT64: {
      const auto v = rep ? r.GetRepeatedInt64(m, &f, index) : r.GetInt64(m, &f);
      return {static_cast<double>(v), fmt::format("{}", v)};
    }
    case FieldDescriptor::CPPTYPE_UINT32: {
      const auto v = rep ? r.GetRepeatedUInt32(m, &f, index) : r.GetUInt32(m, &f);
      return {static_cast<double>(v), fmt::format("{}", v)};
    }
    case FieldDescriptor::CPPTYPE_UINT64: {
      const auto v = rep ? r.GetRepeatedUInt64(m, &f, index) : r.GetUInt64(m, &f);
      return {static_cast<double>(v), fmt::format("{}", v)};
    }
    default: return {0, ""};
  }
}

bool in_range(const FieldRange& r, double v) {
  return std::isfinite(v) && (r.min_open ? v > r.min : v >= r.min) && (r.max_open ? v < r.max : v <= r.max);
}

std::string range_text(const FieldRange& r) {
  // Integers print as integers (2147483647, not 2.147e+09); a uint64 maximum as 2^64-1.
  const auto bound = [](double b) {
    if (b == kUint64Max) return std::string("18446744073709551615");
    return std::abs(b) < 1e15 && b == std::floor(b) ? fmt::format("{:.0f}", b) : fmt::format("{:g}", b);
  };
  return fmt::format("{}{}, {}{}", r.min_open ? '(' : '[', bound(r.min), bound(r.max), r.max_open ? ')' : ']');
}

// The first numeric field of `m` (its path appended to `path`) out of its range. `holder_range`: the
// range that applies to the numeric fields of `m` when m is a Parameter (its holder's), else nullptr
// (each field its own).
std::optional<RangeViolation> first_violation(const Message& m, FieldPath& path, const FieldRange* holder_range) {
  const Reflection& r = *m.GetReflection();
  std::vector<const FieldDescriptor*> fields;
  r.ListFields(m, &fields);
  for (const FieldDescriptor* f : fields) {
    const int count = f->is_repeated() ? r.FieldSize(m, f) : 1;
    for (int i = 0; i < count; ++i) {
      const int index = f->is_repeated() ? i : -1;
      if (f->cpp_type() == FieldDescriptor::CPPTYPE_MESSAGE) {
        path.push_back({f->name(), index});
        const Message& child = f->is_repeated() ? r.GetRepeatedMessage(m, f, i) : r.GetMessage(m, f);
        const bool parameter = f->message_type()->name() == "Parameter";
        if (auto v = first_violation(child, path, parameter ? find_range(*f) : nullptr)) return v;
        path.pop_back();
      } else if (is_numeric(*f)) {
        const FieldRange* range = holder_range ? holder_range : find_range(*f);
        const Number n = number_of(m, *f, index);
        // A Parameter is named by its holder ("stage[1].burn_time_s"), as the readers and the design
        // space name it; a bound says which one.
        const std::string what = holder_range && f->name() != "value" ? f->name() + " " + n.text : n.text;
        std::string why;
        if (range && !in_range(*range, n.value))
          why = fmt::format("{} is out of range: must be in {} ({})", what, range_text(*range), range->why);
        if (!range && !std::isfinite(n.value)) why = fmt::format("{} is not a finite number", what);
        if (!why.empty()) {
          FieldPath at = path;
          if (!holder_range) at.push_back({f->name(), index});
          return RangeViolation{std::move(at), std::move(why)};
        }
      }
    }
  }
  return std::nullopt;
}

}  // namespace

std::span<const FieldRange> field_ranges() { return kRanges; }

const FieldRange* find_range(const FieldDescriptor& field) {
  const std::string& message = field.containing_type()->name();
  const std::string& name = field.name();
  const auto* found = std::find_if(std::begin(kRanges), std::end(kRanges), [&](const FieldRange& r) {
    return r.field.size() == message.size() + 1 + name.size() && r.field.starts_with(message) &&
           r.field[message.size()] == '.' && r.field.ends_with(name);
  });
  return found == std::end(kRanges) ? nullptr : found;
}

std::optional<RangeViolation> first_out_of_range(const Message& config) {
  FieldPath path;
  return first_violation(config, path, nullptr);
}

void check_ranges(const Document& doc) {
  if (const auto v = first_out_of_range(doc.config())) doc.fail(v->path, v->message);
}

}  // namespace srlv::config
