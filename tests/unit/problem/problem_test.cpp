// The design problem: the design vector of a config, the fitness cases of section 6.2.1, and the
// reference problem of the thesis (Tables 6.3-6.4) solved to an orbit-reaching design.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "srlv/optimization/archipelago.hpp"
#include "srlv/optimization/thread_evaluator.hpp"
#include "srlv/problem/launcher_problem.hpp"

#ifndef SRLV_EXAMPLES_DIR
#error "SRLV_EXAMPLES_DIR must name the examples folder"
#endif

namespace srlv::problem {
namespace {

std::unique_ptr<config::Document> reference_problem() {
  const std::string path = std::string(SRLV_EXAMPLES_DIR) + "/reference_500kg_rp1.pbtxt";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return config::Document::parse(text.str(), path);
}

TEST(DesignSpace, TheFreeParametersInSchemaOrder) {
  // Table 6.4: stage 1 has Pc, Pe, Ds, De, tb, tc, O/F and 5 pitch points free; stage 2 Pc, Pe, Ds, De,
  // tb, O/F and 3 pitch points: 21 variables, with the bounds of the table.
  const auto doc = reference_problem();
  const DesignSpace space(*doc, Scope::vehicle_and_ascent);
  ASSERT_EQ(space.size(), 21u);
  EXPECT_EQ(space.names().front(), "stage[1].chamber_pressure_bar");
  EXPECT_EQ(space.names()[7], "stage[1].pitch_deg[1]");
  EXPECT_EQ(space.names().back(), "stage[2].pitch_deg[3]");
  EXPECT_EQ(space.bounds().lower.front(), 30);
  EXPECT_EQ(space.bounds().upper.front(), 200);
  EXPECT_EQ(space.bounds().upper.back(), 0.1);
  // The return's: boostback time, yaw, re-entry start and end, landing-burn start (4 when the last is solved).
  EXPECT_EQ(DesignSpace(*doc, Scope::return_trajectory).size(), 5u);
  EXPECT_EQ(DesignSpace(*doc, Scope::return_trajectory, {"landing_burn_start_altitude_m"}).size(), 4u);
  // Filling fixes the values in place.
  const auto filled = space.fill(doc->config(), space.bounds().lower);
  EXPECT_TRUE(filled.stage(0).chamber_pressure_bar().has_value());
  EXPECT_FALSE(filled.stage(0).chamber_pressure_bar().has_min());
  EXPECT_EQ(filled.stage(1).pitch_deg(2).value(), 0.0);
  EXPECT_THROW(space.fill(doc->config(), std::vector<double>(3, 0.0)), std::invalid_argument);
}

TEST(DesignSpace, AbsurdBoundsAreRefusedWithTheirLine) {
  // A bound of 2^64 (a fuzzed config once hung the search) or infinity is a typing error: exit 2,
  // file:line:field, before any evaluation.
  const auto doc = reference_problem();
  for (const std::string bad : {"18446744073709551615", "inf", "-1e300"}) {
    auto text = doc->config().DebugString();
    const std::string from = "max: 90\n";
    text.replace(text.find(from), from.size(), "max: " + bad + "\n");
    try {
      DesignSpace(*config::Document::parse(text, "bounds.pbtxt"), Scope::vehicle_and_ascent);
      ADD_FAILURE() << bad << ": accepted";
    } catch (const config::ConfigError& e) {
      EXPECT_EQ(e.field(), "stage[1].pitch_deg[1]") << e.what();
      EXPECT_GT(e.line(), 0) << e.what();
    }
  }
}

TEST(LauncherProblem, FitnessCasesOfEquations6_1To6_7) {
  const auto doc = reference_problem();
  const LauncherProblem problem(*doc);
  auto x = problem.space().bounds().lower;
  // Exit diameter larger than the stage (stage 1: De 2 m > Ds 1 m): infeasible, f = 1e6 (Eq. 6.1).
  x[3] = 2.0;
  x[2] = 1.0;
  const auto e = problem.evaluate(x);
  EXPECT_EQ(e.fitness_case, FitnessCase::infeasible_vehicle);
  EXPECT_EQ(e.fitness.objectives.front(), 1e6);
  EXPECT_FALSE(e.reason.empty());
  // The middle of the bounds: a vehicle that flies; its fitness lies in the band of its case.
  std::vector<double> mid;
  for (std::size_t i = 0; i < problem.space().size(); ++i)
    mid.push_back((problem.space().bounds().lower[i] + problem.space().bounds().upper[i]) / 2);
  mid[3] = 0.4;  // nine 1.1 m exits do not pack in the 1.75 m stage (engine_cluster_diameter_m); 0.4 m do
  const auto m = problem.evaluate(mid);
  EXPECT_GT(m.gtow_kg, 0);
  EXPECT_EQ(launcher_case_of(m.fitness, problem.settings()), static_cast<int>(m.fitness_case));
}

TEST(LauncherProblem, CoupledModeCarriesTheReturnInTheVector) {
  // Recommendation 10.1: the 21 vehicle-and-ascent variables and the 5 of the return in one vector;
  // a candidate that reaches orbit but does not land scores between cases 3 and 4.
  const auto doc = reference_problem();
  LauncherProblemSettings settings;
  settings.coupled_return = true;
  const LauncherProblem problem(*doc, settings);
  ASSERT_EQ(problem.space().size(), 26u);
  EXPECT_EQ(problem.space().names()[21], "reuse.boostback_time_s");
  std::vector<double> mid;
  for (std::size_t i = 0; i < problem.space().size(); ++i)
    mid.push_back((problem.space().bounds().lower[i] + problem.space().bounds().upper[i]) / 2);
  const auto e = problem.evaluate(mid);
  EXPECT_TRUE(std::isfinite(e.fitness.objectives.front()));
  if (e.fitness_case == FitnessCase::orbit_reached) {
    EXPECT_TRUE(e.landed);
  }
}

TEST(LauncherProblem, AnyVectorGivesAFiniteFitnessAndNoException) {
  // Robustness (DESIGN.md): whatever the optimiser proposes, inside the bounds or far outside them,
  // the evaluation is a finite fitness with a case, never an exception or a NaN.
  const auto doc = reference_problem();
  const LauncherProblem problem(*doc);
  const auto& b = problem.space().bounds();
  std::uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;  // Knuth's MMIX generator
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int trial = 0; trial < 400; ++trial) {
    std::vector<double> x(problem.space().size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      const double span = b.upper[i] - b.lower[i];
      x[i] = trial % 4 == 3 ? b.lower[i] + (uniform() * 6 - 3) * span
                            : b.lower[i] + uniform() * span;  // every 4th far outside
    }
    Evaluation e;
    ASSERT_NO_THROW(e = problem.evaluate(x)) << "trial " << trial;
    ASSERT_TRUE(std::isfinite(e.fitness.objectives.front())) << "trial " << trial << ": " << e.reason;
    ASSERT_TRUE(std::isfinite(e.fitness.violation));
  }
}

TEST(LauncherProblem, TheReferenceProblemReachesOrbitOnASmallBudget) {
  // Issue: the reference problem (two-stage RP-1, 9 engines, RTLS, 500 kg to 650 km SSO from Plesetsk)
  // with a small budget (4 jDE islands of 20, 100 generations: 8000 evaluations) finds a feasible
  // design that reaches the target orbit (REQ-TR-001..003).
  const auto doc = reference_problem();
  const LauncherProblem problem(*doc);
  optim::Archipelago a(problem.space().bounds(),
                       {.islands = 4,
                        .migration_interval = 10,
                        .island = {.population = 20, .variant = optim::DeVariant::jde, .seed = 1},
                        .stop = {.generations = 100}});
  optim::ThreadEvaluator e([&](const optim::Vector& x) { return problem.evaluate(x).fitness; }, 2);
  optim::run(a, e);
  const auto best = problem.evaluate(a.best().front().x);
  EXPECT_EQ(best.fitness_case, FitnessCase::orbit_reached) << best.reason;
  EXPECT_GT(best.price_per_flight, 0);
}

TEST(LauncherProblem, SameSeedSameCampaignWhateverTheThreads) {
  const auto doc = reference_problem();
  const LauncherProblem problem(*doc);
  const optim::ArchipelagoSettings s{.islands = 2,
                                     .island = {.population = 10, .variant = optim::DeVariant::jde, .seed = 5},
                                     .stop = {.generations = 8}};
  optim::Archipelago one(problem.space().bounds(), s), three(problem.space().bounds(), s);
  const auto f = [&](const optim::Vector& x) { return problem.evaluate(x).fitness; };
  optim::ThreadEvaluator e1(f, 1), e3(f, 3);
  optim::run(one, e1);
  optim::run(three, e3);
  EXPECT_EQ(one.best().front().x, three.best().front().x);
  EXPECT_EQ(one.best().front().f.objectives, three.best().front().f.objectives);
}

}  // namespace
}  // namespace srlv::problem
