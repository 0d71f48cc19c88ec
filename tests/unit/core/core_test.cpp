// Error statistics (thesis Eq. 3.35-3.37) and the data-table reader.
#include <gtest/gtest.h>

#include <vector>

#include "srlv/core/csv.hpp"
#include "srlv/core/error.hpp"
#include "srlv/core/statistics.hpp"

namespace srlv {
namespace {

TEST(ErrorStatistics, HandCalculation) {
  // Relative errors +10 % and -10 %: mu = 0, E = 10 %, sigma (about mu, over n) = 10 %.
  const std::vector<double> actual{100, 200}, model{110, 180};
  const auto s = error_statistics(actual, model);
  EXPECT_NEAR(s.mean_relative_error_pct, 0.0, 1e-12);
  EXPECT_NEAR(s.mean_absolute_error_pct, 10.0, 1e-12);
  EXPECT_NEAR(s.standard_deviation_pct, 10.0, 1e-12);
  EXPECT_EQ(s.samples, 2);
}

TEST(ErrorStatistics, ModelAboveActualIsPositive) {
  const std::vector<double> actual{100}, model{120};
  EXPECT_NEAR(error_statistics(actual, model).mean_relative_error_pct, 20.0, 1e-12);
}

TEST(CsvTable, MetadataHeaderAndRows) {
  const CsvTable t("# kind: liquid   # a comment\n# density: 1141\nname,value,note\na,1.5,\nb,2,x\n", "test.csv");
  EXPECT_EQ(t.meta("kind"), "liquid");
  EXPECT_DOUBLE_EQ(t.meta_number("density"), 1141.0);
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_DOUBLE_EQ(t.number(0, "value"), 1.5);
  EXPECT_FALSE(t.has_number(0, "note"));
  EXPECT_EQ(t.cell(1, "note"), "x");
  EXPECT_THROW(t.number(0, "missing"), InputError);
  EXPECT_THROW(CsvTable("a,b\n1,2,3\n", "bad.csv"), InputError);
}

}  // namespace
}  // namespace srlv
