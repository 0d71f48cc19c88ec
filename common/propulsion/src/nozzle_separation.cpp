#include "srlv/propulsion/nozzle_separation.hpp"

#include <algorithm>
#include <cmath>

namespace srlv {

AmbientThrust thrust_at_ambient(const EnginePerformance& e, double ambient_pressure_Pa, double throttle,
                                const NozzleFlowModel& model) {
  AmbientThrust out;
  out.separation_area_ratio = e.expansion_ratio;
  // Eq. 3.10 throttled: the chamber and exit pressures scale, the ambient term stays. The same
  // arithmetic as the flight's before flow separation, so an attached nozzle's thrust is unchanged.
  const double attached_N = throttle * e.thrust_vac_N - e.correction * e.exit_area_m2 * ambient_pressure_Pa;
  out.thrust_N = std::max(0.0, attached_N);
  const double separation_pressure_Pa = model.separation_pressure_ratio * ambient_pressure_Pa;
  out.separated = ambient_pressure_Pa > 0 && throttle * e.exit_pressure_Pa < separation_pressure_Pa;
  if (!out.separated) return out;

  const double g = e.gamma;
  const double chamber_Pa = throttle * e.chamber_pressure_Pa;
  const double exit_ratio = e.exit_pressure_Pa / e.chamber_pressure_Pa;  // p_e / p_c, the nozzle's (throttle-free)
  if (!(g > 1 && std::isfinite(g) && chamber_Pa > 0 && exit_ratio > 0 && exit_ratio < 1))
    return out;  // no gas to expand

  // The throat's pressure ratio (M = 1 in the isentropic relation): no supersonic station lies above it.
  const double throat_ratio = std::pow(2.0 / (g + 1.0), g / (g - 1.0));
  const double station_ratio =
      std::min(separation_pressure_Pa / chamber_Pa, throat_ratio);  // p_s / p_c, above p_e / p_c
  // The station's area ratio (Eq. 3.5: the isentropic and area-Mach relations together), inside the
  // nozzle: between the throat (1) and the exit.
  out.separation_area_ratio = station_ratio >= throat_ratio ? 1.0
                                                            : std::min(std::max(expansion_ratio(g, station_ratio), 1.0),
                                                                       std::max(e.expansion_ratio, 1.0));
  // Exhaust velocity at the station, scaled from the exit's (Eq. 3.8-3.9: v ~ sqrt(1 - (p/p_c)^((g-1)/g))).
  const double n = (g - 1.0) / g;
  const double station_velocity_mps =
      e.exhaust_velocity_mps * std::sqrt((1.0 - std::pow(station_ratio, n)) / (1.0 - std::pow(exit_ratio, n)));
  const double station_area_m2 = e.throat_area_m2 * out.separation_area_ratio;
  // The nozzle cut at the station; the separated wall downstream carries the ambient pressure.
  const double cut_N = e.correction * (throttle * e.mass_flow_kgps * station_velocity_mps +
                                       station_area_m2 * (station_ratio * chamber_Pa - ambient_pressure_Pa));
  if (model.thrust == OverexpandedThrust::separated_flow) out.thrust_N = std::max(0.0, cut_N);
  return out;
}

}  // namespace srlv
