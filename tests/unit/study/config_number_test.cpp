// study::number_at and study::set_number (issue 12): a numeric config field read and set by its
// dotted path, the syntax of study overrides, through the one path setter (apply_override).
// References: the values written in the config text; unset fields are absent (the model's default
// applies, not protobuf's zero); integer fields take the nearest integer.
#include <gtest/gtest.h>

#include "srlv/study/study.hpp"

namespace srlv::study {
namespace {

constexpr const char* kText = R"(
stage { engines: 9 burn_time_s { value: 172.5 } chamber_pressure_bar { min: 30 max: 200 } }
cost { launches_per_year: 20 transcost { fc: 0.7 } }
)";

TEST(ConfigNumber, ReadsSetFieldsAndFixedParametersAndNothingForUnsetOnes) {
  const auto doc = config::Document::parse(kText, "c.pbtxt");
  const auto& c = doc->config();
  EXPECT_EQ(number_at(c, "cost.launches_per_year", "c.pbtxt", 1)->value, 20);
  EXPECT_EQ(number_at(c, "cost.transcost.fc", "c.pbtxt", 1)->value, 0.7);
  EXPECT_EQ(number_at(c, "stage[0].burn_time_s", "c.pbtxt", 1)->value, 172.5);
  const auto engines = number_at(c, "stage[0].engines", "c.pbtxt", 1);
  EXPECT_EQ(engines->value, 9);
  EXPECT_TRUE(engines->integer);
  EXPECT_FALSE(number_at(c, "cost.transcost.f1", "c.pbtxt", 1));  // unset: the model's default, not 0
  EXPECT_FALSE(number_at(c, "stage[1].engines", "c.pbtxt", 1));   // no second stage
  EXPECT_FALSE(number_at(c, "model_factors.isp", "c.pbtxt", 1));
}

TEST(ConfigNumber, BadPathsAreConfigErrorsAtTheirLine) {
  const auto doc = config::Document::parse(kText, "c.pbtxt");
  for (const std::string path :
       {"cost.nope", "cost.transcost", "stage.engines", "stage[0].chamber_pressure_bar", "cost.launches_per_year.x"}) {
    try {
      number_at(doc->config(), path, "s.pbtxt", 7);
      ADD_FAILURE() << path << " accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.file(), "s.pbtxt");
      EXPECT_EQ(e.line(), 7);
      EXPECT_EQ(e.field(), path);
    }
  }
}

TEST(ConfigNumber, SetNumberWritesWhatNumberAtReads) {
  auto c = config::Document::parse(kText, "c.pbtxt")->config();
  set_number(c, "cost.transcost.f1", 1.3, "s", 1);
  set_number(c, "model_factors.stage_inert_mass", 1.2688071, "s", 1);
  set_number(c, "stage[0].burn_time_s", 180.25, "s", 1);
  set_number(c, "cost.total_launches", 149.6, "s", 1);  // an integer field: the nearest integer
  EXPECT_EQ(number_at(c, "cost.transcost.f1", "s", 1)->value, 1.3);
  EXPECT_EQ(number_at(c, "model_factors.stage_inert_mass", "s", 1)->value, 1.2688071);  // 17 digits: exact
  EXPECT_EQ(number_at(c, "stage[0].burn_time_s", "s", 1)->value, 180.25);
  EXPECT_EQ(number_at(c, "cost.total_launches", "s", 1)->value, 150);
  EXPECT_EQ(c.cost().launches_per_year(), 20);  // the rest as it was
}

}  // namespace
}  // namespace srlv::study
