#pragma once
// Development and manufacturing of one element (thesis section 5.1.2-5.1.3 and Appendix C), before
// the TransCost factors. k EUR of 2015.

#include "srlv/cost/cost_parameters.hpp"

namespace srlv {

struct ElementDevelopment {
  double fm1 =
      0;  // first flight model, Eq. C.1: the TFU, M/PA being added on top (issue 9; the CERs' TFU holds no M&PA)
  double eng = 0;   // engineering, DD FM1, Eq. C.3
  double mait = 0;  // manufacturing, assembly, integration and test, FM1 (STH + L_d #HW), Eq. C.5
  double mpa = 0;   // management and product assurance, (MAIT + ENG) M/PA, Eq. C.4
  double without_mpa() const { return eng + mait; }
};

// `units` identical units per vehicle (#HW); L_d is the mean learning over them (cost-model notes, A1).
ElementDevelopment element_development(double tfu_unit_keur, int units, const CostParameters& p);

// c_p f0 f1 f3 f10 f11 of Eq. 5.4, f0 = 1.04^N over the vehicle's N stages (N = 2 under
// ConventionSwitches::f0_of_two_stages).
double development_factor(const CostParameters& p, ReuseMode mode, std::size_t stages);

// c_p f10 f11 of Eq. 5.7.
double manufacturing_factor(const CostParameters& p);

// The learning factor of one vehicle's set of `units` units of an element when `vehicles` sets are
// built: the mean over all units built (LearningMode::average) or over the last set's
// (LearningMode::nth), with Wright learning over units (Eq. 5.5).
double manufacturing_learning(int units, long vehicles, const CostParameters& p);

// The learning factor of the last set of `units` units when `vehicles` sets are built (whatever
// the learning mode): the refurbishment basis of the thesis's results.
double last_set_learning(int units, long vehicles, const CostParameters& p);

// Manufacturing of one vehicle's set, before the factors and without M/PA.
double element_manufacturing_per_vehicle(double fm1_keur, int units, long vehicles, const CostParameters& p);

}  // namespace srlv
