// The ascent against spherical trigonometry and the two-body problem: a launch azimuth is flown,
// an azimuth derived from a target inclination reaches it, the top stage cuts off on the target
// energy, and "orbit reached" means an orbit (periapsis and apoapsis at the target).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "srlv/core/constants.hpp"
#include "srlv/problem/launcher_problem.hpp"
#include "srlv/trajectory/simulate.hpp"
#include "srlv/validation/flight_cases.hpp"

namespace srlv {
namespace {

class Ascent : public ::testing::Test {
 protected:
  PropellantCatalog catalog = PropellantCatalog::builtin();
  VehicleModelConstants constants;
  EarthModel earth;
  // Falcon 9 FT, expendable, with the SES-10 payload: speed to spare for any azimuth from any latitude.
  Vehicle falcon9 = build_vehicle(validation::falcon9_ft(5282, ReuseMode::expendable, 0), catalog, constants).value();

  Mission mission_from(double latitude_deg, std::optional<double> azimuth_deg,
                       std::optional<double> inclination_deg) const {
    Mission m = validation::ses10_mission();
    m.latitude_rad = deg_to_rad(latitude_deg);
    m.launch_azimuth_rad.reset();
    if (azimuth_deg) m.launch_azimuth_rad = deg_to_rad(*azimuth_deg);
    if (inclination_deg) m.target_inclination_rad = deg_to_rad(*inclination_deg);
    return m;
  }
};

// Spherical trigonometry of a launch (e.g. Vallado, Fundamentals of Astrodynamics, section 6.4):
// an orbit through a point at latitude phi with inertial azimuth beta has cos i = cos(phi) sin(beta);
// the inertial azimuth adds the surface speed omega R cos(phi) (east) to a relative velocity along
// the ground azimuth so that the sum has the orbital speed.
double expected_inclination_deg(const EarthModel& earth, double latitude_deg, double ground_azimuth_deg,
                                double orbital_speed_mps) {
  const double phi = deg_to_rad(latitude_deg), a = deg_to_rad(ground_azimuth_deg);
  const double ve = earth.rotation_rate_radps * earth.radius_m * std::cos(phi);
  // u along (sin a, cos a) (east, north) plus ve east has magnitude V: u^2 + 2 u ve sin a + ve^2 = V^2.
  const double u =
      -ve * std::sin(a) + std::sqrt(std::pow(ve * std::sin(a), 2) - ve * ve + orbital_speed_mps * orbital_speed_mps);
  const double beta = std::atan2(u * std::sin(a) + ve, u * std::cos(a));
  return rad_to_deg(std::acos(std::cos(phi) * std::sin(beta)));
}

TEST_F(Ascent, TheLaunchAzimuthIsFlownFromEveryLatitude) {
  // Sites from the equator to 70 deg, azimuths north-east to south-east and north-west: the final
  // orbit's inclination is the spherical-trigonometry value within 0.5 deg (issue 10).
  for (const double latitude : {0.0, 28.61, 45.0, 62.93, 70.0}) {
    for (const double azimuth : {20.0, 50.8, 85.0, 90.0, 135.0, 160.0, 340.0}) {
      const auto a = simulate_ascent(falcon9, mission_from(latitude, azimuth, std::nullopt), FlightSettings{});
      ASSERT_NE(a.outcome, FlightOutcome::crashed) << latitude << " " << azimuth << ": " << a.reason;
      ASSERT_GT(a.final_orbit.semi_major_axis_m, earth.radius_m) << a.reason;
      const double v_orbit = std::sqrt(earth.gravitational_parameter / a.final_orbit.semi_major_axis_m);
      EXPECT_NEAR(rad_to_deg(a.final_orbit.inclination_rad),
                  expected_inclination_deg(earth, latitude, azimuth, v_orbit), 0.5)
          << "latitude " << latitude << " deg, azimuth " << azimuth << " deg";
    }
  }
}

TEST_F(Ascent, AnAzimuthFromTheTargetInclinationReachesIt) {
  // REQ-TR-003: within 1 deg of the target, prograde and retrograde (Cape to the ISS's 51.6 deg,
  // Plesetsk to a 98 deg sun-synchronous orbit, Kourou-like to 10 deg).
  const struct {
    double latitude_deg, inclination_deg;
  } cases[] = {{28.61, 51.6}, {28.61, 30.0}, {62.93, 98.0}, {62.93, 70.0}, {5.2, 10.0}, {45.0, 135.0}};
  for (const auto& c : cases) {
    const auto a =
        simulate_ascent(falcon9, mission_from(c.latitude_deg, std::nullopt, c.inclination_deg), FlightSettings{});
    ASSERT_GT(a.final_orbit.semi_major_axis_m, earth.radius_m) << a.reason;
    EXPECT_NEAR(rad_to_deg(a.final_orbit.inclination_rad), c.inclination_deg, 1.0)
        << "from " << c.latitude_deg << " deg";
  }
}

TEST_F(Ascent, TheTopStageCutsOffOnTheTargetEnergy) {
  // With propellant to spare, the top stage stops burning when the osculating semi-major axis is
  // Earth radius + target altitude (vis-viva), and keeps the rest of its propellant.
  Mission m = validation::ses10_mission();
  m.cutoff = UpperStageCutoff::target_energy;
  const auto a = simulate_ascent(falcon9, m, FlightSettings{});
  ASSERT_TRUE(a.outcome == FlightOutcome::orbit_reached || a.outcome == FlightOutcome::orbit_not_reached) << a.reason;
  EXPECT_NEAR(a.final_orbit.semi_major_axis_m, earth.radius_m + m.target_altitude_m, 1.0);
  EXPECT_GT(a.propellant_left_kg, 1000.0);
  m.cutoff = UpperStageCutoff::burnout;
  const auto burnout = simulate_ascent(falcon9, m, FlightSettings{});
  EXPECT_LT(burnout.propellant_left_kg, 1.0);
  EXPECT_LT(a.final_time_s, burnout.final_time_s - 10);  // the cutoff comes before burn-out
  EXPECT_GT(burnout.final_orbit.semi_major_axis_m, a.final_orbit.semi_major_axis_m + 100e3);
}

TEST(OrbitCriterion, ASuborbitalArcIsNotAnOrbit) {
  // The case: 635 km altitude, e = 0.096, a = 6441 km: the periapsis is 555 km underground.
  // THESIS (REQ-TR-001..002 as printed) accepts it at a 650 km target; ORBIT does not.
  Mission m;
  m.target_altitude_m = 650e3;
  OrbitalElements arc;
  arc.semi_major_axis_m = 6441e3;
  arc.eccentricity = 0.096;
  arc.periapsis_altitude_m = arc.semi_major_axis_m * (1 - arc.eccentricity) - 6378137.0;
  arc.apoapsis_altitude_m = arc.semi_major_axis_m * (1 + arc.eccentricity) - 6378137.0;
  ASSERT_LT(arc.periapsis_altitude_m, -500e3);
  m.criterion = OrbitCriterion::thesis;
  EXPECT_TRUE(check_orbit(m, 635e3, arc).reached);
  m.criterion = OrbitCriterion::orbit;
  const auto check = check_orbit(m, 635e3, arc);
  EXPECT_FALSE(check.reached);
  EXPECT_NE(check.reason.find("periapsis"), std::string::npos) << check.reason;

  // A circular 650 km orbit passes both; one with its periapsis 30 km low (4.6 %) fails ORBIT's 3 %.
  OrbitalElements circular{6378137.0 + 650e3, 0.0, 0.0, 650e3, 650e3};
  EXPECT_TRUE(check_orbit(m, 650e3, circular).reached);
  OrbitalElements low{6378137.0 + 635e3, 15e3 / (6378137.0 + 635e3), 0.0, 620e3, 650e3};
  EXPECT_FALSE(check_orbit(m, 650e3, low).reached);
  OrbitalElements escape{-1e7, 1.2, 0.0, 400e3, INFINITY};
  EXPECT_FALSE(check_orbit(m, 650e3, escape).reached);
}

TEST(OrbitCriterion, ReachedIsMissedByNothing) {
  // One definition for the ascent's "reached" and the constrained fitness's violation: the sum of
  // the relative misses beyond the tolerances (hand values), zero exactly when the orbit is reached.
  Mission m;
  m.target_altitude_m = 650e3;
  m.target_inclination_rad = deg_to_rad(98.0);
  const double r_e = 6378137.0;
  // ORBIT: circular 715 km (10 % high), at 98.5 deg (within 1 deg): each apsis 10 % - 3 % beyond.
  const OrbitalElements high{r_e + 715e3, 0.0, deg_to_rad(98.5), 715e3, 715e3};
  auto a = assess_orbit(m, 715e3, high);
  EXPECT_FALSE(a.reached());
  EXPECT_NEAR(a.miss(), 2 * (0.10 - 0.03), 1e-12);
  EXPECT_FALSE(check_orbit(m, 715e3, high).reached);
  // 650 km at 100 deg: only the inclination, 2 deg - 1 deg beyond, in radians.
  const OrbitalElements tilted{r_e + 650e3, 0.0, deg_to_rad(100.0), 650e3, 650e3};
  EXPECT_NEAR(assess_orbit(m, 650e3, tilted).miss(), deg_to_rad(1.0), 1e-12);
  const auto check = check_orbit(m, 650e3, tilted);
  EXPECT_FALSE(check.reached);
  EXPECT_EQ(check.reason.find("inclination"), 0U) << check.reason;
  // Reached: nothing missed.
  const OrbitalElements on_target{r_e + 650e3, 0.0, deg_to_rad(98.2), 650e3, 650e3};
  EXPECT_TRUE(assess_orbit(m, 650e3, on_target).reached());
  EXPECT_EQ(assess_orbit(m, 650e3, on_target).miss(), 0.0);
  EXPECT_TRUE(check_orbit(m, 650e3, on_target).reached);
  // An escape: 2 + e; THESIS: the final altitude and the eccentricity beyond their limits.
  const OrbitalElements escape{-1e7, 1.2, deg_to_rad(98.0), 400e3, INFINITY};
  EXPECT_NEAR(assess_orbit(m, 650e3, escape).miss(), 3.2, 1e-12);
  m.criterion = OrbitCriterion::thesis;
  const OrbitalElements eccentric{r_e + 650e3, 0.15, deg_to_rad(98.0), 0, 0};
  EXPECT_NEAR(assess_orbit(m, 715e3, eccentric).miss(), (0.10 - 0.03) + (0.15 - 0.1), 1e-12);
  EXPECT_FALSE(check_orbit(m, 715e3, eccentric).reached);
}

TEST(OrbitFitness, ThePeriapsisPullsTowardARealOrbit) {
  // Case 3 of the fitness (Eq. 6.3-6.6): at the same semi-major axis, eccentricity and final
  // altitude, the arc with the higher periapsis scores better (lower) under ORBIT; under THESIS
  // (Eq. 6.3 as printed) they tie.
  Mission m;
  m.target_altitude_m = 650e3;
  const EarthModel earth;
  AscentResult underground, higher;
  underground.final_altitude_m = higher.final_altitude_m = 640e3;
  underground.final_orbit = {earth.radius_m + 300e3, 0.09, 0.0, -300e3, 900e3};
  higher.final_orbit = {earth.radius_m + 300e3, 0.09, 0.0, 100e3, 900e3};
  EXPECT_LT(problem::orbit_not_reached_fitness(m, earth, higher),
            problem::orbit_not_reached_fitness(m, earth, underground));
  // Both within case 3's range: -1e6 (s_a + s_e + s_p) p with s_a <= 2, s_e <= 1, s_p <= 1, p <= 16.
  EXPECT_GE(problem::orbit_not_reached_fitness(m, earth, higher), -1e6 * 4 * 16);
  EXPECT_LT(problem::orbit_not_reached_fitness(m, earth, underground), 0.0);
  m.criterion = OrbitCriterion::thesis;
  EXPECT_EQ(problem::orbit_not_reached_fitness(m, earth, higher),
            problem::orbit_not_reached_fitness(m, earth, underground));
}

TEST_F(Ascent, TheMecoConstraintOfAReusableAscent) {
  // Section 4.3: a reusable vehicle's MECO altitude must exceed its MECO downrange distance. The
  // SES-10 ascent is shallow (the thesis's Table 4.2: 65 km up, 89 km downrange): a violation.
  Mission m = validation::ses10_mission();
  m.meco_altitude_above_downrange = true;
  const auto a = simulate_ascent(falcon9, m, FlightSettings{});
  ASSERT_GT(a.meco_downrange_m, a.meco_altitude_m);
  const auto is_meco = [](const Violation& v) { return v.constraint == "meco_downrange"; };
  EXPECT_TRUE(std::any_of(a.violations.begin(), a.violations.end(), is_meco));
  m.meco_altitude_above_downrange = false;
  const auto off = simulate_ascent(falcon9, m, FlightSettings{});
  EXPECT_TRUE(std::none_of(off.violations.begin(), off.violations.end(), is_meco));
}

}  // namespace
}  // namespace srlv
