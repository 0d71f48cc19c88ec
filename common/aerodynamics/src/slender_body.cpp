#include "srlv/aerodynamics/slender_body.hpp"

#include <algorithm>
#include <iterator>
#include <cmath>

#include "srlv/core/constants.hpp"

namespace srlv {
namespace {

double interpolate(const double* x, const double* y, std::size_t n, double at) {
  if (at <= x[0]) return y[0];
  if (at >= x[n - 1]) return y[n - 1];
  std::size_t i = 1;
  while (x[i] < at) ++i;
  const double t = (at - x[i - 1]) / (x[i] - x[i - 1]);
  return y[i - 1] + t * (y[i] - y[i - 1]);
}

// Axial force at zero angle of attack, nose-first.
double nose_first_axial(const SlenderBody& b, const FlowConditions& f) {
  const double s_ref = kPi * b.diameter_m * b.diameter_m / 4;
  const double fineness = b.length_m / b.diameter_m;
  const double cf = skin_friction_coefficient(f.reynolds_per_m * b.length_m, f.mach, b.roughness_m / b.length_m);
  const double wetted = kPi * b.diameter_m * b.length_m;
  const double friction = cf * (1 + 1 / (2 * fineness)) * wetted / s_ref;  // Niskanen Eq. 3.85
  const double wave = b.nose_length_m > 0 ? cone_wave_drag(f.mach, std::atan(b.diameter_m / (2 * b.nose_length_m)))
                                          : flat_face_drag(f.mach);
  const double base_area =
      f.thrusting ? std::max(0.0, s_ref - b.nozzle_exit_area_m2) : s_ref;  // Fleeman: nozzles fill the base
  return friction + wave + base_drag(f.mach) * base_area / s_ref;
}

}  // namespace

double skin_friction_coefficient(double reynolds, double mach, double relative_roughness) {
  if (reynolds < 1e4) return 1.48e-2;
  const double log_reynolds = std::log(reynolds);
  const double smooth_root = 1.50 * log_reynolds - 5.6;
  double cf = 1.0 / (smooth_root * smooth_root);  // turbulent, smooth
  // Roughness-limited above the critical Reynolds number 51 (k/L)^-1.039, compared in logarithms.
  const double log_roughness = std::log(relative_roughness);
  const bool roughness_limited = log_reynolds > std::log(51.0) - 1.039 * log_roughness;
  if (roughness_limited) cf = 0.032 * std::exp(0.2 * log_roughness);  // 0.032 (k/L)^0.2
  if (mach < 1.0) return cf * (1 - 0.1 * mach * mach);
  const double turbulent = cf / std::pow(1 + 0.15 * mach * mach, 0.58);
  return roughness_limited ? std::max(turbulent, cf / (1 + 0.18 * mach * mach)) : turbulent;
}

double cone_wave_drag(double mach, double eps) {
  const double s = std::sin(eps);
  const double subsonic = 0.8 * s * s;  // joint angle of a cone is its half angle
  const auto supersonic = [s](double m) { return 2.1 * s * s + 0.5 * s / std::sqrt(m * m - 1); };
  if (mach <= 0.8) return subsonic;
  if (mach <= 1.0) return subsonic + (s - subsonic) * (mach - 0.8) / 0.2;  // to 1.0 sin(eps) at M 1
  if (mach <= 1.3) return s + (supersonic(1.3) - s) * (mach - 1.0) / 0.3;
  return supersonic(mach);
}

double base_drag(double mach) {
  const double empirical = mach < 1.0 ? 0.12 + 0.13 * mach * mach : 0.25 / mach;
  return mach > 1.0 ? std::min(empirical, 2.0 / (1.4 * mach * mach)) : empirical;  // vacuum-base cap
}

double flat_face_drag(double mach) {
  const double m2 = mach * mach;
  const double stagnation =
      mach < 1.0 ? 1 + m2 / 4 + m2 * m2 / 40 : 1.84 - 0.76 / m2 + 0.166 / (m2 * m2) + 0.035 / (m2 * m2 * m2);
  return 0.85 * stagnation;
}

double crossflow_drag(double mc) {
  // Jorgensen Fig. 1 (as digitised in the notes).
  static constexpr double m[] = {0.0, 0.3, 0.5, 0.6, 0.8, 0.9, 0.975, 1.1, 1.27, 1.5, 2.0, 2.5, 3.3, 4.0, 4.8};
  static constexpr double c[] = {1.2, 1.2, 1.30, 1.45, 1.5, 1.7, 2.05, 1.79, 1.59, 1.53, 1.41, 1.36, 1.32, 1.29, 1.275};
  return interpolate(m, c, std::size(m), mc);
}

double jorgensen_eta(double f) {
  // AeroSandbox's fit of Jorgensen Fig. 2.
  const double t = 13.00645 / (f + 24.36756);
  return 1 - 23.00906 / (f + 122.7690) - t * t;
}

ForceCoefficients aerodynamic_coefficients(const SlenderBody& b, const FlowConditions& f) {
  const double fineness = b.length_m / b.diameter_m;
  const double planform_ratio = 4 * fineness / kPi;  // S_p / S_ref = d L / (pi d^2 / 4)
  const bool base_first = f.angle_of_attack_rad > kPi / 2;
  const double a = base_first ? kPi - f.angle_of_attack_rad : f.angle_of_attack_rad;  // from the leading end
  const double sa = std::sin(a), ca = std::cos(a);
  ForceCoefficients c;
  c.normal = jorgensen_eta(fineness) * crossflow_drag(f.mach * sa) * planform_ratio * sa * sa;
  if (base_first) {
    const double no_jet = flat_face_drag(f.mach) * ca * ca + base_drag(f.mach) + b.grid_fin_axial_coefficient;
    const double kept =
        f.thrusting ? std::max(b.retro_drag_floor, 1.0 - (1.0 - b.retro_drag_floor) * f.thrust_coefficient) : 1.0;
    c.axial = no_jet * kept;
  } else {
    c.axial = nose_first_axial(b, f) * ca * ca;
    c.normal += std::sin(2 * a) * std::cos(a / 2);  // potential term (S_b = S_ref for a cylinder)
  }
  c.drag = c.axial * ca + c.normal * sa;
  c.lift = c.normal * ca - c.axial * sa;
  return c;
}

}  // namespace srlv
