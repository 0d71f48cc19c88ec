// The reuse-trajectory problem's objectives (thesis Eq. 6.8-6.11 with the project's penalties) and
// the return's config fields, on hand-made returns with known numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "srlv/config/read_flight.hpp"
#include "srlv/config/read_vehicle.hpp"
#include "srlv/problem/reuse_problem.hpp"

namespace srlv::problem {
namespace {

DescentResult ended(ReturnEnd end, double altitude_m, double speed_mps, double distance_m) {
  DescentResult d;
  d.flown = true;
  d.end = end;
  d.landing_altitude_m = altitude_m;
  d.landing_speed_mps = speed_mps;
  d.landing_distance_m = distance_m;
  d.landed = std::abs(altitude_m) <= 1 && speed_mps <= 5 && distance_m <= 5000;
  return d;
}

TEST(ReturnFitness, Equations6_8To6_11) {
  // Stopped 3 m up, 2 m/s, 1 km away: p = 1, f = (3, 2, 1000). Hitting the ground at 150 m/s 20 km
  // away: p = 1e9 (v > 100 m/s and dd > 10 km).
  EXPECT_EQ(return_fitness(ended(ReturnEnd::stopped, 3, 2, 1000)).objectives, (std::vector<double>{3, 2, 1000}));
  EXPECT_EQ(return_fitness(ended(ReturnEnd::touchdown, 0, 150, 20e3)).objectives,
            (std::vector<double>{0, 150e9, 20e3 * 1e9}));
}

TEST(ReturnFitness, InfeasibleReturnsTakeAFinitePenaltyOrderedByHowCloseTheyCame) {
  // A re-entry burn that stopped the fall 30 km up, and a stage that ran dry and hit the ground at
  // 30 m/s within 2 km: both would score p = 1 by Eq. 6.11; they take p = 1e6, finite, worse than a
  // feasible return with the same misses, and the nearer of two such returns still scores better.
  const auto stopped_high = return_fitness(ended(ReturnEnd::reentry_burn_stopped, 30e3, 20, 2000));
  const auto stopped_higher = return_fitness(ended(ReturnEnd::reentry_burn_stopped, 40e3, 20, 2000));
  EXPECT_EQ(stopped_high.objectives, (std::vector<double>{30e3 * 1e6, 20e6, 2000e6}));
  EXPECT_LT(stopped_high.objectives[0], stopped_higher.objectives[0]);
  const auto dry = return_fitness(ended(ReturnEnd::ran_dry, 0, 30, 2000));
  const auto drier = return_fitness(ended(ReturnEnd::ran_dry, 0, 60, 2000));
  const auto touchdown = return_fitness(ended(ReturnEnd::touchdown, 0, 30, 2000));
  EXPECT_EQ(dry.objectives[1], 30e6);
  EXPECT_LT(dry.objectives[1], drier.objectives[1]);
  EXPECT_GT(dry.objectives[1], touchdown.objectives[1]);
  for (const auto& f : {stopped_high, stopped_higher, dry, drier})
    for (double x : f.objectives) EXPECT_TRUE(std::isfinite(x));
  EXPECT_TRUE(infeasible_return(ended(ReturnEnd::ran_dry, 0, 30, 2000)));
  EXPECT_FALSE(infeasible_return(ended(ReturnEnd::ran_dry, 0.5, 3, 100)));  // ran dry, but down within REQ-TR-004..006
}

TEST(ReturnFitness, NotFlownScoresTheWorst) {
  DescentResult d;
  EXPECT_EQ(return_fitness(d).objectives, (std::vector<double>(3, kNotFlownFitness)));
}

// Line numbers of this text matter: the test below points at them.
const std::string kReturnConfig =
    "mission {\n"                                                                                 // 1
    "  payload_mass_kg: 500 launch_azimuth_deg: 90\n"                                             // 2
    "  launch_site { latitude_deg: 28.6 longitude_deg: -80.6 altitude_m: 0 }\n"                   // 3
    "  target_orbit { altitude_m: 400000 }\n"                                                     // 4
    "}\n"                                                                                         // 5
    "stage { kind: LIQUID propellant: LOX_RP1 engines: 9\n"                                       // 6
    "  chamber_pressure_bar { value: 100 } exit_pressure_bar { value: 0.8 }\n"                    // 7
    "  stage_diameter_m { value: 1.8 } exit_diameter_m { value: 0.45 }\n"                         // 8
    "  burn_time_s { value: 160 } mixture_ratio { value: 2.4 }\n"                                 // 9
    "  pitch_deg { value: 89 } pitch_deg { value: 80 } pitch_deg { value: 60 } }\n"               // 10
    "stage { kind: LIQUID propellant: LOX_RP1\n"                                                  // 11
    "  chamber_pressure_bar { value: 100 } exit_pressure_bar { value: 0.05 }\n"                   // 12
    "  exit_diameter_m { value: 1.2 } burn_time_s { value: 300 } mixture_ratio { value: 2.4 }\n"  // 13
    "  pitch_deg { value: 30 } pitch_deg { value: 0 } pitch_deg { value: 0 } }\n"                 // 14
    "reuse { mode: DRL\n"                                                                         // 15
    "  reentry_start_altitude_m { value: 70000 } reentry_end_altitude_m { value: 40000 }\n"       // 16
    "  landing_burn_start_altitude_m { min: 500 max: 15000 }\n"                                   // 17
    "  reentry_target_speed_mps: SPEED\n"                                                         // 18
    "}\n";                                                                                        // 19

config::FlightInputs read_with_speed(const std::string& speed) {
  std::string text = kReturnConfig;
  text.replace(text.find("SPEED"), 5, speed);
  const auto doc = config::Document::parse(text, "return.pbtxt");
  return config::read_flight_inputs(*doc, config::read_vehicle_design(*doc, PropellantCatalog::builtin()));
}

TEST(ReturnConfig, ReentryTargetSpeed) {
  EXPECT_EQ(read_with_speed("800").plan.reentry_target_speed_mps, 800.0);
  for (const char* bad : {"0", "-5", "inf"}) {
    try {
      read_with_speed(bad);
      ADD_FAILURE() << "no ConfigError for " << bad;
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.line(), 18) << e.what();
      EXPECT_NE(std::string(e.what()).find("return.pbtxt:18"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("reentry_target_speed_mps"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace srlv::problem
