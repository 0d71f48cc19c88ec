// The one evaluation pipeline (common/problem/evaluate.hpp): a candidate's vector applied to the
// inputs read once equals the config with the vector fixed, read by the readers (the reference the
// optimiser's shortcut must reproduce), and the design rules of a fixed design hold for candidates.
#include <gtest/gtest.h>

#include <algorithm>

#include "srlv/problem/design_space.hpp"
#include "srlv/problem/evaluate.hpp"
#include "srlv/problem/launcher_problem.hpp"
#include "srlv/vehicle/design_rules.hpp"

#ifndef SRLV_EXAMPLES_DIR
#error "SRLV_EXAMPLES_DIR must name the examples folder"
#endif

namespace srlv::problem {
namespace {

std::unique_ptr<config::Document> example(const std::string& name) {
  const std::string path = std::string(SRLV_EXAMPLES_DIR) + "/" + name;
  return config::Document::parse(config::read_config_file(path), path);
}

// A vector at `at` of every range (0: the lower bounds, 1: the upper).
std::vector<double> at_fraction(const DesignSpace& space, double at) {
  std::vector<double> x;
  for (std::size_t i = 0; i < space.size(); ++i)
    x.push_back(space.bounds().lower[i] + at * (space.bounds().upper[i] - space.bounds().lower[i]));
  return x;
}

// Every named member of `a` equals `b`'s, bit for bit.
template <class T, class... Member>
void expect_equal_members(const T& a, const T& b, Member T::*... members) {
  const auto expect_equal = [](const auto& x, const auto& y) { EXPECT_EQ(x, y); };
  (expect_equal(a.*members, b.*members), ...);
}

TEST(DesignSpaceApply, EqualsReadingTheConfigWithTheVectorFixed) {
  // The reference problem in the coupled mode (every stage and return parameter free): for vectors
  // across the ranges, the shortcut and the readers give the same inputs, bit for bit.
  auto doc = example("reference_500kg_rp1.pbtxt");
  const auto inputs = read_problem_inputs(*doc, config::FreeParameters::mid_range);
  const DesignSpace space(*doc, Scope::everything);
  ASSERT_EQ(space.size(), 26u);  // 21 of the vehicle and ascent (Table 6.4), 5 of the return
  for (const double at : {0.1, 0.5, 0.9}) {
    const auto x = at_fraction(space, at);
    auto applied = inputs.design;
    space.apply(x, applied);
    const auto filled = config::Document::from_config(space.fill(doc->config(), x), doc->file_name());
    const auto read =
        read_problem_inputs(*filled, config::FreeParameters::mid_range);  // nothing free is left: every value as given
    ASSERT_EQ(applied.vehicle.stages.size(), read.design.vehicle.stages.size());
    for (std::size_t k = 0; k < applied.vehicle.stages.size(); ++k)
      expect_equal_members(applied.vehicle.stages[k], read.design.vehicle.stages[k], &StageDesign::chamber_pressure_Pa,
                           &StageDesign::exit_pressure_Pa, &StageDesign::diameter_m, &StageDesign::exit_diameter_m,
                           &StageDesign::burn_time_s, &StageDesign::coast_time_s, &StageDesign::mixture_ratio,
                           &StageDesign::engines);
    EXPECT_EQ(applied.flight.mission.pitch_deg, read.design.flight.mission.pitch_deg);
    const auto& p = applied.flight.plan;
    expect_equal_members(p, read.design.flight.plan, &ReturnPlan::boostback_time_s, &ReturnPlan::boostback_pitch_rad,
                         &ReturnPlan::yaw_rad, &ReturnPlan::reentry_start_altitude_m,
                         &ReturnPlan::reentry_end_altitude_m, &ReturnPlan::solve_landing_burn_start,
                         &ReturnPlan::landing_burn_start_altitude_m);
    EXPECT_FALSE(p.solve_landing_burn_start);  // fixed by the vector: flown as given
  }
}

TEST(DesignSpaceApply, AnUpperStageWithoutItsOwnDiameterTakesTheStageBelows) {
  // DESIGN.md: an upper stage without stage_diameter_m has the diameter of the stage below.
  auto doc = example("reference_500kg_rp1.pbtxt");
  auto config = doc->config();
  config.mutable_stage(1)->clear_stage_diameter_m();
  const auto tied = config::Document::from_config(config, doc->file_name());
  const auto inputs = read_problem_inputs(*tied, config::FreeParameters::mid_range, FlightInputsOf::ascent);
  const DesignSpace space(*tied, Scope::vehicle_and_ascent);
  ASSERT_EQ(space.size(), 20u);  // one diameter for the vehicle
  auto applied = inputs.design;
  space.apply(at_fraction(space, 0.25), applied);
  EXPECT_EQ(applied.vehicle.stages[0].diameter_m, 1.375);  // 1 + 0.25 (2.5 - 1), Table 6.4's range
  EXPECT_EQ(applied.vehicle.stages[1].diameter_m, 1.375);
}

TEST(DesignRules, NineNozzlesPackWithinTheStageOrTheCandidateIsInfeasible) {
  // launcher_elements.hpp: nine nozzles take 3.61 exit diameters (Falcon 9's octaweb, 8 around 1), so
  // on a 1.8 m stage 0.49 m nozzles fit (1.769 m) and 0.5 m ones do not (1.805 m).
  VehicleDesign design;
  design.stages.push_back(
      {.kind = StageKind::liquid, .propellant = "LOX_RP1", .engines = 9, .diameter_m = 1.8, .exit_diameter_m = 0.49});
  EXPECT_FALSE(design_rule_fault(design));
  design.stages[0].exit_diameter_m = 0.5;
  const auto fault = design_rule_fault(design);
  ASSERT_TRUE(fault);
  EXPECT_EQ(fault->stage, 0);
  EXPECT_EQ(fault->field, "exit_diameter_m");
  EXPECT_EQ(to_string(*fault).rfind("stage[1].exit_diameter_m: 9 nozzles of 0.5 m do not pack", 0), 0u);
}

TEST(LauncherProblem, ACandidateBreakingADesignRuleIsInfeasibleWithItsReason) {
  // Eq. 6.1: an infeasible vehicle scores 1e6. Nine 2 m nozzles on a 1 m first stage (the lower and
  // upper bounds of Table 6.4) cannot pack.
  const auto doc = example("reference_500kg_rp1.pbtxt");
  const LauncherProblem problem(*doc, launcher_settings_of(*doc));
  auto x = at_fraction(problem.space(), 0.0);
  const auto& names = problem.space().names();
  x[static_cast<std::size_t>(std::find(names.begin(), names.end(), "stage[1].exit_diameter_m") - names.begin())] = 2.0;
  const auto e = problem.evaluate(x);
  EXPECT_EQ(e.fitness_case, FitnessCase::infeasible_vehicle);
  EXPECT_EQ(e.fitness.objectives.front(), 1e6);
  EXPECT_NE(e.reason.find("do not pack within the stage diameter 1 m"), std::string::npos) << e.reason;
}

TEST(Evaluate, FliesWhatItIsAskedAndPricesTheSameWhateverItFlies) {
  // The SES-10 example (Table 4.1), a reusable Falcon 9 FT: the return is flown with
  // Flights::ascent_and_return (the commands'), never with Flights::ascent or Flights::none, and the
  // price does not depend on the flights (the cost model sees the vehicle only).
  const auto doc = example("falcon9_ft_ses10.pbtxt");
  const auto inputs = read_problem_inputs(*doc, config::FreeParameters::refused);
  const auto both = evaluate(inputs, {.flights = Flights::ascent_and_return});
  ASSERT_TRUE(both.built()) << both.infeasible_reason;
  EXPECT_TRUE(both.ascent);
  EXPECT_TRUE(both.descent);
  const auto ascent = evaluate(inputs, {.flights = Flights::ascent});
  EXPECT_TRUE(ascent.ascent);
  EXPECT_FALSE(ascent.descent);
  const auto priced_only = evaluate(inputs, {.flights = Flights::none});
  EXPECT_FALSE(priced_only.ascent);
  EXPECT_FALSE(priced_only.descent);
  EXPECT_EQ(priced_only.price_per_flight, both.price_per_flight);
  EXPECT_EQ(ascent.price_per_flight, both.price_per_flight);
}

}  // namespace
}  // namespace srlv::problem
