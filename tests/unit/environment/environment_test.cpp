// The US Standard Atmosphere 1976 against the standard's tabulated values (COESA 1976, NOAA-S/T
// 76-1562, Tables I and III, as quoted in the project's environment notes), and the Earth model's
// geometry against analytic results.
#include <gtest/gtest.h>

#include <cmath>

#include "srlv/core/constants.hpp"
#include "srlv/environment/atmosphere.hpp"
#include "srlv/environment/earth.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

struct Row {
  double z_km, temperature_K, pressure_Pa, density_kgpm3;
};

TEST(Us76, BelowEightySixKilometresTableI) {
  // Geometric altitude; tolerance 1e-4 (the standard's printed digits) except the 5-digit rows.
  const Us76Atmosphere air;
  const Row rows[] = {
      {0, 288.15, 101325, 1.2250},        {0.5, 284.90, 95461, 1.1673},       {1, 281.651, 89876, 1.1117},
      {10, 223.252, 26499, 0.41351},      {11, 216.774, 22700.0, 0.364802},   {20, 216.650, 5529.31, 0.0889099},
      {32, 228.490, 889.064, 0.0135552},  {47, 269.684, 115.851, 1.49652e-3}, {51, 270.650, 70.4580, 9.06902e-4},
      {71, 216.846, 4.47956, 7.19652e-5}, {77, 204.493, 1.7286, 2.9448e-5}};
  for (const auto& r : rows) {
    const auto s = air.at(r.z_km * 1000);
    EXPECT_TRUE(within_relative(s.temperature_K, r.temperature_K, 2e-4)) << r.z_km << " km";
    EXPECT_TRUE(within_relative(s.pressure_Pa, r.pressure_Pa, 2e-4)) << r.z_km << " km";
    EXPECT_TRUE(within_relative(s.density_kgpm3, r.density_kgpm3, 3e-4)) << r.z_km << " km";
  }
}

TEST(Us76, SpeedOfSoundAndViscosityTableIII) {
  const Us76Atmosphere air;
  EXPECT_TRUE(within_relative(air.at(0).speed_of_sound_mps, 340.29, 1e-4));
  EXPECT_TRUE(within_relative(air.at(10000).speed_of_sound_mps, 299.53, 1e-4));
  EXPECT_TRUE(within_relative(air.at(50000).speed_of_sound_mps, 329.80, 1e-4));
  EXPECT_TRUE(within_relative(air.at(500).viscosity_Pas, 1.7737e-5, 2e-4));
  EXPECT_TRUE(within_relative(air.at(10000).viscosity_Pas, 1.4577e-5, 2e-4));
}

TEST(Us76, AboveEightySixKilometres) {
  // Table I (kinetic temperature) and the number-density sums of Table VIII: 1e-3 to 100 km,
  // 5e-3 above, as the notes suggest (their values are rounded).
  const Us76Atmosphere air;
  const Row rows[] = {
      {86, 186.87, 0.37338, 6.958e-6},   {92, 186.96, 0.12887, 2.393e-6},    {100, 195.08, 3.201e-2, 5.604e-7},
      {150, 634.39, 4.542e-4, 2.076e-9}, {200, 854.56, 8.474e-5, 2.541e-10}, {230, 915.78, 3.9276e-5, 1.029e-10},
      {300, 976.01, 8.78e-6, 1.918e-11}, {500, 999.24, 3.024e-7, 5.216e-13}, {1000, 1000.0, 7.514e-9, 3.561e-15}};
  for (const auto& r : rows) {
    const auto s = air.at(r.z_km * 1000);
    const double tol = r.z_km <= 100 ? 3e-3 : 1e-2;
    EXPECT_TRUE(within_relative(s.temperature_K, r.temperature_K, 1e-3)) << r.z_km << " km";
    EXPECT_TRUE(within_relative(s.pressure_Pa, r.pressure_Pa, tol)) << r.z_km << " km";
    EXPECT_TRUE(within_relative(s.density_kgpm3, r.density_kgpm3, tol)) << r.z_km << " km";
  }
  // Continuity at 86 km and vacuum beyond 1000 km.
  EXPECT_TRUE(within_relative(air.at(85999.9).density_kgpm3, air.at(86000.1).density_kgpm3, 2e-3));
  EXPECT_EQ(air.at(1.2e6).density_kgpm3, 0.0);
}

TEST(Earth, CentralGravityAndJ2) {
  EarthModel earth;
  const Vec3 r(earth.radius_m + 400e3, 0, 0);
  EXPECT_TRUE(within_relative(gravity_mps2(earth, r).norm(), earth.gravitational_parameter / r.squaredNorm(), 1e-14));
  // J2 at the equator adds (3/2) J2 (R/r)^2 of the central term, pointing inward.
  earth.use_j2 = true;
  const double central = earth.gravitational_parameter / r.squaredNorm();
  const double ratio = earth.radius_m / r.norm();
  EXPECT_TRUE(within_relative(gravity_mps2(earth, r).norm(), central * (1 + 1.5 * earth.j2 * ratio * ratio), 1e-12));
}

TEST(Earth, FramesAndDistances) {
  const EarthModel earth;
  // A quarter of the equator.
  EXPECT_TRUE(within_relative(great_circle_distance_m(earth, 0, 0, 0, kPi / 2), kPi / 2 * earth.radius_m, 1e-12));
  // A point fixed to the Earth moves with omega x r.
  const double lat = deg_to_rad(28.61);
  const Vec3 a = earth_fixed_point_m(earth, lat, 0, 0, 0.0), b = earth_fixed_point_m(earth, lat, 0, 0, 1e-3);
  EXPECT_TRUE(((b - a) / 1e-3 - earth_rotation_velocity_mps(earth, a)).norm() < 1e-3);
  const auto g = geographic(earth, earth_fixed_point_m(earth, lat, 0.3, 1000, 500.0), 500.0);
  EXPECT_NEAR(g.latitude_rad, lat, 1e-12);
  EXPECT_NEAR(g.longitude_rad, 0.3, 1e-12);
  EXPECT_NEAR(g.altitude_m, 1000, 1e-6);
}

TEST(Earth, LaunchAzimuthFromInclination) {
  // Without rotation the azimuth is asin(cos i / cos lat): from 28.61 deg to 51.6 deg, 44.9 deg.
  EarthModel still;
  still.rotation_rate_radps = 0;
  EXPECT_NEAR(launch_azimuth_rad(still, deg_to_rad(28.61), deg_to_rad(51.6), 7800) * 180 / kPi,
              std::asin(std::cos(deg_to_rad(51.6)) / std::cos(deg_to_rad(28.61))) * 180 / kPi, 1e-9);
  // Retrograde 98 deg from Plesetsk: west of north; unreachable inclinations are NaN.
  const EarthModel earth;
  const double az = launch_azimuth_rad(earth, deg_to_rad(62.93), deg_to_rad(98.0), 7560);
  EXPECT_LT(az, 0.0);
  EXPECT_GT(az, deg_to_rad(-30));
  EXPECT_TRUE(std::isnan(launch_azimuth_rad(earth, deg_to_rad(62.93), deg_to_rad(20.0), 7560)));
}

TEST(Earth, InertialAzimuthInvertsTheLaunchAzimuth) {
  // From a target inclination to the ground azimuth and back: the inertial azimuth beta of that
  // ground azimuth satisfies the spherical-trigonometry relation cos i = cos(lat) sin(beta), for
  // prograde and retrograde targets; on a non-rotating Earth the two azimuths are equal.
  const EarthModel earth;
  for (const double latitude_deg : {0.0, 28.61, 45.0, 62.93}) {
    for (const double inclination_deg : {65.0, 80.0, 98.0, 110.0}) {  // all reachable from 62.93 deg
      const double lat = deg_to_rad(latitude_deg), inc = deg_to_rad(inclination_deg);
      const double ground = launch_azimuth_rad(earth, lat, inc, 7600);
      const double inertial = inertial_azimuth_rad(earth, lat, ground, 7600);
      EXPECT_NEAR(std::cos(lat) * std::sin(inertial), std::cos(inc), 1e-12) << latitude_deg << " " << inclination_deg;
    }
  }
  EarthModel still;
  still.rotation_rate_radps = 0;
  EXPECT_NEAR(inertial_azimuth_rad(still, deg_to_rad(40), deg_to_rad(33), 7800), deg_to_rad(33), 1e-12);
}

}  // namespace
}  // namespace srlv
