#include "srlv/vehicle/design_rules.hpp"

#include <fmt/format.h>

#include "srlv/structures/launcher_elements.hpp"

namespace srlv {

std::optional<DesignFault> stage_rule_fault(const VehicleDesign& design, std::size_t k) {
  const StageDesign& d = design.stages[k];
  const StageDesign* below = k > 0 ? &design.stages[k - 1] : nullptr;
  const int stage = static_cast<int>(k);
  const double cluster_m = engine_cluster_diameter_m(d.engines, d.exit_diameter_m);
  if (d.engines > 1 && cluster_m > d.diameter_m)
    return DesignFault{stage, "exit_diameter_m",
                       fmt::format("{} nozzles of {} m do not pack within the stage diameter {} m (a ring or hexagonal "
                                   "pattern needs {:.3f} m)",
                                   d.engines, d.exit_diameter_m, d.diameter_m, cluster_m)};
  if (below && cluster_m > below->diameter_m)
    return DesignFault{stage, "exit_diameter_m",
                       fmt::format("{:.4g} m of nozzle{} does not fit the interstage, {} m across (the stage below)",
                                   cluster_m, d.engines > 1 ? "s" : "", below->diameter_m)};
  if (!(d.coast_time_s >= 0)) return DesignFault{stage, "coast_time_s", "must not be negative"};
  return std::nullopt;
}

std::optional<DesignFault> design_rule_fault(const VehicleDesign& design) {
  for (std::size_t k = 0; k < design.stages.size(); ++k)
    if (auto fault = stage_rule_fault(design, k)) return fault;
  return std::nullopt;
}

std::string to_string(const DesignFault& fault) {
  const std::string where = fault.stage >= 0 ? fmt::format("stage[{}]", fault.stage + 1) : std::string("reuse");
  return fmt::format("{}.{}: {}", where, fault.field, fault.message);
}

}  // namespace srlv
