// The slender-body aerodynamics against the references of the project's aerodynamics notes.
#include <gtest/gtest.h>

#include <cmath>

#include "srlv/aerodynamics/slender_body.hpp"
#include "srlv/core/constants.hpp"
#include "support/reference.hpp"

namespace srlv {
namespace {

using test::within_relative;

TEST(Aerodynamics, FlatFaceStagnationDrag) {
  // Hoerner via Niskanen Eq. B.1-B.2, the notes' table: 0.85, 0.904, 1.089, 1.307, 1.412, 1.494, 1.538.
  const double m[] = {0, 0.5, 1.0, 1.5, 2, 3, 5};
  const double c[] = {0.85, 0.904, 1.089, 1.307, 1.412, 1.494, 1.538};
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(flat_face_drag(m[i]), c[i], 2e-3) << "M " << m[i];
}

TEST(Aerodynamics, BaseDragAgainstMilHdbk762) {
  // Fleeman's fit against MIL-HDBK-762 Fig. 5-140 (notes' table): within 0.05 of the data (its worst,
  // 0.043, at M 0.8), and the vacuum cap.
  const double m[] = {0.8, 1.5, 2.0, 2.5, 3.0, 4.0};
  const double c[] = {0.16, 0.173, 0.146, 0.120, 0.098, 0.0675};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(base_drag(m[i]), c[i], 0.05) << "M " << m[i];
  EXPECT_LE(base_drag(10), 2.0 / (1.4 * 100));
}

TEST(Aerodynamics, SkinFrictionTurbulentFlatPlate) {
  // Niskanen Eq. 3.81: Re 1e7, smooth: 1/(1.5 ln Re - 5.6)^2 = 2.93e-3; subsonic compressibility (1 - 0.1 M^2).
  EXPECT_NEAR(skin_friction_coefficient(1e7, 0, 1e-9), 1 / std::pow(1.5 * std::log(1e7) - 5.6, 2), 1e-12);
  EXPECT_NEAR(skin_friction_coefficient(1e7, 0.5, 1e-9), 0.975 / std::pow(1.5 * std::log(1e7) - 5.6, 2), 1e-12);
}

TEST(Aerodynamics, ZeroLiftDragOfALauncherBody) {
  // A 10 m fairing-nosed 70 m cylinder (Falcon 9 class) at M 0.5: C_A0 of a few tenths (friction ~0.2,
  // base ~0.15, nose ~0.01); supersonic cone wave drag 2.1 sin^2 + 0.5 sin / beta (Hoerner).
  SlenderBody body{.length_m = 70, .diameter_m = 3.66, .nose_length_m = 10};
  const auto c = aerodynamic_coefficients(body, {.mach = 0.5, .reynolds_per_m = 1.0e7});
  EXPECT_GT(c.axial, 0.25);
  EXPECT_LT(c.axial, 0.55);
  EXPECT_NEAR(c.lift, 0.0, 1e-12);
  const double eps = std::atan(3.66 / 20);
  EXPECT_NEAR(cone_wave_drag(2.0, eps), 2.1 * std::sin(eps) * std::sin(eps) + 0.5 * std::sin(eps) / std::sqrt(3.0),
              1e-12);
}

TEST(Aerodynamics, NormalForceSlopeIsTwoPerRadian) {
  // Slender-body theory: C_N_alpha = 2 S_b / S_ref per radian at small alpha (Jorgensen's potential term).
  SlenderBody body{.length_m = 40, .diameter_m = 3.66, .nose_length_m = 8};
  const double a = 1e-5;  // the viscous crossflow term, of order alpha^2, vanishes
  const auto c = aerodynamic_coefficients(body, {.mach = 2, .reynolds_per_m = 1e6, .angle_of_attack_rad = a});
  EXPECT_NEAR(c.normal / a, 2.0, 0.01);
}

TEST(Aerodynamics, JorgensenEtaFit) {
  // Jorgensen Fig. 2 (notes' table): 0.592 at 3, 0.671 at 9, 0.754 at 20.
  EXPECT_NEAR(jorgensen_eta(3), 0.592, 0.005);
  EXPECT_NEAR(jorgensen_eta(9), 0.671, 0.005);
  EXPECT_NEAR(jorgensen_eta(20), 0.754, 0.005);
}

TEST(Aerodynamics, BaseFirstAndRetroPropulsion) {
  // Base-first at 180 deg: face plus base drag, all of it drag; with the supersonic retro-propulsion
  // reduction on, retro-thrust at C_T >= 1 leaves 5 %.
  SlenderBody stage{.length_m = 47, .diameter_m = 3.66, .retro_drag_floor = 0.05};
  const auto off = aerodynamic_coefficients(stage, {.mach = 2, .reynolds_per_m = 1e6, .angle_of_attack_rad = kPi});
  EXPECT_NEAR(off.drag, flat_face_drag(2) + base_drag(2), 1e-12);
  EXPECT_NEAR(off.lift, 0, 1e-12);
  const auto on = aerodynamic_coefficients(
      stage,
      {.mach = 2, .reynolds_per_m = 1e6, .angle_of_attack_rad = kPi, .thrusting = true, .thrust_coefficient = 5});
  EXPECT_NEAR(on.drag, 0.05 * off.drag, 1e-12);
}

}  // namespace
}  // namespace srlv
