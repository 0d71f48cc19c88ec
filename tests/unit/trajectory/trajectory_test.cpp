// The flight model against analytic results: conservation in vacuum, the rocket equation, events
// landing on their altitude, a landing burn solved to the REQ-TR limits, and flights that cannot
// fly ending as results, not crashes.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <thread>

#include "srlv/core/constants.hpp"
#include "srlv/trajectory/propagate.hpp"
#include "srlv/validation/flight_cases.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

class Propagation : public ::testing::Test {
 protected:
  EarthModel earth;
  Us76Atmosphere atmosphere;
  FlightSettings settings;
  PropagationContext context{earth, atmosphere, settings, 0.0, 0.0};
  FlightRecord record;
  Phase vacuum_phase() const {
    Phase p;
    p.name = "test";
    p.body = {.length_m = 10, .diameter_m = 1};
    return p;
  }
};

TEST_F(Propagation, VacuumCoastConservesEnergyAndAngularMomentum) {
  // Above 1000 km the atmosphere is vacuum: a two-body orbit keeps its energy and angular momentum.
  const double r0 = earth.radius_m + 2000e3;
  StateAt s{0.0, Vec3(r0, 0, 0), Vec3(0, 6500, 2000), 1000};
  const auto energy = [&](const StateAt& x) {
    return x.v_mps.squaredNorm() / 2 - earth.gravitational_parameter / x.r_m.norm();
  };
  const double e0 = energy(s);
  const Vec3 h0 = s.r_m.cross(s.v_mps);
  Phase p = vacuum_phase();
  p.end_time_s = 2000;
  const auto stop = propagate(p, context, s, record);
  ASSERT_EQ(stop.reason, StopReason::end_time);
  EXPECT_NEAR(s.t_s, 2000, 1e-9);
  EXPECT_TRUE(within_relative(energy(s), e0, 1e-7));
  EXPECT_TRUE((s.r_m.cross(s.v_mps) - h0).norm() < 1e-7 * h0.norm());
}

TEST_F(Propagation, VerticalBurnFollowsTheRocketEquation) {
  // Constant vacuum thrust straight up from rest (inertially) at 1500 km: dv = Isp g0 ln(m0/m1) - g t,
  // with g nearly constant over the 20 s climb of a few km (Tsiolkovsky with gravity loss).
  EnginePerformance e;
  e.thrust_vac_N = 30000;
  e.mass_flow_kgps = 10;
  e.correction = 1;
  const double r0 = earth.radius_m + 1500e3;
  StateAt s{0.0, Vec3(r0, 0, 0), Vec3::Zero(), 1000};
  Phase p = vacuum_phase();
  p.engines = 1;
  p.engine = &e;
  p.attitude = Attitude::fixed;
  p.fixed_pitch_rad = kPi / 2;
  p.min_mass_kg = 100;
  p.end_time_s = 20;
  ASSERT_EQ(propagate(p, context, s, record).reason, StopReason::end_time);
  const double g_mid = earth.gravitational_parameter / std::pow((r0 + s.r_m.norm()) / 2, 2);
  const double expected = 30000.0 / 10.0 * std::log(1000.0 / 800.0) - g_mid * 20;
  EXPECT_NEAR(s.mass_kg, 800, 1e-6);
  EXPECT_TRUE(within_relative(s.v_mps.x(), expected, 1e-4));
}

TEST_F(Propagation, AltitudeEventLandsOnItsAltitude) {
  // A fall from rest at 1500 km through 1234.5678 km: the event stops the phase on the altitude.
  StateAt s{0.0, Vec3(earth.radius_m + 1500e3, 0, 0), Vec3::Zero(), 1000};
  Phase p = vacuum_phase();
  p.descending_through_m = {1234567.8};
  const auto stop = propagate(p, context, s, record);
  ASSERT_EQ(stop.reason, StopReason::descending_altitude);
  EXPECT_NEAR(s.r_m.norm() - earth.radius_m, 1234567.8, 1e-4);
}

class Flight : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
  VehicleModelConstants constants;
};

TEST_F(Flight, LandingBurnSolvedToTheRequirements) {
  // A Falcon 9 FT first stage falling at 150 m/s through 6 km over its landing site, 10 t of
  // propellant aboard: the solved landing-burn start brings it down within REQ-TR-004..006
  // (1 m, 5 m/s; the target is where it falls).
  const auto vehicle = build_vehicle(validation::falcon9_ft(5282, ReuseMode::drl, 0.12), catalog, constants).value();
  const auto mission = validation::ses10_mission();
  const EarthModel earth;
  AscentResult ascent;
  StateAt sep;
  sep.r_m = earth_fixed_point_m(earth, mission.latitude_rad, 0.0, 6000.0, 0.0);
  sep.v_mps = earth_rotation_velocity_mps(earth, sep.r_m) - 150.0 * sep.r_m.normalized();
  sep.mass_kg = vehicle.stages[0].inert_mass_kg() + 10000;
  ascent.first_stage_separation = sep;
  ReturnPlan plan;
  plan.mode = ReuseMode::drl;
  plan.reentry_start_altitude_m = 20;  // below the landing burn: no re-entry burn
  plan.reentry_end_altitude_m = 10;
  plan.solve_landing_burn_start = true;
  plan.landing_burn_start_min_m = 300;
  plan.landing_burn_start_max_m = 5900;
  plan.landing_downrange_m = 0.0;
  const auto d = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  EXPECT_TRUE(d.landed) << d.reason;
  EXPECT_LE(std::abs(d.landing_altitude_m), 1.0);
  EXPECT_LE(d.landing_speed_mps, 5.0);
  EXPECT_LT(d.landing_distance_m, 5000.0);
  EXPECT_GT(d.propellant_left_kg, 0.0);
}

TEST_F(Flight, VelocityReductionBurnShortensADownrangeReturn) {
  // Recommendation 10.1: burning against the velocity right after separation lands the stage nearer
  // the launch site than the same return without it, and spends propellant doing so.
  const auto vehicle = build_vehicle(validation::falcon9_ft(5282, ReuseMode::drl, 0.12), catalog, constants).value();
  const auto mission = validation::ses10_mission();
  auto plan = validation::ses10_plan();
  plan.solve_landing_burn_start = false;
  plan.landing_burn_start_altitude_m = 3000;
  const auto ascent = simulate_ascent(vehicle, mission, FlightSettings{});
  const auto plain = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  plan.velocity_reduction_time_s = 10;
  const auto reduced = simulate_return(vehicle, mission, ascent, plan, FlightSettings{});
  EXPECT_LT(reduced.landing_downrange_m, plain.landing_downrange_m - 50e3);
  EXPECT_LT(reduced.propellant_left_kg, plain.propellant_left_kg);
}

TEST_F(Flight, LiftOffThrustBelowWeightIsACrashNotAFailure) {
  auto design = validation::falcon9_ft(600000, ReuseMode::expendable, 0);  // a payload above the lift-off thrust
  const auto vehicle = build_vehicle(design, catalog, constants).value();
  const auto a = simulate_ascent(vehicle, validation::ses10_mission(), FlightSettings{});
  EXPECT_EQ(a.outcome, FlightOutcome::crashed);
  EXPECT_FALSE(a.orbit_reached);
  EXPECT_FALSE(a.reason.empty());
  EXPECT_TRUE(std::isfinite(a.final_altitude_m));
}

TEST_F(Flight, SimulationsAreIndependentAcrossThreads) {
  // Pure functions: two threads flying the same vehicle get the same answer, bit for bit.
  const auto vehicle = build_vehicle(validation::falcon9_ft(5282, ReuseMode::drl, 0.12), catalog, constants).value();
  const auto mission = validation::ses10_mission();
  AscentResult a, b;
  std::thread t1([&] { a = simulate_ascent(vehicle, mission, FlightSettings{}); });
  std::thread t2([&] { b = simulate_ascent(vehicle, mission, FlightSettings{}); });
  t1.join();
  t2.join();
  EXPECT_EQ(a.meco_time_s, b.meco_time_s);
  EXPECT_EQ(a.final_orbit.eccentricity, b.final_orbit.eccentricity);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
}

}  // namespace
}  // namespace srlv
