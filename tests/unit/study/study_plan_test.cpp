// Study files (common/study/study.hpp): overrides by path on a config, the matrix's variants, and the
// errors that name the study file, the line and the override path.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "srlv/study/study.hpp"

namespace {

using namespace srlv;

const char* kBase = R"(
mission { payload_mass_kg: 500 }
stage { kind: LIQUID propellant: LOX_RP1 engines: 9 chamber_pressure_bar { min: 30 max: 200 } }
stage { kind: LIQUID propellant: LOX_RP1 engines: 1 }
reuse { mode: RTLS reserved_propellant_fraction: 0.17 }
cost { recovery_fraction: 0.1 }
)";

study::StudyPlan plan(const std::string& text) {
  return study::plan_study(text, "s.pbtxt", [](const std::string&) { return std::string(kBase); });
}

// The message of the ConfigError that planning `text` throws ("no error" when it plans).
std::string plan_error(const std::string& text) {
  try {
    plan(text);
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(StudyPlan, MatrixIsTheCartesianProductInAxisOrder) {
  const auto p = plan(R"(base: "b"
axis { name: "a" level { name: "x" } level { name: "y" set { path: "mission.payload_mass_kg" value: "100" } } }
axis { name: "b" level { name: "1" set { path: "stage[0].engines" value: "1" } } level { name: "9" }
       level { name: "5" set { path: "stage[0].engines" value: "5" } } })");
  ASSERT_EQ(p.variants.size(), 6u);
  EXPECT_EQ(p.variants[0].name, "x_1");
  EXPECT_EQ(p.variants[5].name, "y_5");
  EXPECT_EQ(p.variants[5].config.mission().payload_mass_kg(), 100);
  EXPECT_EQ(p.variants[5].config.stage(0).engines(), 5);
  EXPECT_EQ(p.variants[1].config.stage(0).engines(), 9);  // the base's
}

TEST(StudyPlan, OverridesAppendRemoveAndTakeBareNumbersForParameters) {
  const auto p = plan(R"(base: "b"
variant { name: "three" set { path: "stage[2]" value: "kind: LIQUID propellant: LOX_LH2 engines: 1" } }
variant { name: "one" set { path: "stage[1]" remove: true } }
variant { name: "fixed" set { path: "stage[0].chamber_pressure_bar" value: "97.5" } })");
  ASSERT_EQ(p.variants.size(), 3u);
  ASSERT_EQ(p.variants[0].config.stage_size(), 3);
  EXPECT_EQ(p.variants[0].config.stage(2).propellant(), config::LOX_LH2);
  EXPECT_EQ(p.variants[1].config.stage_size(), 1);
  EXPECT_EQ(p.variants[2].config.stage(0).chamber_pressure_bar().value(), 97.5);
  EXPECT_FALSE(p.variants[2].config.stage(0).chamber_pressure_bar().has_min());
}

TEST(StudyPlan, ReuseModeClearsWhatTheModeImplies) {
  const auto p = plan(R"(base: "b"
variant { name: "drl" set { path: "cost.recovery_fraction" value: "0.3" } set { path: "reuse.mode" value: "DRL" } })");
  const auto& c = p.variants[0].config;
  EXPECT_EQ(c.reuse().mode(), config::DRL);
  EXPECT_FALSE(c.reuse().has_reserved_propellant_fraction());  // DRL's default (10 %) applies
  EXPECT_EQ(c.cost().recovery_fraction(), 0.3);                // the variant's own, set after the mode
}

// Every scalar kind of a config field from its text (the value read back is the one written), and
// the range of each integer kind (INT32_MAX + 1 for an int32, -1 for a uint64).
TEST(StudyPlan, OverridesSetEveryScalarKindAndCheckItsRange) {
  config::Config c;
  const auto set = [&](const std::string& path, const std::string& value) {
    study::apply_override(c, path, value, false, "s.pbtxt", 7);
  };
  set("optimizer.islands", "-3");                  // int32
  set("optimizer.max_evaluations", "9000000000");  // int64, above INT32_MAX
  set("optimizer.seed", "18446744073709551");      // uint64
  set("optimizer.F", "0.55");                      // double
  set("optimizer.coupled_return", "true");         // bool
  set("optimizer.algorithm", "DE");                // string
  set("reuse.mode", "DRL");                        // enum
  EXPECT_EQ(c.optimizer().islands(), -3);
  EXPECT_EQ(c.optimizer().max_evaluations(), 9000000000LL);
  EXPECT_EQ(c.optimizer().seed(), 18446744073709551ULL);
  EXPECT_EQ(c.optimizer().f(), 0.55);
  EXPECT_TRUE(c.optimizer().coupled_return());
  EXPECT_EQ(c.optimizer().algorithm(), "DE");
  EXPECT_EQ(c.reuse().mode(), config::DRL);
  const auto error = [&](const std::string& path, const std::string& value) {
    try {
      set(path, value);
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("optimizer.islands", "2147483648"), "s.pbtxt:7: optimizer.islands: out of range");
  EXPECT_EQ(error("optimizer.seed", "-1"), "s.pbtxt:7: optimizer.seed: must not be negative");
  EXPECT_EQ(error("optimizer.F", "0.5x"), "s.pbtxt:7: optimizer.F: wrong type: '0.5x' is not a number");
  EXPECT_EQ(error("optimizer.coupled_return", "yes"),
            "s.pbtxt:7: optimizer.coupled_return: wrong type: 'yes' is not true or false");
  EXPECT_EQ(error("reuse.mode", "REUSE_MODE_UNSET"),
            "s.pbtxt:7: reuse.mode: wrong value: 'REUSE_MODE_UNSET' is not one of EXPENDABLE, RTLS, DRL");
}

TEST(StudyPlan, BadOverridesNameTheFileLineAndPath) {
  const auto error = plan_error;
  EXPECT_EQ(error("base: \"b\"\nvariant { name: \"v\"\n set { path: \"reuse.moda\" value: \"DRL\" } }"),
            "s.pbtxt:3: reuse.moda: unknown field 'moda' in Reuse");
  EXPECT_EQ(error("base: \"b\"\nvariant { name: \"v\" set { path: \"stage[0].engines\" value: \"2.5\" } }"),
            "s.pbtxt:2: stage[0].engines: wrong type: '2.5' is not an integer");
  EXPECT_EQ(error("base: \"b\"\nvariant { name: \"v\" set { path: \"stage.engines\" value: \"2\" } }"),
            "s.pbtxt:2: stage.engines: 'stage' is repeated: name an element, stage[N]");
  EXPECT_EQ(error("base: \"b\"\nvariant { name: \"v\" set { path: \"mission.payload_mass_kg.x\" value: \"2\" } }"),
            "s.pbtxt:2: mission.payload_mass_kg.x: 'payload_mass_kg' is a value, not a message: nothing inside it");
  EXPECT_EQ(error("base: \"b\"\nvariant { name: \"v/w\" }"),
            "s.pbtxt:2: name: 'v/w' cannot name a results folder (letters, digits, '-', '_', '.')");
}

// An override goes through the config's range table (common/config/src/ranges.cpp), as the same value
// in a config file would: the bounds asserted are the table's own (Stage.engines [1, 64],
// Mission.payload_mass_kg [0.001, 1e6], Parameter values within the holder's range, NaN and inf
// refused everywhere), each error at the override's line with the field's path.
TEST(StudyPlan, OverridesOutOfTheConfigRangesNameTheFileLineAndField) {
  const auto error = plan_error;
  const auto variant = [](const std::string& set) { return "base: \"b\"\nvariant { name: \"v\"\n  " + set + " }\n"; };
  EXPECT_EQ(error(variant(R"(set { path: "stage[0].engines" value: "65" })")),
            "s.pbtxt:3: stage[0].engines: 65 is out of range: must be in [1, 64] (engines of a stage (Electron: 9))");
  EXPECT_EQ(error(variant(R"(set { path: "stage[0].engines" value: "64" })")), "no error");  // the bound itself
  EXPECT_EQ(error(variant(R"(set { path: "stage[0].engines" value: "0" })")),
            "s.pbtxt:3: stage[0].engines: 0 is out of range: must be in [1, 64] (engines of a stage (Electron: 9))");
  for (const char* not_finite : {"nan", "inf", "-inf", "1e999"})
    EXPECT_NE(error(variant(fmt::format(R"(set {{ path: "mission.payload_mass_kg" value: "{}" }})", not_finite)))
                  .find("s.pbtxt:3: mission.payload_mass_kg: "),
              std::string::npos)
        << not_finite;
  // A design parameter, as a bare number or its text, by its holder's range.
  EXPECT_NE(error(variant(R"(set { path: "stage[0].chamber_pressure_bar" value: "nan" })"))
                .find("s.pbtxt:3: stage[0].chamber_pressure_bar: nan is out of range"),
            std::string::npos);
  EXPECT_NE(error(variant(R"(set { path: "stage[0].burn_time_s" value: "min: 10 max: 1e300" })"))
                .find("s.pbtxt:3: stage[0].burn_time_s: max 1e+300 is out of range"),
            std::string::npos);
  // A message given as text: the field inside it.
  EXPECT_NE(error(variant(R"(set { path: "mission.target_orbit" value: "altitude_m: -5" })"))
                .find("s.pbtxt:3: mission.target_orbit.altitude_m: -5 is out of range"),
            std::string::npos);
  // The study's common overrides and the axes' levels, each at its own line.
  EXPECT_NE(error("base: \"b\"\n\nset { path: \"cost.learning_factor\" value: \"1.5\" }\n")
                .find("s.pbtxt:3: cost.learning_factor: 1.5 is out of range"),
            std::string::npos);
  EXPECT_NE(error("base: \"b\"\naxis { name: \"a\"\n level { name: \"x\" }\n level { name: \"y\" set { path: "
                  "\"reuse.min_throttle\" value: \"-0.1\" } } }\n")
                .find("s.pbtxt:4: reuse.min_throttle: -0.1 is out of range"),
            std::string::npos);
  // An inline base is held to the same table, at the line of its field.
  try {
    study::plan_study("base_config {\n  mission { payload_mass_kg: 500 }\n  stage { engines: 99 }\n}\n", "s.pbtxt",
                      nullptr);
    ADD_FAILURE() << "an inline base with 99 engines was accepted";
  } catch (const config::ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              "s.pbtxt:3: base_config.stage[0].engines: 99 is out of range: must be in [1, 64] (engines of a stage "
              "(Electron: 9))");
  }
}

}  // namespace
