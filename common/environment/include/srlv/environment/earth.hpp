#pragma once
// The Earth of the flight model: a rotating sphere of the WGS-84 equatorial radius with central
// gravity and, optionally, J2. Frames: inertial (ECI: z along the rotation axis, x through the
// launch site's meridian at t = 0), Earth-fixed (rotating with the Earth), local vertical at a
// point (up, east, north). Positions and velocities in m and m/s, angles in rad.

#include <Eigen/Core>

namespace srlv {

using Vec3 = Eigen::Vector3d;

struct EarthModel {
  double radius_m = 6378137.0;                      // WGS-84 semi-major axis
  double rotation_rate_radps = 7.292115e-5;         // WGS-84 (NIMA TR8350.2)
  double gravitational_parameter = 3.986004418e14;  // WGS-84, m^3/s^2
  double j2 = 1.08262668e-3;                        // WGS-84 / EGM96 second zonal harmonic
  bool use_j2 = false;
};

// Gravitational acceleration at an inertial position (central, with J2 when enabled).
Vec3 gravity_mps2(const EarthModel& earth, const Vec3& r_m);

// Inertial position of a point fixed to the Earth (geocentric latitude and longitude on the sphere,
// longitude measured from the inertial x axis at t = 0) at time t.
Vec3 earth_fixed_point_m(const EarthModel& earth, double latitude_rad, double longitude_rad, double altitude_m,
                         double t_s);

// Velocity of the Earth's surface (the atmosphere) at r: omega x r.
Vec3 earth_rotation_velocity_mps(const EarthModel& earth, const Vec3& r_m);

struct LocalFrame {
  Vec3 up, east, north;
};
LocalFrame local_frame(const Vec3& r_m);

struct GeographicPosition {
  double latitude_rad = 0;
  double longitude_rad = 0;  // Earth-fixed, from the launch meridian's inertial position at t = 0
  double altitude_m = 0;
};
GeographicPosition geographic(const EarthModel& earth, const Vec3& r_m, double t_s);

// Great-circle distance on the sphere between two points (haversine).
double great_circle_distance_m(const EarthModel& earth, double lat1_rad, double lon1_rad, double lat2_rad,
                               double lon2_rad);

// Launch azimuth (clockwise from north) for a target inclination from a launch latitude, with the
// Earth-rotation correction for the launch site's eastward speed, the ascending (north-going)
// solution: sin(beta_inertial) = cos(i)/cos(lat); the relative azimuth follows from removing the
// surface speed from an inertial velocity of orbital_speed_mps in that direction. Retrograde
// inclinations (above 90 deg) give azimuths west of north. Returns NaN when the inclination
// cannot be reached directly (|cos i| > cos lat).
double launch_azimuth_rad(const EarthModel& earth, double latitude_rad, double inclination_rad,
                          double orbital_speed_mps);

// The inverse: the inertial azimuth (clockwise from north) of a ground-relative launch azimuth, for
// a vehicle that ends at orbital_speed_mps: the surface speed at the latitude added to a relative
// velocity along the ground azimuth, the sum of magnitude orbital_speed_mps.
double inertial_azimuth_rad(const EarthModel& earth, double latitude_rad, double ground_azimuth_rad,
                            double orbital_speed_mps);

}  // namespace srlv
