// common/uncertainty: the one-at-a-time cases, the per-sample seeded draws and the statistics.
// References: R's quantile(type = 7) (the definition: h = (n - 1) q, linear between order
// statistics), the sample standard deviation of a textbook set, the moments of the uniform
// (1/2, 1/12), standard normal (0, 1) and triangular ((a + b + c) / 3) distributions, within 5
// standard errors of the sample means.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "srlv/uncertainty/uncertainty.hpp"

namespace srlv::uncertainty {
namespace {

TEST(Uncertainty, OneAtATimeGivesPlusAndMinusOfEachAndOnlyPlusWhenOneSided) {
  const std::vector<UncertainParameter> p = {
      {.path = "a", .nominal = 0.7, .change = 0.3, .change_down = 0.3, .relative = false, .one_sided = true},
      {.path = "b", .nominal = 20, .change = 0.5, .change_down = 0.25, .relative = true},
      {.path = "c", .nominal = 0.9, .change = 0.05, .change_down = 0.15}};
  const auto cases = one_at_a_time(p);
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0].parameter, 0u);
  EXPECT_DOUBLE_EQ(cases[0].value, 1.0);
  EXPECT_DOUBLE_EQ(cases[1].value, 30.0);
  EXPECT_DOUBLE_EQ(cases[2].value, 15.0);
  EXPECT_DOUBLE_EQ(cases[2].change, -0.25);
  EXPECT_DOUBLE_EQ(cases[3].value, 0.95);
  EXPECT_DOUBLE_EQ(cases[4].value, 0.75);
  EXPECT_DOUBLE_EQ(p[0].low(), 0.7);
}

TEST(Uncertainty, PercentilesAreRsTypeSeven) {
  const std::vector<double> x = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};  // quantile(1:10, c(.05, .5, .95)): 1.45 5.50 9.55
  EXPECT_NEAR(percentile(x, 0.05), 1.45, 1e-12);
  EXPECT_NEAR(percentile(x, 0.50), 5.50, 1e-12);
  EXPECT_NEAR(percentile(x, 0.95), 9.55, 1e-12);
  EXPECT_EQ(percentile(x, 1.0), 10);
  EXPECT_EQ(percentile(x, 0.0), 1);
}

TEST(Uncertainty, SummaryOfATextbookSet) {
  // 2 4 4 4 5 5 7 9: mean 5, population sd 2, sample sd sqrt(32 / 7).
  const std::vector<double> x = {9, 2, 5, 4, 4, 7, 4, 5};
  const auto s = summarize(x);
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, std::sqrt(32.0 / 7.0), 1e-12);
  EXPECT_NEAR(s.p50, 4.5, 1e-12);
  EXPECT_EQ(s.count, 8u);
  const auto m = running_mean(x);
  EXPECT_DOUBLE_EQ(m[0], 9.0);
  EXPECT_DOUBLE_EQ(m[1], 5.5);
  EXPECT_DOUBLE_EQ(m.back(), 5.0);
  const auto h = histogram(x, 7);
  std::size_t total = 0;
  for (auto c : h.counts) total += c;
  EXPECT_EQ(total, x.size());
  EXPECT_EQ(h.counts.front(), 1u);  // the 2
  EXPECT_EQ(h.counts.back(), 1u);   // the 9
}

TEST(Uncertainty, SampleDrawsDependOnlyOnSeedAndIndex) {
  const std::vector<UncertainParameter> p = {
      {.path = "a", .nominal = 1, .change = 0.1, .change_down = 0.1},
      {.path = "b", .nominal = 1, .change = 0.1, .change_down = 0.1, .distribution = Distribution::normal}};
  const auto a = draw_sample(p, 3, 42, 17), b = draw_sample(p, 3, 42, 17);
  EXPECT_EQ(a.values, b.values);
  EXPECT_EQ(a.normals, b.normals);
  EXPECT_NE(draw_sample(p, 3, 42, 18).values, a.values);
  EXPECT_NE(draw_sample(p, 3, 43, 17).values, a.values);
  // The parameters' values do not depend on how many extra normals follow them.
  EXPECT_EQ(draw_sample(p, 0, 42, 17).values, a.values);
}

TEST(Uncertainty, DistributionsHaveTheirMoments) {
  constexpr int n = 200000;
  const UncertainParameter uniform{.path = "u", .nominal = 0.5, .change = 0.5, .change_down = 0.5};
  const UncertainParameter normal{
      .path = "n", .nominal = 0, .change = 2, .change_down = 2, .distribution = Distribution::normal};  // sd 1
  const UncertainParameter triangular{
      .path = "t", .nominal = 0.2, .change = 0.8, .change_down = 0.2, .distribution = Distribution::triangular};
  std::vector<double> u, z, t;
  for (int i = 0; i < n; ++i) {
    SampleStream s(7, static_cast<std::uint64_t>(i));
    u.push_back(draw(uniform, s));
    z.push_back(draw(normal, s));
    t.push_back(draw(triangular, s));
  }
  const double se = 5.0 / std::sqrt(n);
  const auto su = summarize(u), sz = summarize(z), st = summarize(t);
  EXPECT_NEAR(su.mean, 0.5, se * std::sqrt(1.0 / 12));
  EXPECT_NEAR(su.sd, std::sqrt(1.0 / 12), 0.002);
  EXPECT_NEAR(sz.mean, 0.0, se);
  EXPECT_NEAR(sz.sd, 1.0, 0.01);
  // Triangular over [0, 1] with mode 0.2: mean 0.4, variance (a^2 + b^2 + c^2 - ab - ac - bc) / 18 = 0.84 / 18.
  EXPECT_NEAR(st.mean, 0.4, se * std::sqrt(0.84 / 18));
  EXPECT_NEAR(st.sd, std::sqrt(0.84 / 18), 0.002);
  EXPECT_GE(*std::min_element(t.begin(), t.end()), 0.0);
  EXPECT_LE(*std::max_element(t.begin(), t.end()), 1.0);
}

}  // namespace
}  // namespace srlv::uncertainty
