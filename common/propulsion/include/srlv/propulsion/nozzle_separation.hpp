#pragma once
// The thrust of a nozzle at an ambient pressure, with the flow separation of an overexpanded nozzle.
//
// Eq. 3.10 assumes the ideal nozzle flows full at every ambient pressure p_a, however far below it
// the exit pressure p_e falls: F = xi (mdot v_e + A_e (p_e - p_a)), negative for a vacuum engine at
// sea level (-8 kN). A real overexpanded nozzle does not: once the wall pressure falls below about
// 0.4 of the ambient the boundary layer cannot stand the adverse pressure rise, the flow leaves the
// wall at the station where the wall pressure is k p_a, and the wall downstream carries about the
// ambient pressure (Summerfield's criterion; Sutton and Biblarz, Rocket Propulsion Elements, section
// 3.3: k about 0.25 to 0.4). The thrust is then that of the nozzle cut at the separation station,
// above the ideal overexpanded thrust.
//
// The flow upstream of the separation is the ideal isentropic expansion of the chamber gas (its CEA
// gamma, as ideal_rocket). The station follows from the pressure in closed form: the isentropic
// relation gives its Mach number, p/p_c = (1 + (gamma-1)/2 M^2)^(-gamma/(gamma-1)), and the
// area-Mach relation its area ratio (Eq. 3.5 is the two combined); no iteration, so no root to miss.
// The momentum term follows from the exhaust velocity there, v ~ sqrt(1 - (p/p_c)^((gamma-1)/gamma))
// (Eq. 3.8-3.9), so the model factors that scale v_e scale it alike. The pressure between the
// separation and the ambient over the separated wall (it rises from k p_a to about p_a) is taken at
// p_a: the thrust is the cut nozzle's, an upper bound of the separated nozzle's.
//
// Throttling scales the chamber pressure and with it the exit pressure (the nozzle's pressure ratio
// is its geometry's): a throttled engine separates at a higher ambient pressure.

#include "srlv/propulsion/ideal_rocket.hpp"

namespace srlv {

// Summerfield's criterion: the flow separates where the wall pressure falls below this fraction of the
// ambient pressure (Sutton and Biblarz, Rocket Propulsion Elements, section 3.3: about 0.25 to 0.4;
// 0.4 the usual design value, the earliest separation).
inline constexpr double kSummerfieldSeparationPressureRatio = 0.4;

// Config `flight.overexpanded_thrust`.
enum class OverexpandedThrust {
  separated_flow,  // SEPARATED (default): below k p_a the nozzle cut at its separation station
  thesis,          // THESIS: Eq. 3.10 at every ambient pressure (the thesis), clamped at 0
};

struct NozzleFlowModel {
  OverexpandedThrust thrust = OverexpandedThrust::separated_flow;
  double separation_pressure_ratio =
      kSummerfieldSeparationPressureRatio;  // k, 0 < k < 1 (config `flight.separation_pressure_ratio`)
};

// One engine's thrust at an ambient pressure.
struct AmbientThrust {
  double thrust_N = 0;  // never negative
  // The flow leaves the wall inside the nozzle: the throttled exit pressure below k p_a (whatever the
  // convention used for the thrust).
  bool separated = false;
  double separation_area_ratio = 0;  // A / A_t of the station where the flow leaves the wall; the exit's when attached
};

// One engine of `engine` at `throttle` (the fraction of its chamber pressure, (0, 1]) against
// `ambient_pressure_Pa`. Attached flow, or the THESIS convention: throttle F_vac - xi A_e p_a
// (Eq. 3.10), clamped at 0. Separated flow: xi (throttle mdot v_s + A_s (k p_a - p_a)) at the station s
// where the isentropic pressure is k p_a, clamped at 0; where k p_a reaches the throat's pressure
// (a throttled chamber pressure below k p_a / 0.56 for gamma 1.2) the station is the throat. An engine without its gas
// (gamma or chamber pressure not set: not built by ideal_rocket) is flagged separated by its exit
// pressure but keeps Eq. 3.10's thrust. Finite for finite input.
AmbientThrust thrust_at_ambient(const EnginePerformance& engine, double ambient_pressure_Pa, double throttle = 1.0,
                                const NozzleFlowModel& model = {});

}  // namespace srlv
