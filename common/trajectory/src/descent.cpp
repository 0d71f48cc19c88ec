// The return of a reusable first stage (thesis sections 4.2-4.3), from its state at the end of its
// coast: [RTLS: boostback burn at a fixed pitch and yaw | DRL, optionally: a velocity-reduction burn
// against the relative velocity] -> ballistic, base first -> re-entry burn against the relative
// velocity from its start altitude to its end altitude (or a target speed) -> ballistic -> landing
// burn against the relative velocity until the stage stops, touches down or runs dry.
//
// A re-entry burn that stops the fall (vertical speed rising through zero: the stage would climb)
// ends the return there as infeasible; it never hovers. The altitudes reported are the ones flown.
//
// The landing-burn start, when free, is solved so that the stage stops at the ground: a coarse scan
// of the range from the bottom up brackets the root of a signed miss, then regula falsi
// (Anderson-Bjorck) narrows it. The flight down to a landing-burn start is the same for every start below it, so it
// is flown once: every trial resumes from the state stored where the stage descended through the
// scan altitude just above it (the bracket's top) and flies only its own fall and landing burn.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "flight_phases.hpp"
#include "srlv/core/constants.hpp"
#include "srlv/trajectory/propagate.hpp"

namespace srlv {

const char* return_end_name(ReturnEnd e) {
  switch (e) {
    case ReturnEnd::stopped: return "stopped";
    case ReturnEnd::touchdown: return "touchdown";
    case ReturnEnd::ran_dry: return "ran_dry";
    case ReturnEnd::reentry_burn_stopped: return "reentry_burn_stopped";
    case ReturnEnd::ground_before_landing_burn: return "ground_before_landing_burn";
    case ReturnEnd::not_flown: return "not_flown";
  }
  return "unknown";
}

namespace {

struct ReturnContext {
  const Vehicle& vehicle;
  const Mission& mission;
  const ReturnPlan& plan;
  const PropagationContext& ctx;
  const LandingRequirements& requirements;
  double dry_kg = 0;             // inert mass plus the propellant that can never be burned
  double target_altitude_m = 0;  // RTLS: the launch site's; DRL: sea level
  Phase base;                    // what every phase of the return shares
};

// The legs of a return, in flight order.
enum class Leg { boostback, velocity_reduction, coast, reentry_burn, fall, done };

// The return flown so far: enough to resume it from here with another landing-burn start.
struct Progress {
  StateAt s;
  Leg leg = Leg::boostback;
  FlightRecord record;
  DescentResult out;          // the re-entry burn's fields, and the end once known
  bool dry = false;           // a burn ran out of propellant
  double dry_altitude_m = 0;  // where, above the landing target
};

double altitude_m(const ReturnContext& rc, const StateAt& s) {
  return s.r_m.norm() - rc.ctx.earth.radius_m - rc.target_altitude_m;
}

Vec3 relative_velocity_mps(const ReturnContext& rc, const StateAt& s) {
  return s.v_mps - earth_rotation_velocity_mps(rc.ctx.earth, s.r_m);
}

double relative_speed_mps(const ReturnContext& rc, const StateAt& s) { return relative_velocity_mps(rc, s).norm(); }

double heading_of_velocity(const EarthModel& earth, const StateAt& s) {
  const auto f = local_frame(s.r_m);
  const Vec3 v = s.v_mps - earth_rotation_velocity_mps(earth, s.r_m);
  return std::atan2(v.dot(f.east), v.dot(f.north));
}

void finish(Progress& p, ReturnEnd end, std::string reason) {
  p.leg = Leg::done;
  p.out.end = end;
  p.out.reason = std::move(reason);
}

void end_reentry_burn(const ReturnContext& rc, Progress& p) {
  p.out.reentry_end_altitude_m = altitude_m(rc, p.s) + rc.target_altitude_m;
  p.out.reentry_end_speed_mps = relative_speed_mps(rc, p.s);
}

Phase coast(const ReturnContext& rc, const char* name) {
  Phase p = rc.base;
  p.name = name;
  p.attitude = Attitude::retrograde;  // trimmed base first
  return p;
}

Phase burn(const ReturnContext& rc, const char* name, int engines) {
  Phase p = coast(rc, name);
  p.engines = std::min(engines, rc.vehicle.stages.front().design.engines);
  return p;
}

// Runs one phase; an integration failure or a stop at a path constraint ends the return.
PhaseStop run(const ReturnContext& rc, Progress& p, const Phase& phase) {
  const auto stop = propagate(phase, rc.ctx, p.s, p.record);
  if (stop.reason == StopReason::failure || stop.reason == StopReason::non_finite)
    finish(p, ReturnEnd::not_flown, phase.name + ": " + stop.message);
  else if (stop.reason == StopReason::violation)
    finish(p, ReturnEnd::not_flown,
           phase.name + ": stopped at the first path-constraint violation (" + p.record.violations.back().constraint +
               ")");
  else if (stop.reason == StopReason::end_time && !std::isfinite(phase.end_time_s))
    finish(p, ReturnEnd::not_flown, phase.name + ": the stage did not come down within a day");
  return stop;
}

void reached_ground(const ReturnContext& rc, Progress& p) {
  if (p.dry)
    finish(
        p, ReturnEnd::ran_dry,
        fmt::format(
            "a burn ran out of propellant {:.0f} m above the landing altitude; the stage hit the ground at {:.1f} m/s",
            p.dry_altitude_m, relative_speed_mps(rc, p.s)));
  else
    finish(
        p, ReturnEnd::ground_before_landing_burn,
        fmt::format("the stage reached the ground at {:.1f} m/s before its landing burn", relative_speed_mps(rc, p.s)));
}

void ran_dry(const ReturnContext& rc, Progress& p) {
  p.dry = true;
  p.dry_altitude_m = altitude_m(rc, p.s);
}

// What a burn's stop at the ground or at the end of its propellant means, the same for every burn.
void after_burn(const ReturnContext& rc, Progress& p, const PhaseStop& stop) {
  if (stop.reason == StopReason::ground) reached_ground(rc, p);
  if (stop.reason == StopReason::propellant) ran_dry(rc, p);
}

// A burn of fixed duration right after separation (RTLS: the boostback; DRL: the velocity
// reduction): it ends at its time, at the ground or when the propellant runs out.
void timed_burn(const ReturnContext& rc, Progress& p, Phase b, double duration_s) {
  b.end_time_s = p.s.t_s + duration_s;
  after_burn(rc, p, run(rc, p, b));
}

// Nothing left to burn: the stage falls to the ground.
void fall_dry(const ReturnContext& rc, Progress& p) {
  if (run(rc, p, coast(rc, "descent_fall_dry")).reason == StopReason::ground) reached_ground(rc, p);
}

// The landing burn as flown (the solver's miss reads its thrust at a touchdown).
Phase landing_burn(const ReturnContext& rc) {
  Phase l = burn(rc, "descent_landing_burn", rc.plan.landing_engines);
  l.throttle = rc.plan.landing_throttle;
  l.attitude = Attitude::landing;
  l.stop_when_vertical_speed_rises_through_zero = true;
  return l;
}

// Flies the legs before the landing burn until the stage descends through the landing-burn start
// altitude (above sea level, as the re-entry altitudes; true: `p` is there, its leg the one in
// progress), or the return ends first (false: p.leg is done).
bool fly_to(const ReturnContext& rc, Progress& p, double landing_start_altitude_m) {
  const ReturnPlan& plan = rc.plan;
  while (p.leg != Leg::done) {
    switch (p.leg) {
      case Leg::boostback: {
        p.leg = Leg::velocity_reduction;
        if (plan.mode != ReuseMode::rtls || plan.boostback_time_s <= 0) break;
        Phase b = burn(rc, "descent_boostback", plan.boostback_engines);
        b.attitude = Attitude::fixed;
        b.fixed_pitch_rad = plan.boostback_pitch_rad;
        b.heading_rad = heading_of_velocity(rc.ctx.earth, p.s) + plan.yaw_rad;
        timed_burn(rc, p, b, plan.boostback_time_s);
        break;
      }
      case Leg::velocity_reduction: {
        p.leg = Leg::coast;
        if (plan.mode != ReuseMode::drl || plan.velocity_reduction_time_s <= 0 || p.dry) break;
        // Retrograde, against the relative velocity (burn's attitude).
        timed_burn(rc, p, burn(rc, "descent_velocity_reduction", plan.boostback_engines),
                   plan.velocity_reduction_time_s);
        break;
      }
      case Leg::coast: {
        Phase c = coast(rc, "descent_coast");
        c.descending_through_m = {plan.reentry_start_altitude_m, landing_start_altitude_m};
        const auto stop = run(rc, p, c);
        if (stop.reason == StopReason::ground) reached_ground(rc, p);
        if (stop.reason != StopReason::descending_altitude) break;
        if (stop.altitude_index == 1) return true;
        // At the re-entry start: burn, unless there is nothing to burn or the stage is already slow enough.
        if (p.dry || (plan.reentry_target_speed_mps && relative_speed_mps(rc, p.s) <= *plan.reentry_target_speed_mps)) {
          p.leg = Leg::fall;
          break;
        }
        p.out.reentry_burn_flown = true;
        p.out.reentry_start_altitude_m = altitude_m(rc, p.s) + rc.target_altitude_m;
        p.out.reentry_start_speed_mps = relative_speed_mps(rc, p.s);
        p.leg = Leg::reentry_burn;
        break;
      }
      case Leg::reentry_burn: {
        Phase e = burn(rc, "descent_reentry_burn", plan.reentry_engines);  // retrograde: against the relative velocity
        e.descending_through_m = {plan.reentry_end_altitude_m, landing_start_altitude_m};
        e.stop_when_vertical_speed_rises_through_zero = true;  // the fall stopped: infeasible, not a hover
        if (plan.reentry_target_speed_mps) e.stop_below_speed_mps = *plan.reentry_target_speed_mps;
        const auto stop = run(rc, p, e);
        if (p.leg == Leg::done) {
          end_reentry_burn(rc, p);
          break;
        }
        if (stop.reason == StopReason::descending_altitude && stop.altitude_index == 1)
          return true;  // the landing burn takes over
        end_reentry_burn(rc, p);
        p.leg = Leg::fall;
        after_burn(rc, p, stop);
        if (stop.reason == StopReason::vertical_speed_zero)
          finish(p, ReturnEnd::reentry_burn_stopped,
                 fmt::format("the re-entry burn stopped the fall at {:.2f} km, above its end at {:.2f} km, "
                             "with {:.0f} m/s of relative speed left: infeasible (the stage would climb)",
                             p.out.reentry_end_altitude_m / 1e3, plan.reentry_end_altitude_m / 1e3,
                             p.out.reentry_end_speed_mps));
        break;
      }
      case Leg::fall: {
        Phase f = coast(rc, "descent_fall");
        f.descending_through_m = {landing_start_altitude_m};
        const auto stop = run(rc, p, f);
        if (stop.reason == StopReason::descending_altitude) return true;
        if (stop.reason == StopReason::ground) reached_ground(rc, p);
        break;
      }
      case Leg::done: break;
    }
  }
  return false;
}

// The landing burn from `p`, where the stage descends through its start altitude.
void land(const ReturnContext& rc, Progress& p) {
  if (p.leg == Leg::reentry_burn) end_reentry_burn(rc, p);  // cut short by the landing burn
  p.out.landing_burn_start_altitude_m = altitude_m(rc, p.s) + rc.target_altitude_m;
  p.out.landing_burn_start_speed_mps = relative_speed_mps(rc, p.s);
  if (p.dry) {
    fall_dry(rc, p);
    return;
  }
  p.out.landing_burn_flown = true;
  const auto stop = run(rc, p, landing_burn(rc));
  if (p.leg == Leg::done) return;
  switch (stop.reason) {
    case StopReason::vertical_speed_zero:
      finish(
          p, ReturnEnd::stopped,
          fmt::format("the landing burn stopped the stage {:.2f} m above the landing altitude", altitude_m(rc, p.s)));
      break;
    case StopReason::ground:
      finish(p, ReturnEnd::touchdown,
             fmt::format("the stage reached the ground at {:.2f} m/s with its landing burn on",
                         relative_speed_mps(rc, p.s)));
      break;
    case StopReason::propellant:
      ran_dry(rc, p);
      fall_dry(rc, p);
      break;
    default: finish(p, ReturnEnd::not_flown, "descent_landing_burn: ended without a stop, touchdown or burn-out");
  }
}

DescentResult result_of(const ReturnContext& rc, const Progress& p) {
  const EarthModel& earth = rc.ctx.earth;
  DescentResult out = p.out;
  out.boostback_time_s = rc.plan.mode == ReuseMode::rtls ? rc.plan.boostback_time_s : 0.0;
  const auto geo = geographic(earth, p.s.r_m, p.s.t_s);
  out.flown = out.end != ReturnEnd::not_flown;
  out.landing_altitude_m = geo.altitude_m - rc.target_altitude_m;
  out.landing_speed_mps = relative_speed_mps(rc, p.s);
  out.landing_downrange_m =
      great_circle_distance_m(earth, rc.mission.latitude_rad, 0.0, geo.latitude_rad, geo.longitude_rad);
  out.landing_distance_m = rc.plan.mode == ReuseMode::rtls ? out.landing_downrange_m
                           : rc.plan.landing_downrange_m
                               ? std::abs(out.landing_downrange_m - *rc.plan.landing_downrange_m)
                               : std::numeric_limits<double>::quiet_NaN();
  out.propellant_left_kg = std::max(0.0, p.s.mass_kg - rc.dry_kg);
  out.max_dynamic_pressure_Pa = p.record.max_dynamic_pressure_Pa;
  out.max_axial_acceleration_g = p.record.max_axial_acceleration_g;
  out.violations = p.record.violations;
  out.rhs_evaluations = p.record.rhs_evaluations;
  const auto& req = rc.requirements;
  const bool on_target = std::isnan(out.landing_distance_m) || out.landing_distance_m <= req.max_distance_m;
  out.landed = out.flown && std::abs(out.landing_altitude_m) <= req.max_altitude_error_m &&
               out.landing_speed_mps <= req.max_speed_mps && on_target;
  return out;
}

Progress start(const StateAt& separation, std::vector<PhaseHistory>* history) {
  Progress p;
  p.s = separation;
  p.record.history = history;
  return p;
}

// A return whose landing burn starts at `landing_start_m`, flown through the stops `via` first (the
// solver's scan altitudes, so that a re-flight repeats its trial step for step).
DescentResult fly(const ReturnContext& rc, const StateAt& separation, const std::vector<double>& via,
                  double landing_start_m, std::vector<PhaseHistory>* history) {
  Progress p = start(separation, history);
  bool reached = true;
  for (const double h : via)
    if (!(reached = fly_to(rc, p, h))) break;
  if (reached && fly_to(rc, p, landing_start_m)) land(rc, p);
  return result_of(rc, p);
}

// Signed miss of a landing-burn start, increasing with the start altitude (m or m/s):
//  + the altitude where the fall was stopped (by the landing burn, or by the re-entry burn acting as
//    one): the burn started too early;
//  + the altitude where a burn ran out of propellant while the stage was still falling. Started
//    higher than it needed, the burn spent its propellant holding the stage up against gravity (and,
//    in thin air, on a faster fall): it started too early. This joins "stopped at h" continuously
//    where running dry and stopping coincide. Where it runs dry at the ground it meets "touched down
//    at v" with a jump from 0 to -v: no start lands the stage, and the solver converges on the jump,
//    the start that spends every kilogram before the ground (the nearest miss);
//  - the height the stage lacked when it reached the ground with its burn on (or before it), at
//    speed v: v^2 / (2 (a_T - g)) with the landing burn's deceleration there: started too late.
//    As a height, not a speed, the miss is nearly linear in the start altitude on both sides of
//    the root (a speed goes as the square root of the height lacked), which regula falsi needs.
double miss_of(const ReturnContext& rc, const Progress& p) {
  switch (p.out.end) {
    case ReturnEnd::stopped:
    case ReturnEnd::reentry_burn_stopped: return altitude_m(rc, p.s);
    case ReturnEnd::ran_dry: return p.dry_altitude_m;
    default: {
      const auto c = flight_conditions(landing_burn(rc), rc.ctx, p.s.t_s, p.s.r_m, p.s.v_mps, p.s.mass_kg);
      const double g = gravity_mps2(rc.ctx.earth, p.s.r_m).norm();
      constexpr double kLeastDeceleration_mps2 =
          0.1;  // a burn that cannot hold the stage up: the height lacked is just large
      const double deceleration = std::max(c.thrust_N / p.s.mass_kg - g, kLeastDeceleration_mps2);
      const double v = relative_speed_mps(rc, p.s);
      return -v * v / (2 * deceleration);
    }
  }
}

struct Trial {
  DescentResult d;
  double miss = 0;
  std::vector<double> via;  // the altitudes where the flight was stopped and resumed before its landing-burn start
  double start_m = 0;
};

// How far a return is from the landing requirements (REQ-TR-004, -005), in multiples of them.
double landing_error(const ReturnContext& rc, const DescentResult& d) {
  return std::abs(d.landing_altitude_m) / rc.requirements.max_altitude_error_m +
         d.landing_speed_mps / rc.requirements.max_speed_mps;
}

// Scan points over [min, max] (4 intervals), and the solver's stops: a trial within half the
// requirements (0.5 m, 2.5 m/s by default) ends the search, as does a bracket narrower than a
// millimetre or 40 regula falsi steps.
constexpr int kScanPoints = 5;
constexpr double kSolvedFraction = 0.5;
constexpr double kNarrowestBracket_m = 1e-3;
constexpr int kMaxIterations = 40;

DescentResult solve_landing_burn(const ReturnContext& rc, const StateAt& separation,
                                 std::vector<PhaseHistory>* history) {
  const ReturnPlan& plan = rc.plan;
  const double lo_m = plan.landing_burn_start_min_m, hi_m = plan.landing_burn_start_max_m;
  std::vector<double> scan(kScanPoints);
  for (int k = 0; k < kScanPoints; ++k) scan[k] = hi_m - (hi_m - lo_m) * k / (kScanPoints - 1);

  long rhs = 0;
  int trials = 0;
  std::optional<Trial> best;
  const auto keep = [&](Trial t) {
    ++trials;
    if (!best || (t.d.flown && (!best->d.flown || landing_error(rc, t.d) < landing_error(rc, best->d)))) best = t;
    return t;
  };
  const auto solved = [&] {
    const auto& req = rc.requirements;
    return best && best->d.landed &&
           std::abs(best->d.landing_altitude_m) <= kSolvedFraction * req.max_altitude_error_m &&
           best->d.landing_speed_mps <= kSolvedFraction * req.max_speed_mps;
  };
  const auto finished = [&](const Trial& t) {
    DescentResult d = t.d;
    if (history) {  // fly the chosen trial again, step for step, recording it
      d = fly(rc, separation, t.via, t.start_m, history);
      rhs += d.rhs_evaluations;
      d.history = std::move(*history);
    }
    d.rhs_evaluations = rhs;
    d.landing_burn_trials = trials;
    if (d.flown && !d.landed && d.landing_burn_flown)
      d.reason += fmt::format(
          " (no landing-burn start in [{:.3f}, {:.3f}] km lands the stage within the requirements: the nearest miss)",
          lo_m / 1e3, hi_m / 1e3);
    return d;
  };

  // The flight down to each scan altitude, once: the state where it descends through each.
  std::vector<Progress> at;
  Progress path = start(separation, nullptr);
  for (int k = 0; k < kScanPoints && fly_to(rc, path, scan[k]); ++k) at.push_back(path);
  const auto via_scan = [&](int n) { return std::vector<double>(scan.begin(), scan.begin() + n); };
  rhs += path.record.rhs_evaluations;
  // The coarse scan, bottom up (the cheaper trials, short burns): the first start that stops the
  // stage above the ground (positive miss) above one that reaches it too fast closes the bracket.
  // Starts below the lowest stored state are not scanned: the return ended above them, the same for
  // each, so the first of them stands for all.
  int k = std::min(kScanPoints - 1, static_cast<int>(at.size()));
  double f_below = 0;
  bool bracketed = false;
  Progress top;
  double f_top = 0;
  for (; k >= 0; --k) {
    Trial t;
    if (k < static_cast<int>(at.size())) {
      Progress p = at[k];
      land(rc, p);
      rhs += p.record.rhs_evaluations - at[k].record.rhs_evaluations;
      t = keep({result_of(rc, p), miss_of(rc, p), via_scan(k), scan[k]});
    } else {  // the return ended above this start
      t = keep({result_of(rc, path), miss_of(rc, path), via_scan(k), scan[k]});
    }
    if (!t.d.flown) break;
    if (k < kScanPoints - 1 && f_below < 0 && t.miss > 0) {
      bracketed = true, top = at[k], f_top = t.miss;
      break;
    }
    f_below = t.miss;
  }
  if (!best->d.flown || !bracketed || solved()) return finished(*best);

  // Regula falsi (Anderson-Bjorck) on [scan[k + 1], scan[k]]. Every trial resumes from the state
  // stored at the bracket's top, its lowest start known to be too early, and flies only its own
  // fall and landing burn; a trial that is too early becomes the new top.
  double x0 = scan[k + 1], f0 = f_below, x1 = scan[k], f1 = f_top;
  std::vector<double> top_via = via_scan(k + 1);
  for (int i = 0; i < kMaxIterations && !solved() && std::abs(x1 - x0) > kNarrowestBracket_m; ++i) {
    const double lo = std::min(x0, x1), hi = std::max(x0, x1);
    const double h = std::clamp(x1 - f1 * (x1 - x0) / (f1 - f0), lo, hi);
    Progress p = top;
    const long before = p.record.rhs_evaluations;
    const bool reached = fly_to(rc, p, h);
    const Progress at_start = p;
    if (reached) land(rc, p);
    rhs += p.record.rhs_evaluations - before;
    const Trial t = keep({result_of(rc, p), miss_of(rc, p), top_via, h});
    if (!t.d.flown) break;
    if (t.miss > 0 && reached) {  // the new top
      top = at_start;
      top_via.push_back(h);
    }
    if ((t.miss > 0) != (f1 > 0)) {
      x0 = x1, f0 = f1;
    } else {
      const double m = 1 - t.miss / f1;
      f0 *= m > 0 ? m : 0.5;
    }
    x1 = h, f1 = t.miss;
  }
  return finished(*best);
}

}  // namespace

DescentResult simulate_return_in(const Vehicle& vehicle, const Mission& mission, const AscentResult& ascent,
                                 const ReturnPlan& plan, const FlightSettings& settings,
                                 const LandingRequirements& requirements, const Us76Atmosphere& atmosphere) {
  if (!ascent.first_stage_separation) {
    DescentResult none;
    none.reason = "the first stage did not separate: " + ascent.reason;
    return none;
  }
  const PropagationContext ctx{settings.earth, atmosphere, settings, mission.latitude_rad, mission.longitude_rad};
  const Stage& stage = vehicle.stages.front();
  ReturnContext rc{vehicle, mission, plan, ctx, requirements};
  // The propellant that can never be burned (K_u) stays; everything above it is usable.
  const double unusable_kg = stage.propellant_mass_kg - stage.mass_flow_kgps * stage.design.burn_time_s;
  rc.dry_kg = stage.inert_mass_kg() + std::max(0.0, unusable_kg);
  rc.target_altitude_m = plan.mode == ReuseMode::rtls ? mission.site_altitude_m : 0.0;
  rc.base.body.length_m = stage.length_m();
  rc.base.body.diameter_m = stage.design.diameter_m;
  rc.base.body.nose_length_m = 0;  // the interstage end: flat
  rc.base.body.nozzle_exit_area_m2 = stage.design.engines * stage.engine.exit_area_m2;
  rc.base.body.grid_fin_axial_coefficient = plan.grid_fin_axial_coefficient;
  rc.base.body.retro_drag_floor = plan.retro_propulsion_drag_floor;
  rc.base.engine = &stage.engine;
  rc.base.min_mass_kg = rc.dry_kg;
  rc.base.limits = plan.descent;
  rc.base.ground_altitude_m = rc.target_altitude_m;

  const StateAt& separation = *ascent.first_stage_separation;
  std::vector<PhaseHistory> history;
  auto* history_ptr = settings.record_history ? &history : nullptr;
  if (!plan.solve_landing_burn_start) {
    auto d = fly(rc, separation, {}, plan.landing_burn_start_altitude_m, history_ptr);
    d.history = std::move(history);
    return d;
  }
  return solve_landing_burn(rc, separation, history_ptr);
}

}  // namespace srlv
