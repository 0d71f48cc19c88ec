// The return of a reusable first stage (common/trajectory/src/descent.cpp) against analytic
// solutions: a vertical fall in vacuum over the North Pole, where gravity is along the fall and the
// Earth's rotation adds no Coriolis force, so that a burn straight up obeys the rocket equation:
//   m(t) = m_s - mdot t,  u(t) = u_s - c ln(m_s / m(t)) + g t  (downward speed, c = F / mdot),
//   x(t) = u_s t + g t^2 / 2 - c [ (1 - k t) ln(1 - k t) / k + t ],  k = mdot / m_s  (distance fallen),
// with g taken constant at the middle of the fall (mu / r^2 changes by 0.12 % over 5 km at 2000 km
// altitude, whence the stated tolerances). Then a fall through the atmosphere whose top start runs
// out of propellant, and the SES-10 return.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "srlv/core/constants.hpp"
#include "srlv/validation/flight_cases.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

// A root of f on [a, b] (f(a) and f(b) of opposite signs), by bisection: the reference solutions.
double bisect(const std::function<double(double)>& f, double a, double b) {
  const double fa = f(a);
  for (int i = 0; i < 200; ++i) {
    const double m = (a + b) / 2;
    if ((f(m) < 0) == (fa < 0))
      a = m;
    else
      b = m;
  }
  return (a + b) / 2;
}

// A burn straight up against a vertical fall, in vacuum, at constant thrust and mass flow.
struct RocketEquation {
  double thrust_N, mass_flow_kgps, g_mps2;
  double mass_kg(double m_s, double t) const { return m_s - mass_flow_kgps * t; }
  double speed_mps(double u_s, double m_s, double t) const {  // downward
    return u_s - thrust_N / mass_flow_kgps * std::log(m_s / mass_kg(m_s, t)) + g_mps2 * t;
  }
  double fallen_m(double u_s, double m_s, double t) const {
    const double k = mass_flow_kgps / m_s, c = thrust_N / mass_flow_kgps;
    return u_s * t + g_mps2 * t * t / 2 - c * ((1 - k * t) * std::log(1 - k * t) / k + t);
  }
  double time_to_stop_s(double u_s, double m_s, double t_max) const {
    return bisect([&](double t) { return speed_mps(u_s, m_s, t); }, 0.0, t_max);
  }
};

class VacuumReturn : public ::testing::Test {
 protected:
  // The "ground" 2000 km up, above the US 1976 atmosphere (zero density from 1000 km).
  static constexpr double kSite_m = 2000e3;
  EarthModel earth;
  PropellantCatalog catalog = PropellantCatalog::builtin();
  Vehicle vehicle = make_vehicle();
  Mission mission = make_mission();
  ReturnPlan plan = make_plan();

  Vehicle make_vehicle() const {
    auto v = build_vehicle(validation::falcon9_ft(5282, ReuseMode::rtls, 0.12), catalog, {}).value();
    auto& s = v.stages.front();
    s.propellant_mass_kg = s.mass_flow_kgps * s.design.burn_time_s;  // no unusable propellant: dry = inert
    return v;
  }
  static Mission make_mission() {
    Mission m;
    m.latitude_rad = kPi / 2;
    m.site_altitude_m = kSite_m;
    return m;
  }
  static ReturnPlan make_plan() {
    ReturnPlan p;
    p.mode = ReuseMode::rtls;
    p.boostback_time_s = 0;
    p.reentry_engines = 3;
    p.landing_engines = 1;
    p.reentry_start_altitude_m = 1.0;  // below the ground: no re-entry burn unless a test sets one
    p.reentry_end_altitude_m = 0.5;
    return p;
  }
  double inert_kg() const { return vehicle.stages.front().inert_mass_kg(); }
  // At `height_m` above the ground, falling at `speed_mps`, with `propellant_kg` aboard.
  AscentResult falling(double height_m, double speed_mps, double aboard_kg) const {
    AscentResult a;
    StateAt s;
    s.r_m = Vec3(0, 0, earth.radius_m + kSite_m + height_m);
    s.v_mps = Vec3(0, 0, -speed_mps);
    s.mass_kg = inert_kg() + aboard_kg;
    a.first_stage_separation = s;
    return a;
  }
  RocketEquation engines(int n, double mid_height_m) const {
    const auto& e = vehicle.stages.front().engine;
    const double r = earth.radius_m + kSite_m + mid_height_m;
    return {n * e.thrust_vac_N, n * e.mass_flow_kgps, earth.gravitational_parameter / (r * r)};
  }
  DescentResult fly() const {
    return simulate_return(vehicle, mission, falling(h0_m, v0_mps, propellant_kg), plan, FlightSettings{});
  }
  double h0_m = 10e3, v0_mps = 300, propellant_kg = 10e3;
};

// The landing-burn start that stops the stage at the ground from a fall at v0 from h0.
double landing_start_m(const RocketEquation& eq, double h0_m, double v0_mps, double m_s, double t_dry_s) {
  return bisect(
      [&](double h) {
        const double u_s = std::sqrt(v0_mps * v0_mps + 2 * eq.g_mps2 * (h0_m - h));
        return eq.fallen_m(u_s, m_s, eq.time_to_stop_s(u_s, m_s, t_dry_s)) - h;
      },
      1.0, h0_m);
}

TEST_F(VacuumReturn, SolvedLandingBurnStartFollowsTheRocketEquation) {
  // F9 first stage, one engine, 10 t of propellant, falling at 300 m/s from 10 km: the solver's start
  // altitude stops the stage at the ground (REQ-TR-004/005: 1 m, 5 m/s) and matches the rocket
  // equation's within 0.2 %.
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = kSite_m + 500;
  plan.landing_burn_start_max_m = kSite_m + 9000;
  const auto d = fly();
  ASSERT_TRUE(d.landed) << d.reason;
  EXPECT_EQ(d.end == ReturnEnd::stopped || d.end == ReturnEnd::touchdown, true) << return_end_name(d.end);
  EXPECT_LE(std::abs(d.landing_altitude_m), 1.0);
  EXPECT_LE(d.landing_speed_mps, 5.0);
  const auto eq = engines(1, 2500);
  const double expected =
      landing_start_m(eq, h0_m, v0_mps, inert_kg() + propellant_kg, propellant_kg / eq.mass_flow_kgps);
  EXPECT_TRUE(within_relative(d.landing_burn_start_altitude_m - kSite_m, expected, 2e-3));
  EXPECT_GT(d.landing_burn_trials, 0);
}

TEST_F(VacuumReturn, ConstantAccelerationLimit) {
  // With a mass flow a thousand times smaller the thrust acceleration a_T = F / m is constant, and the
  // start that stops at the ground is h = v_s^2 / (2 (a_T - g)), with v_s^2 = v0^2 + 2 g (h0 - h).
  vehicle.stages.front().engine.mass_flow_kgps /= 1000;
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = kSite_m + 500;
  plan.landing_burn_start_max_m = kSite_m + 9000;
  const auto d = fly();
  ASSERT_TRUE(d.landed) << d.reason;
  const auto eq = engines(1, 2500);
  const double a_T = eq.thrust_N / (inert_kg() + propellant_kg);
  const double h = d.landing_burn_start_altitude_m - kSite_m;
  EXPECT_TRUE(within_relative(
      h, d.landing_burn_start_speed_mps * d.landing_burn_start_speed_mps / (2 * (a_T - eq.g_mps2)), 2e-3));
  EXPECT_TRUE(within_relative(h, (v0_mps * v0_mps + 2 * eq.g_mps2 * h0_m) / (2 * a_T), 2e-3));
}

TEST_F(VacuumReturn, ReportedLandingBurnStartIsWhereItStarted) {
  plan.landing_burn_start_altitude_m = kSite_m + 6000;
  const auto d = fly();
  EXPECT_TRUE(d.landing_burn_flown);
  EXPECT_NEAR(d.landing_burn_start_altitude_m, kSite_m + 6000, 1e-2);
  EXPECT_TRUE(within_relative(d.landing_burn_start_speed_mps,
                              std::sqrt(v0_mps * v0_mps + 2 * engines(1, 8000).g_mps2 * 4000), 1e-4));
  EXPECT_FALSE(d.reentry_burn_flown);
}

TEST_F(VacuumReturn, ReentryBurnEndsAtItsEndAltitude) {
  // Three engines from 40 km to 30 km above the ground, falling at 1400 m/s from 50 km: the burn
  // starts and ends on its altitudes (1 cm), at the speeds of free fall and of the rocket equation.
  h0_m = 50e3, v0_mps = 1400, propellant_kg = 60e3;
  plan.reentry_start_altitude_m = kSite_m + 40e3;
  plan.reentry_end_altitude_m = kSite_m + 30e3;
  plan.landing_burn_start_altitude_m = kSite_m + 5e3;
  const auto d = fly();
  ASSERT_TRUE(d.reentry_burn_flown) << d.reason;
  EXPECT_NEAR(d.reentry_start_altitude_m, plan.reentry_start_altitude_m, 1e-2);
  EXPECT_NEAR(d.reentry_end_altitude_m, plan.reentry_end_altitude_m, 1e-2);
  const auto eq = engines(3, 35e3);
  const double u_s = std::sqrt(v0_mps * v0_mps + 2 * engines(1, 45e3).g_mps2 * 10e3);
  EXPECT_TRUE(within_relative(d.reentry_start_speed_mps, u_s, 1e-4));
  const double m_s = inert_kg() + propellant_kg;
  const double t = bisect([&](double x) { return eq.fallen_m(u_s, m_s, x) - 10e3; }, 0.0, 15.0);
  EXPECT_TRUE(within_relative(d.reentry_end_speed_mps, eq.speed_mps(u_s, m_s, t), 1e-3));
}

TEST_F(VacuumReturn, ReentryBurnEndsAtItsTargetSpeed) {
  // The same burn with a target speed of 1000 m/s: it ends at that speed, above its end altitude,
  // where the rocket equation reaches it.
  h0_m = 50e3, v0_mps = 1400, propellant_kg = 60e3;
  plan.reentry_start_altitude_m = kSite_m + 40e3;
  plan.reentry_end_altitude_m = kSite_m + 10e3;
  plan.reentry_target_speed_mps = 1000;
  plan.landing_burn_start_altitude_m = kSite_m + 5e3;
  const auto d = fly();
  ASSERT_TRUE(d.reentry_burn_flown) << d.reason;
  EXPECT_NEAR(d.reentry_end_speed_mps, 1000, 1e-2);
  const auto eq = engines(3, 35e3);
  const double m_s = inert_kg() + propellant_kg;
  const double u_s = std::sqrt(v0_mps * v0_mps + 2 * engines(1, 45e3).g_mps2 * 10e3);  // free fall from 50 to 40 km
  const double t = bisect([&](double x) { return eq.speed_mps(u_s, m_s, x) - 1000; }, 0.0, 30.0);
  EXPECT_TRUE(
      within_relative(plan.reentry_start_altitude_m - d.reentry_end_altitude_m, eq.fallen_m(u_s, m_s, t), 1e-3));
  EXPECT_GT(d.reentry_end_altitude_m, plan.reentry_end_altitude_m);
}

TEST_F(VacuumReturn, ReentryBurnThatStopsTheStageIsInfeasible) {
  // Falling at 400 m/s, a three-engine burn from 40 km down to 10 km stops the fall long before its end:
  // an infeasible return, reported where the fall stopped (the rocket equation's altitude), no hover.
  h0_m = 45e3, v0_mps = 400, propellant_kg = 60e3;
  plan.reentry_start_altitude_m = kSite_m + 40e3;
  plan.reentry_end_altitude_m = kSite_m + 10e3;
  plan.landing_burn_start_altitude_m = kSite_m + 5e3;
  const auto d = fly();
  EXPECT_EQ(d.end, ReturnEnd::reentry_burn_stopped) << d.reason;
  EXPECT_TRUE(d.flown);
  EXPECT_FALSE(d.landed);
  EXPECT_FALSE(d.landing_burn_flown);
  EXPECT_NE(d.reason.find("infeasible"), std::string::npos) << d.reason;
  const auto eq = engines(3, 40e3);
  const double m_s = inert_kg() + propellant_kg;
  const double u_s = std::sqrt(v0_mps * v0_mps + 2 * engines(1, 42.5e3).g_mps2 * 5e3);  // free fall from 45 to 40 km
  const double t = eq.time_to_stop_s(u_s, m_s, 60.0);
  EXPECT_TRUE(
      within_relative(plan.reentry_start_altitude_m - d.reentry_end_altitude_m, eq.fallen_m(u_s, m_s, t), 1e-3));
  EXPECT_NEAR(d.landing_altitude_m + kSite_m, d.reentry_end_altitude_m, 1e-6);
}

TEST_F(VacuumReturn, NoLandingReportsTheNearestMiss) {
  // With 2 t of propellant no start lands the stage. The nearest miss spends it all just as the
  // stage reaches the ground: the rocket equation's impact speed for a full burn ending there.
  propellant_kg = 2000;
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = kSite_m + 500;
  plan.landing_burn_start_max_m = kSite_m + 9000;
  const auto d = fly();
  EXPECT_TRUE(d.flown);
  EXPECT_FALSE(d.landed);
  EXPECT_NE(d.reason.find("nearest miss"), std::string::npos) << d.reason;
  const auto eq = engines(1, 2000);
  const double m_s = inert_kg() + propellant_kg, t_b = propellant_kg / eq.mass_flow_kgps;
  const double h = bisect(
      [&](double x) { return eq.fallen_m(std::sqrt(v0_mps * v0_mps + 2 * eq.g_mps2 * (h0_m - x)), m_s, t_b) - x; }, 1.0,
      h0_m);
  const double impact = eq.speed_mps(std::sqrt(v0_mps * v0_mps + 2 * eq.g_mps2 * (h0_m - h)), m_s, t_b);
  EXPECT_TRUE(within_relative(d.landing_speed_mps, impact, 3e-3)) << d.reason;
  EXPECT_NEAR(d.landing_altitude_m, 0.0, 1.0);
}

TEST_F(VacuumReturn, NoLandingWhenEveryStartStopsAboveTheGround) {
  // A range that starts too high: the lowest start stops the stage above the ground, and is reported.
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = kSite_m + 8000;
  plan.landing_burn_start_max_m = kSite_m + 9500;
  const auto d = fly();
  EXPECT_EQ(d.end, ReturnEnd::stopped) << d.reason;
  EXPECT_FALSE(d.landed);
  EXPECT_NEAR(d.landing_burn_start_altitude_m, kSite_m + 8000, 1e-2);
  EXPECT_GT(d.landing_altitude_m, 1000.0);
}

class AtmosphericReturn : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
  Vehicle vehicle = build_vehicle(validation::falcon9_ft(5282, ReuseMode::drl, 0.12), catalog, {}).value();
  Mission mission = validation::ses10_mission();
  EarthModel earth;
  // Over the launch site at `height_m`, moving at `speed_mps` relative to the ground along the
  // flight-path angle `gamma_deg` (toward the east), with `aboard_kg` of usable propellant.
  AscentResult at(double height_m, double speed_mps, double gamma_deg, double aboard_kg) const {
    const auto& s = vehicle.stages.front();
    AscentResult a;
    StateAt x;
    x.r_m = earth_fixed_point_m(earth, mission.latitude_rad, 0.0, height_m, 0.0);
    const auto f = local_frame(x.r_m);
    const double g = gamma_deg * kPi / 180;
    x.v_mps = earth_rotation_velocity_mps(earth, x.r_m) + speed_mps * (std::cos(g) * f.east + std::sin(g) * f.up);
    x.mass_kg =
        s.inert_mass_kg() + std::max(0.0, s.propellant_mass_kg - s.mass_flow_kgps * s.design.burn_time_s) + aboard_kg;
    a.first_stage_separation = x;
    return a;
  }
  static ReturnPlan no_reentry_burn() {
    ReturnPlan p;
    p.mode = ReuseMode::drl;
    p.reentry_start_altitude_m = 20;  // below the landing burn: no re-entry burn
    p.reentry_end_altitude_m = 10;
    return p;
  }
};

TEST_F(AtmosphericReturn, SolverLandsWhenTheTopOfTheRangeRunsDry) {
  // Falling at 700 m/s through 12 km with 5 t of propellant: a landing burn started at 11.5 km
  // spends it all against the fast fall in thin air and runs dry kilometres up, while a later
  // start, after the denser air has slowed the stage, lands it (REQ-TR-004/005). The solver must
  // count running dry as starting too early to find that start.
  const auto ascent = at(12e3, 700, -90, 5000);
  auto plan = no_reentry_burn();
  plan.landing_burn_start_altitude_m = 11500;
  const auto top = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  ASSERT_EQ(top.end, ReturnEnd::ran_dry) << top.reason;
  EXPECT_FALSE(top.landed);
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = 500;
  plan.landing_burn_start_max_m = 11500;
  const auto d = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  EXPECT_TRUE(d.landed) << d.reason;
  EXPECT_LE(std::abs(d.landing_altitude_m), 1.0);
  EXPECT_LE(d.landing_speed_mps, 5.0);
  EXPECT_LT(d.landing_burn_start_altitude_m, 11500 - 1000);
  EXPECT_GT(d.propellant_left_kg, 0.0);
}

TEST_F(AtmosphericReturn, SolvedReturnIsTheReturnFlownWithItsStart) {
  // The solver's answer is a flight, not an estimate: flying the return again with the landing
  // burn fixed at the solved start lands it the same way (within the integration's tolerance).
  const auto ascent = at(12e3, 700, -90, 8000);
  auto plan = no_reentry_burn();
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = 500;
  plan.landing_burn_start_max_m = 11500;
  const auto solved = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  ASSERT_TRUE(solved.landed) << solved.reason;
  plan.solve_landing_burn_start = false;
  plan.landing_burn_start_altitude_m = solved.landing_burn_start_altitude_m;
  const auto fixed = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  EXPECT_TRUE(fixed.landed) << fixed.reason;
  EXPECT_NEAR(fixed.landing_altitude_m, solved.landing_altitude_m, 0.5);
  EXPECT_NEAR(fixed.landing_speed_mps, solved.landing_speed_mps, 2.5);
  // Recording the history flies the chosen trial again, step for step: the same landing, bit for bit.
  FlightSettings recording;
  recording.record_history = true;
  plan.solve_landing_burn_start = true;
  const auto recorded = simulate_return(vehicle, mission, ascent, plan, recording);
  EXPECT_EQ(recorded.landing_altitude_m, solved.landing_altitude_m);
  EXPECT_EQ(recorded.landing_speed_mps, solved.landing_speed_mps);
  ASSERT_FALSE(recorded.history.empty());
  EXPECT_EQ(recorded.history.back().name, "descent_landing_burn");
}

TEST_F(AtmosphericReturn, Falcon9EntryBurnAgainstTelemetry) {
  // Falcon 9 RTLS telemetry: about 1408 -> 753 m/s between 62.5 and 36.2 km (a comparison, not a
  // tuning target). Three engines at full thrust on a stage of about 38 t (inert plus 10 t) falling
  // at 60 deg: the burn, told to end at 753 m/s, gets there above 36.2 km (full thrust removes the
  // 655 m/s in a shorter height than the flight, which throttles and flies shallower), and a burn
  // held to the end altitude instead would remove more than the flight did.
  const auto ascent = at(62.6e3, 1408, -60, 10000);
  auto plan = no_reentry_burn();
  plan.reentry_start_altitude_m = 62.5e3;
  plan.reentry_end_altitude_m = 36.2e3;
  plan.landing_burn_start_altitude_m = 3000;
  plan.reentry_target_speed_mps = 753;
  const auto d = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  ASSERT_TRUE(d.reentry_burn_flown) << d.reason;
  EXPECT_NEAR(d.reentry_start_altitude_m, 62.5e3, 1e-2);
  EXPECT_NEAR(d.reentry_end_speed_mps, 753, 1e-2);
  EXPECT_GT(d.reentry_end_altitude_m, 36.2e3);
  EXPECT_LT(d.reentry_end_altitude_m, 62.5e3);
  plan.reentry_target_speed_mps.reset();
  const auto held = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  EXPECT_LT(held.reentry_end_speed_mps, 753);
}

}  // namespace
}  // namespace srlv
