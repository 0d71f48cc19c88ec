#pragma once
// The rules a design's values must keep beyond those build_vehicle refuses itself (sizes, pressures
// and mixture ratios within the models' data): nozzles that fit their stage and the interstage above
// the stage below, and coasts that do not run backwards. A fixed design that breaks one is refused
// when its config is read (exit 2, at the field's line); a candidate of the optimiser that breaks one
// is infeasible, with the same words as its reason.

#include <optional>
#include <string>

#include "srlv/vehicle/design.hpp"

namespace srlv {

// A design value that breaks a rule, with the config field it belongs to.
struct DesignFault {
  int stage = -1;     // 0-based index of the stage, -1 for the reuse block
  std::string field;  // the config's field name, e.g. "exit_diameter_m"
  std::string message;
};

// The rules of stage `k` (bottom first): several nozzles pack within the stage (a ring or hexagonal
// pattern, engine_cluster_diameter_m); an upper stage's nozzles fit its interstage, which has the
// diameter of the stage below; the coast is not negative. The bottom stage's single nozzle may be
// wider than the stage (Orion 50S XL: 1.422 m on 1.275 m): bottom_nozzle_wider_than_stage.
std::optional<DesignFault> stage_rule_fault(const VehicleDesign& design, std::size_t k);

// The first fault of the design, stage by stage from the bottom.
std::optional<DesignFault> design_rule_fault(const VehicleDesign& design);

// "stage[2].exit_diameter_m: ..." (1-based stage, as the config paths print) or "reuse.field: ...".
std::string to_string(const DesignFault& fault);

}  // namespace srlv
