#include "srlv/environment/earth.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

namespace srlv {

Vec3 gravity_mps2(const EarthModel& earth, const Vec3& r) {
  const double r2 = r.squaredNorm();
  const double rn = std::sqrt(r2);
  Vec3 g = -earth.gravitational_parameter / (r2 * rn) * r;
  if (earth.use_j2) {
    // Vallado, Fundamentals of Astrodynamics and Applications, Eq. 8-30.
    const double k = 1.5 * earth.j2 * earth.gravitational_parameter * earth.radius_m * earth.radius_m / (r2 * r2 * rn);
    const double z2 = r.z() * r.z() / r2;
    g += k * Vec3(r.x() * (5 * z2 - 1), r.y() * (5 * z2 - 1), r.z() * (5 * z2 - 3));
  }
  return g;
}

Vec3 earth_fixed_point_m(const EarthModel& earth, double latitude_rad, double longitude_rad, double altitude_m,
                         double t_s) {
  const double radius = earth.radius_m + altitude_m;
  const double lon = longitude_rad + earth.rotation_rate_radps * t_s;
  return radius *
         Vec3(std::cos(latitude_rad) * std::cos(lon), std::cos(latitude_rad) * std::sin(lon), std::sin(latitude_rad));
}

Vec3 earth_rotation_velocity_mps(const EarthModel& earth, const Vec3& r) {
  return Vec3(-earth.rotation_rate_radps * r.y(), earth.rotation_rate_radps * r.x(), 0.0);
}

LocalFrame local_frame(const Vec3& r) {
  LocalFrame f;
  f.up = r.normalized();
  f.east = Vec3::UnitZ().cross(f.up);
  const double n = f.east.norm();
  f.east = n > 1e-12 ? Vec3(f.east / n) : Vec3::UnitY();  // at a pole, any east will do
  f.north = f.up.cross(f.east);
  return f;
}

GeographicPosition geographic(const EarthModel& earth, const Vec3& r, double t_s) {
  const double rn = r.norm();
  GeographicPosition g;
  g.altitude_m = rn - earth.radius_m;
  g.latitude_rad = std::asin(r.z() / rn);
  g.longitude_rad = std::remainder(std::atan2(r.y(), r.x()) - earth.rotation_rate_radps * t_s, 2 * M_PI);
  return g;
}

double great_circle_distance_m(const EarthModel& earth, double lat1, double lon1, double lat2, double lon2) {
  const double s1 = std::sin((lat2 - lat1) / 2), s2 = std::sin((lon2 - lon1) / 2);
  const double h = s1 * s1 + std::cos(lat1) * std::cos(lat2) * s2 * s2;
  return 2 * earth.radius_m * std::asin(std::min(1.0, std::sqrt(h)));
}

double launch_azimuth_rad(const EarthModel& earth, double latitude_rad, double inclination_rad,
                          double orbital_speed_mps) {
  const double s = std::cos(inclination_rad) / std::cos(latitude_rad);
  if (std::abs(s) > 1.0) return std::numeric_limits<double>::quiet_NaN();
  const double inertial = std::asin(s);  // clockwise from north, north-going
  const double surface_speed = earth.rotation_rate_radps * earth.radius_m * std::cos(latitude_rad);
  const double east = orbital_speed_mps * std::sin(inertial) - surface_speed;
  const double north = orbital_speed_mps * std::cos(inertial);
  return std::atan2(east, north);
}

double inertial_azimuth_rad(const EarthModel& earth, double latitude_rad, double ground_azimuth_rad,
                            double orbital_speed_mps) {
  const double surface_speed_mps = earth.rotation_rate_radps * earth.radius_m * std::cos(latitude_rad);
  // The relative speed along the ground azimuth that, with the surface speed, makes orbital_speed_mps.
  const double along_east = std::sin(ground_azimuth_rad), along_north = std::cos(ground_azimuth_rad);
  // |u a + s e| = V  =>  u^2 + 2 u s a_e + s^2 - V^2 = 0
  const double b = surface_speed_mps * along_east;
  const double u =
      -b + std::sqrt(b * b - surface_speed_mps * surface_speed_mps + orbital_speed_mps * orbital_speed_mps);
  return std::atan2(u * along_east + surface_speed_mps, u * along_north);
}

}  // namespace srlv
